/**
 * Dive numbers and names (reference A1) and the degree of difficulty from dives.json for a platform
 * height (m). Counts are HALF somersaults and HALF twists, as in the 3rd and 4th digits.
 */
import divesData from '../data/dives.json';

/** Group of an untwisted dive, or the underlying group (2nd digit) of a twisting one. */
export type DiveDirection = 1 | 2 | 3 | 4;
export type DivePosition = 'A' | 'B' | 'C' | 'D';

export interface DiveNumber {
  readonly direction: DiveDirection;
  /** number of half somersaults, >= 1 */
  readonly halfSomersaults: number;
  /** number of half twists; > 0 makes it a group-5 dive */
  readonly halfTwists: number;
  readonly position: DivePosition;
}

interface DiveEntry {
  readonly code: string;
  readonly dd5m: number | null;
  readonly dd7_5m: number | null;
  readonly dd10m: number | null;
}

const DIVES: ReadonlyMap<string, DiveEntry> = new Map(
  (divesData.dives as readonly DiveEntry[]).map((dive) => [dive.code, dive]),
);

const DIRECTION_NAMES: Record<DiveDirection, string> = { 1: 'forward', 2: 'back', 3: 'reverse', 4: 'inward' };
const POSITION_NAMES: Record<DivePosition, string> = { A: 'straight', B: 'pike', C: 'tuck', D: 'free' };
/** Platform height (m) -> the dives.json column holding its DD. */
const DD_COLUMNS: readonly (readonly [number, 'dd5m' | 'dd7_5m' | 'dd10m'])[] = [
  [5, 'dd5m'],
  [7.5, 'dd7_5m'],
  [10, 'dd10m'],
];

/** A count digit: 10 half twists are written X (513XD). */
const digit = (halves: number): string => (halves === 10 ? 'X' : String(halves));
/** 3 -> "1½", 4 -> "2", 1 -> "½". */
const halvesText = (halves: number): string => `${Math.floor(halves / 2) || ''}${halves % 2 ? '½' : ''}`;
const SOMERSAULT_WORDS: Readonly<Record<number, string>> = { 1: 'dive', 2: 'somersault' };

/** e.g. "105B", "5132D". */
export const diveCode = ({ direction, halfSomersaults, halfTwists, position }: DiveNumber): string =>
  halfTwists > 0
    ? `5${direction}${digit(halfSomersaults)}${digit(halfTwists)}${position}`
    : `${direction}0${digit(halfSomersaults)}${position}`;

/** e.g. "forward 2½ somersaults pike", "forward 1½ somersaults 1 twist free". */
export function diveName({ direction, halfSomersaults, halfTwists, position }: DiveNumber): string {
  const somersaults = SOMERSAULT_WORDS[halfSomersaults] ?? `${halvesText(halfSomersaults)} somersaults`;
  const twists = halfTwists > 0 ? [`${halvesText(halfTwists)} twist${halfTwists > 2 ? 's' : ''}`] : [];
  return [DIRECTION_NAMES[direction], somersaults, ...twists, POSITION_NAMES[position]].join(' ');
}

/** Whether dives.json lists this code. */
export const isListedDive = (code: string): boolean => DIVES.has(code);

/** DD of the dive from a platform of this height (m); null if the dive or the height is not listed. */
export function degreeOfDifficulty(code: string, platformHeight: number): number | null {
  const column = DD_COLUMNS.find(([height]) => Math.abs(height - platformHeight) < 1e-6)?.[1];
  return column === undefined ? null : (DIVES.get(code)?.[column] ?? null);
}

const DIGITS: Readonly<Record<string, number>> = { X: 10 };
const countOf = (c: string): number => DIGITS[c] ?? Number(c);

/** "105B" -> its dive number; the inverse of diveCode, checked by the round trip. */
export function parseDiveCode(code: string): DiveNumber {
  const twisting = code.length === 5 && code[0] === '5';
  const [direction, somersaults, twists] = twisting ? [code[1], code[2], code[3]] : [code[0], code[2], '0'];
  const dive = {
    direction: countOf(direction),
    halfSomersaults: countOf(somersaults),
    halfTwists: countOf(twists),
    position: code[code.length - 1],
  } as DiveNumber;
  if (diveCode(dive) !== code) throw new Error(`"${code}" is not a dive number`);
  return dive;
}
