/** The worker's real-time clock, with a fake wall clock. */
import { describe, expect, it } from 'vitest';
import { MAX_BACKLOG, RealtimeClock } from '../../src/worker/clock';

const STEP = 0.001;

/** Runs the clock for `seconds` of wall time in ticks of `tickMs`, stepping at most `capacity` steps per tick. */
function run(speed: number, seconds: number, tickMs: number, capacity = Infinity) {
  const clock = new RealtimeClock(STEP);
  clock.speed = speed;
  clock.start(0);
  let steps = 0;
  let worstLag = 0;
  let everBehind = false;
  for (let wall = tickMs; wall <= seconds * 1000 + 1e-9; wall += tickMs) {
    const n = Math.min(clock.due(wall), capacity);
    clock.took(n, wall);
    steps += n;
    everBehind ||= clock.behind;
    worstLag = Math.max(worstLag, Math.abs((wall / 1000) * speed - steps * STEP));
  }
  return { clock, steps, worstLag, everBehind };
}

describe('the real-time clock', () => {
  for (const speed of [1, 0.5, 0.25, 0.1]) {
    it(`at ${speed}x stays within 50 ms of wall clock times speed over a minute`, () => {
      const r = run(speed, 60, 16.7);
      expect(r.worstLag).toBeLessThan(0.05);
      expect(r.everBehind).toBe(false);
      expect(r.clock.achievedSpeed).toBeCloseTo(speed, 2);
      expect(r.steps).toBeGreaterThan((60 * speed) / STEP - 50);
    });
  }

  it('when the machine cannot keep up, the speed drops visibly and the clock says it is behind', () => {
    // 10 steps per 16.7 ms tick is 0.6x real time
    const r = run(1, 10, 16.7, 10);
    expect(r.clock.behind).toBe(true);
    expect(r.clock.achievedSpeed).toBeLessThan(0.65);
    expect(r.clock.achievedSpeed).toBeGreaterThan(0.55);
  });

  it('never owes more than its backlog', () => {
    const clock = new RealtimeClock(STEP);
    clock.start(0);
    expect(clock.due(10_000)).toBe(Math.floor((MAX_BACKLOG + STEP / 2) / STEP + 1e-9));
    expect(clock.behind).toBe(true);
  });

  it('owes nothing while stopped', () => {
    const clock = new RealtimeClock(STEP);
    expect(clock.due(1000)).toBe(0);
    clock.start(0);
    clock.stop();
    expect(clock.due(5000)).toBe(0);
  });
});
