/** The grains of a splash or a snow spray (src/view/grains.ts): ballistic arcs, parked once settled, slots reused. */
import { describe, expect, it } from 'vitest';
import { BallisticGrains } from '../../src/view/grains';

describe('ballistic grains', () => {
  it('fly a parabola until their effect says they settled, then are parked out of sight', () => {
    const grains = new BallisticGrains(4);
    const i = grains.throwOne();
    grains.velocities.set([1, 5, 2], i * 3);
    grains.positions.set([0, 0, 0], i * 3);
    const dt = 0.001;
    // settles when it comes back down through y = 0
    const settled = (k: number) => grains.positions[k * 3 + 1] < 0 && grains.velocities[k * 3 + 1] < 0;
    let steps = 0;
    while (grains.active && steps < 5000) {
      grains.fly(dt, 10, settled);
      steps++;
    }
    // up and down at 5 m/s under 10 m/s^2: about 1 s (semi-implicit Euler lands within a step or two)
    expect(steps * dt).toBeCloseTo(1, 2);
    // its age is kept in float32
    expect(grains.ages[i]).toBeCloseTo(steps * dt, 3);
    expect(grains.positions[i * 3 + 1]).toBeLessThan(-100);
    expect(grains.active).toBe(false);
  });

  it('reuses the oldest slot when all are flying, and clear parks them all', () => {
    const grains = new BallisticGrains(3);
    expect([0, 1, 2, 3].map(() => grains.throwOne())).toEqual([0, 1, 2, 0]);
    expect(grains.active).toBe(true);
    grains.clear();
    expect(grains.active).toBe(false);
    // a park is counted once: throwing again makes it active, one fly of a settling grain ends it
    grains.throwOne();
    grains.fly(0.01, 9.81, () => true);
    expect(grains.active).toBe(false);
  });
});
