/** The palette: the twelve diving actions of table B.1 as pads, in the order a dive uses them. */
import { DIVING_ACTIONS } from '../sports/diving/actions';
import { useDriver, useSession } from './driverContext';
import { padAvailability } from './padAvailability';
import { Pad } from './Pad';
import { padPreviewed } from '../state/sessionUpdates';

export function Palette() {
  const driver = useDriver();
  const { status, currentAction, facing, lastPressed } = useSession((s) => ({
    status: s.status,
    currentAction: s.currentAction,
    facing: s.facing,
    lastPressed: s.lastPressed,
  }));
  const available = padAvailability(status, currentAction, facing);
  return (
    <section className="palette" aria-label="palette">
      {DIVING_ACTIONS.map((a) => (
        <Pad
          key={a.id}
          action={a}
          reason={available[a.id]}
          lastPressed={lastPressed[a.id]}
          onPress={(p) => void driver.press(a.id, p)}
          onPreview={(p) => driver.store.setState(padPreviewed(a.id, p))}
        />
      ))}
    </section>
  );
}
