/** Recorded frames cut down to what the view draws: positions and orientations, as Float32. */
import { STATE_STRIDE, type Recording } from '../sim/recording';
import { FRAME_BODY_STRIDE } from './protocol';

export interface FrameChunk {
  /** s: time of the first frame */
  t0: number;
  /** s between frames */
  interval: number;
  count: number;
  /** count * bodies * FRAME_BODY_STRIDE numbers, transferable */
  states: Float32Array;
}

export function recordingFrames(rec: Recording, fromFrame: number): FrameChunk {
  const bodies = rec.bodies.length;
  const count = Math.max(0, rec.frameCount - fromFrame);
  const states = new Float32Array(count * bodies * FRAME_BODY_STRIDE);
  for (let f = 0; f < count; f++)
    for (let b = 0; b < bodies; b++) {
      const src = ((fromFrame + f) * bodies + b) * STATE_STRIDE;
      const dst = (f * bodies + b) * FRAME_BODY_STRIDE;
      for (let k = 0; k < FRAME_BODY_STRIDE; k++) states[dst + k] = rec.states[src + k];
    }
  return { t0: fromFrame * rec.frameInterval, interval: rec.frameInterval, count, states };
}
