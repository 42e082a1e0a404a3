/**
 * Test bodies on the aerial site: a box the size of the thesis's ski (table A.3) and a sled of the
 * skier's total mass. The real skier (welded shin-boot-ski links) is built elsewhere; these are the
 * rigid stand-ins the snow and site tests need: they meet the snow through the same contact,
 * friction and drag as the skier will.
 */
import { Body, Quaternion, Vec3 } from 'cannon-es';
import { addTerrain, boxBottom, type TerrainInWorld } from '../../../src/sim/contact';
import type { TerrainChain } from '../../../src/sim/chain';
import { AirDrag } from '../../../src/sim/drag';
import type { CoulombFriction } from '../../../src/sim/friction';
import { PhysicsWorld } from '../../../src/sim/world';
import { skiFriction } from '../../../src/sports/aerials/site';
import { AIR_DENSITY } from '../../../src/sports/aerials/snow';

/** kg: table A.3's ski and boot rows (the boot rides on the ski) */
export const SKI_MASS = 1.8;
export const BOOT_MASS = 2.34;
/** kg m^2: A.3's ski row, principal (x across, y up, z along) */
const SKI_INERTIA = [0.3376, 0.3394, 0.002] as const;

/**
 * m: the ski's full dimensions, from A.3's inertia as a uniform box: X^2 = 6 (Iy + Iz - Ix) / m and
 * so on. 0.1125 wide, 0.0258 thick, 1.500 long.
 */
export const SKI_SIZE = (() => {
  const [ix, iy, iz] = SKI_INERTIA;
  const m = SKI_MASS;
  return [
    Math.sqrt((6 * (iy + iz - ix)) / m),
    Math.sqrt((6 * (ix + iz - iy)) / m),
    Math.sqrt((6 * (ix + iy - iz)) / m),
  ] as const;
})();

/** kg: the thesis skier's total mass, the sum of table A.3 (with A.1 for the links it keeps) */
export const SKIER_MASS = 95.17;

export interface Slider {
  readonly physics: PhysicsWorld;
  readonly body: Body;
  readonly terrain: TerrainInWorld;
  readonly friction: CoulombFriction;
  readonly drag: AirDrag;
  /** N: the normal force of the body's contacts in the last step */
  readonly normalForce: () => number;
}

/**
 * A box of full size (x across, y up, z along: m) and mass (kg) on a terrain chain of snow, its runner points on
 * the bottom, with the site's ski friction and air drag of `dragArea` (m^2).
 */
export function slider(
  chain: TerrainChain,
  size: readonly [number, number, number],
  mass: number,
  dragArea: number,
): Slider {
  const physics = new PhysicsWorld();
  const terrain = addTerrain(physics, chain);
  const body = new Body({ mass, type: Body.DYNAMIC });
  body.linearDamping = 0;
  body.angularDamping = 0;
  const [x, y, z] = size;
  body.inertia.set(
    (mass * (y * y + z * z)) / 12,
    (mass * (x * x + z * z)) / 12,
    (mass * (x * x + y * y)) / 12,
  );
  body.invInertia.set(1 / body.inertia.x, 1 / body.inertia.y, 1 / body.inertia.z);
  body.updateInertiaWorld(true);
  physics.addBody(body);
  terrain.contact.addRunner(body, boxBottom(x / 2, y / 2, z / 2));
  const friction = skiFriction(physics, terrain, body);
  const drag = new AirDrag([body], AIR_DENSITY, dragArea);
  physics.addHook(drag);
  return { physics, body, terrain, friction, drag, normalForce: () => friction.normalForce };
}

/**
 * Sets the box on the surface at profile point (z, y) whose heading is `angleDeg` (+ rising going
 * +z), its bottom resting on it, turned by `yawDeg` about the surface normal, moving at `speed`
 * (m/s) along `alongDeg` from the box's forward axis (0: along it, 90: across it, towards +x).
 */
export function placeOnSurface(
  s: Slider,
  at: { z: number; y: number; angleDeg: number },
  halfHeight: number,
  speed: number,
  yawDeg = 0,
  alongDeg = 0,
): void {
  const th = (at.angleDeg * Math.PI) / 180;
  const pitch = new Quaternion().setFromAxisAngle(new Vec3(1, 0, 0), -th);
  const yaw = new Quaternion().setFromAxisAngle(new Vec3(0, 1, 0), (yawDeg * Math.PI) / 180);
  const q = pitch.mult(yaw);
  const n = new Vec3(0, Math.cos(th), -Math.sin(th));
  const b = s.body;
  b.quaternion.copy(q);
  b.position.set(0, at.y, at.z).addScaledVector(halfHeight + 0.0002, n, b.position);
  const a = (alongDeg * Math.PI) / 180;
  // the direction in the box's frame: forward z turned towards x
  const dir = q.vmult(new Vec3(Math.sin(a), 0, Math.cos(a)));
  b.velocity.copy(dir.scale(speed));
  b.angularVelocity.set(0, 0, 0);
}
