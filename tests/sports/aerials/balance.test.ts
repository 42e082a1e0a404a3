/**
 * The skier's balance without ankles (src/sim/control/balance.ts hipLean) on flat snow: it stands
 * still for 5 s in its standing and in-run poses, and it moves a COM left behind the boots onto
 * them with its hips, where the same skier without the hip strategy stays behind.
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY } from '../../../src/sim/world';
import { SKIER_POSES } from '../../../src/sports/aerials/pose';
import { skierArena, watch } from './arena';

const deg = Math.PI / 180;

describe('the skier standing on flat snow under its balance', () => {
  for (const name of ['standing', 'inrun'] as const) {
    it(`holds the ${name} pose 5 s: still, upright, the COM over the boots, the joints together`, () => {
      const arena = skierArena(SKIER_POSES[name], 0, false);
      const w = watch(arena, 5, 3);
      expect(w.finite).toBe(true);
      // measured: at most 2.2 mm (standing) and 10.5 mm (in-run) from the start, as the hips
      // settle the COM over the boots in the first second; 0.6 and 1.7 mm in the last 3 s
      expect(w.comDrift).toBeLessThan(0.02);
      expect(w.settledDrift).toBeLessThan(0.003);
      expect(w.separation).toBeLessThan(0.001);
      expect(w.worstRoll).toBeLessThan(0.5 * deg);
      // both skis on the snow all along, carrying the weight (933.6 N)
      const weight = arena.character.totalMass * GRAVITY;
      expect(w.leastSupport).toBeGreaterThan(0.9 * weight);
      const { along, lateral } = arena.balance.measure();
      expect(Math.abs(along)).toBeLessThan(0.002);
      expect(Math.abs(lateral)).toBeLessThan(0.002);
    });
  }

  it('settles under the soft landing gains (hips and knees 400 N m/rad)', () => {
    const arena = skierArena(SKIER_POSES.standing, 0, false);
    arena.pose.setPhase('landing');
    const w = watch(arena, 5, 2);
    // measured: the soft legs let the COM swing 15 mm at most, settled within 3 s, 0.85 mm in the
    // last 2 s (without the strategy's lean-rate term it swung 2-3 cm either way for 8 s)
    expect(w.finite).toBe(true);
    expect(w.comDrift).toBeLessThan(0.03);
    expect(w.settledDrift).toBeLessThan(0.002);
    expect(w.separation).toBeLessThan(0.001);
    expect(Math.abs(arena.balance.measure().along)).toBeLessThan(0.002);
  });

  it('brings a COM left 4.5 cm behind the boots over them with the hips', () => {
    const behind = { ...SKIER_POSES.standing, hip: 15 };
    const passive = skierArena(behind, 0, false);
    passive.balance.settings = { lean: null, lateral: 'hip' };
    watch(passive, 2, 1);
    // without the hip strategy the pose alone leaves the COM behind the boots' middle
    expect(passive.balance.measure().along).toBeLessThan(-0.04);
    const balanced = skierArena(behind, 0, false);
    const w = watch(balanced, 5, 1);
    // measured: 33, 16, 7.5, 3.6 and 1.7 mm behind at 0.5, 1.5, 2.5, 3.5 and 4.5 s (a first-order
    // approach in about 1.4 s), 1.2 mm at 5 s
    expect(Math.abs(balanced.balance.measure().along)).toBeLessThan(0.002);
    expect(w.separation).toBeLessThan(0.001);
    expect(w.finite).toBe(true);
    // by leaning the trunk forward within the strategy's reach of the pose (20 deg)
    const hip = balanced.character.dofByName.get('hipL.x')!;
    hip.joint.measure();
    const flexion = -hip.joint.angles[hip.index] / deg;
    expect(flexion).toBeGreaterThan(25);
    expect(flexion).toBeLessThanOrEqual(40.01);
  });
});
