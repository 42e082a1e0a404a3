/** Whole-body quantities of a character: centre of mass, its velocity, angular momentum, energy. */
import { Vec3 } from 'cannon-es';
import type { Character } from './build';

export function centerOfMass(character: Character, pos: Vec3, vel?: Vec3): Vec3 {
  pos.set(0, 0, 0);
  vel?.set(0, 0, 0);
  for (const link of character.links) {
    pos.addScaledVector(link.mass, link.body.position, pos);
    vel?.addScaledVector(link.mass, link.body.velocity, vel);
  }
  pos.scale(1 / character.totalMass, pos);
  vel?.scale(1 / character.totalMass, vel);
  return pos;
}

const c = new Vec3();
const vc = new Vec3();
const r = new Vec3();
const v = new Vec3();
const tmp = new Vec3();
const wl = new Vec3();

/** Total angular momentum about the centre of mass (kg m^2/s): sum m (r - rc) x (v - vc) + R I R^T w. */
export function angularMomentum(character: Character, out: Vec3): Vec3 {
  centerOfMass(character, c, vc);
  out.set(0, 0, 0);
  for (const link of character.links) {
    const b = link.body;
    b.position.vsub(c, r);
    b.velocity.vsub(vc, v);
    r.cross(v, tmp);
    out.addScaledVector(link.mass, tmp, out);
    // spin: R I R^T w, computed in body coordinates
    b.quaternion.conjugate().vmult(b.angularVelocity, wl);
    wl.set(wl.x * b.inertia.x, wl.y * b.inertia.y, wl.z * b.inertia.z);
    b.quaternion.vmult(wl, tmp);
    out.vadd(tmp, out);
  }
  return out;
}

/** Kinetic energy relative to the centre of mass (J): translation about it plus rotation. */
export function kineticEnergyAboutCom(character: Character): number {
  centerOfMass(character, c, vc);
  let e = 0;
  for (const link of character.links) {
    const b = link.body;
    b.velocity.vsub(vc, v);
    e += 0.5 * link.mass * v.lengthSquared();
    b.quaternion.conjugate().vmult(b.angularVelocity, wl);
    e += 0.5 * (b.inertia.x * wl.x * wl.x + b.inertia.y * wl.y * wl.y + b.inertia.z * wl.z * wl.z);
  }
  return e;
}

/** Largest distance between the two bodies' views of a joint's pivot (m). */
export function maxJointSeparation(character: Character): number {
  let worst = 0;
  const a = new Vec3();
  const b = new Vec3();
  for (const j of character.joints) {
    j.parent.pointToWorldFrame(j.pivotA, a);
    j.child.pointToWorldFrame(j.pivotB, b);
    worst = Math.max(worst, a.distanceTo(b));
  }
  return worst;
}
