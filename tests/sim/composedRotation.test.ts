/**
 * ComposedRotation (a joint's target orientation with its partial products kept) against
 * composeRotation: bit for bit (Object.is) through sequences where the angles stay, change at the
 * front, at the back, or flip between -0 and 0.
 */
import { describe, expect, it } from 'vitest';
import { Quaternion } from 'cannon-es';
import { ComposedRotation, composeRotation, type Axis } from '../../src/sim/rotation';

function same(a: Quaternion, b: Quaternion): boolean {
  return Object.is(a.x, b.x) && Object.is(a.y, b.y) && Object.is(a.z, b.z) && Object.is(a.w, b.w);
}

describe('ComposedRotation', () => {
  for (const axes of [['x', 'z', 'y'], ['y', 'x'], ['z']] as Axis[][]) {
    it(`gives composeRotation's quaternion for axes ${axes.join('')}`, () => {
      const cached = new ComposedRotation(axes);
      const angles = new Float64Array(axes.length);
      const expected = new Quaternion();
      let seed = 7;
      const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 6 - 3;
      for (let k = 0; k < 500; k++) {
        const change = k % 5; // 0: none, 1: first, 2: last, 3: all, 4: a zero's sign
        if (change === 1) angles[0] = rnd();
        if (change === 2) angles[axes.length - 1] = rnd();
        if (change === 3) for (let i = 0; i < axes.length; i++) angles[i] = rnd();
        if (change === 4) angles[k % axes.length] = k % 2 === 0 ? -0 : 0;
        composeRotation(expected, axes, angles);
        expect(same(cached.of(angles), expected), `step ${k}`).toBe(true);
      }
    });
  }

  it('tells -0 from 0 (sin(-0) is -0)', () => {
    const cached = new ComposedRotation(['x']);
    const q = new Quaternion();
    cached.of([0]);
    expect(Object.is(cached.of([-0]).x, composeRotation(q, ['x'], [-0]).x)).toBe(true);
  });
});
