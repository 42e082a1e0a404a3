/**
 * The simulated time the view shows. The worker streams frames every 8 ms of simulated time in
 * bursts; the display draws at its own rate, so the shown time advances smoothly at the clock's
 * speed a little behind the newest frame (so there is always a later frame to interpolate
 * towards), is pulled gently back to that lag when it drifts, and never passes the newest frame.
 */

/** s of wall time between the worker's frame messages */
const WORKER_TICK = 0.008;
/** 1/s: how fast a drift from the target lag is corrected */
const CATCH_UP_RATE = 8;
/** s: further behind than this (a restart, a step, a tab in the background) jumps instead */
const MAX_LAG = 0.25;

export class DisplayClock {
  /** s of simulated time shown */
  time = 0;

  /** The lag behind the newest frame aimed at (s): one frame interval plus two worker ticks of travel. */
  static targetLag(frameInterval: number, speed: number): number {
    return frameInterval + 2 * WORKER_TICK * speed;
  }

  /**
   * Advances by `wallDt` s of wall time towards the newest frame at `latest` (s), the clock running
   * at `speed` or stopped, and returns the time to show.
   */
  advance(wallDt: number, latest: number, running: boolean, speed: number, frameInterval: number): number {
    if (!Number.isFinite(latest)) return this.time;
    const dt = Math.min(Math.max(wallDt, 0), 0.1);
    const lag = latest - this.time;
    if (!running || lag > MAX_LAG || lag < -1e-9) {
      // stopped (paused, stepped, finished) or far off (a restart): show the newest frame
      this.time = latest;
      return this.time;
    }
    const target = DisplayClock.targetLag(frameInterval, speed);
    this.time += dt * speed + (lag - target) * Math.min(1, dt * CATCH_UP_RATE);
    this.time = Math.min(this.time, latest);
    return this.time;
  }
}
