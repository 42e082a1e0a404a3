/**
 * One verdict on a water entry from its two angles: the angle at first contact (deg from the
 * vertical the dive calls for, the instant the first body touches the water) and the angle through
 * the water (deg RMS from first contact until the upper body is under, the square root of the
 * thesis's entry cost C). A dive that touches the water vertical but rotates on through it is not
 * clean: most of the thesis's own dives enter within a few degrees and then go on to 13-40 deg
 * RMS. The card, the optimizer and the CLI all take the verdict from here (words: entryWords.ts).
 */
import type { Entry } from './diveAnalysis';
import { FLAT_ENTRY_ANGLE } from './entryMeasures';
import type { EntrySense } from './entryMeasures';

/**
 * deg at first contact: a clean entry touches the water closer than this to vertical (the
 * gallery's own standard for a good dive: every gallery dive enters within 10 deg).
 */
export const CLEAN_CONTACT_ANGLE = 10;
/**
 * deg RMS through the water: a clean entry stays within this. A body rotating steadily on from
 * vertical has an RMS of its final angle / sqrt(3): 15 deg RMS is about 26 deg off as the upper
 * body goes under, what a judge still sees as a vertical entry with little splash.
 */
export const CLEAN_WATER_ANGLE = 15;
/** deg at first contact: an acceptable entry touches the water closer than this to vertical. */
export const ACCEPTABLE_CONTACT_ANGLE = 20;
/**
 * deg RMS through the water: an acceptable entry stays within this; 25 deg RMS is a steady
 * rotation that reaches about 45 deg (FLAT_ENTRY_ANGLE, flat) just as the upper body goes under.
 */
export const ACCEPTABLE_WATER_ANGLE = 25;
/** deg at first contact: further from vertical is a flat entry (the analysis's own limit). */
export const FLAT_CONTACT_ANGLE = FLAT_ENTRY_ANGLE;

/**
 * clean: both angles within the clean limits; acceptable: both within the acceptable limits;
 * over-rotated, short, twisted: the angle that broke its limit was past vertical, short of it, or
 * sideways; flat: first contact further than FLAT_CONTACT_ANGLE from vertical.
 */
export type EntryVerdict = 'clean' | 'acceptable' | 'over-rotated' | 'short' | 'twisted' | 'flat';

/** What the verdict is judged from: the analysis's (and the report's) own fields. */
export interface EntryNumbers {
  readonly entry: Entry | null;
  readonly expectedEntry: Entry;
  /** deg at first contact */
  readonly entryAngle: number | null;
  readonly entryContactSense: EntrySense | null;
  /** deg RMS through the water; null if the upper body never went under in the recording */
  readonly entryRmsAngle: number | null;
  readonly entrySense: EntrySense | null;
}

const FAULT: Record<EntrySense, EntryVerdict> = { over: 'over-rotated', short: 'short', sideways: 'twisted' };

/** The entry's verdict; null without a water entry. */
export function judgeEntry(n: EntryNumbers): EntryVerdict | null {
  const contact = n.entryAngle;
  if (contact === null) return null;
  // head down when feet first were due (or the reverse) is a half somersault too many or too few,
  // not a flat entry, however far from vertical
  const rightWayUp = n.entry === null || n.entry === n.expectedEntry;
  if (rightWayUp && contact > FLAT_CONTACT_ANGLE) return 'flat';
  const water = n.entryRmsAngle;
  const within = (contactLimit: number, waterLimit: number) =>
    rightWayUp && contact <= contactLimit && (water === null || water <= waterLimit);
  if (within(CLEAN_CONTACT_ANGLE, CLEAN_WATER_ANGLE)) return 'clean';
  if (within(ACCEPTABLE_CONTACT_ANGLE, ACCEPTABLE_WATER_ANGLE)) return 'acceptable';
  // the fault is named by the number that broke its limit, through the water first (the thesis's
  // measure, and the longer look at the entry)
  const waterBroke = water !== null && water > ACCEPTABLE_WATER_ANGLE && rightWayUp;
  const sense = (waterBroke ? n.entrySense : n.entryContactSense) ?? n.entrySense ?? 'over';
  return FAULT[sense];
}

/** Whether the verdict is a fault (not clean and not acceptable). */
export const isEntryFault = (v: EntryVerdict | null): boolean =>
  v !== null && v !== 'clean' && v !== 'acceptable';
