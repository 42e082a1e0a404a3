/**
 * What the search CLIs (author-jump, author-halfpipe) share: a seeded random stream, and a motion
 * template (its events' JSON with each searched number written $name{lo,hi}) sampled from it.
 */

const RANGE = /\$(\w+)\{([-\d.]+),([-\d.]+)\}/g;

/** A seeded Lehmer generator in (0, 1): the same seed, the same search. */
export function seededRandom(seed: number): () => number {
  let s = seed;
  return () => (s = (s * 16807) % 2147483647) / 2147483647;
}

/** A value as the templates write it: 4 decimals. */
export const round = (v: number): number => Number(v.toFixed(4));

/** A template's searched numbers' ranges, in order: each $name{lo,hi}. */
export const templateRanges = (template: string): { lo: number; hi: number }[] =>
  [...template.matchAll(RANGE)].map((m) => ({ lo: Number(m[2]), hi: Number(m[3]) }));

/** The template's text with its searched numbers set to `numbers`, in order. */
export function fillTemplate(template: string, numbers: readonly number[]): string {
  let i = 0;
  return template.replace(RANGE, () => String(numbers[i++]));
}

/** A value drawn between lo and hi of each range, in order (one draw of `random` each). */
export const drawRanges = (ranges: readonly { lo: number; hi: number }[], random: () => number): number[] =>
  ranges.map(({ lo, hi }) => round(lo + (hi - lo) * random()));

/** The template's text with each $name{lo,hi} replaced by a value drawn between lo and hi. */
export const sampleTemplate = (template: string, random: () => number): string =>
  fillTemplate(template, drawRanges(templateRanges(template), random));
