/**
 * Builds each registered sport's gallery manifest (its gallery dir's gallery.json) in Node: every
 * slot of the sport's definition whose motion file is there, in the slots' order, simulated with
 * the same core the app runs. The shared part of an entry (file, ?demo= name, trajectory hash, a
 * strip of side-view stick figures across the flight) is made here; the sport's own fields and
 * its stick figure come from its gallery build (./galleries/). `npm run gallery` writes the
 * manifests; the gallery tests rebuild them and compare.
 */
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { centerOfMass, statesAt, type BodyStates } from '../analysis/bodyKinematics';
import { simulateMotion } from '../analysis/motionRun';
import { add, rotate, sub, type Vec3 } from '../analysis/vec3';
import { parseMotionFileText } from '../motion/file';
import { motionOfSport, type MotionDocument } from '../motion/document';
import type { SportMotionDocument } from '../motion/v3';
import type { Recording } from '../sim/recording';
import type { SportRun } from '../sports/engine';
import type { GallerySlot } from '../sports/sport';
import { INITIAL_SETTING, sportOf, type SportId } from '../sports';
import { engineOf, type SportTypes } from '../sports/engines';
import { buildCharacter, type Character } from '../sim/character/build';
import { STEP } from '../sim/world';
import { characterGeometry } from '../sim/character/geometry';
import {
  listKey,
  type FigurePoint,
  type GalleryEntryBase,
  type GalleryFigure,
  type GalleryManifest,
  type GalleryPose,
} from '../ui/gallery/galleryManifest';

/** Poses in a strip: from the last push off the support to the first touch after the flight, both included. */
export const POSES_PER_STRIP = 6;

/**
 * Where a figure's point is on its joint: its pivot; the far end of the joint's child link (the
 * pivot mirrored through the link's centre of mass: a hand, the toes); the centre of the child's
 * sphere (the head, drawn as a circle of its radius); or the child's sphere farthest forward or
 * back along the link (a ski's tip and tail).
 */
export type Where = 'pivot' | 'end' | 'sphere' | 'front' | 'back';

/** A sport's stick figure: its points (name, the joint it hangs on, where) and bones by point name. */
export interface FigureSpec {
  readonly points: readonly (readonly [name: string, joint: string, where: Where])[];
  readonly bones: readonly (readonly [string, string])[];
}

/**
 * The part of a stick figure every athlete of the project has alike: head, trunk and arms (a sport's
 * figure lists these points and bones first, in this order, then its own legs: feet or skis).
 */
export const HUMAN_FIGURE: FigureSpec = {
  points: [
    ['head', 'neck', 'sphere'],
    ['neck', 'neck', 'pivot'],
    ['waist', 'waist', 'pivot'],
    ['shoulderL', 'shoulderL', 'pivot'],
    ['elbowL', 'elbowL', 'pivot'],
    ['handL', 'elbowL', 'end'],
    ['shoulderR', 'shoulderR', 'pivot'],
    ['elbowR', 'elbowR', 'pivot'],
    ['handR', 'elbowR', 'end'],
  ],
  bones: [
    ['head', 'neck'],
    ['neck', 'waist'],
    ['neck', 'shoulderL'],
    ['shoulderL', 'elbowL'],
    ['elbowL', 'handL'],
    ['neck', 'shoulderR'],
    ['shoulderR', 'elbowR'],
    ['elbowR', 'handR'],
  ],
};

/** What a sport brings to its gallery's build: its words for the manifest, its figure, its fields. */
export interface SportGalleryBuild<
  S extends SportId = SportId,
  E extends GalleryEntryBase = GalleryEntryBase,
> {
  readonly about: string;
  readonly figure: FigureSpec;
  /** the entry's fields but file, demo and poses, in the order the manifest writes them */
  readonly fields: (
    slot: GallerySlot,
    doc: SportMotionDocument<S>,
    report: SportTypes[S]['report'],
  ) => Omit<E, 'file' | 'demo' | 'poses'>;
  /** what `npm run gallery` prints of an entry after its code ("entry 9 deg", "landed, 32.8 deg RMS") */
  readonly summary: (e: E) => string;
}

/** The file the sport's manifest is written to, from the project's root. */
export const manifestFile = (sport: SportId): string =>
  join(sportOf(sport).gallery.dir, sportOf(sport).gallery.manifest);

/** m to whole mm; never -0, which JSON writes as 0 (the manifest read back would differ) */
const mm = (m: number): number => Math.round(m * 1000) + 0;

/** A value to `digits` decimals, as the manifests write their measures. */
export const round = (v: number | null, digits: number): number | null =>
  v === null ? null : Math.round(v * 10 ** digits) / 10 ** digits;

/**
 * A slot's ?demo= name: its file without .json, after its sport and a slash unless it is the
 * first sport's (whose links were made before there were two, src/ui/addressOptions.ts).
 */
export const demoName = (sport: SportId, file: string): string => {
  const name = file.replace(/\.json$/, '');
  return sport === INITIAL_SETTING.sport ? name : `${sport}/${name}`;
};

interface Sphere {
  readonly centre: Vec3;
  readonly radius: number;
}

const spheresOf = (character: Character, link: number): Sphere[] =>
  characterGeometry(character)[link].shapes.flatMap((s) =>
    s.kind === 'sphere' ? [{ centre: s.offset, radius: s.radius }] : [],
  );

/** The centre (in the link's frame, m) and radius of a link's first sphere shape. */
function sphereOf(character: Character, link: number): Sphere {
  const sphere = spheresOf(character, link)[0];
  if (!sphere) throw new Error(`the ${character.table.name}'s ${character.links[link].name} has no sphere`);
  return sphere;
}

const pointIndex = (figure: FigureSpec, name: string): number => {
  const i = figure.points.findIndex(([n]) => n === name);
  if (i < 0) throw new Error(`the figure has no point "${name}"`);
  return i;
};

/** The figure's description in the manifest: point names, bones as index pairs, the head's radius (mm). */
export function figureOf(character: Character, figure: FigureSpec, headLink: string): GalleryFigure {
  const head = character.links.findIndex((l) => l.name === headLink);
  return {
    points: figure.points.map(([name]) => name),
    bones: figure.bones.map(([a, b]) => [pointIndex(figure, a), pointIndex(figure, b)] as const),
    head: pointIndex(figure, 'head'),
    headRadius: mm(sphereOf(character, head).radius),
  };
}

/** Where one point of the figure is in the world (m) in these states. */
type PointOf = (states: BodyStates) => Vec3;

/** The figure's points as functions of the states, from the character's joints. */
function figurePointFunctions(character: Character, figure: FigureSpec): PointOf[] {
  const linkIndex = new Map(character.links.map((l, i) => [l.body, i]));
  return figure.points.map(([, jointName, where]) => {
    const joint = character.joints.find((j) => j.name === jointName);
    if (!joint) throw new Error(`the ${character.table.name} has no joint "${jointName}"`);
    const child = linkIndex.get(joint.child)!;
    const pivot: Vec3 = [joint.pivotB.x, joint.pivotB.y, joint.pivotB.z];
    const alongZ = (pick: (a: number, b: number) => boolean) => () =>
      spheresOf(character, child).reduce((best, s) => (pick(s.centre[2], best.centre[2]) ? s : best)).centre;
    const local: Readonly<Record<Where, () => Vec3>> = {
      pivot: () => pivot,
      end: () => [-pivot[0], -pivot[1], -pivot[2]],
      sphere: () => sphereOf(character, child).centre,
      front: alongZ((a, b) => a > b),
      back: alongZ((a, b) => a < b),
    };
    const inLink = local[where]();
    return (states) => add(states[child].position, rotate(states[child].orientation, inLink));
  });
}

/** POSES_PER_STRIP side views, evenly spaced from the last support contact to the touchdown (or the end). */
function poseStrip(run: SportRun, figure: FigureSpec): GalleryPose[] {
  const rec: Recording = run.simulation.recording;
  const points = figurePointFunctions(run.simulation.character, figure);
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

/** One gallery entry: the slot's motion simulated and described. */
export function galleryEntry(
  sport: SportId,
  build: SportGalleryBuild,
  slot: GallerySlot,
  doc: SportMotionDocument<SportId>,
): GalleryEntryBase {
  const { run, report } = simulateMotion(doc as MotionDocument);
  return {
    file: slot.file,
    demo: demoName(sport, slot.file),
    ...build.fields(slot, doc, report),
    poses: poseStrip(run, build.figure),
  };
}

export interface BuiltGallery {
  readonly sport: SportId;
  readonly manifest: GalleryManifest;
  /** slots whose file is not there yet */
  readonly missing: readonly string[];
}

/** The sport's manifest of every slot whose file exists in `dir` (by default its gallery dir). */
export function buildGallery(
  sport: SportId,
  build: SportGalleryBuild,
  dir = sportOf(sport).gallery.dir,
): BuiltGallery {
  const { slots } = sportOf(sport).gallery;
  const present = slots.filter((slot) => existsSync(join(dir, slot.file)));
  const entries = present.map((slot) =>
    galleryEntry(
      sport,
      build,
      slot,
      motionOfSport(parseMotionFileText(readFileSync(join(dir, slot.file), 'utf8')), sport),
    ),
  );
  // the athlete is the same in every motion: the figure is read off a freshly built one
  const engine = engineOf(sport);
  const figure = figureOf(buildCharacter(engine.character, STEP), build.figure, engine.landmarks.head);
  return {
    sport,
    manifest: { version: 1, about: build.about, figure, entries },
    missing: slots.filter((slot) => !present.includes(slot)).map((slot) => slot.file),
  };
}

/** JSON of any value on one line. */
const inline = (v: unknown): string => JSON.stringify(v);

/**
 * The manifest as text: an entry's fields one per line, each pose on one line (its points are
 * numbers in pairs, unreadable one per line), so a diff shows which motion changed.
 */
export function manifestText(sport: SportId, manifest: GalleryManifest): string {
  const entry = (e: GalleryEntryBase): string => {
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
    `  ${inline(listKey(sport))}: [\n${manifest.entries.map(entry).join(',\n')}\n  ]`,
    '}',
    '',
  ].join('\n');
}
