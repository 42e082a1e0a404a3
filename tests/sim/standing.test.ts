/** Balance (thesis 4.2.2): standing holds its target lean; a pushed crouch comes back. */
import { describe, expect, it } from 'vitest';
import { DiveSimulation } from '../../src/sports/diving/simulation';
import { DIVING_ACTION_BY_ID, paramValue } from '../../src/sports/diving/actions';
import { maxJointSeparation } from '../../src/sim/character/measure';

function standing(x: number): DiveSimulation {
  const sim = new DiveSimulation(5, { t: 0, action: 'stand-forward', x, y: 0 });
  sim.apply('stand-forward', x, 0);
  return sim;
}

const steps = (sim: DiveSimulation, seconds: number) => {
  const end = sim.stepCount + Math.round(seconds / sim.physics.h);
  while (sim.stepCount < end) sim.step();
};

describe('standing balance', () => {
  for (const x of [0.1, 0.35, 0.6]) {
    it(`"stand forward" at x = ${x} holds 10 s and settles at its target lean`, () => {
      const sim = standing(x);
      const target = (paramValue(DIVING_ACTION_BY_ID.get('stand-forward')!.x, x) * Math.PI) / 180;
      let worstSeparation = 0;
      for (let s = 0; s < 10; s++) {
        steps(sim, 1);
        worstSeparation = Math.max(worstSeparation, maxJointSeparation(sim.character));
        expect(sim.physics.world.contacts.length).toBeGreaterThan(0); // still on the platform
      }
      const { lean, lateral } = sim.balance.measure();
      expect(Math.abs(lean - target)).toBeLessThan(0.2 * (Math.PI / 180) + 0.02 * Math.abs(target));
      expect(Math.abs(lateral)).toBeLessThan(0.01);
      expect(sim.pool.moments.touchdown).toBeNull();
      expect(worstSeparation).toBeLessThan(0.001);
    });
  }

  it('the crouch recovers from a lateral push', () => {
    const sim = standing(0.4);
    steps(sim, 0.3);
    // arms down: with the arms over the head (crouch arms-up) this shove tips the diver over
    sim.apply('crouch-arms-down', 0.4, 0.5);
    steps(sim, 0.7);
    // a shove to the diver's left: 0.5 m/s to the chest, 0.3 m/s to the pelvis
    sim.character.linkByName.get('chest')!.body.velocity.x += 0.5;
    sim.character.linkByName.get('pelvis')!.body.velocity.x += 0.3;
    steps(sim, 0.3);
    const pushed = Math.abs(sim.balance.measure().lateral);
    expect(pushed).toBeGreaterThan(0.02);
    steps(sim, 2.7);
    const after = sim.balance.measure();
    expect(Math.abs(after.lateral)).toBeLessThan(0.01);
    expect(Math.abs(after.lateralSpeed)).toBeLessThan(0.02);
    expect(sim.physics.world.contacts.length).toBeGreaterThan(0);
  });
});
