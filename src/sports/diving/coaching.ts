/**
 * Diving's coach on the seam (src/sports/coach.ts), issue 12: from a dive's report, what kind of
 * failure it is, a hint a novice can act on for each kind the recognizer names, the candidate
 * edits worth simulating (each an edit the timeline itself makes: retime or repoint an event, said
 * the way a coach would say it: "extend 0.08 s earlier"), how good an outcome is, and an outcome
 * in the card's words.
 */
import type { MotionReport } from './analysis/report';
import type { CoachCandidate, SportCoach } from '../coach';
import { repointed, retimed, seconds } from '../coach';
import type { EngineEvent } from '../engine';
import { DIVING_ACTION_BY_ID } from './actions';

/** The failures the recognizer names, and a valid dive (which may still enter less than cleanly). */
export type FailureKind =
  | 'never-took-off'
  | 'no-water'
  | 'not-a-real-takeoff'
  | 'wrong-entry'
  | 'flat'
  | 'a-jump'
  | 'over-rotated'
  | 'short'
  | 'twisted'
  | 'valid';

/** The report's failure, in the order the analysis checks them (its first failing check). */
export function failureKind(report: MotionReport): FailureKind {
  const p = report.problem ?? '';
  if (p === 'never took off') return 'never-took-off';
  if (p === 'never reached the water') return 'no-water';
  if (p.startsWith('not a real takeoff')) return 'not-a-real-takeoff';
  if (/ entry after .* expected\)$/.test(p)) return 'wrong-entry';
  if (p.startsWith('flat on')) return 'flat';
  if (p.includes('a jump, not a dive')) return 'a-jump';
  if (
    report.entryVerdict === 'over-rotated' ||
    report.entryVerdict === 'short' ||
    report.entryVerdict === 'twisted'
  )
    return report.entryVerdict;
  return 'valid';
}

/** For every kind, what a novice can do about it, in their words. */
export const HINTS: Readonly<Record<FailureKind, string>> = {
  'never-took-off':
    'The diver never left the platform: press takeoff while the legs are still bent from the crouch, with y higher for a stronger jump.',
  'no-water': 'The dive never reached the water: give it time, or take off further out over the edge.',
  'not-a-real-takeoff':
    'The push did not come from the feet: press takeoff earlier, before the toes roll over the edge, or lean less in the stand.',
  'wrong-entry':
    'The diver entered the wrong way up: change the amount of rotation, by taking off harder or holding the position longer.',
  flat: 'The diver landed flat: extend earlier if it turned too far, later if it did not turn far enough.',
  'a-jump':
    'The diver did not rotate: bend more at the waist at the takeoff (a larger x on its pad) to start a somersault.',
  'over-rotated': 'The diver turned past vertical: extend earlier to stop the rotation sooner.',
  short: 'The diver did not turn far enough: extend later, or take off harder, to rotate more.',
  twisted: 'The diver entered twisted: twist less, or extend earlier to stop the twist before the water.',
  valid: 'A valid dive: to enter cleaner, fine-tune when the extension is pressed.',
};

const label = (e: EngineEvent) => DIVING_ACTION_BY_ID.get(e.action)?.label ?? e.action;
const stageOf = (e: EngineEvent) => DIVING_ACTION_BY_ID.get(e.action)?.stage;
/** "extend" for an extension, "take off" for a takeoff, else the action's name */
const verb = (e: EngineEvent) =>
  stageOf(e) === 'extension' ? 'extend' : stageOf(e) === 'takeoff' ? 'take off' : `press ${label(e)}`;

function lastIndex(events: readonly EngineEvent[], stage: string): number {
  for (let i = events.length - 1; i >= 0; i--) if (stageOf(events[i]) === stage) return i;
  return -1;
}

/**
 * The candidate edits: for the first failure the recognizer names, and for an entry that is not
 * clean (the card judges both: a takeoff that was no real one and an over-rotated entry are two
 * things to fix), each one timeline edit, at most a handful.
 */
export function candidates(events: readonly EngineEvent[], report: MotionReport): CoachCandidate[] {
  const kind = failureKind(report);
  const out: CoachCandidate[] = [];
  const add = (c: CoachCandidate) => {
    if (!out.some((o) => o.words === c.words)) out.push(c);
  };
  const retime = (i: number, dt: number) => {
    if (i <= 0) return;
    const r = retimed(events, i, events[i].t + dt);
    if (r) add({ words: `${verb(events[i])} ${seconds(dt)} ${dt < 0 ? 'earlier' : 'later'}`, events: r });
  };
  const repoint = (i: number, dx: number, dy: number, words: string) => {
    const r = repointed(events, i, dx, dy);
    if (r)
      add({
        words: `${words} (${label(r[i])} at x ${r[i].x.toFixed(2)}, y ${r[i].y.toFixed(2)})`,
        events: r,
      });
  };
  const extension = lastIndex(events, 'extension');
  const takeoff = lastIndex(events, 'takeoff');
  const stand = lastIndex(events, 'stand');
  const over = report.entrySense === 'over' || report.entryContactSense === 'over';
  switch (kind) {
    case 'never-took-off':
      for (const dt of [-0.05, -0.1]) retime(takeoff, dt);
      repoint(takeoff, 0, 0.2, 'jump harder');
      break;
    case 'no-water':
      repoint(takeoff, 0, 0.2, 'jump harder');
      break;
    case 'a-jump':
      repoint(takeoff, 0.2, 0, 'bend more at the takeoff');
      repoint(takeoff, 0.4, 0, 'bend much more at the takeoff');
      break;
    case 'not-a-real-takeoff':
      for (const dt of [-0.02, -0.05]) retime(takeoff, dt);
      repoint(stand, -0.2, 0, 'lean less in the stand');
      break;
    default:
      break;
  }
  // the entry, judged on its own
  const verdict = report.entryVerdict;
  if (verdict === 'over-rotated') for (const dt of [-0.04, -0.08, -0.12]) retime(extension, dt);
  else if (verdict === 'short') {
    for (const dt of [0.04, 0.08, 0.12]) retime(extension, dt);
    repoint(takeoff, 0, 0.15, 'jump harder');
  } else if (verdict !== null && verdict !== 'clean')
    for (const dt of over ? [-0.04, -0.08, 0.04] : [0.04, 0.08, -0.04]) retime(extension, dt);
  return out;
}

/** How far through the recognizer's checks a dive gets: 0 valid, higher is an earlier failure. */
const FAILURE_RANK: Readonly<Record<FailureKind, number>> = {
  'never-took-off': 6,
  'no-water': 5,
  'not-a-real-takeoff': 4,
  'wrong-entry': 3,
  flat: 2,
  'a-jump': 1,
  'over-rotated': 0,
  short: 0,
  twisted: 0,
  valid: 0,
};

/**
 * How good an outcome is, lower better: how far through the recognizer's checks it gets first
 * (a change that makes the dive valid, or fails it later, helps most), then keeping the dive it was,
 * then the entry cost (the RMS angle through the water squared, rad²).
 */
export function outcomeScore(report: MotionReport, code: string | null): number {
  const rank = report.valid ? 0 : Math.max(1, FAILURE_RANK[failureKind(report)]);
  return rank * 100 + (code !== null && report.code !== code ? 10 : 0) + (report.entryCost ?? 5);
}

/** The outcome of a change, in the card's words: the dive it is, whether valid, and its entry. */
export function outcomeText(r: MotionReport): string {
  const dive = r.valid
    ? `a valid ${r.code ?? 'dive'}`
    : `${r.code ?? 'no dive number'}, still not valid (${r.problem ?? 'see the card'})`;
  return r.entrySummary ? `${dive}; ${r.entrySummary}` : dive;
}

/** The hint for a report: the takeoff analysis's own names what happened at the platform. */
export function divingHint(report: MotionReport): { kind: FailureKind; words: string } {
  const kind = failureKind(report);
  const words =
    kind === 'not-a-real-takeoff' && report.takeoff?.hint ? `Try: ${report.takeoff.hint}.` : HINTS[kind];
  return { kind, words };
}

export const DIVING_COACH: SportCoach<MotionReport> = {
  hint: divingHint,
  candidates,
  score: (report, original) => outcomeScore(report, original.code),
  outcome: outcomeText,
};
