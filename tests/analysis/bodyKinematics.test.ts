import { describe, expect, it } from 'vitest';
import {
  angularMomentum,
  bodyIndex,
  centerOfMass,
  centerOfMassVelocity,
  frameStates,
  statesAt,
  type BodyState,
} from '../../src/analysis/bodyKinematics';
import { STATE_STRIDE, type RecordedBody, type Recording } from '../../src/sim/recording';
import { axisAngle, GRAVITY, steadyRotation, syntheticDive } from './syntheticDive';

const close = (actual: readonly number[], expected: readonly number[], digits = 9) =>
  actual.forEach((value, i) => expect(value).toBeCloseTo(expected[i], digits));

describe('centre of mass and angular momentum', () => {
  const bodies: RecordedBody[] = [
    { name: 'a', mass: 1, inertia: [1, 2, 3], halfExtents: [0.1, 0.1, 0.1] },
    { name: 'b', mass: 3, inertia: [2, 2, 2], halfExtents: [0.1, 0.1, 0.1] },
  ];
  const s = Math.SQRT1_2;
  const states: BodyState[] = [
    // turned 90 deg about z, so its local x (I = 1) lies along world y
    { position: [0, 3, 0], orientation: [0, 0, s, s], velocity: [0, 0, 4], angularVelocity: [0, 5, 0] },
    { position: [0, -1, 0], orientation: [0, 0, 0, 1], velocity: [0, 0, 0], angularVelocity: [0, 0, 1] },
  ];

  it('weights positions and velocities by mass', () => {
    close(centerOfMass(bodies, states), [0, 0, 0]);
    close(centerOfMassVelocity(bodies, states), [0, 0, 1]);
  });

  it('adds orbital and spin terms: (12, 5, 2) kg m^2/s by hand', () => {
    // orbital: 1 * (0,3,0) x (0,0,3) + 3 * (0,-1,0) x (0,0,-1) = (9+3, 0, 0)
    // spin: a's world y is its local x, so 1 * 5 along y; b: 2 * 1 along z
    close(angularMomentum(bodies, states), [12, 5, 2]);
  });

  it('is constant for the rigid diver somersaulting forward, + along its left axis', () => {
    const recording = syntheticDive({ somersault: steadyRotation(2, 1) });
    const [early, late] = [20, 150].map((k) => angularMomentum(recording.bodies, frameStates(recording, k)));
    expect(early[0]).toBeGreaterThan(10);
    close(late, early, 5);
    close([early[1], early[2]], [0, 0], 6);
  });
});

describe('interpolation between frames', () => {
  // one body thrown up while turning steadily about z, frames 0.1 s apart
  const rate = 3;
  const at = (t: number) => [
    ...[t, 2 + 4 * t - (GRAVITY * t * t) / 2, 0],
    ...axisAngle([0, 0, 1], rate * t),
    ...[1, 4 - GRAVITY * t, 0],
    ...[0, 0, rate],
  ];
  const recording: Recording = {
    bodies: [{ name: 'ball', mass: 1, inertia: [1, 1, 1], halfExtents: [0.1, 0.1, 0.1] }],
    frameInterval: 0.1,
    states: new Float64Array([0, 1, 2].flatMap((k) => at(k * 0.1))),
    frameCount: 3,
    moments: { lastSupportContact: null, touchdown: null, upperBodyUnderWater: null },
    duration: 0.2,
  };

  it('is exact for a ballistic path and a steady turn', () => {
    const [state] = statesAt(recording, 0.137);
    const expected = at(0.137);
    close(state.position, expected.slice(0, 3));
    close(state.orientation, expected.slice(3, 7));
    close(state.velocity, expected.slice(7, 10));
  });

  it('returns frames at frame times and clamps outside the recording', () => {
    close(statesAt(recording, 0.1)[0].position, at(0.1).slice(0, 3));
    close(statesAt(recording, 5)[0].position, at(0.2).slice(0, 3));
    close(statesAt(recording, -1)[0].position, at(0).slice(0, 3));
    expect(recording.states.length).toBe(3 * STATE_STRIDE);
  });

  it('finds bodies by name', () => {
    expect(bodyIndex(recording, 'ball')).toBe(0);
    expect(() => bodyIndex(recording, 'pelvis')).toThrow(/pelvis/);
  });
});
