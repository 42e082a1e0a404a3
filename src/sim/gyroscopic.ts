/**
 * The gyroscopic term cannon-es leaves out (physics notes 3), as a rotation step that keeps each
 * body's angular momentum and, torque-free, its kinetic energy exactly.
 *
 * cannon turns a body by q += h/2 (w q), normalised: that is exactly the Cayley map, R1 = R0 cay(h b)
 * in body coordinates (b = R0^T w), a turn about b by 2 atan(h |b| / 2). Torque-free, the implicit
 * midpoint rule for Euler's equations, I b1 - I b0 = h (I bm) x bm with bm = (b0 + b1) / 2, is that
 * turn: I b1 = cay(-h bm) I b0. The implicit midpoint rule keeps every quadratic invariant, so
 * |L| and the energy are kept to rounding, and if the body turns with bm (not with b1) its world
 * momentum R1 I b1 = R0 I b0 is kept too. One implicit equation in b1, solved by quasi-Newton steps
 * (Jacobian I - h/2 skew(M), its first order).
 *
 * Split around the solver so the rows are built for the velocity the body turns with:
 *  - before the solve (`predictSpin`): b1 from b0 as above; the body is given bm for the solve;
 *  - after the solve, before cannon integrates (`conserveSpin`): the solver added an impulse
 *    I (bf - bm), the integration adds h tau (folded in here, the torque then cleared); so the
 *    step starts from s = b0 + (bf - bm) + h I^-1 tau, ends at b with I b = cay(-h (s + b)/2) I s,
 *    and the body turns with (s + b) / 2;
 *  - after cannon has turned the body (`endSpin`): its velocity is set to b, in its new frame.
 * The earlier step (Bullet's backward Euler and an energy rescale, before the solve only) turned
 * the body with the solved velocity rather than its own: O(h) per step of h times the joints'
 * impulses, 1e-2 of 20.7 kg m^2/s in 201B's flight.
 * Only + - * / are used (detmath's rule for bit-identical replay).
 */
import type { Body } from 'cannon-es';
import { Quaternion, Vec3 } from 'cannon-es';

const wb = new Vec3();
const tb = new Vec3();
const qInv = new Quaternion();
/** quasi-Newton steps; measured: the residual is at rounding (1e-16 relative) after 3 */
const ITERATIONS = 3;

/** What predictSpin leaves for conserveSpin and conserveSpin for endSpin, body coordinates. */
export class SpinState {
  /** per body: b0 (or, after conserveSpin, the end velocity b), then bm */
  readonly v: Float64Array;
  constructor(bodies: number) {
    this.v = new Float64Array(6 * bodies);
  }
}

const b = new Float64Array(3);
/**
 * solveSpin's arguments: I x y z, s x y z, h. Numbers passed to a function V8 does not inline are
 * boxed, each a heap allocation (7 per call, 26 calls a step for 13 bodies); a typed array holds
 * them unboxed.
 */
const spin = new Float64Array(7);

/**
 * Solves I b = cay(-h (s + b) / 2) M for b (body coordinates), M = I s, starting from s, with I, s
 * and h from `spin`; leaves b in `b`. cay(-a) v = v + k (-a x v + a x (a x v)), k = 2 / (1 + |a|^2),
 * a = h (s + b) / 4.
 */
function solveSpin(): void {
  const Ix = spin[0],
    Iy = spin[1],
    Iz = spin[2],
    sx = spin[3],
    sy = spin[4],
    sz = spin[5],
    h = spin[6];
  const Mx = Ix * sx,
    My = Iy * sy,
    Mz = Iz * sz;
  const g = 0.5 * h;
  // J = I - h/2 skew(M); skew(M) = [[0,-Mz,My],[Mz,0,-Mx],[-My,Mx,0]]
  const j00 = Ix,
    j01 = g * Mz,
    j02 = -g * My;
  const j10 = -g * Mz,
    j11 = Iy,
    j12 = g * Mx;
  const j20 = g * My,
    j21 = -g * Mx,
    j22 = Iz;
  const c00 = j11 * j22 - j12 * j21;
  const c01 = j12 * j20 - j10 * j22;
  const c02 = j10 * j21 - j11 * j20;
  const inv = 1 / (j00 * c00 + j01 * c01 + j02 * c02);
  const i00 = c00 * inv,
    i01 = (j02 * j21 - j01 * j22) * inv,
    i02 = (j01 * j12 - j02 * j11) * inv;
  const i10 = c01 * inv,
    i11 = (j00 * j22 - j02 * j20) * inv,
    i12 = (j02 * j10 - j00 * j12) * inv;
  const i20 = c02 * inv,
    i21 = (j01 * j20 - j00 * j21) * inv,
    i22 = (j00 * j11 - j01 * j10) * inv;
  const q = 0.25 * h;
  let bx = sx,
    by = sy,
    bz = sz;
  for (let n = 0; n < ITERATIONS; n++) {
    const ax = q * (sx + bx),
      ay = q * (sy + by),
      az = q * (sz + bz);
    const k = 2 / (1 + ax * ax + ay * ay + az * az);
    // a x M, a x (a x M)
    const cx = ay * Mz - az * My,
      cy = az * Mx - ax * Mz,
      cz = ax * My - ay * Mx;
    const ddx = ay * cz - az * cy,
      ddy = az * cx - ax * cz,
      ddz = ax * cy - ay * cx;
    // F = I b - cay(-a) M
    const Fx = Ix * bx - (Mx + k * (ddx - cx)),
      Fy = Iy * by - (My + k * (ddy - cy)),
      Fz = Iz * bz - (Mz + k * (ddz - cz));
    bx -= i00 * Fx + i01 * Fy + i02 * Fz;
    by -= i10 * Fx + i11 * Fy + i12 * Fz;
    bz -= i20 * Fx + i21 * Fy + i22 * Fz;
  }
  b[0] = bx;
  b[1] = by;
  b[2] = bz;
}

/** solveSpin's arguments into `spin` (small enough to be inlined: its numbers stay unboxed). */
function setSpin(I: Vec3, sx: number, sy: number, sz: number, h: number): void {
  spin[0] = I.x;
  spin[1] = I.y;
  spin[2] = I.z;
  spin[3] = sx;
  spin[4] = sy;
  spin[5] = sz;
  spin[6] = h;
}

/** Before the solve: the body is given the torque-free step's midpoint velocity (file comment). */
export function predictSpin(body: Body, h: number, state: SpinState, index: number): void {
  const I = body.inertia;
  body.quaternion.conjugate(qInv).vmult(body.angularVelocity, wb);
  setSpin(I, wb.x, wb.y, wb.z, h);
  solveSpin();
  const v = state.v;
  const o = 6 * index;
  v[o] = wb.x;
  v[o + 1] = wb.y;
  v[o + 2] = wb.z;
  wb.set(0.5 * (wb.x + b[0]), 0.5 * (wb.y + b[1]), 0.5 * (wb.z + b[2]));
  v[o + 3] = wb.x;
  v[o + 4] = wb.y;
  v[o + 5] = wb.z;
  body.quaternion.vmult(wb, body.angularVelocity);
}

/** After the solve, before cannon turns the body: the velocity it turns with, keeping its momentum. */
export function conserveSpin(body: Body, h: number, state: SpinState, index: number): void {
  const I = body.inertia;
  const q = body.quaternion;
  q.conjugate(qInv);
  const t = body.torque;
  // the torque's impulse h tau, in body coordinates, folded into the start (cannon would add it)
  qInv.vmult(t, tb);
  t.set(0, 0, 0);
  qInv.vmult(body.angularVelocity, wb);
  const v = state.v;
  const o = 6 * index;
  const sx = v[o] + wb.x - v[o + 3] + (h * tb.x) / I.x,
    sy = v[o + 1] + wb.y - v[o + 4] + (h * tb.y) / I.y,
    sz = v[o + 2] + wb.z - v[o + 5] + (h * tb.z) / I.z;
  setSpin(I, sx, sy, sz, h);
  solveSpin();
  v[o] = b[0];
  v[o + 1] = b[1];
  v[o + 2] = b[2];
  wb.set(0.5 * (sx + b[0]), 0.5 * (sy + b[1]), 0.5 * (sz + b[2]));
  q.vmult(wb, body.angularVelocity);
}

/** After cannon has turned the body: its velocity at the step's end, in its new frame. */
export function endSpin(body: Body, state: SpinState, index: number): void {
  const v = state.v;
  const o = 6 * index;
  wb.set(v[o], v[o + 1], v[o + 2]);
  body.quaternion.vmult(wb, body.angularVelocity);
}
