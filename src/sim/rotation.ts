/**
 * Rotation helpers on cannon-es quaternions: axis rotations, composition in a table's order, and
 * the logarithm (rotation vector). Allocation-free where they run every step.
 */
import { Quaternion, Vec3 } from 'cannon-es';
import { atan2, cos, sin } from './detmath';

export type Axis = 'x' | 'y' | 'z';
export type Vec3Tuple = readonly [number, number, number];

export const AXIS_INDEX: Readonly<Record<Axis, 0 | 1 | 2>> = { x: 0, y: 1, z: 2 };
export const UNIT: Readonly<Record<Axis, Vec3>> = {
  x: new Vec3(1, 0, 0),
  y: new Vec3(0, 1, 0),
  z: new Vec3(0, 0, 1),
};
/** The right-handed successor axes: (u, v, w) with u x v = w. */
export const NEXT: Readonly<Record<Axis, readonly [Axis, Axis]>> = {
  x: ['y', 'z'],
  y: ['z', 'x'],
  z: ['x', 'y'],
};

export function setAxisRotation(q: Quaternion, axis: Axis, angle: number): Quaternion {
  const s = sin(angle / 2);
  q.set(axis === 'x' ? s : 0, axis === 'y' ? s : 0, axis === 'z' ? s : 0, cos(angle / 2));
  return q;
}

const tmpQ = new Quaternion();

/** q = R_axes[0](angles[0]) R_axes[1](angles[1]) ... (intrinsic: each turn about the turned frame). */
export function composeRotation(q: Quaternion, axes: readonly Axis[], angles: ArrayLike<number>): Quaternion {
  q.set(0, 0, 0, 1);
  for (let i = 0; i < axes.length; i++) {
    setAxisRotation(tmpQ, axes[i], angles[i]);
    q.mult(tmpQ, q);
  }
  return q;
}

const IDENTITY = new Quaternion(0, 0, 0, 1);

/**
 * composeRotation for one fixed list of axes, keeping its partial products: when the leading angles
 * are the ones of the last call (Object.is, so -0 and 0 differ), their products are reused. The
 * rest is computed with composeRotation's own operations on the same numbers, so the quaternion is
 * the same bit for bit; a joint whose targets stay put (a held pose) then needs no sin or cos.
 */
export class ComposedRotation {
  private readonly prefix: Quaternion[];
  private readonly angles: Float64Array;
  /** how many leading angles (and products) are known */
  private known = 0;

  constructor(readonly axes: readonly Axis[]) {
    this.prefix = axes.map(() => new Quaternion());
    this.angles = new Float64Array(axes.length);
  }

  /** R_axes[0](angles[0]) R_axes[1](angles[1]) ..., as composeRotation; do not modify the result. */
  of(angles: ArrayLike<number>): Quaternion {
    const n = this.axes.length;
    let i = 0;
    while (i < this.known && Object.is(this.angles[i], angles[i])) i++;
    for (; i < n; i++) {
      // composeRotation: q starts as (0, 0, 0, 1), then q = q * R_i
      setAxisRotation(tmpQ, this.axes[i], angles[i]);
      (i === 0 ? IDENTITY : this.prefix[i - 1]).mult(tmpQ, this.prefix[i]);
      this.angles[i] = angles[i];
    }
    this.known = n;
    return this.prefix[n - 1];
  }
}

/** Rotation vector of q (axis times angle, rad), the shorter way round. */
export function logRotation(q: Quaternion, out: Vec3): Vec3 {
  let { x, y, z, w } = q;
  if (w < 0) {
    x = -x;
    y = -y;
    z = -z;
    w = -w;
  }
  const s = Math.sqrt(x * x + y * y + z * z);
  const k = s < 1e-9 ? 2 : (2 * atan2(s, w)) / s;
  out.set(x * k, y * k, z * k);
  return out;
}

/** conj(a) * b: b expressed relative to a. */
export function relativeRotation(a: Quaternion, b: Quaternion, out: Quaternion): Quaternion {
  // conjugate(a) * b without allocating
  const ax = -a.x,
    ay = -a.y,
    az = -a.z,
    aw = a.w;
  const bx = b.x,
    by = b.y,
    bz = b.z,
    bw = b.w;
  out.x = ax * bw + aw * bx + ay * bz - az * by;
  out.y = ay * bw + aw * by + az * bx - ax * bz;
  out.z = az * bw + aw * bz + ax * by - ay * bx;
  out.w = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

export function component(v: Vec3, axis: Axis): number {
  return axis === 'x' ? v.x : axis === 'y' ? v.y : v.z;
}
