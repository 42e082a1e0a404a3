/**
 * The real skier (not the test sled) from each start position of each kicker's lane, riding the
 * in-run and the kicker in the start's in-run crouch: its take-off speed (the centre of mass's as
 * the skis leave the kicker) within the real range of the start's class (aerials_site.json
 * `takeoff_speeds`: single ~39, double ~48, triple 58-70 km/h), and the normal load on the skis
 * from the gate to the take-off, in body weights, measured (8 ms means, as a force plate's).
 */
import { describe, expect, it } from 'vitest';
import { KICKER_SIZES } from '../../../src/sports/aerials/data/site';
import { START_POSITIONS } from '../../../src/sports/aerials/site';
import { rideToTakeoff } from './skierHelpers';

describe.each(KICKER_SIZES)('the skier from each start of the %s kicker', (kicker) => {
  it.each(START_POSITIONS)('the $name start takes off within its class', (start) => {
    const { kmh, peakBefore, peakOnKicker } = rideToTakeoff(kicker, start.distanceDownM);
    expect(kmh).not.toBeNull();
    expect(kmh!).toBeGreaterThanOrEqual(start.speedKmh[0]);
    expect(kmh!).toBeLessThanOrEqual(start.speedKmh[1]);
    // measured (km/h; body weights before the kicker and on it), small / big: single 37.9 / 36.7,
    // double 48.2 / 46.4, triple 63.2 / 62.0; before the kicker (the in-run's transition to the
    // table) 2.6-3.0; on it 6.0 / 7.6, 14.9 / 12.0, 12.5 / 13.9: the peak is where the welded
    // ski, its tail still on the table, meets the arc (6.0 / 5.5 m, data/site.ts
    // KICKER_LIP_STRAIGHT_M); along the arc the single carries 4-5 (20 ms means)
    expect(peakBefore).toBeLessThan(3.5);
    expect(peakOnKicker).toBeGreaterThan(2);
  });
});
