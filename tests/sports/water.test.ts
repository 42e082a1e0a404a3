/** The platform and the pool: sizes, water entry detection, the diver slowing under water, the end. */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { Vec3 } from 'cannon-es';
import { motionOfSport, parseMotionJson } from '../../src/motion/document';
import { simulateDive } from '../../src/sports/diving/simulateDive';
import { diveInput } from '../../src/sports/diving/analysis/report';
import { makePlatform, PLATFORM_LENGTH, PLATFORM_WIDTH } from '../../src/sports/diving/environment';
import { UNDERWATER_MARGIN } from '../../src/sports/diving/simulation';
import { centerOfMass } from '../../src/sim/character/measure';

describe('the diving environment', () => {
  it('platforms are 5 m and 10 m high, at least 6 m long and 2 m wide, the front edge at z = 0', () => {
    for (const h of [5, 10] as const) {
      const p = makePlatform(h);
      p.updateAABB();
      expect(p.aabb.upperBound.y).toBeCloseTo(h, 9);
      expect(p.aabb.upperBound.z).toBeCloseTo(0, 9);
      expect(PLATFORM_LENGTH).toBeGreaterThanOrEqual(6);
      expect(PLATFORM_WIDTH).toBeGreaterThanOrEqual(2);
      expect(p.aabb.upperBound.z - p.aabb.lowerBound.z).toBeCloseTo(PLATFORM_LENGTH, 9);
    }
  });

  it('a dive is detected entering the water, slows under it and ends by itself', () => {
    const doc = motionOfSport(
      parseMotionJson(readFileSync('public/motions/diving/105b-10m.json', 'utf8')),
      'diving',
    );
    const run = simulateDive(diveInput(doc));
    const sim = run.simulation;
    const { touchdown, upperBodyUnderWater } = sim.pool.moments;
    expect(touchdown).not.toBeNull();
    expect(upperBodyUnderWater!).toBeGreaterThan(touchdown!);
    expect(sim.pool.submergedAt).not.toBeNull();
    expect(sim.time).toBeCloseTo(sim.pool.submergedAt! + UNDERWATER_MARGIN, 6);
    // speed of the COM at first contact (from the recording) against at the end
    const rec = sim.recording;
    const frame = Math.round(touchdown! / rec.frameInterval);
    const speedAt = (k: number) => {
      const v = new Vec3();
      let m = 0;
      rec.bodies.forEach((b, i) => {
        const o = (k * rec.bodies.length + i) * 13;
        v.x += b.mass * rec.states[o + 7];
        v.y += b.mass * rec.states[o + 8];
        v.z += b.mass * rec.states[o + 9];
        m += b.mass;
      });
      return v.length() / m;
    };
    const entrySpeed = speedAt(frame);
    const endSpeed = speedAt(rec.frameCount - 1);
    expect(entrySpeed).toBeGreaterThan(10);
    expect(endSpeed).toBeLessThan(0.5 * entrySpeed);
    expect(centerOfMass(sim.character, new Vec3()).y).toBeLessThan(-0.5);
  });
});
