/**
 * The palette: the twelve diving actions of table B.1 as pads, in the order a dive uses them.
 * Online, a press applies the action now. Offline (the timeline shown), the selected event's pad
 * shows its point as a red crosshair and a press there moves it; a press on another pad inserts
 * its action at the cursor (a refused one says why on the timeline).
 */
import { DIVING_ACTIONS } from '../sports/diving/actions';
import { useDriver, useOffline, useRefiner, useSession } from './driverContext';
import { padAvailability, type PadAvailability } from './padAvailability';
import { Pad } from './Pad';
import { padPreviewed } from '../state/sessionUpdates';

/** Offline, every pad can be pressed: to move the selected event's point, or to insert. */
const OFFLINE_AVAILABILITY = Object.fromEntries(DIVING_ACTIONS.map((a) => [a.id, null])) as PadAvailability;

export function Palette() {
  const driver = useDriver();
  const refiner = useRefiner();
  const { status, currentAction, facing, lastPressed } = useSession((s) => ({
    status: s.status,
    currentAction: s.currentAction,
    facing: s.facing,
    lastPressed: s.lastPressed,
  }));
  const { offline, selectedIndex, selected } = useOffline((s) => ({
    offline: s.active,
    selectedIndex: s.selected,
    selected: s.selected === null ? null : (s.history.present[s.selected] ?? null),
  }));
  const available = offline ? OFFLINE_AVAILABILITY : padAvailability(status, currentAction, facing);
  return (
    <section className="palette" aria-label="palette">
      {DIVING_ACTIONS.map((a) => (
        <Pad
          key={offline && selected?.action === a.id ? `${a.id}-event-${selectedIndex}` : a.id}
          action={a}
          reason={available[a.id]}
          lastPressed={offline ? (selected?.action === a.id ? selected : undefined) : lastPressed[a.id]}
          onPress={(p) =>
            offline
              ? selectedIndex !== null && selected?.action === a.id
                ? void refiner.repoint(selectedIndex, p)
                : void refiner.insert(a.id, p)
              : void driver.press(a.id, p)
          }
          onPreview={(p) => driver.store.setState(padPreviewed(a.id, p))}
        />
      ))}
    </section>
  );
}
