/**
 * Coaching on the result card (issue 12), for any sport: the sport's coach (src/sports/coach.ts,
 * each sport's own in its folder) names the failure, gives a hint and the few candidate edits worth
 * trying; here each candidate is simulated (in a Web Worker: src/worker/coach.worker.ts) and the
 * one whose outcome is best kept, if it is better than the motion as it is.
 */
import { coachOf } from '../sports/coaches';
import type { CoachCandidate, SportCoach } from '../sports/coach';
import type { EngineEvent, SportReport } from '../sports/engine';
import type { SportReportOf } from '../sports/engines';

/** The chosen change, with the outcome the simulation gave it. */
export interface Advice<Report extends SportReport = SportReportOf> extends CoachCandidate {
  /** the failure the coach named for the motion as it was */
  readonly kind: string;
  /** the report of the motion with the change */
  readonly after: Report;
  /** that outcome in the card's words */
  readonly outcome: string;
}

/**
 * The one change most likely to help: each of the coach's candidates simulated (`simulate`, the
 * worker's offline simulation), the best kept if it beats the motion as it is; null when none does.
 */
export function adviseWith<Report extends SportReport>(
  coach: SportCoach<Report>,
  events: readonly EngineEvent[],
  report: Report,
  simulate: (events: EngineEvent[]) => Report,
): Advice<Report> | null {
  let best: Advice<Report> | null = null;
  let bestScore = coach.score(report, report);
  for (const c of coach.candidates(events, report)) {
    const after = simulate(c.events);
    const score = coach.score(after, report);
    if (score < bestScore - 1e-6) {
      bestScore = score;
      best = { ...c, kind: coach.hint(report).kind, after, outcome: coach.outcome(after) };
    }
  }
  return best;
}

/** The advice for a report of any sport, by its own sport's coach. */
export const adviseOn = (
  events: readonly EngineEvent[],
  report: SportReportOf,
  simulate: (events: EngineEvent[]) => SportReportOf,
): Advice | null => adviseWith(coachOf(report.sport), events, report, simulate);
