/**
 * Aerial jump codes as the FIS glossary writes them, their names in words and their degree of
 * difficulty. A code is the direction (b back, f front: lower case, an inverted jump) and one
 * token per somersault in order: T tuck, P pike, L layout, or the twist done in it (H half,
 * F full, Ru rudy = 1½, dF double full, Ra randy = 2½, tF triple full); "bLTL" is back lay-tuck-lay,
 * "bFF" back full-full (../shared/domain/aerials_jumps.json, FIS Aerial Glossary).
 *
 * The DD is the listed value where the FIS list has one (data/jumps.json), else the rule fitted to
 * that list (aerials_jumps.json, dd_rule_C; it reproduces 26 of its 27 back jumps and bLLL):
 *   base 2.000 / 2.550 / 3.150 for 1 / 2 / 3 somersaults (tuck and pike priced alike)
 *   + 0.05 per somersault with a straight body (L and every twisting token)
 *   + 0.25 per full twist, except that a double full prices 0.375 above a full (0.475 in the
 *     first or last somersault of a triple) and a triple full, in a triple's middle only, 0.85.
 * Front jumps have no DD in any source found, and the rule was fitted to back jumps only: their DD
 * is unknown, and said to be. Half twists, rudys and randys are outside the rule.
 */
import jumps from './data/jumps.json';

export type JumpDirection = 'b' | 'f';
/** one somersault: its body position, or the twist done in it */
export type SomersaultToken = 'T' | 'P' | 'L' | 'H' | 'F' | 'Ru' | 'dF' | 'Ra' | 'tF';

export interface JumpCode {
  readonly direction: JumpDirection;
  /** one per somersault, in order */
  readonly somersaults: readonly SomersaultToken[];
}

/** Where a DD comes from: the FIS list, the rule fitted to it, or nowhere. */
export type DdSource = 'listed' | 'fitted rule' | 'none known';

export interface JumpDifficulty {
  readonly dd: number | null;
  readonly source: DdSource;
  /** why there is none, when there is none */
  readonly note: string | null;
}

/** Half twists in a somersault -> its token (a somersault without a twist is named by its position). */
const TWIST_TOKENS: Readonly<Record<number, SomersaultToken>> = {
  1: 'H',
  2: 'F',
  3: 'Ru',
  4: 'dF',
  5: 'Ra',
  6: 'tF',
};
const HALF_TWISTS: Readonly<Record<SomersaultToken, number>> = {
  T: 0,
  P: 0,
  L: 0,
  H: 1,
  F: 2,
  Ru: 3,
  dF: 4,
  Ra: 5,
  tF: 6,
};
const TOKEN_WORDS: Readonly<Record<SomersaultToken, string>> = {
  T: 'tuck',
  P: 'pike',
  L: 'lay',
  H: 'half',
  F: 'full',
  Ru: 'rudy',
  dF: 'double full',
  Ra: 'randy',
  tF: 'triple full',
};
const DIRECTION_WORDS: Readonly<Record<JumpDirection, string>> = { b: 'back', f: 'front' };
const COUNT_WORDS = ['', 'single', 'double', 'triple', 'quadruple'];

/** the rule's base DD by the number of somersaults */
const BASE_DD: Readonly<Record<number, number>> = { 1: 2.0, 2: 2.55, 3: 3.15 };
const STRAIGHT_BODY_DD = 0.05;
const FULL_TWIST_DD = 0.25;
/** the rule's extra for a double full beyond its two fulls: in a double or a triple's middle, at a triple's ends */
const DOUBLE_FULL_EXTRA = { inner: 0.375 - FULL_TWIST_DD, end: 0.475 - FULL_TWIST_DD };
/** a triple full's extra beyond three fulls (middle of a triple only) */
const TRIPLE_FULL_EXTRA = 0.85 - 2 * FULL_TWIST_DD;

const LISTED: Readonly<Record<string, number>> = jumps.listed;

/** The token of a somersault with this many half twists, or its position when it has none. */
export const somersaultToken = (halfTwists: number, position: 'T' | 'P' | 'L'): SomersaultToken | null =>
  halfTwists === 0 ? position : (TWIST_TOKENS[halfTwists] ?? null);

export const halfTwistsOf = (token: SomersaultToken): number => HALF_TWISTS[token];

/** "bLTL" */
export const formatJumpCode = (code: JumpCode): string => code.direction + code.somersaults.join('');

/** Reads a code ("bFdFF"); null when it is not one. */
export function parseJumpCode(text: string): JumpCode | null {
  const direction = text[0];
  if (direction !== 'b' && direction !== 'f') return null;
  const somersaults = text.slice(1).match(/dF|tF|Ru|Ra|[TPLHF]/g) ?? [];
  if (somersaults.length === 0 || somersaults.join('') !== text.slice(1)) return null;
  return { direction, somersaults: somersaults as SomersaultToken[] };
}

/** "back lay-tuck-lay (triple)", "front tuck (single)" */
export function jumpName(code: JumpCode): string {
  // a single layout is a "layout"; in a combination it is a "lay" (lay-tuck-lay)
  const single = code.somersaults.length === 1;
  const words = code.somersaults.map((t) => (t === 'L' && single ? 'layout' : TOKEN_WORDS[t]));
  const count = COUNT_WORDS[code.somersaults.length] ?? `${code.somersaults.length} somersaults`;
  return `${DIRECTION_WORDS[code.direction]} ${words.join('-')} (${count})`;
}

/** The fitted rule's DD for a back jump, or null where the rule does not reach. */
export function fittedDd(somersaults: readonly SomersaultToken[]): number | null {
  const n = somersaults.length;
  const base = BASE_DD[n];
  if (base === undefined) return null;
  let dd = base;
  for (const [i, token] of somersaults.entries()) {
    const halfTwists = HALF_TWISTS[token];
    if (halfTwists % 2 === 1) return null; // halves, rudys and randys: the list has too few to fit
    if (token !== 'T' && token !== 'P') dd += STRAIGHT_BODY_DD;
    dd += (halfTwists / 2) * FULL_TWIST_DD;
    const end = n === 3 && i !== 1;
    if (token === 'dF') dd += end ? DOUBLE_FULL_EXTRA.end : DOUBLE_FULL_EXTRA.inner;
    if (token === 'tF') {
      if (n !== 3 || end) return null;
      dd += TRIPLE_FULL_EXTRA;
    }
  }
  return Math.round(dd * 1000) / 1000;
}

/** The jump's DD and where it comes from. */
export function jumpDifficulty(code: JumpCode): JumpDifficulty {
  const text = formatJumpCode(code);
  const listed = LISTED[text];
  if (listed !== undefined) return { dd: listed, source: 'listed', note: null };
  if (code.direction === 'f')
    return {
      dd: null,
      source: 'none known',
      note: 'no front-somersault DD was found in any FIS source, and the rule is fitted to back jumps',
    };
  const fitted = fittedDd(code.somersaults);
  return fitted === null
    ? {
        dd: null,
        source: 'none known',
        note: `the FIS list has no ${text}, and the fitted rule does not cover it`,
      }
    : { dd: fitted, source: 'fitted rule', note: null };
}
