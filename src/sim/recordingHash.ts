/**
 * The trajectory hash of a recording: the SHA-256 of every recorded state (../motion/hash.ts), the
 * number a share link, a motion file and a replay compare to tell the same motion bit for bit.
 * Every sport's report carries it, so it lives beside the recording, not in a sport's analysis.
 */
import { trajectoryHash } from '../motion/hash';
import { STATE_STRIDE, type Recording } from './recording';

/** Hash of every state in a recording. */
export function recordingHash(rec: Recording): string {
  return trajectoryHash(rec.states, rec.frameCount * rec.bodies.length * STATE_STRIDE);
}
