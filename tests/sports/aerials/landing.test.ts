import { describe, expect, it } from 'vitest';
import {
  crashKind,
  landingCost,
  landingError,
  landingVerdict,
  UPRIGHT_LIMIT,
} from '../../../src/sports/aerials/landing';
import type { Vec3 } from '../../../src/analysis/vec3';

const deg = Math.PI / 180;
/** the upward normal of a slope falling `angle` deg toward +x */
const slopeNormal = (angle: number): Vec3 => [Math.sin(angle * deg), Math.cos(angle * deg), 0];
/** an axis `lean` deg from the normal of a 37 deg hill, tilted toward +x */
const leaning = (lean: number): Vec3 => slopeNormal(37 + lean);

describe('the landing', () => {
  it('measures the error from the hill normal, not from the vertical', () => {
    const hill = slopeNormal(37);
    expect(landingError({ t: 0, longAxis: hill, normal: hill })).toBeCloseTo(0, 12);
    expect(landingError({ t: 0, longAxis: [0, 1, 0], normal: hill }) / deg).toBeCloseTo(37, 9);
  });

  it('costs the mean square error over the time from first contact', () => {
    const hill = slopeNormal(37);
    // 10 deg for the first half second, then 0 for the second: mean of E^2 ~ (10 deg)^2 / 2
    const samples = Array.from({ length: 1001 }, (_, i) => ({
      t: i / 1000,
      longAxis: leaning(i < 500 ? 10 : 0),
      normal: hill,
    }));
    expect(landingCost(samples) / (10 * deg) ** 2).toBeCloseTo(0.5, 2);
    const steady = samples.map((s) => ({ ...s, longAxis: leaning(-6) }));
    expect(Math.sqrt(landingCost(steady)) / deg).toBeCloseTo(6, 9);
  });

  it('names a crash by what touched the snow first', () => {
    const normal: Vec3 = [0, 1, 0];
    expect(crashKind({ part: 'hands', chestFront: [1, 0, 0], normal })).toBe('hand drag');
    expect(crashKind({ part: 'trunk', chestFront: [0, 1, 0], normal })).toBe('back-slap');
    expect(crashKind({ part: 'trunk', chestFront: [0, -1, 0], normal })).toBe('fell forward');
    expect(crashKind({ part: 'head', chestFront: [0.3, -0.2, 0.93], normal })).toBe('fell forward');
    expect(crashKind({ part: 'trunk', chestFront: [0, 0.2, 0.98], normal })).toBe('fell on the side');
    expect(crashKind({ part: 'seat', chestFront: [1, 0, 0], normal })).toBe('sat down');
  });

  it('is a landing only on the skis alone and upright at the end', () => {
    expect(landingVerdict(null, 10 * deg)).toEqual({ landed: true });
    expect(landingVerdict(null, UPRIGHT_LIMIT + 0.01)).toEqual({
      landed: false,
      crash: 'not upright',
      at: null,
    });
    expect(landingVerdict({ part: 'trunk', chestFront: [0, 1, 0], normal: [0, 1, 0], t: 3.2 }, 0)).toEqual({
      landed: false,
      crash: 'back-slap',
      at: 3.2,
    });
  });
});
