/**
 * Where the diving venue's fixed cameras stand and look (pure functions, metres): 'side' is the
 * judges' view from the diver's left (+x), looking along -x at the plane of the dive and framing the
 * platform's front and the air down to the water; 'front' stands over the water looking back at
 * the tower; 'follow' keeps a set offset from the diver's centre of mass.
 */
import type { PlatformHeight } from '../../../sports/diving/environment';
import { CAMERA_FOV, fitDistance, type Framing, type Vec3 } from '../../cameraFraming';
import { OTHER_PLATFORM_X, PLATFORM_WIDTH } from './dimensions';

/**
 * m: the air a dive goes through, relative to the active platform's front edge. Tight enough that
 * on 5 m the standing diver (about 1.8 m) is a fifth of the side view's height (issue 12: on a
 * looser box a new user saw a diver 30 to 80 px tall; on a phone held upright the box's width
 * decides): the platform's front and an entry up to 4 m out; the top is arms up at a 0.5 m rise, the
 * bottom the hands and head going under as the entry is judged.
 */
export const DIVE_BOX = {
  /** behind the edge (the platform the diver stands on) and ahead of it (the entry) */
  zMin: -1.8,
  zMax: 4.2,
  /** below the surface (the entry) and above the platform (arms up at the top of the flight) */
  yMin: -0.7,
  aboveTop: 2.1,
};
/** m: the front camera's height over the water */
export const FRONT_CAMERA_Y = 2.5;
/** m: the follow camera's offset from the centre of mass (left, up, towards the water) */
export const FOLLOW_OFFSET: Vec3 = [6.5, 1.0, 2.6];
/** m: the follow camera stays above the water, and looks no lower than this */
export const FOLLOW_MIN_CAMERA_Y = 0.8;
export const FOLLOW_MIN_TARGET_Y = -0.4;

/** The judges' view: from +x, level, looking along -x at the dive's plane x = 0. */
export function sideFraming(platform: PlatformHeight, aspect: number, fovDeg = CAMERA_FOV): Framing {
  const { zMin, zMax, yMin, aboveTop } = DIVE_BOX;
  const yMax = platform + aboveTop;
  const yc = (yMin + yMax) / 2;
  const zc = (zMin + zMax) / 2;
  const d = fitDistance((zMax - zMin) / 2, (yMax - yMin) / 2, fovDeg, aspect);
  return { position: [d, yc, zc], target: [0, yc, zc] };
}

/** From over the water looking back at the platform: the dive comes towards the camera. */
export function frontFraming(platform: PlatformHeight, aspect: number, fovDeg = CAMERA_FOV): Framing {
  const { yMin, aboveTop } = DIVE_BOX;
  const yMax = platform + aboveTop;
  const yc = (yMin + yMax) / 2;
  // both platforms across, the active one a little right of the middle
  const xMin = Math.min(0, OTHER_PLATFORM_X) - PLATFORM_WIDTH / 2 - 0.5;
  const xMax = Math.max(0, OTHER_PLATFORM_X) + PLATFORM_WIDTH / 2 + 0.5;
  const xc = (xMin + xMax) / 2;
  // the distance is measured from the dive's middle (z = 1), the part nearest the camera
  const d = fitDistance((xMax - xMin) / 2, (yMax - yMin) / 2, fovDeg, aspect);
  // from low over the water, looking up a little, like a camera on the far side of the pool
  return { position: [xc + 0.15 * d, FRONT_CAMERA_Y, 1 + d], target: [xc, yc, 0] };
}

/** The follow camera for a centre of mass at com (m). */
export function followFraming(com: readonly [number, number, number]): Framing {
  const ty = Math.max(FOLLOW_MIN_TARGET_Y, com[1]);
  const target: Vec3 = [com[0], ty, com[2]];
  return {
    position: [
      com[0] + FOLLOW_OFFSET[0],
      Math.max(FOLLOW_MIN_CAMERA_Y, ty + FOLLOW_OFFSET[1]),
      com[2] + FOLLOW_OFFSET[2],
    ],
    target,
  };
}

/** A starting view for the free orbit: three-quarters from the front left, the whole tower in. */
export function orbitStart(platform: PlatformHeight, aspect: number, fovDeg = CAMERA_FOV): Framing {
  const yc = platform / 2 + 1;
  const d = fitDistance(6, platform / 2 + 2.5, fovDeg, aspect);
  const dir: Vec3 = [0.62, 0.28, 0.73];
  const len = Math.hypot(...dir);
  return {
    position: [(dir[0] / len) * d - 1, yc + (dir[1] / len) * d, (dir[2] / len) * d],
    target: [-1, yc, 0],
  };
}

/** The standing diver's centre of mass (m), before any frame has come. */
export function standingCentre(platform: PlatformHeight): [number, number, number] {
  return [0, platform + 1.0, -0.21];
}
