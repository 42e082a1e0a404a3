/**
 * Analysis of a recorded platform dive: takeoff facing and somersault direction, somersault and
 * twist rotation (deg), the flight position held, flight time (s), peak centre-of-mass height
 * above the water (m), entry angle (deg) and the entry cost C of thesis section 4.3.2 (rad^2), and
 * from these the dive number, name and DD, or why the motion is not a valid dive.
 *
 * World frame: y up, water surface y = 0, platform front edge z = 0, water towards +z.
 */
import type { Recording } from '../../../sim/recording';
import {
  type BodyStates,
  bodyIndex,
  centerOfMass,
  frameTime,
  lastFrameTime,
  statesAt,
  frameStates,
  worldAxis,
} from '../../../analysis/bodyKinematics';
import {
  type DiveDirection,
  type DivePosition,
  degreeOfDifficulty,
  diveCode,
  diveName,
  isListedDive,
} from './diveCatalog';
import { angleBetween, cross, dot, lerp, normalize, sub, type Vec3 } from '../../../analysis/vec3';
import { measureEntry, type EntryMeasures } from './entryMeasures';
import { analyzeTakeoff, type TakeoffAnalysis } from './takeoff';
import { DIVER_LANDMARKS } from '../landmarks';

/** s: a flight position counts only if held at least this long. */
export const POSITION_HOLD_TIME = 0.15;
/** deg: a held hip angle below this (180 = straight) means the hips are bent: pike or tuck. */
export const HIP_BENT_ANGLE = 120;
/** deg: a held knee flexion above this (0 = straight) with bent hips means tuck. */
export const KNEE_TUCK_FLEXION = 60;
// with the entry's measures (cannon-free): the result card's verdict reads it in the main bundle
import { FLAT_ENTRY_ANGLE } from './entryMeasures';
export { FLAT_ENTRY_ANGLE };
/** s: a support contact this close to the end of the recording means the diver never left. */
export const STILL_ON_PLATFORM_TIME = 0.05;
/** s: integration step of the entry cost (the simulation's 1 ms event resolution). */
export const ENTRY_COST_STEP = 0.001;

export type Facing = 'forward' | 'backward';
export type Entry = 'head-first' | 'feet-first';

/** Through the water (entryMeasures.ts): the in-plane sense at first contact and after, the largest angle. */
export interface DiveAnalysis extends EntryMeasures {
  /** false if the motion is not a valid dive (the takeoff's rule included); problem says why */
  valid: boolean;
  problem: string | null;
  /** which check found the problem, as data (DIVE_PROBLEM_KINDS); null when valid */
  problemKind: DiveProblemKind | null;
  /** dive number the rotation counts as, e.g. "105B"; null without a half somersault */
  code: string | null;
  /** e.g. "forward 2½ somersaults pike", or "not a valid dive: flat on the back" */
  name: string;
  /** degree of difficulty for the platform height, null if not listed */
  dd: number | null;
  /** 1 forward, 2 back, 3 reverse, 4 inward, 5 twisting */
  group: 1 | 2 | 3 | 4 | 5;
  /** at takeoff: 'forward' = facing the water (+z) */
  facing: Facing;
  /** 'forward' = the head moves towards where the diver faced at takeoff */
  rotation: Facing;
  /** deg, + = forward; orientation of the pelvis->head axis relative to standing upright */
  somersaultDegrees: number;
  /** number of HALF somersaults */
  somersaults: number;
  /** deg, + = anticlockwise about the long axis seen from the head */
  twistDegrees: number;
  /** number of HALF twists */
  twists: number;
  position: DivePosition;
  /** deg: the smallest hip angle (180 = straight) held for POSITION_HOLD_TIME */
  heldHipAngle: number;
  /** deg: the largest knee flexion (0 = straight) held for POSITION_HOLD_TIME */
  heldKneeFlexion: number;
  /** s: lastSupportContact, 0 if the diver never touched the platform */
  takeoffTime: number;
  /** s: touchdown */
  entryTime: number | null;
  /** s: takeoff to first water contact */
  flightTime: number | null;
  /** m: peak centre-of-mass height above the water surface during the flight */
  maxHeight: number;
  /** the direction the feet->head axis pointed at first water contact */
  entry: Entry | null;
  /** head-first for an odd half-somersault count, feet-first for an even one */
  expectedEntry: Entry;
  /** deg: feet->head axis from the expected vertical (straight down for head-first) at first water contact */
  entryAngle: number | null;
  /** rad^2: mean squared entry-angle error from first water contact to upper body under water */
  entryCost: number | null;
  /** deg: the angle through the water, sqrt(entryCost) (RMS of the entry-angle error) */
  entryRmsAngle: number | null;
  /** where the takeoff's push came from and whether it was from the feet; null without a contact log */
  takeoff: TakeoffAnalysis | null;
}

const UP: Vec3 = [0, 1, 0];
const DOWN: Vec3 = [0, -1, 0];
const LEFT: Vec3 = [1, 0, 0];
const WATER_DIRECTION: Vec3 = [0, 0, 1];
const BODY_NAMES = [
  'pelvis',
  'chest',
  'head',
  'thighL',
  'thighR',
  'shinL',
  'shinR',
  'footL',
  'footR',
] as const;
type Bodies = Record<(typeof BODY_NAMES)[number], number>;
/** The recording's link for each body the recognizer reads: the seam's landmarks where it names them. */
const LINK_OF: Readonly<Record<keyof Bodies, string>> = {
  pelvis: DIVER_LANDMARKS.root,
  chest: 'chest',
  head: DIVER_LANDMARKS.head,
  thighL: 'thighL',
  thighR: 'thighR',
  shinL: 'shinL',
  shinR: 'shinR',
  footL: DIVER_LANDMARKS.supports[0],
  footR: DIVER_LANDMARKS.supports[1],
};

/** What can make a motion not a valid dive, in the order the checks run. */
export const DIVE_PROBLEM_KINDS = [
  'no-flight',
  'takeoff',
  'wrong-entry',
  'flat-entry',
  'no-somersault',
] as const;
export type DiveProblemKind = (typeof DIVE_PROBLEM_KINDS)[number];
const LEGS = [
  ['thighL', 'shinL'],
  ['thighR', 'shinR'],
] as const;

/** Facing at takeoff x somersault direction -> group (direction digit). */
const DIRECTIONS: Record<Facing, Record<Facing, DiveDirection>> = {
  forward: { forward: 1, backward: 3 },
  backward: { backward: 2, forward: 4 },
};
/** The expected feet->head direction at entry. */
const ENTRY_AXES: Record<Entry, Vec3> = { 'head-first': DOWN, 'feet-first': UP };
/** Chest axes naming the side that meets the water in a flat entry. */
const FLAT_SIDES: readonly (readonly [string, Vec3])[] = [
  ['front', [0, 0, 1]],
  ['back', [0, 0, -1]],
  ['left side', [1, 0, 0]],
  ['right side', [-1, 0, 0]],
];
/** Most flexed first: the first whose condition the held angles (deg) meet. */
const POSITION_RULES: readonly (readonly [DivePosition, (hip: number, knee: number) => boolean])[] = [
  ['C', (hip, knee) => hip < HIP_BENT_ANGLE && knee > KNEE_TUCK_FLEXION],
  ['B', (hip) => hip < HIP_BENT_ANGLE],
  ['A', () => true],
];

const DEG = 180 / Math.PI;

interface Sample {
  readonly time: number;
  readonly states: BodyStates;
}

/** States at `from`, at every frame strictly between, and at `to` (s). */
function samplesBetween(recording: Recording, from: number, to: number): Sample[] {
  const inner = Array.from({ length: recording.frameCount }, (_, k) => k)
    .filter((k) => frameTime(recording, k) > from && frameTime(recording, k) < to)
    .map((k) => ({ time: frameTime(recording, k), states: frameStates(recording, k) }));
  const at = (time: number): Sample => ({ time, states: statesAt(recording, time) });
  return to > from ? [at(from), ...inner, at(to)] : [at(from)];
}

/** Trapezoidal integral of f over the samples (unit of f times s). */
function integrate(samples: readonly Sample[], f: (s: Sample) => number): number {
  const values = samples.map(f);
  return samples
    .slice(1)
    .reduce((sum, s, i) => sum + ((values[i] + values[i + 1]) / 2) * (s.time - samples[i].time), 0);
}

/** Wraps an angle difference into (-pi, pi]. */
const wrap = (a: number): number => a - 2 * Math.PI * Math.ceil((a - Math.PI) / (2 * Math.PI));

/**
 * Direction the diver faces, horizontal: the pelvis left axis x world up. Using the left axis keeps
 * it right however far the diver already leans forward or back at takeoff.
 */
const facingDirection = (states: BodyStates, ix: Bodies): Vec3 =>
  normalize(cross(worldAxis(states[ix.pelvis], LEFT), UP));

/**
 * Somersault angle (rad, + = forward): the unwrapped angle of the pelvis->head axis from world up in
 * the vertical plane through the takeoff facing direction, starting from its value at takeoff (so it
 * is measured from standing upright). Twisting is rotation about this very axis, so it leaves the
 * angle alone; a body-fixed lateral axis would instead reverse with every half twist, and the
 * angular velocity about it would cancel the somersault.
 */
function somersaultAngle(samples: readonly Sample[], ix: Bodies, facing: Vec3): number {
  const angles = samples.map(({ states }) => {
    const axis = sub(states[ix.head].position, states[ix.pelvis].position);
    return Math.atan2(dot(axis, facing), axis[1]);
  });
  return angles.slice(1).reduce((total, a, i) => total + wrap(a - angles[i]), angles[0]);
}

/** Twist rate (rad/s): the pelvis and chest angular velocities about their own long axes, averaged. */
const twistRate = (states: BodyStates, ix: Bodies): number =>
  [ix.pelvis, ix.chest].reduce(
    (sum, b) => sum + dot(states[b].angularVelocity, worldAxis(states[b], UP)),
    0,
  ) / 2;

/** Hip angle (rad, pi = straight) between the chest up axis and the thigh down axis, both legs averaged. */
const hipAngle = (states: BodyStates, ix: Bodies): number =>
  LEGS.reduce(
    (sum, [thigh]) => sum + angleBetween(worldAxis(states[ix.chest], UP), worldAxis(states[ix[thigh]], DOWN)),
    0,
  ) / LEGS.length;

/** Knee flexion (rad, 0 = straight) between the thigh and the shin, both legs averaged. */
const kneeFlexion = (states: BodyStates, ix: Bodies): number =>
  LEGS.reduce(
    (sum, [thigh, shin]) =>
      sum + angleBetween(worldAxis(states[ix[thigh]], DOWN), worldAxis(states[ix[shin]], DOWN)),
    0,
  ) / LEGS.length;

/**
 * The lowest level the values stayed at or below for at least `hold` s: the minimum over all
 * windows of that length of the window maximum (the whole series if it is shorter).
 */
function sustainedMinimum(times: readonly number[], values: readonly number[], hold: number): number {
  let best = Math.max(...values);
  for (let i = 0, j = 0; i < times.length; i++) {
    while (j < times.length && times[j] - times[i] < hold - 1e-9) j++;
    if (j === times.length) break;
    best = Math.min(best, Math.max(...values.slice(i, j + 1)));
  }
  return best;
}

/** Feet-midpoint -> head axis (m). */
const longAxis = (states: BodyStates, ix: Bodies): Vec3 =>
  sub(states[ix.head].position, lerp(states[ix.footL].position, states[ix.footR].position, 0.5));

/** Entry-angle error (rad): the long axis from the expected vertical. */
const entryError = (states: BodyStates, ix: Bodies, expected: Entry): number =>
  angleBetween(longAxis(states, ix), ENTRY_AXES[expected]);

/** C = (1/(t2 - t1)) * integral_{t1}^{t2} E(t)^2 dt (rad^2), trapezoid on ENTRY_COST_STEP sub-steps. */
function entryCost(recording: Recording, ix: Bodies, expected: Entry, t1: number, t2: number): number {
  const n = Math.max(1, Math.ceil((t2 - t1) / ENTRY_COST_STEP));
  const samples = Array.from({ length: n + 1 }, (_, i) => t1 + ((t2 - t1) * i) / n).map((time) => ({
    time,
    states: statesAt(recording, time),
  }));
  return integrate(samples, (s) => entryError(s.states, ix, expected) ** 2) / (t2 - t1);
}

/** The side of the body facing the water most directly. */
const lowestSide = (states: BodyStates, ix: Bodies): string =>
  FLAT_SIDES.reduce((low, side) =>
    worldAxis(states[ix.chest], side[1])[1] < worldAxis(states[ix.chest], low[1])[1] ? side : low,
  )[0];

export function analyzeDive(recording: Recording, platformHeight: number): DiveAnalysis {
  const ix = Object.fromEntries(
    BODY_NAMES.map((name) => [name, bodyIndex(recording, LINK_OF[name])]),
  ) as Bodies;
  const { lastSupportContact, touchdown: t1, upperBodyUnderWater: t2 } = recording.moments;
  const end = lastFrameTime(recording);
  const takeoff = Math.min(lastSupportContact ?? 0, end);
  const samples = samplesBetween(recording, takeoff, Math.max(takeoff, t1 ?? end));
  const times = samples.map((s) => s.time);

  const facingAxis = facingDirection(samples[0].states, ix);
  const facing: Facing = dot(facingAxis, WATER_DIRECTION) >= 0 ? 'forward' : 'backward';
  const somersaultDegrees = somersaultAngle(samples, ix, facingAxis) * DEG;
  const twistDegrees = integrate(samples, (s) => twistRate(s.states, ix)) * DEG;
  const somersaults = Math.round(Math.abs(somersaultDegrees) / 180);
  const twists = Math.round(Math.abs(twistDegrees) / 180);
  const rotation: Facing = somersaultDegrees >= 0 ? 'forward' : 'backward';
  const direction = DIRECTIONS[facing][rotation];

  const heldHipAngle = sustainedMinimum(
    times,
    samples.map((s) => hipAngle(s.states, ix) * DEG),
    POSITION_HOLD_TIME,
  );
  const heldKneeFlexion = -sustainedMinimum(
    times,
    samples.map((s) => -kneeFlexion(s.states, ix) * DEG),
    POSITION_HOLD_TIME,
  );
  const held = POSITION_RULES.find(([, holds]) => holds(heldHipAngle, heldKneeFlexion))![0];
  const dive = { direction, halfSomersaults: somersaults, halfTwists: twists };
  // Twisting dives are free (D) unless dives.json lists the twist in the held position (e.g. 5253B).
  const position = twists === 0 || isListedDive(diveCode({ ...dive, position: held })) ? held : 'D';
  const code = somersaults > 0 ? diveCode({ ...dive, position }) : null;

  const expectedEntry: Entry = somersaults % 2 === 1 ? 'head-first' : 'feet-first';
  const atEntry = t1 === null ? null : statesAt(recording, t1);
  const entry: Entry | null = atEntry && (longAxis(atEntry, ix)[1] < 0 ? 'head-first' : 'feet-first');
  const entryAngle = atEntry && entryError(atEntry, ix, expectedEntry) * DEG;
  // a recording without a contact log (a constructed one) has no takeoff to judge
  const takeoffAnalysis =
    recording.contacts && lastSupportContact !== null ? analyzeTakeoff(recording, t1 ?? end) : null;

  /** Checks in order; the first that fails names the problem. */
  const checks: readonly (() => string | null)[] = [
    () =>
      t1 !== null
        ? null
        : lastSupportContact !== null && lastSupportContact >= recording.duration - STILL_ON_PLATFORM_TIME
          ? 'never took off'
          : 'never reached the water',
    () => takeoffAnalysis?.problem ?? null,
    () =>
      entry === expectedEntry
        ? null
        : `${entry} entry after ${somersaults} half somersault${somersaults === 1 ? '' : 's'} (${expectedEntry} expected)`,
    () =>
      atEntry && entryAngle !== null && entryAngle > FLAT_ENTRY_ANGLE
        ? `flat on the ${lowestSide(atEntry, ix)}`
        : null,
    () => (somersaults > 0 ? null : 'no somersault rotation: a jump, not a dive'),
  ];
  let problem: string | null = null;
  let problemKind: DiveProblemKind | null = null;
  for (const [i, check] of checks.entries()) {
    problem = check();
    if (problem !== null) {
      problemKind = DIVE_PROBLEM_KINDS[i];
      break;
    }
  }

  const cost = t1 !== null && t2 !== null && t2 > t1 ? entryCost(recording, ix, expectedEntry, t1, t2) : null;
  return {
    valid: problem === null,
    problem,
    problemKind,
    code,
    name: problem === null ? diveName({ ...dive, position }) : `not a valid dive: ${problem}`,
    dd: code === null ? null : degreeOfDifficulty(code, platformHeight),
    group: twists > 0 ? 5 : direction,
    facing,
    rotation,
    somersaultDegrees,
    somersaults,
    twistDegrees,
    twists,
    position,
    heldHipAngle,
    heldKneeFlexion,
    takeoffTime: takeoff,
    entryTime: t1,
    flightTime: t1 === null ? null : t1 - takeoff,
    maxHeight: Math.max(...samples.map((s) => centerOfMass(recording.bodies, s.states)[1])),
    entry,
    expectedEntry,
    entryAngle,
    entryCost: cost,
    entryRmsAngle: cost === null ? null : Math.sqrt(cost) * DEG,
    takeoff: takeoffAnalysis,
    ...measureEntry(recording, expectedEntry, facingAxis, rotation, t1, t2, DIVER_LANDMARKS),
  };
}
