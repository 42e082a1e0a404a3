/**
 * The worker's real-time clock: how many 1 ms steps the simulation owes the wall clock at a given
 * speed. It never drops simulated time silently: when stepping falls behind, the backlog is kept
 * up to MAX_BACKLOG and beyond that the clock slows down, reporting the speed it really achieved and
 * that it is behind, so the user can be told.
 */

/** s of simulated time the clock may owe before it slows down instead */
export const MAX_BACKLOG = 0.05;
/** s over which the achieved speed is averaged */
export const SPEED_WINDOW = 1;

export class RealtimeClock {
  speed = 1;
  /** simulated seconds owed, not yet stepped */
  private owed = 0;
  private lastWall: number | null = null;
  /** (wall s, simulated s) samples for the achieved speed */
  private samples: { wall: number; sim: number }[] = [];
  private simulated = 0;
  behind = false;

  constructor(private readonly step: number) {}

  /** Starts (or resumes) counting from this wall time (ms). */
  start(wallMs: number): void {
    this.lastWall = wallMs;
    this.owed = 0;
    this.samples = [{ wall: wallMs / 1000, sim: this.simulated }];
    this.behind = false;
  }

  stop(): void {
    this.lastWall = null;
    this.owed = 0;
  }

  get running(): boolean {
    return this.lastWall !== null;
  }

  /** Steps owed at wall time `wallMs` (ms). */
  due(wallMs: number): number {
    if (this.lastWall === null) return 0;
    this.owed += ((wallMs - this.lastWall) / 1000) * this.speed;
    this.lastWall = wallMs;
    const limit = MAX_BACKLOG + this.step / 2;
    this.behind = this.owed > limit;
    if (this.behind) this.owed = limit; // the rest is not owed: the clock runs slower, visibly
    return Math.floor(this.owed / this.step + 1e-9);
  }

  /** Reports steps actually taken at wall time `wallMs`. */
  took(steps: number, wallMs: number): void {
    this.owed -= steps * this.step;
    this.simulated += steps * this.step;
    this.samples.push({ wall: wallMs / 1000, sim: this.simulated });
    const cutoff = wallMs / 1000 - SPEED_WINDOW;
    while (this.samples.length > 2 && this.samples[1].wall <= cutoff) this.samples.shift();
  }

  /** Simulated seconds per wall second over the last SPEED_WINDOW. */
  get achievedSpeed(): number {
    const first = this.samples[0];
    const last = this.samples[this.samples.length - 1];
    if (!first || !last || last.wall - first.wall < 1e-3) return this.speed;
    return (last.sim - first.sim) / (last.wall - first.wall);
  }
}
