/**
 * The outcome of a take in a few words, in its sport's words (src/ui/results/: a dive's entry, a
 * jump's landing), for setting the previous take beside the current one.
 */
import type { Take } from '../state/previousTake';
import { resultView } from './results';

export const takeOutcomeText = (take: Take): string => resultView(take.report).outcome(take.report);

/** "previous: 105B, first contact 1.7° over, … (acceptable) · now: …" */
export const comparisonText = (previous: Take, current: Take): string =>
  `previous: ${takeOutcomeText(previous)} · now: ${takeOutcomeText(current)}`;
