/**
 * Frames between frames: the worker streams the diver's state every 8 ms, the display draws at its
 * own rate (60, 120, 144 Hz...). These pure functions blend two frames (positions lerped,
 * orientations slerped along the shorter arc), and FrameBuffer keeps the last seconds of streamed
 * frames in a bounded ring and answers "the pose at time t" for the render loop. Times in seconds,
 * positions in metres; a frame is bodies * FRAME_BODY_STRIDE numbers (px py pz qx qy qz qw).
 */
import { FRAME_BODY_STRIDE } from '../worker/protocol';

/** Below this angle between two orientations slerp falls back to a normalized lerp (rad). */
const SLERP_MIN_ANGLE = 1e-4;

/**
 * Writes into out[outOffset..] the rotation a fraction alpha of the way from quaternion a (at
 * a[ai..ai+3], x y z w) to quaternion b, along the shorter arc (b is negated when the two lie in
 * opposite hemispheres: q and -q are the same rotation). The result is unit length.
 */
export function slerpQuaternion(
  a: ArrayLike<number>,
  ai: number,
  b: ArrayLike<number>,
  bi: number,
  alpha: number,
  out: Float32Array | Float64Array | number[],
  oi: number,
): void {
  const ax = a[ai],
    ay = a[ai + 1],
    az = a[ai + 2],
    aw = a[ai + 3];
  let bx = b[bi],
    by = b[bi + 1],
    bz = b[bi + 2],
    bw = b[bi + 3];
  let dot = ax * bx + ay * by + az * bz + aw * bw;
  if (dot < 0) {
    dot = -dot;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  let wa = 1 - alpha;
  let wb = alpha;
  if (dot < 1) {
    const theta = Math.acos(Math.min(1, dot));
    if (theta > SLERP_MIN_ANGLE) {
      const s = Math.sin(theta);
      wa = Math.sin(wa * theta) / s;
      wb = Math.sin(wb * theta) / s;
    }
  }
  const x = wa * ax + wb * bx;
  const y = wa * ay + wb * by;
  const z = wa * az + wb * bz;
  const w = wa * aw + wb * bw;
  const len = Math.hypot(x, y, z, w);
  const k = len > 0 ? 1 / len : 0;
  out[oi] = x * k;
  out[oi + 1] = y * k;
  out[oi + 2] = z * k;
  out[oi + 3] = w * k;
}

/**
 * Writes into out (from outOffset) the frame a fraction alpha in [0, 1] of the way from frame a (from
 * aOffset) to frame b (from bOffset), for `bodies` bodies. alpha 0 gives a exactly, alpha 1 gives b
 * exactly (up to the quaternion's sign and normalization). out may be a or b.
 */
export function interpolateFrames(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  alpha: number,
  out: Float32Array,
  bodies: number = Math.floor(out.length / FRAME_BODY_STRIDE),
  aOffset = 0,
  bOffset = 0,
  outOffset = 0,
): void {
  const t = Math.min(1, Math.max(0, alpha));
  for (let i = 0; i < bodies; i++) {
    const ai = aOffset + i * FRAME_BODY_STRIDE;
    const bi = bOffset + i * FRAME_BODY_STRIDE;
    const oi = outOffset + i * FRAME_BODY_STRIDE;
    if (t === 0) {
      for (let k = 0; k < FRAME_BODY_STRIDE; k++) out[oi + k] = a[ai + k];
      continue;
    }
    if (t === 1) {
      for (let k = 0; k < FRAME_BODY_STRIDE; k++) out[oi + k] = b[bi + k];
      continue;
    }
    const px = a[ai] + (b[bi] - a[ai]) * t;
    const py = a[ai + 1] + (b[bi + 1] - a[ai + 1]) * t;
    const pz = a[ai + 2] + (b[bi + 2] - a[ai + 2]) * t;
    slerpQuaternion(a, ai + 3, b, bi + 3, t, out, oi + 3);
    out[oi] = px;
    out[oi + 1] = py;
    out[oi + 2] = pz;
  }
}

/** Frames of about this many seconds are kept by default. */
export const DEFAULT_BUFFER_SECONDS = 10;
/** The worker's frame interval (s): 8 steps of 1 ms. */
export const DEFAULT_FRAME_INTERVAL = 0.008;

/**
 * The last frames streamed by the worker, in a ring of fixed capacity (the oldest frames are
 * dropped), each with its time. Chunks arrive in time order; a chunk that starts at or before the
 * latest stored time (a restart, a resimulation from an earlier event) replaces the stored frames
 * from its start on.
 */
export class FrameBuffer {
  /** numbers per frame */
  readonly frameSize: number;
  /** frames the ring holds */
  readonly capacity: number;
  private readonly states: Float32Array;
  private readonly times: Float64Array;
  /** ring index of the oldest frame */
  private head = 0;
  private count = 0;

  constructor(
    readonly bodies: number,
    seconds: number = DEFAULT_BUFFER_SECONDS,
    interval: number = DEFAULT_FRAME_INTERVAL,
  ) {
    if (!(bodies > 0) || !Number.isInteger(bodies)) throw new RangeError(`bodies must be a positive integer`);
    this.frameSize = bodies * FRAME_BODY_STRIDE;
    this.capacity = Math.max(2, Math.ceil(seconds / interval) + 1);
    this.states = new Float32Array(this.capacity * this.frameSize);
    this.times = new Float64Array(this.capacity);
  }

  /** Frames stored now. */
  get size(): number {
    return this.count;
  }

  /** s: time of the oldest stored frame, NaN when empty */
  get earliestTime(): number {
    return this.count === 0 ? NaN : this.times[this.head];
  }

  /** s: time of the newest stored frame, NaN when empty */
  get latestTime(): number {
    return this.count === 0 ? NaN : this.times[this.slot(this.count - 1)];
  }

  clear(): void {
    this.head = 0;
    this.count = 0;
  }

  /**
   * Stores `count` frames taken every `interval` s from `t0` (the worker's 'frames' message);
   * states holds count * frameSize numbers. The chunk is copied: the caller may reuse it.
   */
  push(t0: number, interval: number, count: number, states: ArrayLike<number>): void {
    if (states.length < count * this.frameSize)
      throw new RangeError(
        `chunk of ${count} frames needs ${count * this.frameSize} numbers, got ${states.length}`,
      );
    if (count <= 0) return;
    // a chunk starting at or before the stored frames replaces them from its start on
    const tolerance = Math.abs(interval) * 1e-3 + 1e-9;
    while (this.count > 0 && this.times[this.slot(this.count - 1)] >= t0 - tolerance) this.count--;
    // only the newest `capacity` frames of a very long chunk can be kept
    const first = Math.max(0, count - this.capacity);
    for (let k = first; k < count; k++) {
      let index: number;
      if (this.count < this.capacity) {
        index = this.slot(this.count);
        this.count++;
      } else {
        index = this.head;
        this.head = (this.head + 1) % this.capacity;
      }
      this.times[index] = t0 + k * interval;
      const src = k * this.frameSize;
      const dst = index * this.frameSize;
      for (let i = 0; i < this.frameSize; i++) this.states[dst + i] = states[src + i];
    }
  }

  /**
   * Writes into out (from outOffset) the frame at time t (s), interpolated between the two stored
   * frames around it, or the first/last stored frame when t is outside the stored range. Returns
   * false (out untouched) when nothing is stored.
   */
  sample(t: number, out: Float32Array, outOffset = 0): boolean {
    if (this.count === 0) return false;
    const last = this.count - 1;
    if (!(t > this.times[this.head]) || this.count === 1) {
      this.copyFrame(0, out, outOffset);
      return true;
    }
    if (t >= this.times[this.slot(last)]) {
      this.copyFrame(last, out, outOffset);
      return true;
    }
    // the last stored frame at or before t (logical indices, times increase with them)
    let lo = 0;
    let hi = last;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (this.times[this.slot(mid)] <= t) lo = mid;
      else hi = mid;
    }
    const ta = this.times[this.slot(lo)];
    const tb = this.times[this.slot(hi)];
    const alpha = tb > ta ? (t - ta) / (tb - ta) : 0;
    interpolateFrames(
      this.states,
      this.states,
      alpha,
      out,
      this.bodies,
      this.slot(lo) * this.frameSize,
      this.slot(hi) * this.frameSize,
      outOffset,
    );
    return true;
  }

  /** Time (s) of the i-th stored frame, oldest first. */
  timeAt(i: number): number {
    if (i < 0 || i >= this.count) throw new RangeError(`frame ${i} of ${this.count}`);
    return this.times[this.slot(i)];
  }

  private slot(i: number): number {
    return (this.head + i) % this.capacity;
  }

  private copyFrame(i: number, out: Float32Array, outOffset: number): void {
    const src = this.slot(i) * this.frameSize;
    out.set(this.states.subarray(src, src + this.frameSize), outOffset);
  }
}
