/**
 * Notices over the view: the machine cannot keep up (the speed dropped), and errors or refused
 * presses.
 */
import { slowdown } from '../state/selectors';
import { useSession } from './driverContext';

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
    </div>
  );
}
