/**
 * The coaching worker: simulates the candidate edits of a finished dive (src/analysis/coaching.ts)
 * off the main thread and answers with the one change most likely to help, or null. One request
 * at a time; the client ends a worker whose answer is no longer wanted.
 */
import { adviseOn } from '../analysis/coaching';
import { OfflineMotion } from './offline';
import type { FromCoach, ToCoach } from './coachClient';

const scope = self as unknown as {
  postMessage(message: FromCoach): void;
  onmessage: ((e: MessageEvent<ToCoach>) => void) | null;
};
scope.onmessage = ({ data: { requestId, setting, events, report } }) => {
  // the coaching is diving's (its candidates are dive edits): only a diving motion is sent here
  const advice = adviseOn(
    events,
    report,
    (edited) => new OfflineMotion(setting, edited).report() as typeof report,
  );
  scope.postMessage({ requestId, advice });
};
