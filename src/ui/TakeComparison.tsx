/**
 * "What if": the previous take's outcome beside the current one's, each named, and the "Show
 * previous take" switch for it and its ghost in the view. Shown while a motion is refined on the
 * timeline and an earlier take of it is kept (src/state/previousTake.ts).
 */
import { useStore } from 'zustand';
import { useShallow } from 'zustand/react/shallow';
import { useOffline, useRefiner } from './driverContext';
import { takeOutcomeText } from './takeComparisonText';

export function TakeComparison() {
  const refiner = useRefiner();
  const active = useOffline((s) => s.active);
  const { previous, current, show } = useStore(
    refiner.takes,
    useShallow((s) => ({ previous: s.previous, current: s.current, show: s.show })),
  );
  if (!active || !previous || !current) return null;
  return (
    <div className="take-comparison" role="group" aria-label="previous take">
      <label className="switch">
        <input type="checkbox" checked={show} onChange={(e) => refiner.showPrevious(e.target.checked)} />
        Show previous take
      </label>
      {show && (
        <p className="take-outcomes" data-testid="take-comparison">
          <span className="take-previous">previous: {takeOutcomeText(previous)}</span>
          {' · '}
          <span className="take-now">now: {takeOutcomeText(current)}</span>
        </p>
      )}
    </div>
  );
}
