/**
 * A dive's outcome in a few words, for setting the previous take beside the current one: the dive
 * number, the entry's two angles to a tenth of a degree (at first contact, through the water) and
 * the entry's verdict, all from the report in the words of src/sports/diving/analysis/entryWords.ts, e.g.
 * "105B, first contact 1.7° over, through the water 19.4° RMS over (acceptable)".
 */
import type { MotionReport } from '../../sports/diving/analysis/report';
import { contactText, VERDICT_WORDS, verdictText, waterText } from '../../sports/diving/analysis/entryWords';

/** The entry's verdict in a word or two, or why there is none. */
export function diveVerdictWords(report: MotionReport): string {
  if (report.entryVerdict === null)
    return report.entryAngle === null ? 'no entry' : (report.problem ?? 'no dive');
  return VERDICT_WORDS[report.entryVerdict];
}

export function diveOutcomeText(r: MotionReport): string {
  const entry =
    r.entryAngle === null
      ? 'no water entry'
      : `first contact ${contactText(r.entryAngle, r.entryContactSense, 1)}, through the water ${waterText(r.entryRmsAngle, r.entrySense, 1)}`;
  return `${r.code ?? 'no dive number'}, ${entry} (${diveVerdictWords(r)})`;
}

/** The result card in a few sentences (the guided first dive's end), with the preset's own words. */
export function diveExplained(report: MotionReport, presetResult: string): string[] {
  return [
    report.code
      ? `The title, ${report.code}, is the dive number the simulation recognized from the rotation and the position.`
      : 'The title says no dive number: the rotation and position match no listed dive.',
    presetResult,
    report.entryVerdict ? `The entry: ${verdictText(report.entryVerdict)}` : 'There was no water entry.',
    report.valid
      ? 'It is a valid dive.'
      : `It is not a valid dive: ${report.problem ?? 'see what went wrong on the card'}. The card says what to try.`,
    'Edit it on the timeline below the view (drag an event, or press a pad to insert one), or press New live dive.',
  ];
}
