import { describe, expect, it } from 'vitest';
import { analyzeDive } from '../../src/sports/diving/analysis/diveAnalysis';
import { GRAVITY, held, smoothStep, steadyRotation, syntheticDive } from './syntheticDive';

const DEG = Math.PI / 180;
/** s: about when the head of the synthetic diver reaches the water */
const ENTRY = 1.78;

describe('takeoff groups', () => {
  it.each([
    ['forward', 1, '101A', 1, 'forward dive straight'],
    ['backward', -1, '201A', 2, 'back dive straight'],
    ['forward', -1, '301A', 3, 'reverse dive straight'],
    ['backward', 1, '401A', 4, 'inward dive straight'],
  ] as const)('facing %s, rotating %d half somersault: %s', (facing, halves, code, group, name) => {
    const result = analyzeDive(syntheticDive({ facing, somersault: steadyRotation(halves, ENTRY) }), 10);
    expect(result).toMatchObject({ code, group, name, valid: true, problem: null, facing, somersaults: 1 });
    expect(result.rotation).toBe(halves > 0 ? 'forward' : 'backward');
    expect(Math.sign(result.somersaultDegrees)).toBe(halves);
    expect(Math.abs(result.somersaultDegrees)).toBeGreaterThan(170);
    expect(Math.abs(result.somersaultDegrees)).toBeLessThan(190);
  });
});

describe('takeoff after the rotation has begun', () => {
  it('keeps the facing and counts from standing upright when the diver leaves leaning past horizontal', () => {
    const recording = syntheticDive({ somersault: steadyRotation(3, ENTRY) });
    // 3 half turns in 1.78 s: 106 deg forward at 0.35 s
    const result = analyzeDive(
      { ...recording, moments: { ...recording.moments, lastSupportContact: 0.35 } },
      10,
    );
    expect(result).toMatchObject({ facing: 'forward', rotation: 'forward', code: '103A', takeoffTime: 0.35 });
    expect(result.somersaultDegrees).toBeGreaterThan(530);
  });
});

describe('101A, forward dive straight', () => {
  const recording = syntheticDive({ somersault: steadyRotation(1, ENTRY) });
  const result = analyzeDive(recording, 10);

  it('is recognised with its 10 m DD', () => {
    expect(result).toMatchObject({ code: '101A', dd: 1.6, position: 'A', twists: 0, entry: 'head-first' });
    expect(analyzeDive(recording, 5).dd).toBe(1.4);
  });

  it('times the flight and finds the peak height of the centre of mass', () => {
    expect(result.flightTime).toBeCloseTo(recording.moments.touchdown!, 9);
    expect(
      analyzeDive({ ...recording, moments: { ...recording.moments, lastSupportContact: 0.25 } }, 10)
        .flightTime,
    ).toBeCloseTo(recording.moments.touchdown! - 0.25, 9);
    // 11 m + v^2 / 2g with v = 3 m/s up
    expect(result.maxHeight).toBeCloseTo(11 + 9 / (2 * GRAVITY), 3);
  });
});

describe('entry angle and entry cost', () => {
  // 2 rad/s forward; the water is met 0.2 rad before vertical and the upper body is under 0.1 rad past it
  const t1 = (Math.PI - 0.2) / 2;
  const t2 = (Math.PI + 0.1) / 2;
  const result = analyzeDive(
    syntheticDive({ somersault: (t) => 2 * t, moments: { touchdown: t1, upperBodyUnderWater: t2 } }),
    10,
  );

  it('measures the head-first entry from straight down at first water contact', () => {
    expect(result.entryAngle).toBeCloseTo(0.2 / DEG, 6);
  });

  it('is C = (1/(t2 - t1)) * integral E^2 dt = (0.2^3 + 0.1^3) / (3 * 0.3) = 0.01 rad^2', () => {
    // the 1 ms trapezoid sub-steps add (h^2 / 12) * E''^2 = 7e-7
    expect(result.entryCost).toBeCloseTo(0.01, 5);
  });

  it('measures a feet-first entry (an even count) from straight up', () => {
    // one full somersault plus 10 deg at t1
    const feetFirst = analyzeDive(
      syntheticDive({
        somersault: (t) => 2 * t,
        duration: 3.5,
        moments: { touchdown: (2 * Math.PI + 10 * DEG) / 2, upperBodyUnderWater: null },
      }),
      10,
    );
    expect(feetFirst).toMatchObject({
      code: '102A',
      somersaults: 2,
      expectedEntry: 'feet-first',
      entry: 'feet-first',
    });
    expect(feetFirst).toMatchObject({ valid: true, dd: null, entryCost: null });
    expect(feetFirst.entryAngle).toBeCloseTo(10, 6);
  });
});

describe('flight positions', () => {
  it('105B: a pike (thighs towards the chest, knees straight)', () => {
    const result = analyzeDive(
      syntheticDive({ somersault: steadyRotation(5, ENTRY), hipFlexion: held(110 * DEG, 0.3, 1.4) }),
      10,
    );
    expect(result).toMatchObject({ code: '105B', name: 'forward 2½ somersaults pike', dd: 2.3, valid: true });
    expect(result.heldHipAngle).toBeCloseTo(70, 6);
    expect(result.heldKneeFlexion).toBeCloseTo(0, 6);
  });

  it('203C: a tuck (hips and knees bent) in a back 1½', () => {
    const bent = held(120 * DEG, 0.3, 1.3);
    const result = analyzeDive(
      syntheticDive({
        facing: 'backward',
        somersault: steadyRotation(-3, ENTRY),
        hipFlexion: bent,
        kneeFlexion: bent,
      }),
      10,
    );
    expect(result).toMatchObject({ code: '203C', name: 'back 1½ somersaults tuck', dd: 1.9, valid: true });
    expect(result.heldHipAngle).toBeCloseTo(60, 6);
    expect(result.heldKneeFlexion).toBeCloseTo(120, 6);
  });

  it('counts a pike only when held for 0.15 s', () => {
    const pike = (until: number) =>
      analyzeDive(
        syntheticDive({
          somersault: steadyRotation(3, ENTRY),
          hipFlexion: held(110 * DEG, 0.5, until, 0.01),
        }),
        10,
      ).code;
    expect(pike(0.6)).toBe('103A');
    expect(pike(0.7)).toBe('103B');
  });
});

describe('5132D, forward 1½ somersaults 1 twist free', () => {
  const result = analyzeDive(
    syntheticDive({
      somersault: steadyRotation(3, ENTRY),
      twist: (t) => 2 * Math.PI * smoothStep(0.4, 1.2, t),
    }),
    10,
  );

  it('counts the somersault unchanged by the twist, and the twist about the long axis', () => {
    expect(result.somersaultDegrees).toBeGreaterThan(530);
    expect(result.somersaultDegrees).toBeLessThan(550);
    expect(result.twistDegrees).toBeCloseTo(360, 0);
    expect(result).toMatchObject({ somersaults: 3, twists: 2, group: 5 });
  });

  it('is named as a free twisting dive with its DD', () => {
    expect(result).toMatchObject({
      code: '5132D',
      name: 'forward 1½ somersaults 1 twist free',
      dd: 2.1,
      valid: true,
    });
  });
});

describe('5253B, back 2½ somersaults 1½ twists pike', () => {
  it('keeps the held pike because dives.json lists the twist in pike', () => {
    const result = analyzeDive(
      syntheticDive({
        facing: 'backward',
        somersault: steadyRotation(-5, ENTRY),
        hipFlexion: held(110 * DEG, 0.3, 0.8),
        twist: (t) => 3 * Math.PI * smoothStep(1, 1.6, t),
      }),
      10,
    );
    expect(result).toMatchObject({
      code: '5253B',
      name: 'back 2½ somersaults 1½ twists pike',
      dd: 3.2,
      group: 5,
    });
  });
});

describe('invalid motions', () => {
  it('a forward dive landing flat on the front', () => {
    const result = analyzeDive(syntheticDive({ somersault: steadyRotation(0.55, ENTRY) }), 10);
    expect(result).toMatchObject({
      valid: false,
      problem: 'flat on the front',
      name: 'not a valid dive: flat on the front',
    });
    expect(result.entryAngle).toBeGreaterThan(45);
  });

  it('a back dive landing flat on the back', () => {
    const result = analyzeDive(
      syntheticDive({ facing: 'backward', somersault: steadyRotation(-0.55, ENTRY) }),
      10,
    );
    expect(result).toMatchObject({ valid: false, problem: 'flat on the back' });
  });

  it('feet first after an odd half-somersault count', () => {
    const result = analyzeDive(
      syntheticDive({ somersault: steadyRotation(150 / 180, ENTRY), hipFlexion: held(120 * DEG, 0.3, 10) }),
      10,
    );
    expect(result).toMatchObject({
      valid: false,
      somersaults: 1,
      entry: 'feet-first',
      expectedEntry: 'head-first',
    });
    expect(result.problem).toBe('feet-first entry after 1 half somersault (head-first expected)');
  });

  it('a jump without a half somersault', () => {
    const result = analyzeDive(syntheticDive({ somersault: () => 0 }), 10);
    expect(result).toMatchObject({ valid: false, code: null, somersaults: 0, entry: 'feet-first' });
    expect(result.problem).toMatch(/no somersault/);
  });

  it('never reaching the water, or never leaving the platform', () => {
    const recording = syntheticDive({ somersault: steadyRotation(1, ENTRY), duration: 1 });
    const missing = { touchdown: null, upperBodyUnderWater: null };
    expect(analyzeDive({ ...recording, moments: { lastSupportContact: 0, ...missing } }, 10)).toMatchObject({
      valid: false,
      problem: 'never reached the water',
      entry: null,
      entryAngle: null,
      flightTime: null,
    });
    expect(analyzeDive({ ...recording, moments: { lastSupportContact: 1, ...missing } }, 10).problem).toBe(
      'never took off',
    );
  });
});
