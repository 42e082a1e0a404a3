/**
 * The real skier (not the test sled) from each start position of the small kicker's lane, riding
 * the in-run and the kicker in the start's in-run crouch: its take-off speed (the centre of mass's
 * as the skis leave the kicker) within the real range of the start's class (aerials_site.json
 * `takeoff_speeds`: single ~39, double ~48, triple 58-70 km/h), and the normal load on the skis
 * from the gate to the take-off, in body weights, measured (8 ms means, as a force plate's).
 */
import { describe, expect, it } from 'vitest';
import { START_POSITIONS } from '../../../src/sports/aerials/site';
import { rideToTakeoff } from './skierHelpers';

describe('the skier from each start of the small kicker', () => {
  it.each(START_POSITIONS)('the $name start takes off within its class', (start) => {
    const { kmh, peakBefore, peakOnKicker } = rideToTakeoff('small', start.distanceDownM);
    expect(kmh).not.toBeNull();
    expect(kmh!).toBeGreaterThanOrEqual(start.speedKmh[0]);
    expect(kmh!).toBeLessThanOrEqual(start.speedKmh[1]);
    // measured: single 40.0 km/h, double 46.3, triple 58.8; the load (body weights, 8 ms means)
    // 2.6 before the kicker (the in-run's transition to the table) and 7.3 on it; double 2.6 and
    // 18.4; triple 3.0 and 13.0. The kicker's arc (3.47 m, site.ts kickerProfile) at these speeds
    // loads the skis far past a human's few g: the profile's radius is bounded by the lip's height,
    // angle and a ski-long straight, and the skier's waist (300 N m) folds under it
    expect(peakBefore).toBeLessThan(3.5);
    expect(peakOnKicker).toBeGreaterThan(2);
  });
});
