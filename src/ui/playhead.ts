/**
 * The offline playhead: the time of the recording on screen (s). Scrubbing sets it; playing runs it
 * at a speed until the end of the recording, where it stops. Plain data read by the render loop at
 * the display's rate, never React state.
 */
export class Playhead {
  time = 0;
  playing = false;

  /** Advances by dt wall seconds at `speed` while playing, stopping at `end` (s); returns the time. */
  advance(dt: number, speed: number, end: number): number {
    if (!this.playing) return this.time;
    this.time = Math.min(end, this.time + Math.max(0, dt) * speed);
    if (this.time >= end) this.playing = false;
    return this.time;
  }

  /** Starts playing, from the start when at the end. */
  play(end: number): void {
    if (this.time >= end) this.time = 0;
    this.playing = true;
  }

  seek(t: number, end: number): void {
    this.time = Math.min(end, Math.max(0, t));
  }
}
