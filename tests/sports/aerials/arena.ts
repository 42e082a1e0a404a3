/**
 * A minimal test arena for the skier: a flat or uniformly inclined snow plane (a static box), the
 * skier standing on it in a pose under its balance, the skis on the project's Coulomb friction with
 * the thesis's snow coefficients, and, on an incline, a start bar across the skis just ahead of the
 * boots that holds the skier (the real site is built elsewhere).
 */
import { Body, Box, Quaternion, Vec3 } from 'cannon-es';
import {
  buildCharacter,
  GROUP_CHARACTER,
  GROUP_ENVIRONMENT,
  tableOrientation,
  type Character,
} from '../../../src/sim/character/build';
import { centerOfMass, maxJointSeparation } from '../../../src/sim/character/measure';
import { BalanceController } from '../../../src/sim/control/balance';
import { PoseController } from '../../../src/sim/control/pose';
import { CoulombFriction } from '../../../src/sim/friction';
import { PhysicsWorld } from '../../../src/sim/world';
import { SKIER, BOOT_CENTER, BOOT_HALF, SKI_BASE } from '../../../src/sports/aerials/skier';
import { SKIER_BALANCE } from '../../../src/sports/aerials/landmarks';
import { skierPose, type SkierPose } from '../../../src/sports/aerials/pose';
import { placeSkier } from '../../../src/sports/aerials/placement';

/** thesis 5.4: snow friction along the ski and across it */
export const SNOW_FORWARD = 0.001;
export const SNOW_SIDE = 0.1;
/** m: half extents of the snow box (10 m wide, 1 m deep, 40 m long) */
const SNOW_HALF = new Vec3(5, 0.5, 20);
/** m: the start bar's half extents (across, up, along) and its gap ahead of the boots' toes */
const BAR_HALF = new Vec3(0.3, 0.03, 0.02);
const BAR_GAP = 0.001;

export interface SkierArena {
  physics: PhysicsWorld;
  character: Character;
  pose: PoseController;
  balance: BalanceController;
  friction: CoulombFriction[];
  /** the plane's orientation: its y the snow's normal, its z down the fall line */
  surface: Quaternion;
}

/** The skier in `pose` on snow inclined `slopeDeg` down towards +z, held by a start bar if `held`. */
export function skierArena(pose: SkierPose, slopeDeg: number, held: boolean): SkierArena {
  const physics = new PhysicsWorld();
  const character = buildCharacter(SKIER, physics.h);
  const surface = new Quaternion().setFromAxisAngle(new Vec3(1, 0, 0), (slopeDeg * Math.PI) / 180);
  const snow = staticBox(SNOW_HALF, surface, new Vec3(0, -SNOW_HALF.y, 0));
  physics.addBody(snow);
  if (held) {
    // the bar's face just ahead of the boots' toes, above the ski (the ski's box does not collide)
    const along = BOOT_HALF[2] + BAR_GAP + BAR_HALF.z;
    const up = BOOT_CENTER[1] - SKI_BASE;
    physics.addBody(staticBox(BAR_HALF, surface, new Vec3(0, up, along)));
  }
  for (const l of character.links) physics.addBody(l.body);
  for (const j of character.joints) physics.world.addConstraint(j);
  // the rows take every contact of the ski's body, the boot's on the bar too (their mean normal
  // tilts a little toward the slope's fall line, and N includes the bar's push): enough for a
  // skier held still, where the friction has little to do
  const friction = ['skiL', 'skiR'].map((name) => {
    const link = character.linkByName.get(name)!;
    // the ski's forward axis is its table z, seen from its rotated principal frame
    const forward = new Vec3(0, 0, 1);
    link.frame?.conjugate().vmult(forward, forward);
    const f = new CoulombFriction(physics, link.body, snow, SNOW_FORWARD, SNOW_SIDE, forward);
    physics.world.addConstraint(f);
    return f;
  });
  const control = new PoseController(character, physics.h);
  const balance = new BalanceController(character, control, SKIER_BALANCE);
  physics.addHook(balance);
  physics.addHook(control);
  for (const f of friction) physics.addHook(f);
  const angles = skierPose(pose);
  placeSkier(character, angles, surface, new Vec3(0, 0, 0));
  control.jumpTo(angles, 0);
  control.setPhase('stance');
  balance.settings = { lean: 0, lateral: 'hip' };
  return { physics, character, pose: control, balance, friction, surface };
}

function staticBox(half: Vec3, orientation: Quaternion, centreInPlane: Vec3): Body {
  const body = new Body({ mass: 0, type: Body.STATIC });
  body.addShape(new Box(half));
  body.quaternion.copy(orientation);
  body.position.copy(orientation.vmult(centreInPlane));
  body.collisionFilterGroup = GROUP_ENVIRONMENT;
  body.collisionFilterMask = GROUP_CHARACTER;
  return body;
}

export interface Watch {
  /** m: the COM's largest distance from where it started */
  comDrift: number;
  /** m: the same, in the last `settled` seconds, from where it was at their start */
  settledDrift: number;
  /** m: the joints' largest separation */
  separation: number;
  /** rad: the trunk's largest tilt from the snow's normal (pelvis to head), sideways */
  worstRoll: number;
  /** rad: the trunk's smallest and largest angle forward of the snow's normal (pelvis to head) */
  trunkPitch: [number, number];
  /** every body's position and velocity finite at every step */
  finite: boolean;
  /** N: the skis' least total normal force after the first 0.1 s */
  leastSupport: number;
}

/** Runs `seconds`, watching what the tests judge; the last `settled` seconds' drift is kept apart. */
export function watch(arena: SkierArena, seconds: number, settled: number): Watch {
  const { physics, character, surface } = arena;
  const steps = Math.round(seconds / physics.h);
  const settleFrom = steps - Math.round(settled / physics.h);
  const start = centerOfMass(character, new Vec3());
  const settledStart = new Vec3();
  const com = new Vec3();
  const normal = surface.vmult(new Vec3(0, 1, 0));
  const forward = surface.vmult(new Vec3(0, 0, 1));
  const left = surface.vmult(new Vec3(1, 0, 0));
  const head = character.linkByName.get('head')!.body;
  const pelvis = character.linkByName.get('pelvis')!.body;
  const out: Watch = {
    comDrift: 0,
    settledDrift: 0,
    separation: 0,
    worstRoll: 0,
    trunkPitch: [Infinity, -Infinity],
    finite: true,
    leastSupport: Infinity,
  };
  const trunk = new Vec3();
  for (let i = 0; i < steps; i++) {
    physics.step();
    centerOfMass(character, com);
    if (i === settleFrom) settledStart.copy(com);
    if (i >= settleFrom) out.settledDrift = Math.max(out.settledDrift, com.distanceTo(settledStart));
    out.comDrift = Math.max(out.comDrift, com.distanceTo(start));
    out.separation = Math.max(out.separation, maxJointSeparation(character));
    head.position.vsub(pelvis.position, trunk);
    const up = trunk.dot(normal);
    out.worstRoll = Math.max(out.worstRoll, Math.abs(Math.atan2(trunk.dot(left), up)));
    const pitch = Math.atan2(trunk.dot(forward), up);
    out.trunkPitch = [Math.min(out.trunkPitch[0], pitch), Math.max(out.trunkPitch[1], pitch)];
    for (const l of character.links) {
      const b = l.body;
      out.finite &&= Number.isFinite(b.position.x + b.position.y + b.position.z);
      out.finite &&= Number.isFinite(b.velocity.x + b.velocity.y + b.velocity.z);
    }
    if (physics.time > 0.1)
      out.leastSupport = Math.min(
        out.leastSupport,
        arena.friction.reduce((s, f) => s + f.normalForce, 0),
      );
  }
  return out;
}

/** The skis' forward axis, for a test that looks at their pitch on the snow. */
export const skiForward = (character: Character, name: string): Vec3 =>
  tableOrientation(character.linkByName.get(name)!, new Quaternion()).vmult(new Vec3(0, 0, 1));
