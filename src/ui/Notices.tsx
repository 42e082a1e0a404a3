/**
 * Notices over the view: the machine cannot keep up (the speed dropped), and errors or refused
 * presses.
 */
import { slowdown } from '../state/selectors';
import { useSession } from './driverContext';

export function Notices() {
  const { slow, error } = useSession((s) => ({ slow: slowdown(s), error: s.error }));
  return (
    <div className="notices">
      {slow && (
        <p className="notice notice-slow" role="alert" data-testid="behind-notice">
          This machine cannot keep up: the simulation runs at {slow.achieved.toFixed(2)}x instead of{' '}
          {slow.asked}x. Simulated time is not skipped; the dive is just slower. A slower speed may run
          smoothly.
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
