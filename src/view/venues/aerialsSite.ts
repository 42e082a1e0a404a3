/**
 * The aerial site's side profile as the view draws it: the physics' own (src/sports/aerials/
 * profile.ts buildSite, pure geometry without cannon-es), one per kicker, so what is drawn is the
 * snow the skis ride. World frame as the physics': downhill +z, y up, the origin at the knoll's
 * start at the table's height.
 */
import { buildSite, type AerialSite } from '../../sports/aerials/profile';
import { START_POSITIONS, type KickerSize } from '../../sports/aerials/data/site';

/** The snow of each piece, by the index profile.ts SITE_MATERIALS gives it */
export const SNOW = ['groomed', 'chopped'] as const;

/** The pieces that are the kicker itself (drawn as a ramp on the table, not across the whole site) */
export const KICKER_PIECES: readonly string[] = ['kicker transition', 'kicker lip', 'kicker back'];

export type SiteProfile = AerialSite;

const PROFILES: Readonly<Record<KickerSize, SiteProfile>> = {
  small: buildSite('small'),
  big: buildSite('big'),
};

/** One lane's profile. */
export const siteProfile = (kicker: KickerSize): SiteProfile => PROFILES[kicker];

/** m down the in-run of the lowest start (the single's): where a first jump starts */
export const LOWEST_START_M = START_POSITIONS[0].distanceDownM;
