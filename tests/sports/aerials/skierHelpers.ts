/**
 * Helpers for the tests of the whole skier on the site (src/sports/aerials/simulation.ts): run a
 * simulation to a condition, and read what the tests judge (centre of mass, the trunk's angle from
 * the snow's normal, the heading of the skis).
 */
import { Vec3 } from 'cannon-es';
import { centerOfMass } from '../../../src/sim/character/measure';
import { tableOrientation } from '../../../src/sim/character/build';
import { Quaternion } from 'cannon-es';
import type { AerialsSimulation } from '../../../src/sports/aerials/simulation';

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

/** s: the single's start reaches the table's middle at about 5.6 s and the lip at about 6.2 s */
/** the straight jump of straightJump.test.ts: start (single), crouch, takeoff forward at 50 %, landing */
export const STRAIGHT_JUMP = [
  { t: 0, action: 'start-small', x: 0, y: 0.3 },
  { t: 5.2, action: 'crouch-arms-up', x: 0, y: 0 },
  { t: 5.6, action: 'takeoff-forward', x: 0.5, y: 0.5 },
  { t: 6.7, action: 'landing', x: 0.4, y: 0.4 },
];
