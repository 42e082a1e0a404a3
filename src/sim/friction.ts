/**
 * Coulomb friction for one body on the static environment. cannon's built-in friction bounds an
 * impulse by mu g m per contact whatever the normal force, 1000x too strong at 1 ms (physics notes
 * 7). Here two tangential rows act at the mean point of the body's contacts, each bounded by
 * mu N h with N the normal force of the previous step: forward (the body's own forward axis on the
 * contact plane) and sideways, each with its own coefficient. On a surface whose material changes
 * from place to place (a terrain chain, contact.ts) `coefficientsOf` gives each contact's pair of
 * coefficients, and the rows take their mean over the body's contacts.
 */
import { Body, Constraint, FrictionEquation, Vec3, type ContactEquation } from 'cannon-es';
import type { PhysicsWorld, StepHook } from './world';

/** A contact's friction coefficients along the body's forward axis and across it, written into `out`. */
export type CoefficientsOf = (contact: ContactEquation, out: { forward: number; side: number }) => void;

export class CoulombFriction extends Constraint implements StepHook {
  /** N: the normal force the body's contacts carried in the last step */
  normalForce = 0;
  /** whether the body touched anything in the last step */
  touching = false;
  private readonly forward: FrictionEquation;
  private readonly side: FrictionEquation;
  private readonly point = new Vec3();
  private readonly normal = new Vec3();
  private readonly axis = new Vec3();
  private readonly pair = { forward: 0, side: 0 };

  constructor(
    private readonly physics: PhysicsWorld,
    readonly body: Body,
    ground: Body,
    /** friction coefficients along the body's forward axis and across it */
    readonly muForward: number,
    readonly muSide: number,
    /** the body's forward axis in its own frame */
    private readonly localForward: Vec3 = new Vec3(0, 0, 1),
    /** per-contact coefficients (they replace muForward and muSide); null: those two everywhere */
    private readonly coefficientsOf: CoefficientsOf | null = null,
  ) {
    super(ground, body, { collideConnected: true, wakeUpBodies: false });
    this.forward = new FrictionEquation(ground, body, 0);
    this.side = new FrictionEquation(ground, body, 0);
    for (const eq of [this.forward, this.side]) eq.setSpookParams(1e7, 3, physics.h);
    this.equations.push(this.forward, this.side);
  }

  override update(): void {
    const contacts = this.physics.world.contacts;
    const p = this.point.set(0, 0, 0);
    const n = this.normal.set(0, 0, 0);
    let count = 0;
    let muForward = 0;
    let muSide = 0;
    const each = this.coefficientsOf;
    for (const c of contacts) {
      if (each && (c.bj === this.body || c.bi === this.body)) {
        each(c, this.pair);
        muForward += this.pair.forward;
        muSide += this.pair.side;
      }
      if (c.bj === this.body) {
        // ri is from bi's centre to the contact point; ni points out of bi (the ground)
        p.x += c.bi.position.x + c.ri.x;
        p.y += c.bi.position.y + c.ri.y;
        p.z += c.bi.position.z + c.ri.z;
        n.vadd(c.ni, n);
        count++;
      } else if (c.bi === this.body) {
        p.x += c.bi.position.x + c.ri.x;
        p.y += c.bi.position.y + c.ri.y;
        p.z += c.bi.position.z + c.ri.z;
        n.vsub(c.ni, n);
        count++;
      }
    }
    if (each && count > 0) {
      muForward /= count;
      muSide /= count;
    } else {
      muForward = this.muForward;
      muSide = this.muSide;
    }
    // without a coefficient the rows stay out of the solver: the body's contacts are only tracked
    const active = count > 0 && this.normalForce > 0 && (muForward > 0 || muSide > 0);
    this.forward.enabled = this.side.enabled = active;
    if (!active) return;
    p.scale(1 / count, p);
    n.normalize();
    const ground = this.bodyA;
    for (const eq of [this.forward, this.side]) {
      p.vsub(ground.position, eq.ri);
      p.vsub(this.body.position, eq.rj);
    }
    // forward axis projected on the contact plane; side = n x forward
    this.body.quaternion.vmult(this.localForward, this.axis);
    const t = this.forward.t;
    this.axis.addScaledVector(-this.axis.dot(n), n, t);
    if (t.lengthSquared() < 1e-12) n.tangents(t, this.side.t);
    t.normalize();
    n.cross(t, this.side.t);
    const h = this.physics.h;
    this.forward.maxForce = muForward * this.normalForce * h;
    this.forward.minForce = -this.forward.maxForce;
    this.side.maxForce = muSide * this.normalForce * h;
    this.side.minForce = -this.side.maxForce;
  }

  afterStep(): void {
    let sum = 0;
    let touching = false;
    for (const c of this.physics.world.contacts) {
      if (c.bi === this.body || c.bj === this.body) {
        sum += c.multiplier;
        touching = true;
      }
    }
    this.normalForce = Math.max(0, sum);
    this.touching = touching;
  }
}
