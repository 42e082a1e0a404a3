/**
 * The skier released from the gate in the in-run crouch rides the in-run and its transition to
 * the table upright on the in-run (the trunk folds in the transition: see the test), its skis running straight (the torsional friction, src/sim/friction.ts: before
 * it a sliding skier yawed and fell within about 2.4 s), only the skis on the snow.
 */
import { describe, expect, it } from 'vitest';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { com, runUntil, skiYaw, trunkAngles } from './skierHelpers';

describe('the skier released down the in-run', () => {
  it('stays upright and runs straight from the top to the table, only the skis on the snow', () => {
    const s = new AerialsSimulation('small', { t: 0, action: 'start-small', x: 1, y: 0.3 });
    let worstRoll = 0;
    let worstYaw = 0;
    let pitch: [number, number] = [Infinity, -Infinity];
    let transitionPitch = -Infinity;
    const transition = s.site.chain.pieces[s.site.chain.indexOf('transition')];
    const table = s.site.chain.pieces[s.site.chain.indexOf('table')];
    runUntil(
      s,
      (sim) => {
        const a = trunkAngles(sim);
        worstRoll = Math.max(worstRoll, Math.abs(a.roll));
        worstYaw = Math.max(worstYaw, Math.abs(skiYaw(sim)));
        const z = sim.character.linkByName.get('skiL')!.body.position.z;
        if (z < transition.start[0]) pitch = [Math.min(pitch[0], a.pitch), Math.max(pitch[1], a.pitch)];
        else transitionPitch = Math.max(transitionPitch, a.pitch);
        return sim.character.linkByName.get('skiL')!.body.position.z > (table.start[0] + table.end[0]) / 2;
      },
      9000,
    );
    expect(s.character.linkByName.get('skiL')!.body.position.z).toBeGreaterThan(
      (table.start[0] + table.end[0]) / 2,
    );
    expect(s.moments.gateOpened).toBe(1);
    expect(s.crashedAt).toBeNull();
    expect(worstRoll).toBeLessThan(2);
    // measured: roll 0.32 deg, yaw 0.26 deg at the worst
    expect(worstYaw).toBeLessThan(1);
    // on the 25 deg straight the trunk leans over the skis as the in-run crouch holds it (measured
    // 38-48 deg from the snow's normal); through the transition to the table (30 m radius, 2.4
    // body weights at the top start's 73 km/h) the hips and waist (300 N m each) give and the trunk
    // folds forward to 122 deg (to 144 before the hips and waist had their ranges, skier.ts), with
    // nothing but the skis touching: a known weakness
    expect(pitch[0]).toBeGreaterThan(30);
    expect(pitch[1]).toBeLessThan(60);
    expect(transitionPitch).toBeLessThan(135);
    expect(com(s).v.length() * 3.6).toBeGreaterThan(70);
  });
});
