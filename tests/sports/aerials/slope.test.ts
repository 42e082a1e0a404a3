/**
 * The skier held at the start of an in-run: on snow inclined 20 and 25 deg (the FIS in-run's range),
 * its boots against a start bar, under its balance, it settles within its first 3 s and then stands
 * still and upright, perpendicular to the slope, with its COM over the middle of its boots.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { GRAVITY } from '../../../src/sim/world';
import { SKIER_POSES } from '../../../src/sports/aerials/pose';
import { skiForward, skierArena, watch } from './arena';

const deg = Math.PI / 180;

describe('the skier held at the top of an in-run', () => {
  for (const slope of [20, 25])
    it(`stands 5 s against the start bar at ${slope} deg: settled, upright, the joints together`, () => {
      const arena = skierArena(SKIER_POSES.standing, slope, true);
      const w = watch(arena, 5, 2);
      expect(w.finite).toBe(true);
      // measured: the slope's pull meets the bar and sways the upper body forward in the first
      // 0.3 s (2.1 cm at most at 20 deg, 2.5 cm at 25), then back (the hips lean it less than on
      // the flat, where the COM is over the boots perpendicular to the slope); in the last 2 s the
      // COM moves 1.1-1.4 mm as the last of the sway dies away
      expect(w.comDrift).toBeLessThan(0.05);
      expect(w.settledDrift).toBeLessThan(0.002);
      expect(w.separation).toBeLessThan(0.001);
      expect(w.worstRoll).toBeLessThan(0.5 * deg);
      // the trunk (pelvis to head) 19-25 deg forward of the slope's normal all along: upright, not folded
      expect(w.trunkPitch[0]).toBeGreaterThan(12 * deg);
      expect(w.trunkPitch[1]).toBeLessThan(35 * deg);
      // the skis stay on the snow and the bar, carrying at least the weight's component into the slope
      const weight = arena.character.totalMass * GRAVITY;
      expect(w.leastSupport).toBeGreaterThan(weight * Math.cos(slope * deg));
      const { along, lean, lateral } = arena.balance.measure();
      expect(Math.abs(along)).toBeLessThan(0.003);
      expect(Math.abs(lean)).toBeLessThan(0.2 * deg);
      expect(Math.abs(lateral)).toBeLessThan(0.002);
      // the skis lie flat on the snow (their forward axis in the slope's plane)
      const normal = arena.surface.vmult(new Vec3(0, 1, 0));
      for (const ski of ['skiL', 'skiR'])
        expect(Math.abs(skiForward(arena.character, ski).dot(normal))).toBeLessThan(Math.sin(0.5 * deg));
    });
});
