/**
 * The render loop's clock: it starts just behind the newest frame, runs at the simulation's
 * speed, never passes the newest frame (so a pause freezes it), drifts back to its lag and jumps
 * when far behind.
 */
import { describe, expect, it } from 'vitest';
import { PlaybackClock } from '../../src/view/playbackClock';

describe('PlaybackClock', () => {
  it('waits for frames, then starts one lag behind the newest', () => {
    const clock = new PlaybackClock(0.05);
    expect(clock.advance(0.016, NaN)).toBeNaN();
    expect(clock.advance(0.016, 1)).toBeCloseTo(0.95, 12);
  });

  it('runs at the speed asked while frames keep coming at that speed', () => {
    for (const speed of [1, 0.25]) {
      const clock = new PlaybackClock(0.05);
      let latest = 0.2;
      clock.advance(0, latest, speed);
      const start = clock.time;
      for (let k = 0; k < 120; k++) {
        latest += (1 / 60) * speed;
        clock.advance(1 / 60, latest, speed);
      }
      expect(clock.time - start).toBeCloseTo(2 * speed, 6);
      expect(latest - clock.time).toBeCloseTo(0.05 * speed, 6);
    }
  });

  it('stops at the newest frame when the frames stop (paused), and never runs backwards', () => {
    const clock = new PlaybackClock(0.05);
    clock.advance(0, 1);
    let last = clock.time;
    for (let k = 0; k < 30; k++) {
      const t = clock.advance(1 / 60, 1);
      expect(t).toBeGreaterThanOrEqual(last);
      expect(t).toBeLessThanOrEqual(1);
      last = t;
    }
    expect(clock.time).toBe(1);
  });

  it('catches up smoothly when a little behind and jumps when far behind', () => {
    const clock = new PlaybackClock(0.05, 0.5);
    clock.advance(0, 1);
    // a chunk arrives early: 0.2 s ahead
    const t = clock.advance(1 / 60, 1.2 + 1 / 60);
    expect(t).toBeGreaterThan(0.95 + 1 / 60);
    expect(t).toBeLessThan(1.15);
    // far behind (a hidden tab): jump to one lag behind
    expect(clock.advance(1 / 60, 10)).toBeCloseTo(9.95, 12);
    clock.reset();
    expect(clock.advance(0, 3)).toBeCloseTo(2.95, 12);
  });
});
