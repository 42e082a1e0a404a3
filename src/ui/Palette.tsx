/**
 * The palette: the twelve diving actions of table B.1 as pads, in the order a dive uses them.
 * Online, a press applies the action now. Offline (the timeline shown), the selected event's pad
 * shows its point as a red crosshair and a press there moves it; the other pads wait.
 */
import { DIVING_ACTIONS } from '../sports/diving/actions';
import type { DivingActionId } from '../sports/diving/actionIds';
import { useDriver, useOffline, useRefiner, useSession } from './driverContext';
import { padAvailability, type PadAvailability } from './padAvailability';
import { Pad } from './Pad';
import { padPreviewed } from '../state/sessionUpdates';
import type { MotionEventData } from '../worker/protocol';

/** Offline, only the selected event's pad can be pressed. */
function offlineAvailability(selected: MotionEventData | null): PadAvailability {
  const reason = (id: DivingActionId) =>
    selected?.action === id ? null : 'select an event of this action on the timeline to move its point';
  return Object.fromEntries(DIVING_ACTIONS.map((a) => [a.id, reason(a.id)])) as PadAvailability;
}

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
  const available = offline ? offlineAvailability(selected) : padAvailability(status, currentAction, facing);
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
              ? selectedIndex !== null && void refiner.repoint(selectedIndex, p)
              : void driver.press(a.id, p)
          }
          onPreview={(p) => driver.store.setState(padPreviewed(a.id, p))}
        />
      ))}
    </section>
  );
}
