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
): { kmh: number; angleDeg: number; peakBw: number; bounces: number } {
  const site = thesis ? buildSite(kicker, [THESIS_SNOW, THESIS_SNOW]) : buildSite(kicker);
  const s = slider(site.chain, SLED, SKIER_MASS, thesis ? 0 : dragArea('standing'));
  placeOnSurface(s, site.startPoint(distanceDown), SLED[1] / 2, 0);
  let kmh = 0;
  let angleDeg = 0;
  // the normal load on the kicker, 8 ms means in body weights, and how often the runner came down
  // on it again after leaving it before the lip's straight (at the lip the box's tail may scrape
  // the edge as it tips off: that is the take-off)
  const kickerFrom = site.chain.pieces[site.chain.indexOf('kicker transition')].start[0];
  const lipStraightFrom = site.chain.pieces[site.chain.indexOf('kicker lip')].start[0];
  let window = 0;
  let steps = 0;
  let peakBw = 0;
  let bounces = 0;
  let touching = false;
  let left = false;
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
      if (touching && !now) left = true;
      if (left && now && s.body.position.z < lipStraightFrom) {
        bounces++;
        left = false;
      }
      touching = now;
    }
    if (s.physics.world.contacts.length > 0) {
      const v = s.body.velocity;
      kmh = v.length() * 3.6;
      angleDeg = (Math.atan2(v.y, v.z) * 180) / Math.PI;
    }
  }
  expect(s.body.position.z).toBeGreaterThan(site.lip.z + 3);
  return { kmh, angleDeg, peakBw, bounces };
}

describe.each(KICKER_SIZES)('the %s kicker', (kicker) => {
  // measured, km/h (small / big): single 36.8 / 35.8, double 49.2 / 48.4, triple 63.4 / 63.1 (the
  // start positions are the skier's, skierTakeoff.test.ts; the sled takes off within each class)
  it.each(START_POSITIONS)('the $name start ($distanceDownM m down) takes off in its class', (start) => {
    const { kmh, angleDeg, peakBw, bounces } = takeoff(kicker, start.distanceDownM);
    expect(kmh).toBeGreaterThanOrEqual(start.speedKmh[0]);
    expect(kmh).toBeLessThanOrEqual(start.speedKmh[1]);
    // it leaves along the lip (50 / 55 deg), not thrown off before it
    const lip = buildSite(kicker).lip.angleDeg;
    expect(Math.abs(angleDeg - lip)).toBeLessThan(2);
    // the rigid runner rides the one-arc kicker without bouncing (on the segment reading's fillets
    // it lifted off 1-6 times and slammed the lip's edge at 40-85 body weights); measured (8 ms
    // means, small / big) single 7.9 / 9.7, double 13.3 / 12.0, triple 15.6 / 15.6 body weights:
    // a rigid 1.5 m box meeting the arc (its tail still on the table as its nose turns up), where
    // the skier's legs carry 4-5 (skierTakeoff.test.ts)
    expect(bounces).toBe(0);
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
