/**
 * Aerial skiing poses in anatomical words and degrees, turned into the skier's joint coordinates,
 * and the poses the skier stands and rides the in-run in. Sign conventions are the diver's
 * (src/sports/diving/pose.ts): hip flexion turns the thigh forward (-x), knee flexion the shin back
 * (+x), waist and neck flexion bend forward (+x). Arms: `plane` is the plane the arm swings in
 * (-90 deg forward, 0 sideways, +90 backward), `elevation` its angle above horizontal (-90 down,
 * +90 overhead). The skier has no ankle to set: its shins are fixed square to the skis.
 */
import type { PoseAngles } from '../../sim/character/build';

export interface ArmPose {
  /** deg */
  plane?: number;
  /** deg */
  elevation?: number;
  /** deg, 0 straight */
  elbow?: number;
}

export interface SkierPose {
  /** deg of hip flexion (both hips) */
  hip?: number;
  /** deg of knee flexion */
  knee?: number;
  /** deg of waist flexion */
  waist?: number;
  /** waist twist, deg, + turns the chest to the skier's left */
  waistTwist?: number;
  /** sideways bend of the waist, deg, + towards the skier's left */
  waistSide?: number;
  /** deg of neck flexion */
  neck?: number;
  arms?: ArmPose;
  armL?: ArmPose;
  armR?: ArmPose;
}

const rad = Math.PI / 180;

export function skierPose(p: SkierPose): PoseAngles {
  const out: Record<string, number> = {};
  const set = (name: string, deg: number | undefined, scale = 1) => {
    if (deg !== undefined) out[name] = deg * rad * scale;
  };
  for (const s of ['L', 'R']) {
    set(`hip${s}.x`, p.hip, -1);
    set(`hip${s}.z`, p.hip === undefined ? undefined : 0);
    set(`hip${s}.y`, p.hip === undefined ? undefined : 0);
    set(`knee${s}.x`, p.knee);
    const arm = { ...p.arms, ...(s === 'L' ? p.armL : p.armR) };
    set(`shoulder${s}.y`, arm.plane);
    set(`shoulder${s}.z`, arm.elevation);
    set(`elbow${s}.y`, arm.elbow, -1);
    set(`elbow${s}.x`, arm.elbow === undefined ? undefined : 0);
  }
  set('waist.x', p.waist);
  set('waist.y', p.waistTwist);
  set('waist.z', p.waistSide);
  set('neck.x', p.neck);
  set('neck.y', p.neck === undefined ? undefined : 0);
  set('neck.z', p.neck === undefined ? undefined : 0);
  return out;
}

/** Arms hanging by the sides, a little forward: standing. */
export const ARMS_DOWN: ArmPose = { plane: -90, elevation: -75, elbow: 10 };
/** Arms reaching forward at shoulder height, elbows a little bent: the in-run's ride. */
export const ARMS_FORWARD: ArmPose = { plane: -90, elevation: 0, elbow: 20 };
/** Arms raised overhead in front: the finish, or the start's arm raise at its top. */
export const ARMS_UP: ArmPose = { plane: -90, elevation: 80, elbow: 0 };

/**
 * The poses, as data. The hips' angles are where the balance starts from; it moves them (at most
 * balance.ts HIP_REACH) to keep the centre of mass over the middle of the boots.
 */
export const SKIER_POSES = {
  /**
   * standing on the skis, knees a little bent, arms down. With the shins square to the skis (the
   * ankles fixed at the table's angle, no boot forward lean) the COM is over the middle of the
   * boots only with the trunk leaned forward: 35 deg of hip flexion, where the balance settles it
   * on flat snow (34.8 deg; without it the pose's 20 deg left the COM 4.6 cm behind the boots).
   */
  standing: { hip: 35, knee: 8, waist: 5, neck: 0, arms: ARMS_DOWN },
  /**
   * the in-run's crouch: knees bent 20 deg, trunk forward over them, arms reaching forward; 59 deg
   * of hip flexion is where the balance settles it on flat snow. A deeper crouch carries the hips
   * back further than the trunk can bring the COM forward: at 30 deg of knee the hips reached the
   * balance's limit (20 deg past the pose) with the trunk nearly level and the COM still 3 cm
   * behind the boots.
   */
  inrun: { hip: 59, knee: 20, waist: 15, neck: -15, arms: ARMS_FORWARD },
} as const satisfies Record<string, SkierPose>;
