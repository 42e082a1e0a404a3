/**
 * A takeoff pressed too early in the crouch: the diver does not leave the platform but falls on it.
 * The body then rests where it fell (friction on every part that touches, not only the soles), the
 * dive ends by itself a moment later instead of running on, and the analysis says it never took off.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { simulateDive } from '../../src/sports/diving/simulateDive';
import { analyzeDive } from '../../src/sports/diving/analysis/diveAnalysis';
import { FALLEN_MARGIN } from '../../src/sports/diving/simulation';
import { centerOfMass } from '../../src/sim/character/measure';

describe('a diver who falls on the platform', () => {
  it('stops sliding, the dive ends by itself, and it is named as never taking off', () => {
    const run = simulateDive({
      platform: 5,
      events: [
        { t: 0, action: 'stand-forward', x: 0.5, y: 0.5 },
        { t: 0.763, action: 'crouch-arms-down', x: 0.313, y: 0.512 },
        { t: 1.076, action: 'takeoff-forward', x: 0.712, y: 0.31 },
      ],
    });
    const sim = run.simulation;
    expect(sim.finished).toBe(true);
    // it ended long before the runner's 4 s after the last event, and over the platform
    expect(sim.time).toBeLessThan(1.076 + 4 - 0.5);
    expect(sim.time).toBeGreaterThan(1.076 + FALLEN_MARGIN);
    const com = centerOfMass(sim.character, new Vec3());
    expect(com.y).toBeGreaterThan(5);
    // at rest where it fell: the COM's horizontal speed is small (it slid at 1.6 m/s without friction)
    const v = new Vec3();
    for (const l of sim.character.links)
      v.addScaledVector(l.mass / sim.character.totalMass, l.body.velocity, v);
    expect(Math.hypot(v.x, v.z)).toBeLessThan(0.2);
    expect(analyzeDive(sim.recording, 5).problem).toBe('never took off');
  });
});
