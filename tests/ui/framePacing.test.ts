/** Frame pacing: a slow renderer draws at most about half the time, at a lower resolution; a fast one is left alone. */
import { describe, expect, it } from 'vitest';
import { FramePacer, MIN_SCALE } from '../../src/ui/framePacing';

/** Frames as fast as the pacer allows for `seconds` from `start` (ms), each costing cost(scale) ms. */
function drive(pacer: FramePacer, cost: (scale: number) => number, seconds: number, start = 0) {
  let drawnMs = 0;
  let now = start;
  let first = start === 0;
  while (now < start + seconds * 1000) {
    if (pacer.due(now)) {
      const ms = first ? 3000 : cost(pacer.scale); // the first frame compiles shaders
      first = false;
      drawnMs += ms;
      now += ms;
      pacer.drew(now, ms);
    } else now += 16.7;
  }
  return { drawnShare: drawnMs / (now - start), end: now };
}

describe('FramePacer', () => {
  it('leaves a fast renderer at full resolution, every frame', () => {
    const pacer = new FramePacer();
    const { drawnShare } = drive(pacer, () => 16.7, 5);
    expect(pacer.scale).toBe(1);
    expect(drawnShare).toBeGreaterThan(0.95);
  });

  it('a slow renderer: lower resolution, and the page gets about half its time back', () => {
    const pacer = new FramePacer();
    const { drawnShare } = drive(pacer, (scale) => 30 + 300 * scale * scale, 60);
    expect(pacer.scale).toBeLessThan(0.6);
    expect(pacer.scale).toBeGreaterThanOrEqual(MIN_SCALE);
    expect(drawnShare).toBeLessThan(0.6);
  });

  it('comes back to full resolution when frames get fast again', () => {
    const pacer = new FramePacer();
    const { end } = drive(pacer, () => 200, 20);
    expect(pacer.scale).toBe(MIN_SCALE);
    drive(pacer, () => 10, 20, end);
    expect(pacer.scale).toBe(1);
  });
});
