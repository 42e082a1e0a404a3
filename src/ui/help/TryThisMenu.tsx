/**
 * "Try this": the presets of the sport on screen (its definition's, src/sports/<sport>/index.ts);
 * choosing one stands its athlete ready in its environment and at its speed and shows its points
 * on the pads, numbered in order with their times, to press in turn.
 */
import { useGuide, useGuideState } from './guideContext';
import { presetsOf } from './presetLoad';
import { useSession } from '../driverContext';

export function TryThisMenu() {
  const guide = useGuide();
  const sport = useSession((s) => s.setting.sport);
  const shown = useGuideState((s) => (s.shown ? `${s.shown.sport}/${s.shown.name}` : null));
  return (
    <details className="try-this">
      <summary>Try this</summary>
      <ul>
        {presetsOf(sport).map(({ name, title }) => (
          <li key={name}>
            <button
              type="button"
              aria-pressed={shown === `${sport}/${name}`}
              onClick={(e) => {
                e.currentTarget.closest('details')?.removeAttribute('open');
                void guide.show({ sport, name });
              }}
            >
              {title}
            </button>
          </li>
        ))}
        {shown && (
          <li>
            <button type="button" onClick={() => guide.store.setState({ shown: null })}>
              Hide the points
            </button>
          </li>
        )}
      </ul>
    </details>
  );
}
