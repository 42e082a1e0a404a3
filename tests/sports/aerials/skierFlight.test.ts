/**
 * The skier's flight after the kicker, with the air drag off (options.drag): gravity exerts no
 * torque about the centre of mass and the joints' torques are internal, so the angular momentum
 * about the centre of mass stays what it was at the take-off, and the centre of mass follows a
 * parabola (its horizontal velocity constant, its vertical one losing g per second) however the
 * body moves (physics notes 11). The skier folds into a tuck in the air to move its joints.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { angularMomentum } from '../../../src/sim/character/measure';
import { GRAVITY } from '../../../src/sim/world';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { com, runUntil } from './skierHelpers';

describe('the skier in flight, without drag', () => {
  it('keeps its angular momentum about the COM and flies a parabola', () => {
    const s = new AerialsSimulation('small', { t: 0, action: 'start-small', x: 0, y: 0.3 }, { drag: false });
    runUntil(
      s,
      (sim) => sim.airborne && sim.character.linkByName.get('skiL')!.body.position.z > sim.site.lip.z + 0.5,
      9000,
    );
    expect(s.airborne).toBe(true);
    // a few steps clear of the lip, then fold into a tuck
    for (let i = 0; i < 20; i++) s.step();
    s.apply('crouch-arms-up', 0, 0);
    s.apply('takeoff-forward', 0.5, 0);
    s.apply('tuck', 0, 0.3);
    const L0 = angularMomentum(s.character, new Vec3());
    const c0 = com(s);
    const t0 = s.time;
    let worstL = 0;
    let worstV = 0;
    for (let i = 0; i < 1200 && s.airborne; i++) {
      s.step();
      const L = angularMomentum(s.character, new Vec3());
      worstL = Math.max(worstL, L.vsub(L0).length());
      const c = com(s);
      const dt = s.time - t0;
      const expected = new Vec3(c0.v.x, c0.v.y - GRAVITY * dt, c0.v.z);
      worstV = Math.max(worstV, c.v.vsub(expected).length());
    }
    expect(s.time - t0).toBeGreaterThan(1);
    // measured over 1.2 s: L0 2.07 N m s (the in-run crouch leaves the 6 m arc turning slowly; on
    // the old 3.5 m arc it left with 30.8), its drift 1.9e-13 N m s; the COM's velocity within
    // 9e-14 m/s of the parabola's
    expect(L0.length()).toBeGreaterThan(1);
    expect(worstL / L0.length()).toBeLessThan(1e-9);
    expect(worstV).toBeLessThan(1e-9);
  });
});
