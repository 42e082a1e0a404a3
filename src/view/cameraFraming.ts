/**
 * The cameras every venue frames (src/view/venues/): the presets, a framing (where a camera stands
 * and what it looks at, metres), the field of view, and the distance at which a box fills the view
 * at an aspect ratio. Each venue places its own side, front and follow cameras with these.
 */

export type CameraPreset = 'side' | 'front' | 'follow' | 'orbit';
export const CAMERA_PRESETS: readonly CameraPreset[] = ['side', 'front', 'follow', 'orbit'];

export type Vec3 = [number, number, number];

export interface Framing {
  readonly position: Vec3;
  readonly target: Vec3;
}

/** deg: vertical field of view of the perspective camera */
export const CAMERA_FOV = 40;
/** fraction of the view left free round a framed box */
const MARGIN = 1.06;

/** Distance at which a box of half width and half height (m) fills the view. */
export function fitDistance(halfWidth: number, halfHeight: number, fovDeg: number, aspect: number): number {
  const t = Math.tan((fovDeg * Math.PI) / 360);
  return MARGIN * Math.max(halfHeight / t, halfWidth / (t * Math.max(aspect, 1e-3)));
}
