/**
 * The thesis's human in anatomical words and degrees, turned into joint coordinates: the diver
 * and the skier are the same body (tables A.1 and A.3), so they share this mapping and add only
 * the legs' own dofs (the diver's ankles and knee roll; the skier's ankles are fixed). Sign
 * conventions (x left, y up, z forward): hip flexion turns the thigh forward (-x), knee flexion the
 * shin back (+x), waist and neck flexion bend forward (+x). Arms: `plane` is the plane the arm
 * swings in (-90 deg forward, 0 sideways, +90 backward), `elevation` its angle above horizontal
 * (-90 down, +90 overhead).
 */
import type { PoseAngles } from '../sim/character/build';

export interface ArmPose {
  /** deg */
  plane?: number;
  /** deg */
  elevation?: number;
  /** deg, 0 straight */
  elbow?: number;
}

export interface HumanPose {
  /** deg of hip flexion (both hips) */
  hip?: number;
  /** deg of knee flexion */
  knee?: number;
  /** deg of waist flexion */
  waist?: number;
  /** waist twist, deg, + turns the chest to the athlete's left */
  waistTwist?: number;
  /** sideways bend of the waist, deg, + towards the athlete's left */
  waistSide?: number;
  /** deg of neck flexion */
  neck?: number;
  arms?: ArmPose;
  armL?: ArmPose;
  armR?: ArmPose;
}

/** Sets a dof's target from degrees (times `scale`, the dof's sign); undefined leaves it free. */
export type SetDof = (name: string, deg: number | undefined, scale?: number) => void;

const rad = Math.PI / 180;

/**
 * The pose's joint targets (rad). `leg` sets a character's own leg dofs for side 'L' or 'R', after
 * that side's knee flexion (the order the targets are listed in stays the same for a character).
 */
export function humanPose(p: HumanPose, leg?: (side: 'L' | 'R', set: SetDof) => void): PoseAngles {
  const out: Record<string, number> = {};
  const set: SetDof = (name, deg, scale = 1) => {
    if (deg !== undefined) out[name] = deg * rad * scale;
  };
  for (const s of ['L', 'R'] as const) {
    set(`hip${s}.x`, p.hip, -1);
    set(`hip${s}.z`, p.hip === undefined ? undefined : 0);
    set(`hip${s}.y`, p.hip === undefined ? undefined : 0);
    set(`knee${s}.x`, p.knee);
    leg?.(s, set);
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
