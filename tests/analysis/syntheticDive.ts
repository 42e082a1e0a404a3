/**
 * Synthetic recordings for the analysis tests: the 13-body diver, its upper body rigid, flying its
 * centre of mass (m) on a ballistic parabola while it somersaults, twists and bends hips and knees
 * as prescribed functions of time (rad). Velocities come from central differences, so they match
 * the positions and orientations exactly enough for the interpolation.
 */
import {
  STATE_STRIDE,
  type RecordedBody,
  type RecordedMoments,
  type Recording,
} from '../../src/sim/recording';
import { add, rotate, scale, sub, type Quat, type Vec3 } from '../../src/analysis/vec3';

export const GRAVITY = 9.81;

export interface DiveSpec {
  /** facing at t = 0: 'forward' = towards +z, the water */
  facing?: 'forward' | 'backward';
  /** rad, + = forward: rotation about the diver's left axis */
  somersault: (t: number) => number;
  /** rad, about the body's long axis */
  twist?: (t: number) => number;
  /** rad, thighs towards the chest (0 = straight) */
  hipFlexion?: (t: number) => number;
  /** rad, shins back from the thighs (0 = straight) */
  kneeFlexion?: (t: number) => number;
  /** m and m/s of the centre of mass at t = 0 */
  com0?: Vec3;
  comVelocity0?: Vec3;
  /** s */
  duration?: number;
  frameInterval?: number;
  /** replaces the moments found by scanning the motion */
  moments?: Readonly<Record<string, number | null>>;
}

/** axis (unit) and angle (rad) -> quaternion */
export const axisAngle = (axis: Vec3, angle: number): Quat => {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
};

export const multiply = (a: Quat, b: Quat): Quat => [
  a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
];

const X: Vec3 = [1, 0, 0];
const Y: Vec3 = [0, 1, 0];
const IDENTITY: Quat = [0, 0, 0, 1];

const body = (name: string, mass: number): RecordedBody => ({
  name,
  mass,
  inertia: [mass * 0.01, mass * 0.004, mass * 0.01],
  halfExtents: [0.1, 0.1, 0.1],
});

export const BODIES: readonly RecordedBody[] = [
  body('pelvis', 10),
  body('chest', 20),
  body('head', 5),
  body('thighL', 8),
  body('thighR', 8),
  body('shinL', 4),
  body('shinR', 4),
  body('footL', 1),
  body('footR', 1),
  body('upperArmL', 2.5),
  body('upperArmR', 2.5),
  body('forearmL', 1.5),
  body('forearmR', 1.5),
];

interface Placed {
  position: Vec3;
  orientation: Quat;
}

/** Every body in the pelvis frame (pelvis at the origin), legs bent by the given flexions (rad). */
function localPose(hipFlexion: number, kneeFlexion: number): Placed[] {
  const thigh = axisAngle(X, -hipFlexion);
  const shin = multiply(thigh, axisAngle(X, kneeFlexion));
  const fixed = (position: Vec3): Placed => ({ position, orientation: IDENTITY });
  const leg = (side: number): Placed[] => {
    const hip: Vec3 = [0.09 * side, -0.08, 0];
    const knee = add(hip, rotate(thigh, [0, -0.42, 0]));
    const ankle = add(knee, rotate(shin, [0, -0.42, 0]));
    return [
      { position: add(hip, rotate(thigh, [0, -0.2, 0])), orientation: thigh },
      { position: add(knee, rotate(shin, [0, -0.2, 0])), orientation: shin },
      { position: add(ankle, rotate(shin, [0, -0.04, 0])), orientation: shin },
    ];
  };
  const [thighL, shinL, footL] = leg(1);
  const [thighR, shinR, footR] = leg(-1);
  return [
    fixed([0, 0, 0]),
    fixed([0, 0.35, 0]),
    fixed([0, 0.7, 0]),
    thighL,
    thighR,
    shinL,
    shinR,
    footL,
    footR,
    fixed([0.33, 0.48, 0]),
    fixed([-0.33, 0.48, 0]),
    fixed([0.6, 0.48, 0]),
    fixed([-0.6, 0.48, 0]),
  ];
}

/** Every body in the world at time t (s). */
function worldPose(spec: DiveSpec, t: number): Placed[] {
  const com0 = spec.com0 ?? [0, 11, 0.6];
  const v0 = spec.comVelocity0 ?? [0, 3, 1.5];
  const com = add(add(com0, scale(v0, t)), [0, (-GRAVITY * t * t) / 2, 0]);
  const facing = axisAngle(Y, spec.facing === 'backward' ? Math.PI : 0);
  const pelvis = multiply(
    multiply(facing, axisAngle(X, spec.somersault(t))),
    axisAngle(Y, spec.twist?.(t) ?? 0),
  );
  const local = localPose(spec.hipFlexion?.(t) ?? 0, spec.kneeFlexion?.(t) ?? 0);
  const localCom = scale(
    local.reduce<Vec3>((sum, p, i) => add(sum, scale(p.position, BODIES[i].mass)), [0, 0, 0]),
    1 / BODIES.reduce((m, b) => m + b.mass, 0),
  );
  return local.map((p) => ({
    position: add(com, rotate(pelvis, sub(p.position, localCom))),
    orientation: multiply(pelvis, p.orientation),
  }));
}

const H = 1e-5;

/** Moments found on a 1 ms scan: the first time a body centre is below the water, the upper body below -0.1 m. */
function scanMoments(spec: DiveSpec, duration: number): RecordedMoments {
  let touchdown: number | null = null;
  let upperBodyUnderWater: number | null = null;
  for (let ms = 0; ms <= duration * 1000 && upperBodyUnderWater === null; ms++) {
    const pose = worldPose(spec, ms / 1000);
    if (touchdown === null && pose.some((p) => p.position[1] < 0)) touchdown = ms / 1000;
    if (pose.slice(0, 3).every((p) => p.position[1] < -0.1)) upperBodyUnderWater = ms / 1000;
  }
  return { lastSupportContact: 0, touchdown, upperBodyUnderWater };
}

export function syntheticDive(spec: DiveSpec): Recording {
  const frameInterval = spec.frameInterval ?? 0.01;
  const duration = spec.duration ?? 2.2;
  const frameCount = Math.round(duration / frameInterval) + 1;
  const states = new Float64Array(frameCount * BODIES.length * STATE_STRIDE);
  for (let k = 0; k < frameCount; k++) {
    const t = k * frameInterval;
    const [now, before, after] = [t, t - H, t + H].map((time) => worldPose(spec, time));
    now.forEach((p, b) => {
      const velocity = scale(sub(after[b].position, before[b].position), 1 / (2 * H));
      // w = 2 dq/dt q*, with dq/dt by central difference
      const dq = after[b].orientation.map(
        (c, i) => (c - before[b].orientation[i]) / (2 * H),
      ) as unknown as Quat;
      const q = p.orientation;
      const w = multiply(dq, [-q[0], -q[1], -q[2], q[3]]);
      states.set(
        [...p.position, ...q, ...velocity, 2 * w[0], 2 * w[1], 2 * w[2]],
        (k * BODIES.length + b) * STATE_STRIDE,
      );
    });
  }
  return {
    bodies: BODIES,
    frameInterval,
    states,
    frameCount,
    moments: { ...scanMoments(spec, duration), ...spec.moments },
    duration: (frameCount - 1) * frameInterval,
  };
}

/** 0 before `from`, 1 after `to`, smooth in between. */
export function smoothStep(from: number, to: number, t: number): number {
  const u = Math.min(Math.max((t - from) / (to - from), 0), 1);
  return u * u * (3 - 2 * u);
}

/** `value` held from `from` to `to` (s), ramping in and out over `ramp` s. */
export const held =
  (value: number, from: number, to: number, ramp = 0.1) =>
  (t: number) =>
    value * (smoothStep(from - ramp, from, t) - smoothStep(to, to + ramp, t));

/** Constant-rate somersault reaching `halfSomersaults` half turns at time `at` (s). */
export const steadyRotation = (halfSomersaults: number, at: number) => (t: number) =>
  (halfSomersaults * Math.PI * t) / at;
