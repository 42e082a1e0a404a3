/**
 * The skier in the start gate on the in-run (25 deg), held by the bar ahead of its boots: it stands
 * still for 5 s in the start's in-run crouch, upright on its skis, the joints together.
 */
import { describe, expect, it } from 'vitest';
import { maxJointSeparation } from '../../../src/sim/character/measure';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { com, trunkAngles } from './skierHelpers';

describe('the skier held in the start gate', () => {
  it('stands still 5 s on the in-run: settled within a few mm, upright, nothing but the skis on the snow', () => {
    const s = new AerialsSimulation(
      'small',
      { t: 0, action: 'start-small', x: 0.5, y: 0.3 },
      { gateOpens: Infinity },
    );
    const start = com(s).p.clone();
    let drift = 0;
    let late = 0;
    let separation = 0;
    let worstRoll = 0;
    let settledFrom = start;
    for (let i = 0; i < 5000; i++) {
      s.step();
      const p = com(s).p;
      drift = Math.max(drift, p.distanceTo(start));
      if (i === 4000) settledFrom = p.clone();
      if (i > 4000) late = Math.max(late, p.distanceTo(settledFrom));
      separation = Math.max(separation, maxJointSeparation(s.character));
      worstRoll = Math.max(worstRoll, Math.abs(trunkAngles(s).roll));
    }
    expect(s.moments.gateOpened).toBeNull();
    expect(s.crashedAt).toBeNull();
    expect(s.finished).toBe(false);
    // measured: the hips settle the COM over the boots against the bar, 5.9 cm at most in the first
    // second, then a decaying sway (0.7 mm in the last second): still, not creeping past the bar
    expect(drift).toBeLessThan(0.07);
    expect(late).toBeLessThan(0.008);
    expect(Math.abs(s.balance.measure().along)).toBeLessThan(0.005);
    expect(separation).toBeLessThan(0.002);
    expect(worstRoll).toBeLessThan(1);
  });
});
