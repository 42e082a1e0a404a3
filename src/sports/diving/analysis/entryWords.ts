/**
 * The words for a water entry, one vocabulary for the result card, the optimizer panel and the
 * CLI (`npm run simulate`'s entrySummary, `npm run optimize`'s text), so that the same number has
 * the same name and unit wherever it is shown:
 *   - "first contact": the angle from vertical (deg) the instant the first body touches the water;
 *   - "through the water": the RMS angle from vertical (deg RMS) from first contact until the
 *     upper body is under, the square root of the thesis's entry cost C (rad^2);
 *   - "at most": the largest angle from vertical in that time (deg);
 *   - "over" past vertical in the direction of the rotation, "short" not yet there, "sideways"
 *     leaning out of the somersault plane;
 *   - the verdict (entryVerdict.ts): clean, acceptable, over-rotated, short, twisted, flat.
 */
import type { EntrySense } from './entryMeasures';
import {
  ACCEPTABLE_CONTACT_ANGLE,
  ACCEPTABLE_WATER_ANGLE,
  CLEAN_CONTACT_ANGLE,
  CLEAN_WATER_ANGLE,
  FLAT_CONTACT_ANGLE,
  type EntryVerdict,
} from './entryVerdict';

const DEG = 180 / Math.PI;

/** The names of the entry's numbers, as labels. */
export const ENTRY_LABELS = {
  contact: 'angle at first contact',
  water: 'angle through the water',
  max: 'largest angle in the water',
  cost: 'entry cost C',
} as const;

export const SENSE_WORDS: Readonly<Record<EntrySense, string>> = {
  over: 'over',
  short: 'short',
  sideways: 'sideways',
};

/** The verdict as a heading word. */
export const VERDICT_WORDS: Readonly<Record<EntryVerdict, string>> = {
  clean: 'clean',
  acceptable: 'acceptable',
  'over-rotated': 'over-rotated',
  short: 'short (under-rotated)',
  twisted: 'twisted',
  flat: 'flat',
};

/** What C is, in one sentence (the optimizer's metric and the CLI's cost). */
export const ENTRY_COST_MEANING =
  'C: the mean of the squared angle between the body and the vertical from first contact until the upper ' +
  'body is under water, in rad² (lower is a cleaner entry); its square root is the angle through the water, in ° RMS.';

/** deg: the verdict's limits, which an angle shown rounded must not seem to sit on the wrong side of */
export const ENTRY_LIMITS: readonly number[] = [
  CLEAN_CONTACT_ANGLE,
  CLEAN_WATER_ANGLE,
  ACCEPTABLE_CONTACT_ANGLE,
  ACCEPTABLE_WATER_ANGLE,
  FLAT_CONTACT_ANGLE,
];

/**
 * Degrees to `digits` decimals (whole degrees on the card and in the summaries); one more decimal
 * when the rounded angle would land on a limit it is not on (45.3° is flat, "45°" would not read so).
 */
const degrees = (deg: number, digits = 0): string => {
  const a = Math.abs(deg);
  const shown = Number(a.toFixed(digits));
  const onLimit = ENTRY_LIMITS.some((limit) => shown === limit && a !== limit);
  return `${a.toFixed(onLimit ? digits + 1 : digits)}°`;
};

/** Whether an angle is large enough, as shown, for its sense to mean anything. */
const showsSense = (deg: number, digits: number): boolean => Number(Math.abs(deg).toFixed(digits)) > 0.5;

/** The angle at first contact, e.g. "3° over" ("–" without a water entry). */
export const contactText = (angle: number | null, sense: EntrySense | null, digits = 0): string =>
  angle === null
    ? '–'
    : `${degrees(angle, digits)}${sense !== null && showsSense(angle, digits) ? ` ${SENSE_WORDS[sense]}` : ''}`;

/** The angle through the water, e.g. "22° RMS over" ("–" if the upper body never went under). */
export const waterText = (rmsAngle: number | null, sense: EntrySense | null, digits = 0): string =>
  rmsAngle === null
    ? '–'
    : `${degrees(rmsAngle, digits)} RMS${sense !== null && showsSense(rmsAngle, digits) ? ` ${SENSE_WORDS[sense]}` : ''}`;

/** The largest angle in the water, e.g. "41°". */
export const maxText = (maxAngle: number | null): string => (maxAngle === null ? '–' : degrees(maxAngle));

/** The angle through the water a cost C (rad^2) amounts to (deg RMS). */
export const rmsAngleOfCost = (cost: number): number => Math.sqrt(cost) * DEG;

/** C in rad² and the angle through the water it is, e.g. "0.1146 rad² (19.4° RMS through the water)". */
export const costText = (cost: number): string =>
  `${cost < 0.1 ? cost.toFixed(4) : cost.toFixed(3)} rad² (${rmsAngleOfCost(cost).toFixed(1)}° RMS through the water)`;

/** What the verdict is judged from, as the report carries it. */
export interface EntryFigures {
  readonly entryAngle: number | null;
  readonly entryContactSense: EntrySense | null;
  readonly entryRmsAngle: number | null;
  readonly entrySense: EntrySense | null;
  readonly entryMaxAngle: number | null;
  readonly entryVerdict: EntryVerdict | null;
}

/** Why the verdict is what it is, with its limits and no number of the dive's own (the card shows those beside it). */
export function verdictReason(v: EntryVerdict): string {
  switch (v) {
    case 'clean':
      return `within ${CLEAN_CONTACT_ANGLE}° of vertical at first contact and ${CLEAN_WATER_ANGLE}° RMS through the water`;
    case 'acceptable':
      return `within ${ACCEPTABLE_CONTACT_ANGLE}° at first contact and ${ACCEPTABLE_WATER_ANGLE}° RMS through the water, not within the clean ${CLEAN_CONTACT_ANGLE}° and ${CLEAN_WATER_ANGLE}° RMS`;
    case 'flat':
      return `more than ${FLAT_CONTACT_ANGLE}° from vertical at first contact`;
    case 'over-rotated':
      return 'the body went past vertical, beyond the acceptable limits';
    case 'short':
      return 'the body had not rotated to vertical, beyond the acceptable limits';
    case 'twisted':
      return 'the body leaned sideways, beyond the acceptable limits';
  }
}

/** The verdict as the head of a sentence. */
const VERDICT_HEADINGS: Readonly<Record<EntryVerdict, string>> = {
  clean: 'Clean entry',
  acceptable: 'Acceptable entry',
  'over-rotated': 'Over-rotated',
  short: 'Short (under-rotated)',
  twisted: 'Twisted',
  flat: 'Flat',
};

/** "Over-rotated: the body went past vertical, beyond the acceptable limits." */
export const verdictText = (v: EntryVerdict): string => `${VERDICT_HEADINGS[v]}: ${verdictReason(v)}.`;

/**
 * The entry in one line, e.g. "first contact 3° over; through the water 22° RMS over, at most 41°:
 * acceptable"; null without a water entry.
 */
export function entrySummary(f: EntryFigures): string | null {
  if (f.entryAngle === null) return null;
  const water =
    f.entryRmsAngle === null
      ? 'through the water – (the upper body never went under)'
      : `through the water ${waterText(f.entryRmsAngle, f.entrySense)}, at most ${maxText(f.entryMaxAngle)}`;
  const verdict = f.entryVerdict === null ? '' : `: ${VERDICT_WORDS[f.entryVerdict]}`;
  return `first contact ${contactText(f.entryAngle, f.entryContactSense)}; ${water}${verdict}`;
}
