/**
 * Go limp in aerials (thesis 3.2.2 in the air): a skier who goes limp after leaving the kicker flies
 * on as a rag doll at the pad's gravity. Without air drag (the flight invariants' test, as
 * skierFlight.test.ts) the angular momentum about the centre of mass stays what it was, the centre
 * of mass falls on the parabola of the pad's gravity, and no energy is created; a snapshot taken
 * while limp restores the limp body's gravity and joints, so the rest replays bit for bit.
 */
import { describe, expect, it } from 'vitest';
import { limpGravity, limpSettings } from '../../../src/sim/control/limp';
import { recordingHash } from '../../../src/sim/recordingHash';
import { AERIALS_ACTION_IDS, sequenceProblem } from '../../../src/sports/aerials/actions';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { GRAVITY } from '../../../src/sim/world';
import { flyLimp } from '../limpFlight';
import { runUntil } from './skierHelpers';

describe('go limp in aerials', () => {
  it('follows the table (only the tilt, added later, after it), and in the air only', () => {
    expect(AERIALS_ACTION_IDS.slice(-2)).toEqual(['go-limp', 'tilt']);
    expect(
      sequenceProblem(['start-small', 'crouch-arms-up', 'takeoff-forward', 'go-limp', 'landing']),
    ).toBeNull();
    expect(sequenceProblem(['start-small', 'crouch-arms-up', 'go-limp'])).toMatch(/cannot follow/);
  });

  it('in the air: gravity as x says, the flight invariants kept, a limp snapshot replays bit for bit', () => {
    const s = new AerialsSimulation('small', { t: 0, action: 'start-small', x: 0, y: 0.3 }, { drag: false });
    runUntil(
      s,
      (sim) => sim.airborne && sim.character.linkByName.get('skiL')!.body.position.z > sim.site.lip.z + 0.5,
      9000,
    );
    expect(s.airborne).toBe(true);
    s.apply('crouch-arms-up', 0, 0);
    s.apply('takeoff-forward', 0.5, 0);
    for (let i = 0; i < 100; i++) s.step();
    const [x, y] = [0.3, 0.1];
    const settings = limpSettings(x, y);
    s.apply('go-limp', x, y);
    expect(s.physics.world.gravity.y).toBeCloseTo(limpGravity(settings), 12);
    const flight = flyLimp(
      s.character,
      settings,
      () => s.step(),
      () => s.airborne,
      () => s.time,
      1500,
    );
    // measured at 0.37 g over 1.5 s (still in the air): L0 20.2 N m s drifting 8e-12 of it, the
    // COM's velocity within 4e-13 m/s of the parabola's, the energy at most 6626 J of its 6684 J start
    expect(flight.seconds).toBeCloseTo(1.5, 9);
    expect(flight.worstL).toBeLessThan(1e-6);
    expect(flight.worstV).toBeLessThan(1e-6);
    expect(flight.highest).toBeLessThan(flight.start + 0.005 * Math.abs(flight.start));

    // a snapshot keeps the limp gravity and joints, and the rest replays bit for bit
    const snap = s.snapshot();
    for (let i = 0; i < 500; i++) s.step();
    const hash = recordingHash(s.recording);
    s.physics.world.gravity.set(0, -GRAVITY, 0);
    s.restore(snap);
    expect(s.physics.world.gravity.y).toBeCloseTo(limpGravity(settings), 12);
    for (let i = 0; i < 500; i++) s.step();
    expect(recordingHash(s.recording)).toBe(hash);
  }, 120_000);
});
