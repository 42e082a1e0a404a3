/**
 * Where a twist comes from (src/sports/aerials/actions.ts, the tilt). On the kicker the snow holds
 * the skis, so a waist twisted there (the twisting takeoffs of table B.2) gives the flight little
 * turn about the long axis, and with the arms-up crouch the same twist moves the somersault's own
 * momentum from back to forward (the bFF searches' chaotic take-off). In the air the somersault's
 * momentum is the skier's to keep: the tilt (one arm up, the other down) leans the long axis off
 * its plane and turns part of it into twist, as much as the arms ask and no more, from a back
 * take-off that stays what it was. Each flight is run to its touchdown only.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { angularMomentum } from '../../../src/sim/character/measure';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import type { AerialsSimulation, AerialsSnapshot } from '../../../src/sports/aerials/simulation';
import type { EngineEvent } from '../../../src/sports/engine';
import { runEventsUntil, stepOf } from '../../../src/sports/runEvents';

const environment = { kicker: 'big' as const };
const START: EngineEvent = { t: 0, action: 'start-big', x: 0.372, y: 0.3 };
const CROUCH_AT = 6.1367;

/** the skier at the crouch's press on the big kicker (simulated once), and a way back to it */
function atTheCrouch() {
  const run = AERIALS_ENGINE.simulate(environment, [START], { until: CROUCH_AT });
  const s = run.simulation as unknown as AerialsSimulation;
  const there = s.snapshot();
  return { s, back: () => s.restore(there) };
}

/** runs `events` (after the start) from the simulation's state until `done` */
function run(s: AerialsSimulation, events: EngineEvent[], done: (s: AerialsSimulation) => boolean) {
  runEventsUntil(s, [START, ...events], 1, [] as AerialsSnapshot[], stepOf(12), done);
}

/** N m s: the angular momentum about the COM 0.5 m past the lip, and its part along the long axis (skis to head) */
function leaving(s: AerialsSimulation): { somersault: number; along: number } {
  const at = (name: string) => s.character.linkByName.get(name)!.body.position;
  const axis = at('head').vsub(at('skiL').vadd(at('skiR')).scale(0.5));
  axis.normalize();
  const L = angularMomentum(s.character, new Vec3());
  return { somersault: L.x, along: L.dot(axis) };
}
const pastTheLip = (s: AerialsSimulation) =>
  s.airborne && s.character.linkByName.get('skiL')!.body.position.z > s.site.lip.z + 0.5;

describe('the twist, started on the kicker or in the air', () => {
  let shared: ReturnType<typeof atTheCrouch> | null = null;
  const crouching = () => (shared ??= atTheCrouch());
  it('a waist twisted on the kicker leaves little twist, and with the arms up it moves the somersault', () => {
    // measured 0.5 m past the lip (x 0.5, 0.6, 0.65: 0, 12 and 18 deg of waist twist): the arms-down
    // twisting take-off leaves with -96.7 to -96.9 N m s of back somersault and 0.0, -1.3 and -1.8
    // along the long axis (-4.3 at 60 deg; a full twist in each of two somersaults asks some 8);
    // the arms-up one with +45.3 (forward) at no twist and -11.8 (back) at 21 deg: a few degrees of
    // waist twist turn the somersault round
    const { s, back } = crouching();
    const takeoff = (crouch: string, action: string, t: number, x: number, y: number) => {
      back();
      run(
        s,
        [
          { t: CROUCH_AT, action: crouch, x: 0, y: 0 },
          { t, action, x, y },
        ],
        pastTheLip,
      );
      return leaving(s);
    };
    for (const x of [0.5, 0.6, 0.65]) {
      const l = takeoff('crouch-arms-down', 'takeoff-twist-backward', 6.4467, x, 0);
      expect(l.somersault).toBeCloseTo(-96.8, 0);
      expect(Math.abs(l.along)).toBeLessThan(2.5);
    }
    const forward = [0.5, 0.85].map((x) =>
      takeoff('crouch-arms-up', 'takeoff-twist-forward', 6.471, x, 0.8373),
    );
    expect(forward[0].somersault).toBeGreaterThan(30);
    expect(forward[1].somersault).toBeLessThan(-5);
  });

  it('the tilt in the air twists as far as the arms ask, the somersault unchanged', () => {
    // the gallery's bFF to its touchdown, its tilt's arms at 0.9, 0.9865 (the file's) and 1 (72,
    // 87.6 and 90 deg): measured twist -704, -787 and -795 deg, somersault -608.7, -607.6, -607.4
    const { s, back } = crouching();
    const bff: EngineEvent[] = [
      { t: CROUCH_AT, action: 'crouch-arms-down', x: 0, y: 0 },
      { t: 6.4467, action: 'takeoff-backward', x: 0.5345, y: 0 },
      { t: 7.1306, action: 'layout', x: 0.4422, y: 0.2173 },
      { t: 7.2237, action: 'tilt', x: 0.9865, y: 0.341 },
      { t: 7.9366, action: 'twist', x: 0, y: 0.0499 },
      { t: 9.6699, action: 'twist', x: 0.5206, y: 0.909 },
    ];
    const flights = [0.9, 0.9865, 1].map((x) => {
      back();
      run(
        s,
        bff.map((e) => (e.action === 'tilt' ? { ...e, x } : e)),
        (sim) => sim.moments.touchdown !== null,
      );
      return AERIALS_ENGINE.report(s.recording, environment, 0, 0).read!;
    });
    const twists = flights.map((f) => f.twistDegrees);
    expect(twists[0]).toBeGreaterThan(twists[1]);
    expect(twists[1]).toBeGreaterThan(twists[2]);
    expect(twists[1]).toBeLessThan(-720);
    for (const f of flights) expect(f.somersaultDegrees).toBeCloseTo(flights[1].somersaultDegrees, -1.5);
  });
});
