/**
 * Diving poses: the human's (../humanPose.ts, its words, degrees and sign conventions) with the
 * diver's ankles (plantar flexion turns the toes down, +x) and its knees' roll held at 0.
 */
import type { PoseAngles } from '../../sim/character/build';
import { humanPose, type HumanPose } from '../humanPose';

export type { ArmPose } from '../humanPose';

export interface DivingPose extends HumanPose {
  /** deg of plantar flexion */
  ankle?: number;
}

export const divingPose = (p: DivingPose): PoseAngles =>
  humanPose(p, (s, set) => {
    set(`knee${s}.z`, p.knee === undefined ? undefined : 0);
    set(`ankle${s}.x`, p.ankle);
  });
