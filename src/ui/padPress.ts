/**
 * A press on a pad, from the pointer, the keyboard or a gamepad: online it applies the action now;
 * offline (the timeline shown) it moves the selected event's point if the event is of this action,
 * else inserts the action at the cursor; a recording playing is paused first.
 */
import type { PadPoint } from '../state/sessionStore';
import type { OnlineSessionDriver } from './onlineSession';
import type { OfflineRefiner } from './offlineRefiner';

export function pressPad(
  driver: OnlineSessionDriver,
  refiner: OfflineRefiner,
  action: string,
  point: PadPoint,
): Promise<unknown> {
  const offline = refiner.store.getState();
  if (!offline.active) return driver.press(action, point);
  if (offline.playing) refiner.pausePlaying();
  const selected = offline.selected === null ? null : offline.history.present[offline.selected];
  return offline.selected !== null && selected?.action === action
    ? refiner.repoint(offline.selected, point)
    : refiner.insert(action, point);
}
