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
