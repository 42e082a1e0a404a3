/**
 * Helpers for the tests of the whole skier on the site (src/sports/aerials/simulation.ts): run a
 * simulation to a condition, and read what the tests judge (centre of mass, the trunk's angle from
 * the snow's normal, the heading of the skis).
 */
import { Vec3 } from 'cannon-es';
import { centerOfMass } from '../../../src/sim/character/measure';
import { tableOrientation } from '../../../src/sim/character/build';
import { Quaternion } from 'cannon-es';
import { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { analyzeJump } from '../../../src/sports/aerials/analysis';
import { START_POSITIONS } from '../../../src/sports/aerials/site';
import type { KickerSize } from '../../../src/sports/aerials/data/site';
import { GRAVITY } from '../../../src/sim/world';

/** deg: the trunk's (pelvis to head) angle from the snow's normal under the skis, forward, and its tilt out of the site's side plane */
export function trunkAngles(s: AerialsSimulation): { pitch: number; roll: number } {
  const head = s.character.linkByName.get('head')!.body.position;
  const pelvis = s.character.linkByName.get('pelvis')!.body.position;
  const z = s.character.linkByName.get('skiL')!.body.position.z;
  const n = s.site.normalAt(z);
  const t = head.vsub(pelvis);
  const up = t.y * n.y + t.z * n.z;
  const along = t.z * n.y - t.y * n.z;
  return {
    pitch: (Math.atan2(along, up) * 180) / Math.PI,
    roll: (Math.asin(t.x / t.length()) * 180) / Math.PI,
  };
}

/** deg: the left ski's heading about the vertical (0 straight down the site, +z) */
export function skiYaw(s: AerialsSimulation): number {
  const ski = s.character.linkByName.get('skiL')!;
  const f = tableOrientation(ski, new Quaternion()).vmult(new Vec3(0, 0, 1));
  return (Math.atan2(f.x, f.z) * 180) / Math.PI;
}

export function com(s: AerialsSimulation): { p: Vec3; v: Vec3 } {
  const p = new Vec3();
  const v = new Vec3();
  centerOfMass(s.character, p, v);
  return { p, v };
}

/** Steps until `done` or `maxSteps`; returns the steps taken. */
export function runUntil(
  s: AerialsSimulation,
  done: (s: AerialsSimulation) => boolean,
  maxSteps: number,
): number {
  let i = 0;
  for (; i < maxSteps && !done(s); i++) s.step();
  return i;
}

/**
 * The straight jump of straightJump.test.ts, found by a search over the actions' times and
 * parameters (the search npm run author-jump does): start (single), crouch, takeoff forward before the kicker
 * (the trunk 4 deg forward, 96 % of the legs' strength), layout just after the lip, landing.
 */
export const STRAIGHT_JUMP = [
  { t: 0, action: 'start-small', x: 0, y: 0.3 },
  { t: 5.2, action: 'crouch-arms-up', x: 0, y: 0 },
  { t: 5.5154, action: 'takeoff-forward', x: 0.5671, y: 0.9637 },
  { t: 6.7296, action: 'layout', x: 0.2189, y: 0.6132 },
  { t: 7.8463, action: 'landing', x: 0.5486, y: 0.5933 },
];

/** x of the start action for a distance down the in-run (site.ts startDistance inverted) */
export const startX = (distanceDownM: number) => 1 - distanceDownM / START_POSITIONS[0].distanceDownM;

/**
 * The skier from a start, in its in-run crouch, to just after its skis leave the kicker: its
 * take-off speed (km/h) and the skis' normal load in body weights (8 ms means) before the kicker
 * (after the gate opened) and on it.
 */
export function rideToTakeoff(
  kicker: KickerSize,
  distanceDownM: number,
): { kmh: number | null; peakBefore: number; peakOnKicker: number } {
  const s = new AerialsSimulation(kicker, {
    t: 0,
    action: kicker === 'small' ? 'start-small' : 'start-big',
    x: startX(distanceDownM),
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
  return { kmh: analyzeJump(s.recording, kicker, s.site).takeoffSpeedKmh, peakBefore, peakOnKicker };
}
