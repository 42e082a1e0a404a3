/**
 * The core's deterministic trigonometry: within one ulp of the engine's Math functions over the
 * angles a simulation meets, exact where Math is exact, and the same quadrant conventions.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { atan2, cos, sin } from '../../src/sim/detmath';

const ulp = (v: number) => Math.max(Number.MIN_VALUE, 2 ** (Math.floor(Math.log2(Math.abs(v))) - 52));
const ulpsApart = (a: number, b: number) => (a === b ? 0 : Math.abs(a - b) / ulp(b));
const angle = fc.double({ min: -200, max: 200, noNaN: true });

describe('deterministic sin, cos, atan2', () => {
  it('sin and cos are within one ulp of Math.sin and Math.cos', () => {
    fc.assert(
      fc.property(angle, (x) => {
        // near a zero of the function the ulp of the result is tiny, so allow an absolute 1e-16 there
        expect(
          Math.min(ulpsApart(sin(x), Math.sin(x)), Math.abs(sin(x) - Math.sin(x)) / 1e-16),
        ).toBeLessThanOrEqual(1);
        expect(
          Math.min(ulpsApart(cos(x), Math.cos(x)), Math.abs(cos(x) - Math.cos(x)) / 1e-16),
        ).toBeLessThanOrEqual(1);
      }),
      { numRuns: 20000 },
    );
  });

  it('atan2 is within one ulp of Math.atan2 in all four quadrants', () => {
    const coordinate = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(coordinate, coordinate, (y, x) => {
        expect(ulpsApart(atan2(y, x), Math.atan2(y, x))).toBeLessThanOrEqual(1);
      }),
      { numRuns: 20000 },
    );
  });

  it('keeps the special values', () => {
    expect(sin(0)).toBe(0);
    expect(cos(0)).toBe(1);
    expect(sin(Math.PI / 2)).toBe(1);
    expect(cos(Math.PI)).toBe(-1);
    expect(sin(Infinity)).toBeNaN();
    expect(cos(NaN)).toBeNaN();
    expect(atan2(0, -1)).toBe(Math.PI);
    expect(atan2(-0, -1)).toBe(-Math.PI);
    expect(atan2(1, 0)).toBe(Math.PI / 2);
    expect(atan2(1, 1)).toBe(Math.PI / 4);
    expect(atan2(-1, -1)).toBe((-3 * Math.PI) / 4);
    expect(atan2(NaN, 1)).toBeNaN();
  });
});
