/**
 * The water entry measured through the water, not only at its first instant: from first water
 * contact until the upper body is under water, the body's feet->head line against the vertical
 * the dive calls for. Split into its part in the somersault plane, signed (+ past vertical in the
 * direction of the rotation, "over"; - short of it, "short"), and its sideways lean out of that
 * plane (a twisting or leaning entry). The thesis's cost C is the mean of the whole angle squared
 * (rad^2); its square root, in deg, is the "angle through the water" the result card, the
 * optimizer and the CLI show beside the angle at first contact.
 *
 * World frame: y up, water surface y = 0. Angles in deg unless named rad.
 */
import type { Recording } from '../../../sim/recording';
import { bodyIndex, statesAt, type BodyStates } from '../../../analysis/bodyKinematics';
import { angleBetween, cross, dot, lerp, norm, sub, type Vec3 } from '../../../analysis/vec3';
import type { Landmarks } from '../../sport';

/** deg: an entry further than this from vertical is flat. */
export const FLAT_ENTRY_ANGLE = 45;

/** s: the sampling step through the water (as the entry cost's, the simulation's 1 ms) */
export const ENTRY_MEASURE_STEP = 0.001;

/**
 * Which way the body is off vertical: over = rotated past it, short = not yet there, sideways =
 * leaning out of the somersault plane more than it is off in it.
 */
export type EntrySense = 'over' | 'short' | 'sideways';

export interface EntryMeasures {
  /** deg, signed in the somersault plane at first contact: + over, - short */
  entryContactRotation: number | null;
  /** the sense of the angle at first contact */
  entryContactSense: EntrySense | null;
  /** deg: the largest angle from vertical from first contact until the upper body is under */
  entryMaxAngle: number | null;
  /** deg, signed in the somersault plane, time-averaged through the water: + over, - short */
  entryMeanRotation: number | null;
  /** the sense through the water (from the time-averaged in-plane and sideways parts) */
  entrySense: EntrySense | null;
}

const DEG = 180 / Math.PI;
const UP: Vec3 = [0, 1, 0];
const DOWN: Vec3 = [0, -1, 0];

/** Wraps an angle into (-pi, pi]. */
const wrap = (a: number): number => a - 2 * Math.PI * Math.ceil((a - Math.PI) / (2 * Math.PI));

/** The body's angle off the vertical at one instant (rad): whole, signed in plane, and sideways. */
interface Offset {
  /** rad, 0..pi: as the entry cost's E */
  whole: number;
  /** rad, signed: + over */
  inPlane: number;
  /** rad, 0..pi/2 */
  sideways: number;
}

/** The sense of an in-plane part and a sideways part (both deg or both rad, any sign for inPlane). */
export const senseOf = (inPlane: number, sideways: number): EntrySense =>
  Math.abs(sideways) > Math.abs(inPlane) ? 'sideways' : inPlane >= 0 ? 'over' : 'short';

/**
 * The recording's entry measured against the expected vertical (straight down head-first, up feet
 * first). facing: the horizontal unit direction the diver faced at takeoff, which with world up
 * spans the somersault plane; rotation: the somersault's direction in it.
 */
export function measureEntry(
  recording: Recording,
  expected: 'head-first' | 'feet-first',
  facing: Vec3,
  rotation: 'forward' | 'backward',
  touchdown: number | null,
  upperBodyUnderWater: number | null,
  landmarks: Landmarks,
): EntryMeasures {
  const none: EntryMeasures = {
    entryContactRotation: null,
    entryContactSense: null,
    entryMaxAngle: null,
    entryMeanRotation: null,
    entrySense: null,
  };
  if (touchdown === null) return none;
  // the body's long axis: from between the supports (the feet) to the head
  const head = bodyIndex(recording, landmarks.head);
  const feet = [
    bodyIndex(recording, landmarks.supports[0]),
    bodyIndex(recording, landmarks.supports.at(-1)!),
  ];
  const lateral = cross(facing, UP);
  // the vertical's angle in the plane: 0 = head up (feet first), pi = head down (head first)
  const target = expected === 'head-first' ? Math.PI : 0;
  const sign = rotation === 'forward' ? 1 : -1;
  const offset = (states: BodyStates): Offset => {
    const axis = sub(states[head].position, lerp(states[feet[0]].position, states[feet[1]].position, 0.5));
    const inPlaneAngle = Math.atan2(dot(axis, facing), axis[1]);
    return {
      whole: angleBetween(axis, expected === 'head-first' ? DOWN : UP),
      inPlane: wrap(inPlaneAngle - target) * sign,
      sideways: Math.asin(Math.min(1, Math.abs(dot(axis, lateral)) / norm(axis))),
    };
  };
  const atContact = offset(statesAt(recording, touchdown));
  const contact = {
    entryContactRotation: atContact.inPlane * DEG,
    entryContactSense: senseOf(atContact.inPlane, atContact.sideways),
  };
  const t1 = touchdown;
  const t2 = upperBodyUnderWater;
  if (t2 === null || !(t2 > t1)) return { ...none, ...contact };

  const n = Math.max(1, Math.ceil((t2 - t1) / ENTRY_MEASURE_STEP));
  const offsets = Array.from({ length: n + 1 }, (_, i) =>
    offset(statesAt(recording, t1 + ((t2 - t1) * i) / n)),
  );
  // trapezoid means over equal sub-steps, as the entry cost integrates
  const mean = (f: (o: Offset) => number): number =>
    offsets.slice(1).reduce((sum, o, i) => sum + (f(offsets[i]) + f(o)) / 2, 0) / n;
  const meanInPlane = mean((o) => o.inPlane);
  const rmsInPlane = Math.sqrt(mean((o) => o.inPlane ** 2));
  const rmsSideways = Math.sqrt(mean((o) => o.sideways ** 2));
  return {
    ...contact,
    entryMaxAngle: Math.max(...offsets.map((o) => o.whole)) * DEG,
    entryMeanRotation: meanInPlane * DEG,
    // the in-plane part's sign from its mean, its size from its RMS (a mean near 0 can still be far off)
    entrySense: senseOf(rmsInPlane * Math.sign(meanInPlane || 1), rmsSideways),
  };
}
