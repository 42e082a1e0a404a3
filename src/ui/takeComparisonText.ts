/**
 * The outcome of a take in a few words, for setting the previous take beside the current one:
 * the dive number, the entry angle to a tenth of a degree and the verdict of the entry (the worst
 * fault of src/ui/entryVerdict.ts, or clean), e.g. "105B, entry 14.2° (over-rotated)".
 */
import { DIVING_ACTION_BY_ID } from '../sports/diving/actions';
import type { Take } from '../state/previousTake';
import { entryFaults, type EntryFaultKind } from './entryVerdict';

const FAULT_WORDS: Record<EntryFaultKind, string> = {
  'over-rotated': 'over-rotated',
  short: 'short',
  twisted: 'twisted',
  flat: 'flat',
  'off-vertical': 'not straight',
};

/** The entry's verdict in a word or two: the worst fault, clean, or why it is no dive. */
export function takeVerdict(take: Take): string {
  const { report } = take;
  // the first stand fixes the facing (the session's facing belongs to the online dive)
  const facing = take.events[0] ? (DIVING_ACTION_BY_ID.get(take.events[0].action)?.facing ?? null) : null;
  const [worst] = entryFaults(report, take.entryPose, facing);
  if (worst) return FAULT_WORDS[worst.kind];
  if (report.entryAngle === null) return 'no entry';
  return report.valid ? 'clean' : (report.problem ?? 'no dive');
}

export function takeOutcomeText(take: Take): string {
  const { code, entryAngle } = take.report;
  const entry = entryAngle === null ? 'no entry angle' : `entry ${entryAngle.toFixed(1)}°`;
  return `${code ?? 'no dive number'}, ${entry} (${takeVerdict(take)})`;
}

/** "previous: 105B, entry 14.2° (over-rotated) · now: 105B, entry 4.1° (clean)" */
export const comparisonText = (previous: Take, current: Take): string =>
  `previous: ${takeOutcomeText(previous)} · now: ${takeOutcomeText(current)}`;
