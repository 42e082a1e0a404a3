/**
 * A sport's gallery manifest (its gallery dir's gallery.json), written by `npm run gallery`
 * (src/cli/galleryBuild.ts) and read by the gallery panel: for each of its gallery's motions the
 * file, its ?demo= name, the code it is meant to be and that code's name, what the simulation
 * recognized, the trajectory hash, a pose strip (side-view stick figures across the flight), and
 * the fields the sport itself reports (./sports/). The list is named in the sport's words ("dives",
 * "jumps"), so diving's manifest reads as it did before there were two sports. Plain data, no DOM:
 * the CLI imports the types, the panel checks the fetched file with `readManifest`.
 */
import { sportOf, type SportId } from '../../sports';

/** A point of a stick figure in the side plane: [z, y] in mm from the whole-body centre of mass, direction of travel to the right. */
export type FigurePoint = readonly [number, number];

export interface GalleryPose {
  /** s from the start of the motion */
  readonly t: number;
  /** one point per entry of the manifest's figure.points, in that order */
  readonly points: readonly FigurePoint[];
}

/** What every sport's entry has; the sport adds its own fields (./sports/). */
export interface GalleryEntryBase {
  /** the motion file's name in the sport's gallery dir, e.g. "105b.json" */
  readonly file: string;
  /** its ?demo= name ("105b", "aerials/bl": src/ui/addressOptions.ts) */
  readonly demo: string;
  /** the code the file is meant to be, e.g. "105B", "bL" */
  readonly code: string;
  /** the code in words, e.g. "forward 2½ somersaults pike" */
  readonly name: string;
  /** the code the simulation recognized (null: none) */
  readonly recognized: string | null;
  /** a deliberately bad motion: which part of it is bad */
  readonly bad: string | null;
  /** SHA-256 of the recorded states: the same file always replays to it */
  readonly trajectoryHash: string;
  /** side views from the last push off the support to the first touch after the flight, evenly spaced */
  readonly poses: readonly GalleryPose[];
}

/** The stick figure: point names, bones as pairs of point indices, the head drawn as a circle. */
export interface GalleryFigure {
  readonly points: readonly string[];
  readonly bones: readonly (readonly [number, number])[];
  /** index of the head's centre among the points */
  readonly head: number;
  /** mm */
  readonly headRadius: number;
}

export interface GalleryManifest<E extends GalleryEntryBase = GalleryEntryBase> {
  readonly version: 1;
  readonly about: string;
  readonly figure: GalleryFigure;
  /** on disk under the sport's name for its motions, plural (`listKey`) */
  readonly entries: readonly E[];
}

/** The manifest's key for its list: the sport's word for a motion, plural ("dives", "jumps"). */
export const listKey = (sport: SportId): string => `${sportOf(sport).words.motion}s`;

/** What is wrong with a sport's own fields of an entry (its file already named), or null. */
export type EntryCheck = (e: Record<string, unknown>) => string | null;

export const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null;
const isPair = (v: unknown): v is [number, number] =>
  Array.isArray(v) && v.length === 2 && v.every((n) => typeof n === 'number' && Number.isFinite(n));
export const nullableNumber = (v: unknown) => v === null || (typeof v === 'number' && Number.isFinite(v));
export const nullableString = (v: unknown) => v === null || typeof v === 'string';

/** What is wrong with one entry, or null. */
function entryProblem(e: unknown, pointCount: number, check: EntryCheck): string | null {
  if (!isObject(e)) return 'an entry is not an object';
  const strings = ['file', 'demo', 'code', 'name', 'trajectoryHash'] as const;
  for (const key of strings) if (typeof e[key] !== 'string') return `an entry has no ${key}`;
  if (!nullableString(e.recognized)) return `${String(e.file)}: bad recognized`;
  if (!nullableString(e.bad)) return `${String(e.file)}: bad "bad"`;
  const own = check(e);
  if (own) return `${String(e.file)}: ${own}`;
  const poses = e.poses;
  if (!Array.isArray(poses)) return `${String(e.file)}: no poses`;
  const posesOk = poses.every(
    (p) =>
      isObject(p) &&
      typeof p.t === 'number' &&
      Array.isArray(p.points) &&
      p.points.length === pointCount &&
      p.points.every(isPair),
  );
  return posesOk ? null : `${String(e.file)}: a pose does not match the figure`;
}

/**
 * A sport's manifest in fetched JSON, its entries checked by the sport's own `check`; throws an
 * Error naming the problem if it is not one.
 */
export function readManifest<E extends GalleryEntryBase>(
  json: unknown,
  sport: SportId,
  check: EntryCheck,
): GalleryManifest<E> {
  if (!isObject(json) || json.version !== 1) throw new Error('not a gallery manifest (version 1)');
  const figure = json.figure;
  if (!isObject(figure) || !Array.isArray(figure.points) || !Array.isArray(figure.bones))
    throw new Error('the gallery has no figure');
  const pointCount = figure.points.length;
  const bonesOk = figure.bones.every(
    (b) => isPair(b) && b.every((i) => Number.isInteger(i) && i >= 0 && i < pointCount),
  );
  if (!bonesOk) throw new Error('a bone of the figure joins no points');
  const headOk =
    Number.isInteger(figure.head) && (figure.head as number) >= 0 && (figure.head as number) < pointCount;
  if (!headOk || typeof figure.headRadius !== 'number') throw new Error('the figure has no head');
  const key = listKey(sport);
  const entries = json[key];
  if (!Array.isArray(entries)) throw new Error(`the gallery lists no ${key}`);
  for (const entry of entries) {
    const problem = entryProblem(entry, pointCount, check);
    if (problem) throw new Error(problem);
  }
  return {
    version: 1,
    about: String(json.about),
    figure: figure as unknown as GalleryFigure,
    entries: entries as E[],
  };
}
