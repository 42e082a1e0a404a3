/** The view's shown time: smooth at the clock's speed, behind the newest frame, never past it. */
import { describe, expect, it } from 'vitest';
import { DisplayClock } from '../../src/ui/displayClock';

const INTERVAL = 0.008;

/** The worker: a frame every 8 ms of simulated time, delivered every 8 ms of wall time at `speed`. */
function run(speed: number, displayHz: number, seconds: number) {
  const clock = new DisplayClock();
  let simulated = 0;
  let nextTick = 0;
  const shown: number[] = [];
  const latestAt: number[] = [];
  const dt = 1 / displayHz;
  for (let wall = 0; wall < seconds; wall += dt) {
    while (nextTick <= wall) {
      simulated = nextTick * speed;
      nextTick += 0.008;
    }
    const latest = Math.floor(simulated / INTERVAL + 1e-9) * INTERVAL;
    shown.push(clock.advance(dt, latest, true, speed, INTERVAL));
    latestAt.push(latest);
  }
  return { shown, latestAt, dt };
}

describe('DisplayClock', () => {
  for (const [speed, hz] of [
    [1, 60],
    [1, 144],
    [0.1, 60],
    [0.25, 120],
  ])
    it(`at ${speed}x on a ${hz} Hz display: moves every frame at the speed, never past the newest frame`, () => {
      const { shown, latestAt, dt } = run(speed, hz, 4);
      const steady = shown.slice(Math.round(hz));
      for (let i = 1; i < steady.length; i++) expect(steady[i]).toBeGreaterThan(steady[i - 1]);
      shown.forEach((t, i) => expect(t).toBeLessThanOrEqual(latestAt[i] + 1e-12));
      const rate = (steady[steady.length - 1] - steady[0]) / ((steady.length - 1) * dt);
      expect(rate).toBeCloseTo(speed, 2);
      const lag = latestAt[latestAt.length - 1] - shown[shown.length - 1];
      expect(lag).toBeLessThan(DisplayClock.targetLag(INTERVAL, speed) + INTERVAL + 1e-9);
    });

  it('shows the newest frame when the clock stops (pause, step) and jumps back on a restart', () => {
    const clock = new DisplayClock();
    clock.advance(0.016, 1, true, 1, INTERVAL);
    expect(clock.advance(0.016, 1.2, false, 1, INTERVAL)).toBe(1.2);
    expect(clock.advance(0.016, 0, true, 1, INTERVAL)).toBe(0);
    expect(clock.advance(0.016, NaN, true, 1, INTERVAL)).toBe(0);
  });
});
