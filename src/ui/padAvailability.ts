/**
 * Which pads can be pressed now, and if not, why: the palette's view of the sport's rule for which
 * action may follow which (its definition's sequenceProblem, given the environment) and of the
 * session's status. A motion starts with a start action, so an athlete standing ready takes only
 * those (a start restarts the motion with it).
 */
import type { SportDefinition } from '../sports/sport';
import type { SessionState, SessionStatus } from '../state/sessionStore';

/** For every action of the sport: null when it can be pressed, else the reason it cannot. */
export type PadAvailability = Readonly<Record<string, string | null>>;

/** sequenceProblem says "event 3: ..."; on a pad the event is the one pressed, so it goes */
const EVENT_PREFIX = /^event \d+: /;

export function padAvailability(
  sport: SportDefinition,
  status: SessionStatus,
  pressed: readonly string[],
  environment: unknown,
): PadAvailability {
  const before = status === 'ready' ? [] : pressed;
  const reason = (next: string): string | null => {
    if (status === 'loading') return 'the simulation is starting';
    if (status === 'finished') return `the ${sport.words.motion} is over: restart to go again`;
    return sport.sequenceProblem([...before, next], environment)?.replace(EVENT_PREFIX, '') ?? null;
  };
  return Object.fromEntries(sport.actions.map((a) => [a.id, reason(a.id)]));
}

/** The palette's pads now: offline (the timeline shown) all of them, online as the motion allows. */
export function paletteAvailability(
  sport: SportDefinition,
  session: Pick<SessionState, 'status' | 'events' | 'setting'>,
  offline: boolean,
): PadAvailability {
  // offline every pad can be pressed: to move the selected event's point, or to insert
  if (offline) return Object.fromEntries(sport.actions.map((a) => [a.id, null]));
  return padAvailability(
    sport,
    session.status,
    session.events.map((e) => e.action),
    session.setting.environment,
  );
}
