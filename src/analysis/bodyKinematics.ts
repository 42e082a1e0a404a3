/**
 * Reading a Recording: one body's state in frame k, every body's state at an arbitrary time
 * (interpolated between frames), the whole-body centre of mass (m) and its velocity (m/s), and the
 * total angular momentum about the centre of mass (kg m^2/s). World frame, SI units throughout.
 */
import { STATE_STRIDE, type RecordedBody, type Recording } from '../sim/recording';
import { add, cross, type Quat, rotate, scale, slerp, sub, type Vec3, conjugate, lerp } from './vec3';

export interface BodyState {
  /** m, the body's centre of mass */
  readonly position: Vec3;
  /** unit quaternion [x, y, z, w], body frame -> world frame */
  readonly orientation: Quat;
  /** m/s */
  readonly velocity: Vec3;
  /** rad/s, world frame */
  readonly angularVelocity: Vec3;
}

/** Every body's state at one instant, indexed like recording.bodies. */
export type BodyStates = readonly BodyState[];

/** Time of frame k (s). */
export const frameTime = (recording: Recording, k: number): number => k * recording.frameInterval;

/** Time of the last valid frame (s). */
export const lastFrameTime = (recording: Recording): number => frameTime(recording, recording.frameCount - 1);

/** Index of the body with this name; throws if the recording has none. */
export function bodyIndex(recording: Recording, name: string): number {
  const index = recording.bodies.findIndex((body) => body.name === name);
  if (index < 0) throw new Error(`recording has no body named "${name}"`);
  return index;
}

/** State of body b in frame k. */
export function bodyState(recording: Recording, k: number, b: number): BodyState {
  const s = recording.states;
  const o = (k * recording.bodies.length + b) * STATE_STRIDE;
  return {
    position: [s[o], s[o + 1], s[o + 2]],
    orientation: [s[o + 3], s[o + 4], s[o + 5], s[o + 6]],
    velocity: [s[o + 7], s[o + 8], s[o + 9]],
    angularVelocity: [s[o + 10], s[o + 11], s[o + 12]],
  };
}

/** Every body's state in frame k. */
export const frameStates = (recording: Recording, k: number): BodyStates =>
  recording.bodies.map((_, b) => bodyState(recording, k, b));

/** Cubic Hermite between two states dt apart: exact for ballistic (quadratic) centre-of-mass paths. */
function hermite(p0: Vec3, v0: Vec3, p1: Vec3, v1: Vec3, dt: number, u: number): Vec3 {
  const u2 = u * u;
  const u3 = u2 * u;
  return add(
    add(scale(p0, 2 * u3 - 3 * u2 + 1), scale(v0, (u3 - 2 * u2 + u) * dt)),
    add(scale(p1, -2 * u3 + 3 * u2), scale(v1, (u3 - u2) * dt)),
  );
}

/**
 * Every body's state at time t (s), clamped to the recorded frames: positions by cubic Hermite
 * (using the recorded velocities), orientations by slerp, velocities linearly.
 */
export function statesAt(recording: Recording, t: number): BodyStates {
  const dt = recording.frameInterval;
  const last = recording.frameCount - 1;
  const x = Math.min(Math.max(t / dt, 0), last);
  const k = Math.min(Math.floor(x), Math.max(last - 1, 0));
  const u = Math.min(x - k, 1);
  if (last === 0 || u === 0) return frameStates(recording, k);
  return recording.bodies.map((_, b) => {
    const a = bodyState(recording, k, b);
    const c = bodyState(recording, k + 1, b);
    return {
      position: hermite(a.position, a.velocity, c.position, c.velocity, dt, u),
      orientation: slerp(a.orientation, c.orientation, u),
      velocity: lerp(a.velocity, c.velocity, u),
      angularVelocity: lerp(a.angularVelocity, c.angularVelocity, u),
    };
  });
}

/** A body axis given in the body frame (e.g. [0, 1, 0] = up), in the world frame. */
export const worldAxis = (state: BodyState, local: Vec3): Vec3 => rotate(state.orientation, local);

function massWeightedMean(bodies: readonly RecordedBody[], values: readonly Vec3[]): Vec3 {
  let total: Vec3 = [0, 0, 0];
  let mass = 0;
  bodies.forEach((body, i) => {
    total = add(total, scale(values[i], body.mass));
    mass += body.mass;
  });
  return scale(total, 1 / mass);
}

/** Whole-body centre of mass (m). */
export const centerOfMass = (bodies: readonly RecordedBody[], states: BodyStates): Vec3 =>
  massWeightedMean(
    bodies,
    states.map((s) => s.position),
  );

/** Velocity of the whole-body centre of mass (m/s). */
export const centerOfMassVelocity = (bodies: readonly RecordedBody[], states: BodyStates): Vec3 =>
  massWeightedMean(
    bodies,
    states.map((s) => s.velocity),
  );

/**
 * Total angular momentum about the whole-body centre of mass (kg m^2/s):
 * L = sum_i m_i (r_i - r_c) x (v_i - v_c) + R_i diag(I_i) R_i^T w_i.
 */
export function angularMomentum(bodies: readonly RecordedBody[], states: BodyStates): Vec3 {
  const rc = centerOfMass(bodies, states);
  const vc = centerOfMassVelocity(bodies, states);
  return bodies.reduce<Vec3>(
    (total, body, i) => {
      const { position, velocity, orientation, angularVelocity } = states[i];
      const orbital = scale(cross(sub(position, rc), sub(velocity, vc)), body.mass);
      const local = rotate(conjugate(orientation), angularVelocity);
      const spin = rotate(orientation, [
        local[0] * body.inertia[0],
        local[1] * body.inertia[1],
        local[2] * body.inertia[2],
      ]);
      return add(total, add(orbital, spin));
    },
    [0, 0, 0],
  );
}
