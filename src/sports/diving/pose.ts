/**
 * Diving poses in anatomical words and degrees, turned into the diver's joint coordinates.
 * Sign conventions of the diver's joints (x left, y up, z forward): hip flexion turns the thigh
 * forward (-x), knee flexion the shin back (+x), plantar flexion the toes down (+x), waist and neck
 * flexion bend forward (+x). Arms: `plane` is the plane the arm swings in (-90 deg forward,
 * 0 sideways, +90 backward) and `elevation` its angle above horizontal (-90 down, +90 overhead).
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

export interface DivingPose {
  hip?: number;
  knee?: number;
  ankle?: number;
  waist?: number;
  /** waist twist, deg, + turns the chest to the diver's left */
  waistTwist?: number;
  /** sideways bend of the waist, deg, + towards the diver's left */
  waistSide?: number;
  neck?: number;
  arms?: ArmPose;
  armL?: ArmPose;
  armR?: ArmPose;
}

const rad = Math.PI / 180;

export function divingPose(p: DivingPose): PoseAngles {
  const out: Record<string, number> = {};
  const set = (name: string, deg: number | undefined, scale = 1) => {
    if (deg !== undefined) out[name] = deg * rad * scale;
  };
  for (const s of ['L', 'R']) {
    set(`hip${s}.x`, p.hip, -1);
    set(`hip${s}.z`, p.hip === undefined ? undefined : 0);
    set(`hip${s}.y`, p.hip === undefined ? undefined : 0);
    set(`knee${s}.x`, p.knee);
    set(`knee${s}.z`, p.knee === undefined ? undefined : 0);
    set(`ankle${s}.x`, p.ankle);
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
