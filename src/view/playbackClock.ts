/**
 * The time the render loop draws (simulated seconds): it runs at the simulation's speed between
 * display frames and trails the newest streamed frame by a small lag, so there is always a frame
 * on each side of it to interpolate between (the worker posts frames in chunks). It never runs
 * past the newest frame (paused: it stops there), drifts back to its lag when chunks come early
 * or late, and jumps when it has fallen far behind (a hidden tab).
 */

/** s of simulated time (at speed 1) the drawn time trails the newest frame */
export const DEFAULT_LAG = 0.05;
/** further behind than this (s at speed 1), the clock jumps instead of catching up */
export const DEFAULT_MAX_LAG = 0.5;
/** s: time constant of the drift back to the lag */
const CORRECTION_TIME = 0.5;

export class PlaybackClock {
  /** s: the time drawn last, NaN before the first frame */
  time = NaN;

  constructor(
    readonly lag = DEFAULT_LAG,
    readonly maxLag = DEFAULT_MAX_LAG,
  ) {}

  /**
   * Advances by dt wall seconds at `speed` simulated seconds per wall second, with frames up to
   * `latest` (s, NaN when none) available; returns the time to draw.
   */
  advance(dt: number, latest: number, speed = 1): number {
    if (!Number.isFinite(latest)) return this.time;
    const lag = this.lag * speed;
    const target = latest - lag;
    if (!Number.isFinite(this.time) || target - this.time > this.maxLag * speed) this.time = target;
    else {
      const step = Math.max(0, dt) * speed;
      this.time += step;
      // ease back towards the lag (only forwards: time never runs backwards)
      const behind = target - this.time;
      if (behind > 0) this.time += behind * Math.min(1, dt / CORRECTION_TIME);
    }
    if (this.time > latest) this.time = latest;
    return this.time;
  }

  /** Starts again at the next frame (a new session, a jump on the timeline). */
  reset(time = NaN): void {
    this.time = time;
  }
}
