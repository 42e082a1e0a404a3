/**
 * Aerial skiing poses: the human's (../humanPose.ts, its words, degrees and sign conventions),
 * and the poses the skier stands and rides the in-run in. The skier has no ankle to set: its
 * shins are fixed square to the skis.
 */
import type { PoseAngles } from '../../sim/character/build';
import { humanPose, type ArmPose, type HumanPose } from '../humanPose';

export type { ArmPose } from '../humanPose';
/** the skier sets no ankle: its shins are fixed square to the skis */
export type SkierPose = HumanPose;

export const skierPose = (p: SkierPose): PoseAngles => humanPose(p);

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
   * standing on the skis, knees a little bent, arms down. The shins lean forward in the boots
   * (skier.ts BOOT_FORWARD_LEAN_DEG), so 15 deg of knee bend leaves the thighs upright, and the
   * COM is over the middle of the boots with the trunk leaned 30 deg forward at the hips (0.1 cm
   * ahead, placed; the balance holds it there).
   */
  standing: { hip: 30, knee: 15, waist: 5, neck: 0, arms: ARMS_DOWN },
  /**
   * the in-run's crouch: knees bent 30 deg, trunk forward over them, arms reaching forward; the
   * COM over the boots' middle at 60 deg of hip flexion (0.2 cm ahead, placed). Each 5 deg more of
   * knee carries the hips back some 4 cm, which the trunk must bring forward again.
   */
  inrun: { hip: 60, knee: 30, waist: 15, neck: -15, arms: ARMS_FORWARD },
} as const satisfies Record<string, SkierPose>;
