/**
 * The gallery's targets (src/sports/diving/analysis/galleryTargets.ts) on hand-made report and takeoff pairs:
 * met only when all five hold, one failure per missed target, a penalty ordered by weight (a wrong
 * dive number above an invalid dive above a takeoff problem above the rise and the angles), and a
 * score that puts every met dive before every missed one, the smaller angle through the water first.
 */
import { describe, expect, it } from 'vitest';
import {
  MAX_ENTRY_ANGLE,
  MAX_ENTRY_RMS,
  MIN_RISE,
  galleryTargets,
  parseDiveCode,
  type TargetReport,
  type TargetTakeoff,
} from '../../src/sports/diving/analysis/galleryTargets';

const rad = Math.PI / 180;
/** a report with an entry of `rms` deg RMS through the water */
const report = (over: Partial<TargetReport> = {}, rms = 5): TargetReport => ({
  code: '101A',
  valid: true,
  entryAngle: 4,
  entryCost: (rms * rad) ** 2,
  somersaults: 1,
  twists: 0,
  ...over,
});
const takeoff = (over: Partial<TargetTakeoff> = {}): TargetTakeoff => ({
  fromFeet: true,
  problem: null,
  rise: 0.45,
  soleVerticalShare: 1,
  soleAngularShare: 1,
  hop: 0,
  peakForce: 3,
  verticalSpeed: 2.5,
  ...over,
});

describe('galleryTargets', () => {
  it('exports the thresholds', () => {
    expect([MIN_RISE, MAX_ENTRY_ANGLE, MAX_ENTRY_RMS]).toEqual([0.3, 10, 10]);
  });

  it('meets all targets: penalty 0, score -1 + rms / 10', () => {
    const r = galleryTargets(report(), takeoff(), '101A');
    expect(r).toMatchObject({ met: true, failures: [], penalty: 0 });
    expect(r.entryRms).toBeCloseTo(5, 9);
    expect(r.score).toBeCloseTo(-0.5, 9);
    // at the thresholds exactly, still met
    const edge = galleryTargets(report({ entryAngle: 10 }, 10), takeoff({ rise: 0.3 }), '101a');
    expect(edge.met).toBe(true);
    expect(edge.score).toBeCloseTo(0, 9);
  });

  it('names each missed target', () => {
    const cases: [Partial<TargetReport>, Partial<TargetTakeoff>, RegExp][] = [
      [{ code: '103A', somersaults: 3 }, {}, /recognized as 103A, not 101A/],
      [{ code: null }, {}, /no dive number/],
      [{ valid: false }, {}, /not a valid dive/],
      [
        {},
        { fromFeet: false, problem: 'not a real takeoff: a push of 6.6 body weights' },
        /6\.6 body weights/,
      ],
      [{}, { rise: 0.12 }, /rise 0\.120 m < 0\.3 m/],
      [{ entryAngle: 14.5 }, {}, /entry angle 14\.5° > 10°/],
      [{ entryCost: (12 * rad) ** 2 }, {}, /12\.0° RMS > 10°/],
      [{ entryAngle: null, entryCost: null }, {}, /no water contact/],
    ];
    for (const [r, t, message] of cases) {
      const result = galleryTargets(report(r), takeoff(t), '101A');
      expect(result.met).toBe(false);
      expect(result.penalty).toBeGreaterThan(0);
      expect(result.score).toBe(result.penalty);
      expect(result.failures.join('; ')).toMatch(message);
    }
  });

  it('without a code, any recognized number will do', () => {
    expect(galleryTargets(report({ code: '405B' }), takeoff()).met).toBe(true);
    expect(galleryTargets(report({ code: null }), takeoff()).met).toBe(false);
  });

  it('orders the penalty by weight and grades the shortfalls', () => {
    const p = (r: Partial<TargetReport>, t: Partial<TargetTakeoff> = {}) =>
      galleryTargets(report(r), takeoff(t), '101A').penalty;
    const wrongCode = p({ code: '103A', somersaults: 3 });
    const invalid = p({ valid: false });
    const notFromFeet = p({}, { fromFeet: false, peakForce: 6 });
    const lowRise = p({}, { rise: 0.1 });
    expect(wrongCode).toBeGreaterThan(invalid);
    expect(invalid).toBeGreaterThan(notFromFeet);
    expect(notFromFeet).toBeGreaterThan(lowRise);
    // further off, more penalty
    expect(p({ code: '105A', somersaults: 5 })).toBeGreaterThan(wrongCode);
    expect(p({}, { fromFeet: false, peakForce: 8 })).toBeGreaterThan(notFromFeet);
    expect(p({}, { fromFeet: false, soleVerticalShare: 0.5 })).toBeGreaterThan(p({}, { fromFeet: false }));
    expect(p({}, { rise: 0.05 })).toBeGreaterThan(lowRise);
    expect(p({ entryAngle: 30 })).toBeGreaterThan(p({ entryAngle: 15 }));
    expect(lowRise).toBeCloseTo((0.3 - 0.1) / 0.3, 9);
    expect(p({ entryAngle: 15 })).toBeCloseTo(0.5, 9);
  });

  it('scores every met dive before every missed one, the smaller RMS first', () => {
    const met = [2, 9.9].map((rms) => galleryTargets(report({}, rms), takeoff(), '101A').score);
    const missed = galleryTargets(report({}, 10.01), takeoff(), '101A').score;
    expect(met[0]).toBeLessThan(met[1]);
    expect(met[1]).toBeLessThan(missed);
    expect(missed).toBeGreaterThan(0);
  });
});

describe('parseDiveCode', () => {
  it('reads untwisted and twisting dive numbers', () => {
    expect(parseDiveCode('405b')).toEqual({ direction: 4, halfSomersaults: 5, halfTwists: 0, position: 'B' });
    expect(parseDiveCode('5132D')).toEqual({
      direction: 1,
      halfSomersaults: 3,
      halfTwists: 2,
      position: 'D',
    });
    expect(parseDiveCode('513XD')?.halfTwists).toBe(10);
    for (const bad of ['', '105', '105E', '6132D', 'abc']) expect(parseDiveCode(bad)).toBeNull();
  });
});
