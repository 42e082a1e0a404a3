/**
 * Every gain set of table A.4 is stable on the skier (physics notes 5: prove it for every phase):
 * standing on flat snow for 1 s with each phase's gains, and in flight with the flight gains,
 * where its angular momentum about its centre of mass must stay what it was.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { PHASES } from '../../../src/sim/character/table';
import { angularMomentum, maxJointSeparation } from '../../../src/sim/character/measure';
import { GRAVITY } from '../../../src/sim/world';
import { SKIER } from '../../../src/sports/aerials/skier';
import { SKIER_POSES, skierPose } from '../../../src/sports/aerials/pose';
import { flyingCharacter } from '../../sim/helpers';
import { skierArena, watch } from './arena';

describe('the skier is stable with every gain set of table A.4', () => {
  for (const phase of PHASES) {
    it(`stands 1 s on flat snow with the ${phase} gains`, () => {
      const arena = skierArena(SKIER_POSES.standing, 0, false);
      arena.pose.setPhase(phase);
      const w = watch(arena, 1, 0.5);
      expect(w.finite).toBe(true);
      expect(w.separation).toBeLessThan(0.001);
      // on its skis throughout (the soft landing gains let it sink a little, not fall)
      expect(w.leastSupport).toBeGreaterThan(0.8 * arena.character.totalMass * GRAVITY);
      expect(w.comDrift).toBeLessThan(0.05);
    });
  }

  it('flies 1 s tumbling from the in-run pose into a tuck with the flight gains, keeping its angular momentum', () => {
    const d = flyingCharacter(SKIER, skierPose(SKIER_POSES.inrun), new Vec3(-4, 0.3, 0.2), new Vec3(0, 5, 8));
    d.pose.moveTo(
      skierPose({ hip: 120, knee: 130, waist: 20, arms: { plane: -90, elevation: -20, elbow: 90 } }),
      0,
      0.3,
    );
    const L0 = angularMomentum(d.character, new Vec3());
    let worst = 0;
    for (let i = 0; i < 1000; i++) {
      d.physics.step();
      worst = Math.max(worst, maxJointSeparation(d.character));
    }
    const L1 = angularMomentum(d.character, new Vec3());
    expect(Number.isFinite(L1.x + L1.y + L1.z)).toBe(true);
    expect(worst).toBeLessThan(0.001);
    expect(L1.vsub(L0).length() / L0.length()).toBeLessThan(1e-3);
  });
});
