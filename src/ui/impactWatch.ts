/**
 * Watches the streamed frames for the athlete's first meeting with the venue's surface after it
 * has been clear of it (a diver's water entry, a skier's touchdown on the landing hill) and keeps
 * the pose and speed there: where the impact effect (the splash, the snow spray) rises and how big
 * it is. The surface is the venue's (src/view/venues/venue.ts ImpactSurface): the water's y = 0, as
 * the pool decides it, or the snow's profile; a link touches it when a corner of its bounding box
 * is below the surface under that corner.
 */
import type { LinkGeometry } from '../sim/character/geometry';
import { FRAME_BODY_STRIDE } from '../worker/protocol';
import type { Landmarks } from '../sports/sport';
import type { ImpactSurface } from '../view';

/** Where the athlete's head, pelvis and supports were at the impact (m, world frame). */
export interface ImpactPose {
  readonly head: readonly [number, number, number];
  readonly pelvis: readonly [number, number, number];
  readonly feet: readonly [number, number, number];
}

export interface Impact {
  /** s */
  readonly time: number;
  readonly pose: ImpactPose;
  /** m/s downwards, of the pelvis */
  readonly speed: number;
}

type V3 = [number, number, number];

/** Vertical half-extent (m) of a box with half extents h turned by the unit quaternion (x, y, z, w). */
export function verticalHalfExtent(h: readonly number[], x: number, y: number, z: number, w: number): number {
  return (
    Math.abs(2 * (x * y + w * z)) * h[0] +
    Math.abs(1 - 2 * (x * x + z * z)) * h[1] +
    Math.abs(2 * (y * z - w * x)) * h[2]
  );
}

/** m: the lowest height above the surface of a box's corners (h half extents, at p turned by q). */
function clearanceOf(h: readonly number[], s: Float32Array, i: number, surface: ImpactSurface): number {
  const [py, pz, x, y, z, w] = [s[i + 1], s[i + 2], s[i + 3], s[i + 4], s[i + 5], s[i + 6]];
  // a level surface: the lowest corner alone, as the pool measures it
  if (surface.level) return py - verticalHalfExtent(h, x, y, z, w) - surface.heightAt(pz);
  // the rotation's second and third rows: a corner's world y and z offsets
  const yx = 2 * (x * y + w * z);
  const yy = 1 - 2 * (x * x + z * z);
  const yz = 2 * (y * z - w * x);
  const zx = 2 * (x * z - w * y);
  const zy = 2 * (y * z + w * x);
  const zz = 1 - 2 * (x * x + y * y);
  let lowest = Infinity;
  for (const a of [-1, 1])
    for (const b of [-1, 1])
      for (const c of [-1, 1]) {
        const cy = py + yx * a * h[0] + yy * b * h[1] + yz * c * h[2];
        const cz = pz + zx * a * h[0] + zy * b * h[1] + zz * c * h[2];
        lowest = Math.min(lowest, cy - surface.heightAt(cz));
      }
  return lowest;
}

export class ImpactWatch {
  impact: Impact | null = null;
  private readonly halfExtents: readonly (readonly number[])[];
  private readonly head: number;
  private readonly pelvis: number;
  private readonly feet: readonly number[];
  private previousPelvisY: number | null = null;
  /** the athlete has been clear of the surface by its `clearance` */
  private clear: boolean;

  /**
   * landmarks: the sport's links for the head, the pelvis (its root) and the feet (its supports);
   * surface: the venue's, for the setting on screen
   */
  constructor(
    geometry: readonly LinkGeometry[],
    landmarks: Landmarks,
    private readonly surface: ImpactSurface,
  ) {
    const index = (name: string) => {
      const i = geometry.findIndex((g) => g.name === name);
      if (i < 0) throw new Error(`the character has no link "${name}"`);
      return i;
    };
    this.halfExtents = geometry.map((g) => g.halfExtents);
    this.head = index(landmarks.head);
    this.pelvis = index(landmarks.root);
    this.feet = landmarks.supports.map(index);
    this.clear = surface.clearance <= 0;
  }

  /** Looks at `count` frames every `interval` s from `t0` (a 'frames' message). */
  push(t0: number, interval: number, count: number, states: Float32Array): void {
    const size = this.halfExtents.length * FRAME_BODY_STRIDE;
    for (let f = 0; f < count && !this.impact; f++) {
      const o = f * size;
      const at = (b: number): V3 => {
        const i = o + b * FRAME_BODY_STRIDE;
        return [states[i], states[i + 1], states[i + 2]];
      };
      let lowest = Infinity;
      for (let b = 0; b < this.halfExtents.length && lowest >= 0; b++)
        lowest = Math.min(
          lowest,
          clearanceOf(this.halfExtents[b], states, o + b * FRAME_BODY_STRIDE, this.surface),
        );
      const pelvis = at(this.pelvis);
      if (this.clear && lowest < 0) {
        // the middle of the supports (two feet, two skis, or one board)
        const supports = this.feet.map(at);
        const mean = (k: number) => supports.reduce((s, p) => s + p[k], 0) / supports.length;
        const feet: V3 = [mean(0), mean(1), mean(2)];
        const speed = this.previousPelvisY === null ? 0 : (this.previousPelvisY - pelvis[1]) / interval;
        this.impact = { time: t0 + f * interval, pose: { head: at(this.head), pelvis, feet }, speed };
      }
      this.clear ||= lowest > this.surface.clearance;
      this.previousPelvisY = pelvis[1];
    }
  }
}
