/**
 * Where the venue's parts stand (m, world frame: y up, the water surface y = 0, the active
 * platform's front edge at z = 0, the water towards +z, x the standing diver's left). The
 * platform's size repeats the physics' (src/sports/diving/environment.ts; tests/view/venue.test.ts
 * checks they agree), so the view does not load the simulation code; the rest are the drawing's
 * own choices around it.
 */
import type { PlatformHeight } from '../../../sports/diving/environment';

export const PLATFORM_HEIGHTS: readonly PlatformHeight[] = [5, 10];
/** the platform's top is at its height, its front edge at z = 0, it reaches back towards -z */
export const PLATFORM_LENGTH = 6;
export const PLATFORM_WIDTH = 2;
export const PLATFORM_THICKNESS = 0.4;

/** the pool deck's top, above the water surface */
export const DECK_Y = 0.3;
/** the diving well: x from -WELL_HALF_WIDTH to WELL_HALF_WIDTH, z from POOL_BACK to POOL_FRONT */
export const WELL_HALF_WIDTH = 12.5;
/** the pool wall under the platform: the platform's front edge overhangs the water by 1.5 m */
export const POOL_BACK = -1.5;
export const POOL_FRONT = 23.5;
export const WELL_DEPTH = 5;
/** a shallower pool joins the well on the diver's left (+x), under the side camera */
export const POOL_RIGHT_END = 30.5;
export const SHALLOW_DEPTH = 2;
/** the deck's width round the water; grass beyond it */
export const DECK_MARGIN = 9;
/** the deck behind the tower reaches this z */
export const DECK_BACK = -16;
/** grass reaches this far from the origin in every direction */
export const GROUND_REACH = 320;
/** the other platform's centre line: beside the active one, on the diver's right (-x) */
export const OTHER_PLATFORM_X = -2.8;
/** the tower's concrete core behind the platforms (z) */
export const CORE_FRONT = -5.4;
export const CORE_BACK = -8.6;

/** The platform the physics does not use. */
export function otherPlatform(active: PlatformHeight): PlatformHeight {
  return PLATFORM_HEIGHTS.find((h) => h !== active) ?? active;
}
