/**
 * Grains thrown on ballistic arcs: the droplets of a splash, the snow of a landing. Flat arrays a
 * THREE.Points geometry draws from (positions, 3 per grain); a grain is thrown from the oldest
 * slot, flies under gravity and is parked out of sight once its effect says it has settled. Purely
 * visual, stepped by the render loop's time.
 */

/** m: where grains not flying are parked (below anything drawn) */
const PARKED_Y = -500;

export class BallisticGrains {
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
  /** s since each grain was thrown */
  readonly ages: Float32Array;
  private readonly flying: Uint8Array;
  private live = 0;
  private next = 0;

  constructor(readonly capacity: number) {
    this.positions = new Float32Array(capacity * 3).fill(PARKED_Y);
    this.velocities = new Float32Array(capacity * 3);
    this.ages = new Float32Array(capacity);
    this.flying = new Uint8Array(capacity);
  }

  /** Whether any grain is in the air. */
  get active(): boolean {
    return this.live > 0;
  }

  /** The slot of a new grain, its age 0 (the oldest is reused when all are flying); set its position and velocity. */
  throwOne(): number {
    const i = this.next;
    this.next = (this.next + 1) % this.capacity;
    if (!this.flying[i]) this.live++;
    this.flying[i] = 1;
    this.ages[i] = 0;
    return i;
  }

  /** Moves every flying grain dt (s) along its arc (gravity in m/s^2); `settled(i)` true parks it. */
  fly(dt: number, gravity: number, settled: (i: number) => boolean): void {
    for (let i = 0; i < this.capacity; i++) {
      if (!this.flying[i]) continue;
      const p = i * 3;
      this.velocities[p + 1] -= gravity * dt;
      this.positions[p] += this.velocities[p] * dt;
      this.positions[p + 1] += this.velocities[p + 1] * dt;
      this.positions[p + 2] += this.velocities[p + 2] * dt;
      this.ages[i] += dt;
      if (settled(i)) this.park(i);
    }
  }

  /** Parks every grain. */
  clear(): void {
    for (let i = 0; i < this.capacity; i++) if (this.flying[i]) this.park(i);
  }

  private park(i: number): void {
    this.flying[i] = 0;
    this.live--;
    this.positions[i * 3 + 1] = PARKED_Y;
  }
}
