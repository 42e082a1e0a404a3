/**
 * Take-off speed at the lip from each start position, on both kickers, within the real range of
 * its speed class (aerials_site.json `takeoff_speeds`). The skier is stood in for by a rigid sled:
 * a box of the thesis skier's total mass (95.2 kg, table A.3) on a ski-length runner (1.5 m), with
 * the standing skier's drag area (0.8 x 0.7 m^2), sliding on the site's snow with the skier's ski
 * friction. The speed is the centre of mass's at the last contact with the kicker, where the sled
 * leaves it. With the thesis's snow (0.001 along) and no drag the same sled from the top reaches
 * the 84 km/h the reference computes.
 */
import { describe, expect, it } from 'vitest';
import { buildSite, START_POSITIONS } from '../../../src/sports/aerials/site';
import { KICKER_SIZES, type KickerSize } from '../../../src/sports/aerials/data/site';
import { dragArea, THESIS_SNOW } from '../../../src/sports/aerials/snow';
import { GRAVITY } from '../../../src/sim/world';
import { placeOnSurface, SKIER_MASS, slider } from './bodies';

/** m: the sled, across, up, along */
const SLED = [0.4, 0.3, 1.5] as const;

/** km/h and deg: the sled's speed and direction at its last contact before it is 3 m past the lip */
function takeoff(
  kicker: KickerSize,
  distanceDown: number,
  thesis = false,
): { kmh: number; angleDeg: number; peakBw: number; liftOffs: number } {
  const site = thesis ? buildSite(kicker, [THESIS_SNOW, THESIS_SNOW]) : buildSite(kicker);
  const s = slider(site.chain, SLED, SKIER_MASS, thesis ? 0 : dragArea('standing'));
  placeOnSurface(s, site.startPoint(distanceDown), SLED[1] / 2, 0);
  let kmh = 0;
  let angleDeg = 0;
  // the normal load on the kicker, 8 ms means in body weights, and how often the runner left it
  const kickerFrom = site.chain.pieces[site.chain.indexOf('kicker transition')].start[0];
  let window = 0;
  let steps = 0;
  let peakBw = 0;
  let liftOffs = 0;
  let touching = false;
  // the run to the lip is under 8 s from the top
  for (let i = 0; i < 10_000 && s.body.position.z < site.lip.z + 3; i++) {
    s.physics.step();
    const onKicker = s.body.position.z > kickerFrom - SLED[2] / 2 && s.body.position.z < site.lip.z;
    if (onKicker) {
      window += s.normalForce();
      if (++steps === 8) {
        peakBw = Math.max(peakBw, window / 8 / (SKIER_MASS * GRAVITY));
        window = steps = 0;
      }
      const now = s.physics.world.contacts.length > 0;
      if (touching && !now) liftOffs++;
      touching = now;
    }
    if (s.physics.world.contacts.length > 0) {
      const v = s.body.velocity;
      kmh = v.length() * 3.6;
      angleDeg = (Math.atan2(v.y, v.z) * 180) / Math.PI;
    }
  }
  expect(s.body.position.z).toBeGreaterThan(site.lip.z + 3);
  return { kmh, angleDeg, peakBw, liftOffs };
}

describe.each(KICKER_SIZES)('the %s kicker', (kicker) => {
  // measured, km/h (small / big) on the segment-reading kicker, with the single's start at 39 m:
  // single 39.9 / 39.0, double 48.7 / 48.0, triple 62.8 / 62.0 (the start positions are now the
  // skier's, skierTakeoff.test.ts; the sled still takes off within each class)
  it.each(START_POSITIONS)('the $name start ($distanceDownM m down) takes off in its class', (start) => {
    const { kmh, angleDeg, peakBw, liftOffs } = takeoff(kicker, start.distanceDownM);
    expect(kmh).toBeGreaterThanOrEqual(start.speedKmh[0]);
    expect(kmh).toBeLessThanOrEqual(start.speedKmh[1]);
    // it leaves along the lip (50 / 55 deg), not thrown off before it
    const lip = buildSite(kicker).lip.angleDeg;
    expect(Math.abs(angleDeg - lip)).toBeLessThan(2);
    // the rigid runner rides the one-arc kicker without leaving it (on the segment reading's
    // fillets it lifted off 1-6 times and slammed the lip's edge at 40-85 body weights); its load
    // is the arc's, m (v^2 / R + g cos): measured (8 ms means, small / big) single 6.5 / 7.1, double
    // 9.4 / 10.1, triple 13.7 / 14.8 body weights, the most a 3.2-3.5 m radius allows at these
    // speeds, and far above a human's few g
    expect(liftOffs).toBe(0);
    expect(peakBw).toBeGreaterThan(5);
    expect(peakBw).toBeLessThan(16);
  });
});

describe('the thesis snow (0.001 along, no drag) from the top', () => {
  it('gives the 84 km/h the reference computes (free fall from the top to the lip, less 0.1 % friction)', () => {
    const site = buildSite('small');
    const drop = site.inrunTop.y - site.lip.y;
    const free = Math.sqrt(2 * GRAVITY * drop) * 3.6;
    expect(free).toBeCloseTo(84.2, 1);
    const { kmh } = takeoff('small', 0, true);
    expect(kmh).toBeGreaterThan(80);
    expect(kmh).toBeLessThan(free);
  });
});
