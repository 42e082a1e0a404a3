/**
 * Frame interpolation for the render loop: exact frames at alpha 0 and 1, the slerp of a known
 * rotation, the shorter arc when the two quaternions have opposite signs, and the FrameBuffer's
 * ring (wrap-around, clamping, sampling across chunk boundaries, a restart replacing frames).
 */
import { describe, expect, it } from 'vitest';
import { FrameBuffer, interpolateFrames, slerpQuaternion } from '../../src/view/interpolate';
import { FRAME_BODY_STRIDE } from '../../src/worker/protocol';

const S = FRAME_BODY_STRIDE;

/** unit quaternion (x y z w) of a turn of `angle` rad about a unit axis */
function axisAngle(axis: [number, number, number], angle: number): [number, number, number, number] {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

function randomFrame(bodies: number, seed: number): Float32Array {
  let a = seed;
  const rand = () => {
    a = (a * 16807) % 2147483647;
    return a / 2147483647;
  };
  const f = new Float32Array(bodies * S);
  for (let b = 0; b < bodies; b++) {
    const axis: [number, number, number] = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const n = Math.hypot(...axis);
    const q = axisAngle([axis[0] / n, axis[1] / n, axis[2] / n], 6 * rand());
    f.set([10 * rand() - 5, 12 * rand(), 10 * rand() - 5, ...q], b * S);
  }
  return f;
}

/** one body at position p with orientation q */
const body = (p: [number, number, number], q: readonly number[]) => new Float32Array([...p, ...q]);

function expectQuaternion(actual: ArrayLike<number>, at: number, expected: readonly number[], digits = 6) {
  for (let k = 0; k < 4; k++) expect(actual[at + k]).toBeCloseTo(expected[k], digits);
}

describe('interpolateFrames', () => {
  it('gives the first frame exactly at alpha 0 and the second exactly at alpha 1', () => {
    const a = randomFrame(13, 7);
    const b = randomFrame(13, 11);
    const out = new Float32Array(13 * S);
    interpolateFrames(a, b, 0, out);
    expect(Array.from(out)).toEqual(Array.from(a));
    interpolateFrames(a, b, 1, out);
    expect(Array.from(out)).toEqual(Array.from(b));
  });

  it('lerps positions and slerps a known rotation: 90 deg about y gives 45 deg at the midpoint', () => {
    const a = body([0, 10, 0], [0, 0, 0, 1]);
    const b = body([2, 8, 4], axisAngle([0, 1, 0], Math.PI / 2));
    const out = new Float32Array(S);
    interpolateFrames(a, b, 0.5, out);
    expect(out[0]).toBeCloseTo(1, 6);
    expect(out[1]).toBeCloseTo(9, 6);
    expect(out[2]).toBeCloseTo(2, 6);
    expectQuaternion(out, 3, axisAngle([0, 1, 0], Math.PI / 4));
    // a true slerp: a quarter of the way is a quarter of the angle (nlerp would be off by ~1e-2)
    interpolateFrames(a, b, 0.25, out);
    expectQuaternion(out, 3, axisAngle([0, 1, 0], Math.PI / 8));
    expect(Math.hypot(out[3], out[4], out[5], out[6])).toBeCloseTo(1, 6);
  });

  it('turns the shorter way when the second quaternion has the opposite sign', () => {
    const q = axisAngle([1, 0, 0], Math.PI / 3);
    const a = body([0, 0, 0], [0, 0, 0, 1]);
    const b = body(
      [0, 0, 0],
      q.map((c) => -c),
    ); // the same 60 deg turn, as -q
    const out = new Float32Array(S);
    interpolateFrames(a, b, 0.5, out);
    const half = axisAngle([1, 0, 0], Math.PI / 6);
    // either sign of the answer is the same rotation; it must be the 30 deg one, not 150 deg
    const sign = Math.sign(out[6]);
    expectQuaternion(
      out.subarray(3).map((c) => c * sign),
      0,
      half,
    );
    // and two orientations 340 deg apart "the long way" are 20 deg apart the short way
    const c = body([0, 0, 0], axisAngle([0, 0, 1], (170 * Math.PI) / 180));
    const d = body([0, 0, 0], axisAngle([0, 0, 1], (-170 * Math.PI) / 180));
    interpolateFrames(c, d, 0.5, out);
    const s2 = Math.sign(out[5]);
    expectQuaternion(
      out.subarray(3).map((v) => v * s2),
      0,
      axisAngle([0, 0, 1], Math.PI),
    );
  });

  it('reads and writes at offsets, and slerpQuaternion matches at the ends', () => {
    const a = randomFrame(3, 3);
    const b = randomFrame(3, 5);
    const big = new Float32Array(10 + 3 * S);
    interpolateFrames(a, b, 1, big, 3, 0, 0, 10);
    expect(Array.from(big.subarray(10))).toEqual(Array.from(b));
    const q = new Float64Array(4);
    slerpQuaternion(a, 3, b, 3, 0, q, 0);
    expectQuaternion(q, 0, Array.from(a.subarray(3, 7)));
  });
});

describe('FrameBuffer', () => {
  /** n frames of one body whose x is the frame's time (s) */
  const chunk = (t0: number, interval: number, n: number) => {
    const states = new Float32Array(n * S);
    for (let k = 0; k < n; k++) states.set([t0 + k * interval, 1, 2, 0, 0, 0, 1], k * S);
    return states;
  };

  it('answers nothing when empty', () => {
    const buffer = new FrameBuffer(1);
    const out = new Float32Array(S).fill(-1);
    expect(buffer.sample(0, out)).toBe(false);
    expect(out[0]).toBe(-1);
    expect(buffer.latestTime).toBeNaN();
    expect(buffer.size).toBe(0);
  });

  it('keeps only the newest frames when the ring wraps round, and clamps outside them', () => {
    const buffer = new FrameBuffer(1, 0.04, 0.01); // 5 frames
    expect(buffer.capacity).toBe(5);
    buffer.push(0, 0.01, 3, chunk(0, 0.01, 3));
    buffer.push(0.03, 0.01, 5, chunk(0.03, 0.01, 5)); // 8 frames pushed: 0.03..0.07 kept
    expect(buffer.size).toBe(5);
    expect(buffer.earliestTime).toBeCloseTo(0.03, 12);
    expect(buffer.latestTime).toBeCloseTo(0.07, 12);
    expect([0, 1, 2, 3, 4].map((i) => buffer.timeAt(i))).toEqual([0.03, 0.04, 0.05, 0.06, 0.07]);
    const out = new Float32Array(S);
    for (const t of [0.031, 0.045, 0.059, 0.0655]) {
      expect(buffer.sample(t, out)).toBe(true);
      expect(out[0]).toBeCloseTo(t, 6);
    }
    buffer.sample(-1, out);
    expect(out[0]).toBeCloseTo(0.03, 6);
    buffer.sample(99, out);
    expect(out[0]).toBeCloseTo(0.07, 6);
    // many more chunks: still the newest 5
    for (let c = 1; c <= 20; c++) buffer.push(0.07 + c * 0.02, 0.01, 2, chunk(0.07 + c * 0.02, 0.01, 2));
    expect(buffer.size).toBe(5);
    expect(buffer.latestTime).toBeCloseTo(0.48, 9);
    buffer.sample(0.455, out);
    expect(out[0]).toBeCloseTo(0.455, 5);
  });

  it('interpolates between the last frame of one chunk and the first of the next', () => {
    const buffer = new FrameBuffer(1);
    buffer.push(0, 0.008, 3, chunk(0, 0.008, 3)); // 0, 0.008, 0.016
    buffer.push(0.024, 0.008, 3, chunk(0.024, 0.008, 3)); // 0.024 ...
    const out = new Float32Array(S);
    buffer.sample(0.02, out);
    expect(out[0]).toBeCloseTo(0.02, 6);
    expect(out[1]).toBeCloseTo(1, 6);
    expectQuaternion(out, 3, [0, 0, 0, 1]);
    // exactly on a stored frame: that frame
    buffer.sample(0.024, out);
    expect(out[0]).toBeCloseTo(0.024, 7);
  });

  it('lets a restart replace the frames from its start on, and clears', () => {
    const buffer = new FrameBuffer(1);
    buffer.push(0, 0.008, 10, chunk(0, 0.008, 10)); // to 0.072
    buffer.push(0.04, 0.008, 2, chunk(100, 1, 2)); // x = 100, 101 at 0.04, 0.048
    expect(buffer.size).toBe(7);
    expect(buffer.latestTime).toBeCloseTo(0.048, 12);
    const out = new Float32Array(S);
    buffer.sample(0.044, out);
    expect(out[0]).toBeCloseTo(100.5, 4);
    buffer.sample(0.036, out);
    expect(out[0]).toBeCloseTo((0.032 + 100) / 2, 4); // halfway from the frame at 0.032 to the new one
    buffer.clear();
    expect(buffer.size).toBe(0);
    expect(buffer.sample(0, out)).toBe(false);
  });

  it('refuses a chunk shorter than its count says', () => {
    const buffer = new FrameBuffer(2);
    expect(() => buffer.push(0, 0.008, 2, new Float32Array(2 * S))).toThrow(RangeError);
  });
});
