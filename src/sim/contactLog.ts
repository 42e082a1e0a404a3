/**
 * Where the contact forces on a character come from, frame by frame: after every step the normal
 * and friction impulses (N s) that the environment applied, summed by group of links (e.g. the feet)
 * and by surface (e.g. the top of a support, its edge), with their angular impulse about the
 * whole body's centre of mass (N m s). This is what a force plate and a motion-capture system
 * measure together, and it lets the analysis say whether a takeoff came from the feet or from a
 * shin pushing on an edge, which the body states alone cannot tell.
 *
 * A sensor only: it reads the solved multipliers after the step and changes nothing, so a
 * simulation's trajectory is the same with or without it.
 *
 * Layout: frame k (the steps between recorded frames k-1 and k; frame 0 holds nothing) has
 * CONTACT_FRAME_HEADER numbers, then for each group g and surface s (g * surfaces + s) six numbers:
 * linear impulse x y z (N s), then angular impulse about the centre of mass x y z (N m s).
 * The header: the number of steps of the frame in which any link of the character touched the
 * environment.
 */
import { FrictionEquation, type Body, type ContactEquation, type Equation } from 'cannon-es';
import type { PhysicsWorld, StepHook } from './world';

export const CONTACT_FRAME_HEADER = 1;
export const CONTACT_SLOT = 6;

/** The sensor's output: one block of numbers per recorded frame (layout above). */
export interface ContactFrames {
  /** names of the link groups, in slot order */
  readonly groups: readonly string[];
  /** names of the surfaces, in slot order */
  readonly surfaces: readonly string[];
  /** numbers per frame */
  readonly stride: number;
  data: Float64Array;
  frameCount: number;
}

/** Which surface a contact is on, from its point on the character (m) and its normal into the character. */
export type SurfaceOf = (px: number, py: number, pz: number, nx: number, ny: number, nz: number) => number;

/** Tangential rows acting at one point on one body (a Coulomb friction constraint). */
export interface FrictionRows {
  readonly body: Body;
  /**
   * FrictionEquations, each pushing the body (their bj) along its `t` at bj.position + rj; any
   * other row is a torque on the body (a torsional friction row, its Jacobian's rotational part on
   * bj the axis), logged as angular impulse alone, at the body's centre
   */
  readonly equations: readonly Equation[];
}

export interface ContactLogOptions {
  readonly groups: readonly { readonly name: string; readonly bodies: readonly Body[] }[];
  readonly surfaces: readonly string[];
  readonly surfaceOf: SurfaceOf;
  /** every body of the character, with its mass (kg): for the centre of mass */
  readonly bodies: readonly Body[];
  readonly friction: readonly FrictionRows[];
  /** steps per recorded frame */
  readonly frameSteps: number;
}

export class ContactLog implements StepHook {
  readonly frames: ContactFrames;
  private readonly groupOf = new Map<Body, number>();
  private readonly totalMass: number;
  /** where the frame of the current step starts in frames.data */
  private offset = 0;
  private readonly com = [0, 0, 0];

  constructor(
    private readonly physics: PhysicsWorld,
    private readonly options: ContactLogOptions,
  ) {
    options.groups.forEach((g, i) => g.bodies.forEach((b) => this.groupOf.set(b, i)));
    this.totalMass = options.bodies.reduce((s, b) => s + b.mass, 0);
    const stride = CONTACT_FRAME_HEADER + options.groups.length * options.surfaces.length * CONTACT_SLOT;
    this.frames = {
      groups: options.groups.map((g) => g.name),
      surfaces: options.surfaces,
      stride,
      data: new Float64Array(stride * 1024),
      frameCount: 1,
    };
  }

  afterStep(): void {
    this.openFrame(this.physics.stepCount);
    const contacts = this.physics.world.contacts;
    // in the air there is nothing to log (and the friction rows, which need contacts, are off)
    if (contacts.length === 0) return;
    const h = this.physics.h;
    this.computeCom();
    let touched = false;
    for (let i = 0; i < contacts.length; i++) {
      const c: ContactEquation = contacts[i];
      const onJ = this.groupOf.has(c.bj);
      const body = onJ ? c.bj : c.bi;
      const group = this.groupOf.get(body);
      if (group === undefined) continue;
      touched = true;
      // ni points out of bi; the character's body is pushed along +ni if it is bj, -ni if bi
      const sign = onJ ? 1 : -1;
      const r = onJ ? c.rj : c.ri;
      const px = body.position.x + r.x;
      const py = body.position.y + r.y;
      const pz = body.position.z + r.z;
      const nx = sign * c.ni.x;
      const ny = sign * c.ni.y;
      const nz = sign * c.ni.z;
      const surface = this.options.surfaceOf(px, py, pz, nx, ny, nz);
      const m = c.multiplier;
      this.add(group, surface, px, py, pz, nx * m, ny * m, nz * m, h);
    }
    for (const rows of this.options.friction) {
      const group = this.groupOf.get(rows.body);
      if (group === undefined) continue;
      for (const row of rows.equations) {
        if (!row.enabled || row.multiplier === 0) continue;
        if (!(row instanceof FrictionEquation)) {
          const a = row.jacobianElementB.rotational;
          const p = row.bj.position;
          const m = row.multiplier * h;
          const o = this.slotOf(group, this.options.surfaceOf(p.x, p.y, p.z, 0, 1, 0));
          this.frames.data[o + 3] += a.x * m;
          this.frames.data[o + 4] += a.y * m;
          this.frames.data[o + 5] += a.z * m;
          continue;
        }
        const eq = row;
        const t = eq.t;
        const p = eq.bj.position;
        const px = p.x + eq.rj.x;
        const py = p.y + eq.rj.y;
        const pz = p.z + eq.rj.z;
        // friction rubs along the surface the body rests on; at the rows' mean point an upward
        // normal names it (a top), the point itself tells an edge or a face
        const surface = this.options.surfaceOf(px, py, pz, 0, 1, 0);
        const m = eq.multiplier;
        this.add(group, surface, px, py, pz, t.x * m, t.y * m, t.z * m, h);
      }
    }
    if (touched) this.frames.data[this.offset]++;
  }

  /** The sums of the frame in progress: a snapshot of the simulation keeps them. */
  snapshot(step: number): Float64Array {
    const k = this.frameOf(step);
    return this.frames.data.slice(k * this.frames.stride, (k + 1) * this.frames.stride);
  }

  /** Back to a snapshot taken at `step` with the frame in progress as `partial`. */
  restore(step: number, partial: Float64Array): void {
    const k = this.frameOf(step);
    this.frames.data.set(partial, k * this.frames.stride);
    this.frames.frameCount = k + 1;
    this.offset = k * this.frames.stride;
  }

  /** The frame a step's contacts are summed in: steps (k-1) * n + 1 ... k * n go to frame k. */
  private frameOf(step: number): number {
    return Math.ceil(step / this.options.frameSteps);
  }

  private openFrame(step: number): void {
    const fr = this.frames;
    const k = this.frameOf(step);
    this.offset = k * fr.stride;
    if (k + 1 > fr.frameCount) {
      const needed = (k + 1) * fr.stride;
      if (needed > fr.data.length) {
        const grown = new Float64Array(Math.max(needed, fr.data.length * 2));
        grown.set(fr.data);
        fr.data = grown;
      }
      fr.data.fill(0, this.offset, needed);
      fr.frameCount = k + 1;
    }
  }

  private computeCom(): void {
    const c = this.com;
    c[0] = c[1] = c[2] = 0;
    for (const b of this.options.bodies) {
      c[0] += b.mass * b.position.x;
      c[1] += b.mass * b.position.y;
      c[2] += b.mass * b.position.z;
    }
    c[0] /= this.totalMass;
    c[1] /= this.totalMass;
    c[2] /= this.totalMass;
  }

  /** Where a group's and surface's six numbers start in the frame in progress. */
  private slotOf(group: number, surface: number): number {
    return (
      this.offset + CONTACT_FRAME_HEADER + (group * this.frames.surfaces.length + surface) * CONTACT_SLOT
    );
  }

  private add(
    group: number,
    surface: number,
    px: number,
    py: number,
    pz: number,
    fx: number,
    fy: number,
    fz: number,
    h: number,
  ): void {
    const d = this.frames.data;
    const o = this.slotOf(group, surface);
    const jx = fx * h;
    const jy = fy * h;
    const jz = fz * h;
    const rx = px - this.com[0];
    const ry = py - this.com[1];
    const rz = pz - this.com[2];
    d[o] += jx;
    d[o + 1] += jy;
    d[o + 2] += jz;
    d[o + 3] += ry * jz - rz * jy;
    d[o + 4] += rz * jx - rx * jz;
    d[o + 5] += rx * jy - ry * jx;
  }
}
