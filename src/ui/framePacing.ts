/**
 * Keeps the 3D view from starving the page on a slow (software) renderer: after a frame that cost
 * d ms (drawing and compositing: from the draw to the next animation frame), the next waits at
 * least as long again (so the view takes at most about half the main thread), and while frames
 * stay slow the drawing resolution steps down (to MIN_SCALE of the CSS size) and back up when they
 * are fast again. On a GPU a frame costs one display interval and nothing changes.
 */

/** ms: an average frame slower than this lowers the resolution, faster than FAST_FRAME raises it */
export const SLOW_FRAME = 45;
export const FAST_FRAME = 20;
export const MIN_SCALE = 0.4;
const SCALE_STEP = 0.7;
/** ms: a frame is counted as costing at most this (a stall of the page is not the view's) */
const MAX_COUNTED_COST = 400;
/** weight of the newest frame in the running average */
const SMOOTHING = 0.25;
/** frames between resolution changes, so the average settles at the new size */
const SETTLE_FRAMES = 3;

export class FramePacer {
  /** drawing resolution as a fraction of the CSS size */
  scale = 1;
  /** ms per frame, running average */
  average = 0;
  private nextAt = 0;
  private sinceChange = 0;
  private frames = 0;

  /** May a frame be drawn at wall time `now` (ms)? */
  due(now: number): boolean {
    return now >= this.nextAt;
  }

  /**
   * A frame drawn by `now` cost `ms`; true when the resolution scale changed. The first frame
   * (shader compilation) says nothing about the rest and is not counted.
   */
  drew(now: number, cost: number): boolean {
    if (this.frames++ === 0) return false;
    const ms = Math.min(cost, MAX_COUNTED_COST);
    this.average = this.average === 0 ? ms : this.average + (ms - this.average) * SMOOTHING;
    // a frame at the display's rate (up to 30 ms: 33 Hz and faster) needs no pause after it
    this.nextAt = ms > 30 ? now + ms : now;
    if (++this.sinceChange < SETTLE_FRAMES) return false;
    const next =
      this.average > SLOW_FRAME
        ? Math.max(MIN_SCALE, this.scale * SCALE_STEP)
        : this.average < FAST_FRAME
          ? Math.min(1, this.scale / SCALE_STEP)
          : this.scale;
    if (Math.abs(next - this.scale) < 1e-9) return false;
    this.scale = next;
    this.sinceChange = 0;
    return true;
  }
}
