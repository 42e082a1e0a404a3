/**
 * The real skier (not the test sled) from each start position of the small kicker's lane, riding
 * the in-run and the kicker in the start's in-run crouch: its take-off speed (the centre of mass's
 * as the skis leave the kicker) within the real range of the start's class (aerials_site.json
 * `takeoff_speeds`: single ~39, double ~48, triple 58-70 km/h), and the normal load on the skis
 * from the gate to the take-off, in body weights, measured (8 ms means, as a force plate's).
 */
import { describe, expect, it } from 'vitest';
import { GRAVITY } from '../../../src/sim/world';
import { START_POSITIONS } from '../../../src/sports/aerials/site';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { analyzeJump } from '../../../src/sports/aerials/analysis';
import { runUntil } from './skierHelpers';

/** x of the start action for a distance down the in-run (site.ts startDistance inverted) */
const startX = (distanceDownM: number) => 1 - distanceDownM / START_POSITIONS[0].distanceDownM;

describe('the skier from each start of the small kicker', () => {
  it.each(START_POSITIONS)('the $name start takes off within its class', (start) => {
    const s = new AerialsSimulation('small', {
      t: 0,
      action: 'start-small',
      x: startX(start.distanceDownM),
      y: 0.3,
    });
    const weight = s.character.totalMass * GRAVITY;
    let window = 0;
    let steps = 0;
    let peakOnKicker = 0;
    let peakBefore = 0;
    const kickerFrom = s.site.chain.pieces[s.site.chain.indexOf('kicker transition')].start[0];
    runUntil(
      s,
      (sim) => {
        window += sim.friction[0].normalForce + sim.friction[1].normalForce;
        if (++steps === 8) {
          const bw = window / 8 / weight;
          const z = sim.character.linkByName.get('skiL')!.body.position.z;
          if (z > kickerFrom - 0.75) peakOnKicker = Math.max(peakOnKicker, bw);
          else if (sim.moments.gateOpened !== null) peakBefore = Math.max(peakBefore, bw);
          window = 0;
          steps = 0;
        }
        const up = sim.moments.lastSupportContact;
        return sim.airborne && up !== null && sim.time > up + 0.05;
      },
      12000,
    );
    const a = analyzeJump(s.recording, 'small', s.site);
    expect(a.takeoffSpeedKmh).not.toBeNull();
    expect(a.takeoffSpeedKmh!).toBeGreaterThanOrEqual(start.speedKmh[0]);
    expect(a.takeoffSpeedKmh!).toBeLessThanOrEqual(start.speedKmh[1]);
    // measured: single 40.0 km/h, double 46.3, triple 58.8; the load (body weights, 8 ms means)
    // 2.6 before the kicker (the in-run's transition to the table) and 7.3 on it; double 2.6 and
    // 18.4; triple 3.0 and 13.0. The kicker's arc (3.47 m, site.ts kickerProfile) at these speeds
    // loads the skis far past a human's few g: the profile's radius is bounded by the lip's height,
    // angle and a ski-long straight, and the skier's waist (300 N m) folds under it
    expect(peakBefore).toBeLessThan(3.5);
    expect(peakOnKicker).toBeGreaterThan(2);
  });
});
