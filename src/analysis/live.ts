/**
 * Rotation counted as it happens, for the live display: somersault as the unwrapped angle of the
 * pelvis->head line in the vertical plane the diver faced at the start (forward positive, 0 =
 * upright; the same measure as analyzeDive), twist as the pelvis's spin about its own long axis
 * integrated while in the air.
 */
export type V3 = readonly [number, number, number];

export class LiveRotation {
  /** deg */
  somersaultDegrees = 0;
  twistDegrees = 0;
  private previous: number | null = null;
  private unwrapped = 0;

  /** facing: +1 facing the water (+z), -1 with the back to it */
  constructor(private readonly facing: 1 | -1) {}

  /**
   * One sample: pelvis and head centres (m), the pelvis's long axis (unit, world) and angular
   * velocity (rad/s), the time since the last sample (s), and whether the diver is in the air.
   */
  update(pelvis: V3, head: V3, pelvisUp: V3, pelvisSpin: V3, dt: number, airborne: boolean): void {
    const dy = head[1] - pelvis[1];
    const dz = (head[2] - pelvis[2]) * this.facing;
    const angle = Math.atan2(dz, dy);
    if (this.previous !== null) {
      let d = angle - this.previous;
      if (d > Math.PI) d -= 2 * Math.PI;
      if (d < -Math.PI) d += 2 * Math.PI;
      this.unwrapped += d;
    } else this.unwrapped = angle;
    this.previous = angle;
    this.somersaultDegrees = (this.unwrapped * 180) / Math.PI;
    if (airborne) {
      const spin = pelvisSpin[0] * pelvisUp[0] + pelvisSpin[1] * pelvisUp[1] + pelvisSpin[2] * pelvisUp[2];
      this.twistDegrees += (spin * dt * 180) / Math.PI;
    }
  }
}
