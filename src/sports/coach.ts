/**
 * The sport seam, coaching side: what the result card's coaching needs of a sport (the kind of
 * failure its report names and a hint a novice can act on, the few candidate edits worth
 * simulating, how good an outcome is, and an outcome in words). Each sport's coach lives in its
 * own folder (src/sports/<sport>/coaching.ts) and reads only its own report; the shared code
 * (src/analysis/coaching.ts, the coaching worker, the card) picks it from COACHES
 * (./coaches.ts). Pure: no physics engine, no DOM; the worker simulates the candidates.
 */
import type { EngineEvent, SportReport } from './engine';

/** The failure a report names, as data (`kind`, the sport's own list) and a hint in words. */
export interface CoachHint {
  readonly kind: string;
  readonly words: string;
}

/** A change to try: the edited events (one timeline edit) and how a coach would say it. */
export interface CoachCandidate {
  /** how a coach says the change: an action, by how much, which way ("… 0.08 s earlier") */
  readonly words: string;
  readonly events: EngineEvent[];
}

export interface SportCoach<Report extends SportReport = SportReport> {
  /** what went wrong (or how it went) and what to try, from the report alone */
  readonly hint: (report: Report) => CoachHint;
  /** the edits worth simulating for this report, each one timeline edit, at most a handful */
  readonly candidates: (events: readonly EngineEvent[], report: Report) => CoachCandidate[];
  /** how good an outcome is, lower better; `original` is the motion as it is (keeping its code counts) */
  readonly score: (report: Report, original: Report) => number;
  /** an outcome in the card's words ("a valid 101A; first contact 2° over…") */
  readonly outcome: (report: Report) => string;
}

/**
 * Event i at time t, if it stays after the event before it and before the one after it (1 ms
 * apart at least, times on whole milliseconds, as the timeline's edits keep them; the first event
 * stays at 0); null if not.
 */
export function retimed(events: readonly EngineEvent[], i: number, t: number): EngineEvent[] | null {
  const at = Math.round(t * 1000) / 1000;
  if (i <= 0 || i >= events.length) return null;
  if (at < events[i - 1].t + 0.001 || (i + 1 < events.length && at > events[i + 1].t - 0.001)) return null;
  return events.map((e, k) => (k === i ? { ...e, t: at } : e));
}

/**
 * Event i pressed at another point of its pad, each coordinate moved by (dx, dy) and kept in
 * [0, 1] on whole thousandths; null when the point does not move.
 */
export function repointed(
  events: readonly EngineEvent[],
  i: number,
  dx: number,
  dy: number,
): EngineEvent[] | null {
  if (i < 0 || i >= events.length) return null;
  const e = events[i];
  const x = Math.min(1, Math.max(0, Math.round((e.x + dx) * 1000) / 1000));
  const y = Math.min(1, Math.max(0, Math.round((e.y + dy) * 1000) / 1000));
  if (x === e.x && y === e.y) return null;
  return events.map((ev, k) => (k === i ? { ...ev, x, y } : ev));
}

/** "0.05 s" */
export const seconds = (dt: number): string => `${Math.abs(dt).toFixed(2)} s`;

/** A list of candidates without two of the same words (the first kept). */
export function distinct(candidates: readonly (CoachCandidate | null)[]): CoachCandidate[] {
  const out: CoachCandidate[] = [];
  for (const c of candidates) if (c && !out.some((o) => o.words === c.words)) out.push(c);
  return out;
}
