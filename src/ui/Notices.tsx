/**
 * Notices over the view: the machine cannot keep up (the speed dropped), errors or refused
 * presses, and about the last motion opened (a bad link, a replay that differs from the original).
 */
import { slowdown } from '../state/selectors';
import { useOffline, useSession } from './driverContext';

export function Notices() {
  // primitives only: the selector's result is compared shallowly
  const { slow, asked, achieved, error } = useSession((s) => {
    const notice = slowdown(s);
    return {
      slow: notice !== null,
      asked: notice?.asked ?? 0,
      achieved: notice?.achieved ?? 0,
      error: s.error,
    };
  });
  const notice = useOffline((s) => s.notice);
  return (
    <div className="notices">
      {slow && (
        <p className="notice notice-slow" role="alert" data-testid="behind-notice">
          This machine cannot keep up: the simulation runs at {achieved.toFixed(2)}x instead of {asked}x.
          Simulated time is not skipped; the dive is just slower. A slower speed may run smoothly.
        </p>
      )}
      {error && (
        <p className="notice notice-error" role="alert">
          {error}
        </p>
      )}
      {notice && (
        <p
          className={`notice ${notice.tone === 'problem' ? 'notice-error' : 'notice-slow'}`}
          role="alert"
          data-testid="motion-notice"
        >
          {notice.text}
        </p>
      )}
    </div>
  );
}
