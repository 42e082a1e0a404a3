/**
 * Builds the gallery's manifest (public/motions/diving/gallery.json) in Node: each of the 28 dives
 * the thesis authored with its interface, in its order, then the deliberately bad entry of its
 * figure 5.6 (an inward 1½ pike extended too early), simulated from its motion file with the same
 * core the app runs. Per dive: the official name and DD of the number it is meant to be (for the
 * file's platform), what was recognized, the entry angle, the flight time, the trajectory hash and
 * a strip of side-view stick figures across the flight. `npm run gallery` writes it; the gallery
 * test rebuilds it and compares.
 */
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { centerOfMass, statesAt, type BodyStates } from '../analysis/bodyKinematics';
import { degreeOfDifficulty, diveCode, diveName, type DiveNumber } from '../analysis/diveCatalog';
import { simulateMotion } from '../analysis/motionRun';
import { add, rotate, sub, type Vec3 } from '../analysis/vec3';
import { parseMotionFileText } from '../motion/file';
import { motionOfSport } from '../motion/document';
import type { DivingMotion } from '../sports/diving';
import type { Recording } from '../sim/recording';
import type { SportRun } from '../sports/engine';
import type { Landmarks } from '../sports/sport';
import { DIVING, DIVING_GALLERY_SLOTS, THESIS_DIVES } from '../sports/diving';
import { buildCharacter, type Character } from '../sim/character/build';
import { STEP } from '../sim/world';
import { DIVER } from '../sports/diving/diver';
import { characterGeometry } from '../sim/character/geometry';
import type { FigurePoint, GalleryEntry, GalleryManifest, GalleryPose } from '../ui/gallery/galleryManifest';

export const GALLERY_DIR = DIVING.gallery.dir;
export const MANIFEST_FILE = join(GALLERY_DIR, DIVING.gallery.manifest);

/** The 5 m platform dives the thesis lists, in its order (the diving definition holds them). */
export { THESIS_DIVES };

type GallerySlot = (typeof DIVING_GALLERY_SLOTS)[number];

/** Every file of the gallery, from the diving definition's gallery slots. */
export const GALLERY_SLOTS: readonly GallerySlot[] = DIVING_GALLERY_SLOTS;

/** Poses in a strip: from takeoff to the first water contact, both included. */
export const POSES_PER_STRIP = 6;

/**
 * The stick figure: a joint's point is its pivot; an end (a hand, the toes) is the joint's pivot
 * mirrored through its child link's centre of mass, the far end of that link; the head is the
 * centre of the head's sphere, drawn as a circle of its radius.
 */
type Where = 'pivot' | 'end' | 'sphere';
const FIGURE_POINTS: readonly (readonly [name: string, joint: string, where: Where])[] = [
  ['head', 'neck', 'sphere'],
  ['neck', 'neck', 'pivot'],
  ['waist', 'waist', 'pivot'],
  ['shoulderL', 'shoulderL', 'pivot'],
  ['elbowL', 'elbowL', 'pivot'],
  ['handL', 'elbowL', 'end'],
  ['shoulderR', 'shoulderR', 'pivot'],
  ['elbowR', 'elbowR', 'pivot'],
  ['handR', 'elbowR', 'end'],
  ['hipL', 'hipL', 'pivot'],
  ['kneeL', 'kneeL', 'pivot'],
  ['ankleL', 'ankleL', 'pivot'],
  ['toeL', 'ankleL', 'end'],
  ['hipR', 'hipR', 'pivot'],
  ['kneeR', 'kneeR', 'pivot'],
  ['ankleR', 'ankleR', 'pivot'],
  ['toeR', 'ankleR', 'end'],
];
const FIGURE_BONES: readonly (readonly [string, string])[] = [
  ['head', 'neck'],
  ['neck', 'waist'],
  ['neck', 'shoulderL'],
  ['shoulderL', 'elbowL'],
  ['elbowL', 'handL'],
  ['neck', 'shoulderR'],
  ['shoulderR', 'elbowR'],
  ['elbowR', 'handR'],
  ['waist', 'hipL'],
  ['hipL', 'kneeL'],
  ['kneeL', 'ankleL'],
  ['ankleL', 'toeL'],
  ['waist', 'hipR'],
  ['hipR', 'kneeR'],
  ['kneeR', 'ankleR'],
  ['ankleR', 'toeR'],
];
const pointIndex = (name: string): number => FIGURE_POINTS.findIndex(([n]) => n === name);

/** The centre (in the link's frame, m) and radius of a link's sphere shape. */
function sphereOf(character: Character, link: number): { centre: Vec3; radius: number } {
  const shape = characterGeometry(character)[link].shapes.find((s) => s.kind === 'sphere');
  if (shape?.kind !== 'sphere')
    throw new Error(`the ${character.table.name}'s ${character.links[link].name} has no sphere`);
  return { centre: shape.offset, radius: shape.radius };
}

/** The figure's description in the manifest: point names, bones as index pairs, the head's radius (mm). */
export function figureOf(
  character: Character,
  landmarks: Landmarks = DIVING.landmarks,
): GalleryManifest['figure'] {
  const head = character.links.findIndex((l) => l.name === landmarks.head);
  return {
    points: FIGURE_POINTS.map(([name]) => name),
    bones: FIGURE_BONES.map(([a, b]) => [pointIndex(a), pointIndex(b)] as const),
    head: pointIndex('head'),
    headRadius: mm(sphereOf(character, head).radius),
  };
}

/** m to whole mm; never -0, which JSON writes as 0 (the manifest read back would differ) */
const mm = (m: number): number => Math.round(m * 1000) + 0;

const DIGITS: Readonly<Record<string, number>> = { X: 10 };
const digit = (c: string): number => DIGITS[c] ?? Number(c);

/** "105B" -> its dive number; the inverse of diveCode, checked by the round trip. */
export function parseDiveCode(code: string): DiveNumber {
  const twisting = code.length === 5 && code[0] === '5';
  const [direction, somersaults, twists] = twisting ? [code[1], code[2], code[3]] : [code[0], code[2], '0'];
  const dive = {
    direction: digit(direction),
    halfSomersaults: digit(somersaults),
    halfTwists: digit(twists),
    position: code[code.length - 1],
  } as DiveNumber;
  if (diveCode(dive) !== code) throw new Error(`"${code}" is not a dive number`);
  return dive;
}

/** Where one point of the figure is in the world (m) in these states. */
type PointOf = (states: BodyStates) => Vec3;

/** The figure's points as functions of the states, from the character's joints. */
function figurePointFunctions(character: Character): PointOf[] {
  const linkIndex = new Map(character.links.map((l, i) => [l.body, i]));
  return FIGURE_POINTS.map(([, jointName, where]) => {
    const joint = character.joints.find((j) => j.name === jointName);
    if (!joint) throw new Error(`the diver has no joint "${jointName}"`);
    const child = linkIndex.get(joint.child)!;
    const pivot: Vec3 = [joint.pivotB.x, joint.pivotB.y, joint.pivotB.z];
    const local: Readonly<Record<Where, () => Vec3>> = {
      pivot: () => pivot,
      end: () => [-pivot[0], -pivot[1], -pivot[2]],
      sphere: () => sphereOf(character, child).centre,
    };
    const inLink = local[where]();
    return (states) => add(states[child].position, rotate(states[child].orientation, inLink));
  });
}

/** POSES_PER_STRIP side views, evenly spaced from takeoff to the first water contact (or the end). */
function poseStrip(run: SportRun): GalleryPose[] {
  const rec: Recording = run.simulation.recording;
  const points = figurePointFunctions(run.simulation.character);
  const from = rec.moments.lastSupportContact ?? 0;
  const to = rec.moments.touchdown ?? rec.duration;
  return Array.from({ length: POSES_PER_STRIP }, (_, i) => {
    const t = Math.round((from + ((to - from) * i) / (POSES_PER_STRIP - 1)) * 1000) / 1000;
    const states = statesAt(rec, t);
    const com = centerOfMass(rec.bodies, states);
    return {
      t,
      points: points.map((p): FigurePoint => {
        const d = sub(p(states), com);
        return [mm(d[2]), mm(d[1])];
      }),
    };
  });
}

const round = (v: number | null, digits: number): number | null =>
  v === null ? null : Math.round(v * 10 ** digits) / 10 ** digits;

/** One gallery entry: the slot's motion simulated and described. */
export function galleryEntry(slot: GallerySlot, doc: DivingMotion): GalleryEntry {
  const { run, report } = simulateMotion(doc);
  const platform = doc.environment.platform;
  return {
    file: slot.file,
    demo: slot.file.replace(/\.json$/, ''),
    code: slot.code,
    name: diveName(parseDiveCode(slot.code)),
    dd: degreeOfDifficulty(slot.code, platform),
    platform,
    recognized: report.code,
    valid: report.valid,
    entryAngle: round(report.entryAngle, 1),
    entryRms: round(report.entryRmsAngle, 1),
    rise: round(report.takeoff?.rise ?? null, 2),
    flightTime: round(report.flightTime, 3),
    bad: slot.bad,
    // the result card's words for the entry, e.g. "first contact 47° over; ...: flat"
    verdict: slot.bad === 'entry' ? report.entrySummary : null,
    takeoff: report.takeoff?.problem ?? null,
    trajectoryHash: report.trajectoryHash,
    poses: poseStrip(run),
  };
}

export interface BuiltGallery {
  readonly manifest: GalleryManifest;
  /** slots whose file is not there yet */
  readonly missing: readonly string[];
}

/** The manifest of every slot whose file exists in `dir`. */
export function buildGallery(dir = GALLERY_DIR): BuiltGallery {
  const present = GALLERY_SLOTS.filter((slot) => existsSync(join(dir, slot.file)));
  const dives = present.map((slot) =>
    galleryEntry(
      slot,
      motionOfSport(parseMotionFileText(readFileSync(join(dir, slot.file), 'utf8')), 'diving'),
    ),
  );
  // the diver is the same in every dive: the figure is read off a freshly built one
  const figure = figureOf(buildCharacter(DIVER, STEP));
  return {
    manifest: {
      version: 1,
      about:
        "The thesis's platform dives and its deliberately bad entry (figure 5.6), simulated from their motion files; written by npm run gallery",
      figure,
      dives,
    },
    missing: GALLERY_SLOTS.filter((slot) => !present.includes(slot)).map((slot) => slot.file),
  };
}

/** JSON of any value on one line. */
const inline = (v: unknown): string => JSON.stringify(v);

/**
 * The manifest as text: an entry's fields one per line, each pose on one line (its points are
 * numbers in pairs, unreadable one per line), so a diff shows which dive changed.
 */
export function manifestText(manifest: GalleryManifest): string {
  const entry = (e: GalleryEntry): string => {
    const fields = Object.entries(e).map(([key, value]) =>
      key === 'poses'
        ? `      "poses": [\n${e.poses.map((p) => `        ${inline(p)}`).join(',\n')}\n      ]`
        : `      ${inline(key)}: ${inline(value)}`,
    );
    return `    {\n${fields.join(',\n')}\n    }`;
  };
  return [
    '{',
    `  "version": ${manifest.version},`,
    `  "about": ${inline(manifest.about)},`,
    `  "figure": {\n${Object.entries(manifest.figure)
      .map(([key, value]) => `    ${inline(key)}: ${inline(value)}`)
      .join(',\n')}\n  },`,
    `  "dives": [\n${manifest.dives.map(entry).join(',\n')}\n  ]`,
    '}',
    '',
  ].join('\n');
}
