/**
 * The edits of a motion's events on the timeline, as pure functions: retime an event (kept between
 * its neighbours, the start fixed at t = 0, times on whole milliseconds), move its point on the
 * pad, insert an action at a time, delete an event. Each returns the new events, or the reason the
 * edit is refused (the sport's rule for which action may follow which, given the environment:
 * sequenceOf), so a refused edit changes nothing.
 */
import { sportOf, type SportSetting } from '../sports';
import type { MotionEventData } from '../worker/protocol';
import type { PadPoint } from './sessionStore';

/** Why a sequence of action ids cannot be simulated (null when it can). */
export type SequenceRule = (ids: readonly string[]) => string | null;

/** The rule of a setting: its sport's, in its environment. */
export const sequenceOf =
  (setting: SportSetting): SequenceRule =>
  (ids) =>
    sportOf(setting.sport).sequenceProblem(ids, setting.environment);

export type EditResult = { events: MotionEventData[] } | { refused: string };

/** s: the smallest gap between two events (one simulation step) */
export const MIN_GAP = 0.001;

const ms = (t: number) => Math.round(t * 1000) / 1000;

/** The time event i may take: whole ms, after the one before it and before the one after it. */
export function clampedTime(
  events: readonly MotionEventData[],
  i: number,
  t: number,
  end = Infinity,
): number {
  if (i === 0) return 0;
  const lo = events[i - 1].t + MIN_GAP;
  const hi = Math.min(end, i + 1 < events.length ? events[i + 1].t - MIN_GAP : Infinity);
  return ms(Math.min(hi, Math.max(lo, ms(t))));
}

function checked(rule: SequenceRule, events: MotionEventData[]): EditResult {
  const problem = rule(events.map((e) => e.action));
  return problem ? { refused: problem } : { events };
}

export function retimed(
  rule: SequenceRule,
  events: readonly MotionEventData[],
  i: number,
  t: number,
  end?: number,
): EditResult {
  if (!events[i]) return { refused: `there is no event ${i + 1}` };
  return checked(
    rule,
    events.map((e, k) => (k === i ? { ...e, t: clampedTime(events, i, t, end) } : e)),
  );
}

export function repointed(
  rule: SequenceRule,
  events: readonly MotionEventData[],
  i: number,
  p: PadPoint,
): EditResult {
  if (!events[i]) return { refused: `there is no event ${i + 1}` };
  return checked(
    rule,
    events.map((e, k) => (k === i ? { ...e, x: p.x, y: p.y } : e)),
  );
}

/** A new event of `action` at time t (whole ms, after the start), at `p` on its pad. */
export function inserted(
  rule: SequenceRule,
  events: readonly MotionEventData[],
  t: number,
  action: MotionEventData['action'],
  p: PadPoint,
): EditResult {
  const at = ms(t);
  if (!(at > 0)) return { refused: 'move the cursor past the start to insert an action' };
  const found = events.findIndex((e) => e.t > at);
  const i = found < 0 ? events.length : found;
  const next = [...events.slice(0, i), { t: at, action, x: p.x, y: p.y }, ...events.slice(i)];
  next[i] = { ...next[i], t: clampedTime(next, i, at) };
  return checked(rule, next);
}

export function removed(rule: SequenceRule, events: readonly MotionEventData[], i: number): EditResult {
  if (!events[i]) return { refused: `there is no event ${i + 1}` };
  if (events.length === 1) return { refused: 'a motion needs at least its start' };
  return checked(
    rule,
    events.filter((_, k) => k !== i),
  );
}

/** The same events (times, actions and points)? */
export const sameEvents = (a: readonly MotionEventData[], b: readonly MotionEventData[]): boolean =>
  a.length === b.length &&
  a.every((e, i) => e.t === b[i].t && e.action === b[i].action && e.x === b[i].x && e.y === b[i].y);
