/**
 * The aerial site's side profile as the view draws it: the same chain of in-run, transition,
 * table, kicker, back face, knoll, 37 deg landing hill and out-run as the physics'
 * (src/sports/aerials/site.ts buildSite), built here from the same numbers (data/site.ts) with the
 * same cannon-free chain builder (src/sim/chain.ts), so the view does not load the simulation code;
 * tests/view/aerialsVenue.test.ts checks the two chains agree piece by piece. World frame as the
 * physics': downhill +z, y up, the origin at the knoll's start at the table's height.
 */
import { ChainBuilder, type TerrainChain } from '../../sim/chain';
import { atan2, cos, sin } from '../../sim/detmath';
import {
  INRUN,
  INRUN_TRANSITION_RADIUS_M,
  KICKER_BACK_M,
  KICKER_LIP_STRAIGHT_M,
  KICKERS,
  KNOLL_RADIUS_M,
  LANDING,
  LIP_TO_KNOLL_M,
  OUTRUN_M,
  OUTRUN_TRANSITION_RADIUS_M,
  RUNUP_M,
  START_POSITIONS,
  type KickerSize,
} from '../../sports/aerials/data/site';

const DEG = Math.PI / 180;

/** The snow of each piece, as the physics numbers them (site.ts SITE_MATERIALS) */
export const SNOW = ['groomed', 'chopped'] as const;
export type SnowKind = (typeof SNOW)[number];
const GROOMED = 0;
const CHOPPED = 1;

/** The pieces that are the kicker itself (drawn as a ramp on the table, not across the whole site) */
export const KICKER_PIECES: readonly string[] = ['kicker transition', 'kicker lip', 'kicker back'];

/** A place of the profile: world z and y (m). */
export interface ProfilePoint {
  readonly z: number;
  readonly y: number;
}

export interface SiteProfile {
  readonly kicker: KickerSize;
  /** s along world z, y world y; materials are SNOW's kinds */
  readonly chain: TerrainChain;
  readonly top: ProfilePoint;
  readonly table: ProfilePoint;
  readonly lip: ProfilePoint;
  readonly knoll: ProfilePoint;
  readonly landingStart: ProfilePoint;
  readonly landingEnd: ProfilePoint;
  /** where each start position's skier stands (m down the in-run from its top) */
  readonly startAt: (distanceDownM: number) => ProfilePoint;
}

/** The ridden kicker's arc radius and lip angle (site.ts kickerProfile: one arc, then the lip's straight). */
function kickerArc(kicker: KickerSize): { angle: number; radius: number } {
  const segments = KICKERS[kicker].segments;
  const height = segments.reduce((sum, [deg, length]) => sum + length * sin(deg * DEG), 0);
  const angle = segments[segments.length - 1][0] * DEG;
  return { angle, radius: (height - KICKER_LIP_STRAIGHT_M * sin(angle)) / (1 - cos(angle)) };
}

/** One lane's profile, as site.ts buildSite draws it. */
export function siteProfile(kicker: KickerSize): SiteProfile {
  const b = new ChainBuilder([0, 0], -INRUN.angleDeg * DEG);
  b.mark('top');
  b.line('in-run', GROOMED, INRUN.lengthM);
  b.arcTo('transition', GROOMED, INRUN_TRANSITION_RADIUS_M, 0);
  b.mark('table');
  b.line('table', GROOMED, RUNUP_M);
  const { radius, angle } = kickerArc(kicker);
  b.arcTo('kicker transition', GROOMED, radius, angle);
  b.line('kicker lip', GROOMED, KICKER_LIP_STRAIGHT_M);
  b.mark('lip');
  const lipHeight = b.at('lip')[1] - b.at('table')[1];
  b.turn(atan2(-lipHeight, KICKER_BACK_M));
  b.line('kicker back', GROOMED, Math.sqrt(KICKER_BACK_M * KICKER_BACK_M + lipHeight * lipHeight));
  b.turn(0);
  b.line('table to knoll', GROOMED, LIP_TO_KNOLL_M - KICKER_BACK_M);
  b.mark('knoll');
  b.arcTo('knoll', GROOMED, KNOLL_RADIUS_M, -LANDING.angleDeg * DEG);
  b.mark('landing start');
  b.line('landing hill', CHOPPED, LANDING.lengthM);
  b.mark('landing end');
  b.arcTo('out-run transition', CHOPPED, OUTRUN_TRANSITION_RADIUS_M, 0);
  b.line('out-run', CHOPPED, OUTRUN_M);
  const origin = b.at('knoll');
  const chain = b.build(SNOW, origin);
  const place = (name: string): ProfilePoint => {
    const [s, y] = b.at(name);
    return { z: s - origin[0], y: y - origin[1] };
  };
  return {
    kicker,
    chain,
    top: place('top'),
    table: place('table'),
    lip: place('lip'),
    knoll: place('knoll'),
    landingStart: place('landing start'),
    landingEnd: place('landing end'),
    startAt: (d) => {
      const [z, y] = chain.pointAt(Math.min(INRUN.lengthM, Math.max(0, d)));
      return { z, y };
    },
  };
}

/** m down the in-run of the lowest start (the single's): where a first jump starts */
export const LOWEST_START_M = START_POSITIONS[0].distanceDownM;
