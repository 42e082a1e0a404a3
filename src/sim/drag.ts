/**
 * Air drag on a body of several links: F = -1/2 rho CdA |v| v, quadratic in the speed v of the
 * whole body's centre of mass through still air, with CdA (m^2) the drag area (drag coefficient
 * times frontal area) of the posture the body holds. The force is shared among the links in
 * proportion to their mass, so it acts at the centre of mass: it slows the body without turning
 * it (the torque of a centre of pressure away from the centre of mass is not modelled; wind-tunnel
 * drag areas are measured for the whole body, not per limb). Lift is not modelled either.
 *
 * An explicit force applied before the solve (physics notes 1); its time constant m / (rho CdA v),
 * about 7 s for a 95 kg skier at 20 m/s, is far above the 1 ms step, so explicit is stable.
 */
import type { Body } from 'cannon-es';
import type { StepHook } from './world';

export class AirDrag implements StepHook {
  private readonly totalMass: number;
  /** m/s: the centre of mass's velocity x y z and its length, as last measured */
  private readonly v = new Float64Array(4);

  constructor(
    private readonly bodies: readonly Body[],
    /** kg/m^3 */
    readonly density: number,
    /** m^2: Cd times frontal area; set it when the posture changes */
    public dragArea: number,
  ) {
    this.totalMass = bodies.reduce((s, b) => s + b.mass, 0);
    if (!(this.totalMass > 0)) throw new Error('air drag needs bodies with mass');
  }

  /** N: the drag force's magnitude at the body's current speed */
  get force(): number {
    const speed = this.comVelocity()[3];
    return 0.5 * this.density * this.dragArea * speed * speed;
  }

  beforeStep(): void {
    if (this.dragArea === 0) return;
    const v = this.comVelocity();
    const vx = v[0];
    const vy = v[1];
    const vz = v[2];
    // per unit mass, so every link is slowed alike
    const k = (0.5 * this.density * this.dragArea * v[3]) / this.totalMass;
    const bodies = this.bodies;
    for (let i = 0; i < bodies.length; i++) {
      const b = bodies[i];
      const km = k * b.mass;
      b.force.x -= km * vx;
      b.force.y -= km * vy;
      b.force.z -= km * vz;
    }
  }

  /** m/s: the centre of mass's velocity and its length */
  private comVelocity(): Float64Array {
    let x = 0;
    let y = 0;
    let z = 0;
    const bodies = this.bodies;
    for (let i = 0; i < bodies.length; i++) {
      const b = bodies[i];
      x += b.mass * b.velocity.x;
      y += b.mass * b.velocity.y;
      z += b.mass * b.velocity.z;
    }
    const m = this.totalMass;
    x /= m;
    y /= m;
    z /= m;
    const v = this.v;
    v[0] = x;
    v[1] = y;
    v[2] = z;
    v[3] = Math.sqrt(x * x + y * y + z * z);
    return v;
  }
}
