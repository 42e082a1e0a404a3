/**
 * Platform diving as a sport of the seam (src/sports/sport.ts): the 5 m and 10 m platforms, the
 * twelve actions of table B.1 and go limp in palette order with the stage rule of thesis 5.3, the diver's
 * landmark links, the words of the HUD, the cameras and the gallery of the thesis's 28 dives.
 * Data and pure rules only (no cannon-es): the physics is ./engine.ts.
 */
import * as v from 'valibot';
import { got, record } from '../../motion/schema';
import type { SportDefinition } from '../sport';
import type { SportMotionDocument } from '../../motion/v3';
import { DIVING_ACTIONS, sequenceProblem } from './actions';
import type { DivingActionId } from './actionIds';
import type { PlatformHeight } from './environment';
import { DIVER_LANDMARKS } from './landmarks';
import { ENTRY_COST_MEANING, ENTRY_LABELS, costText } from './analysis/entryWords';
import { FIVE_DEGREES, squaredDegreesText } from '../metricWords';

/** A motion document of a dive (what diving's own tools read: authoring, the bench, the gallery). */
export type DivingMotion = SportMotionDocument<'diving'>;

/** Where a dive happens: the platform's height. */
export interface DivingEnvironment {
  /** m */
  readonly platform: PlatformHeight;
}

/** The 5 m platform dives the thesis lists (../shared/seed/tables.md), in its order. */
// prettier-ignore
export const THESIS_DIVES: readonly string[] = [
  '101A', '101B', '101C', '103B', '103C', '105B', '107C', '201A', '201B', '201C', '203B', '203C', '205C',
  '301A', '301B', '301C', '303B', '303C', '305C', '401A', '401B', '401C', '403B', '403C', '405B', '405C',
  '407C', '5132D',
];

/** The deliberately bad dives of the gallery, and what is bad in each. */
export type DivingBadPart = 'entry' | 'takeoff';

/**
 * The thesis dives whose gallery file is not <code>.json. 105b.json stays the 5 m dive the
 * challenges, the bench and the browser tests read, with its hash; from 5 m, with takeoffs from
 * the feet, a 105B reaches only 104B (its 1.3 s of flight are too short for 2½ somersaults piked
 * from the 74 kg m²/s a forward takeoff leaves with), so the gallery's 105B is the 10 m one.
 */
const GALLERY_FILES: Readonly<Record<string, string>> = { '105B': '105b-10m.json' };

/**
 * Every file of the gallery: a thesis dive is <code>.json (but GALLERY_FILES); the bad entry (thesis figure 5.6) and
 * the bad takeoff (a back "takeoff" that only pivots off the platform, as a new user made it) are
 * files of their own.
 */
export const DIVING_GALLERY_SLOTS: readonly {
  readonly file: string;
  readonly code: string;
  readonly bad: DivingBadPart | null;
}[] = [
  ...THESIS_DIVES.map((code) => ({
    file: GALLERY_FILES[code] ?? `${code.toLowerCase()}.json`,
    code,
    bad: null,
  })),
  { file: '403b-bad-entry.json', code: '403B', bad: 'entry' },
  { file: '201a-bad-takeoff.json', code: '201A', bad: 'takeoff' },
];

export const DIVING_ENVIRONMENT_SCHEMA = record(
  { platform: v.picklist([5, 10], (issue) => `must be 5 or 10 ${got(issue)}`) },
  'an environment',
);

export const DIVING: SportDefinition<DivingEnvironment, DivingActionId> = {
  id: 'diving',
  title: 'Platform diving',
  environment: {
    schema: DIVING_ENVIRONMENT_SCHEMA,
    initial: { platform: 5 },
    choices: [
      { label: '5 m', environment: { platform: 5 } },
      { label: '10 m', environment: { platform: 10 } },
    ],
    canonical: ({ platform }) => ({ platform }),
    label: ({ platform }) => `${platform} m`,
  },
  actions: DIVING_ACTIONS,
  startActions: ['stand-forward', 'stand-backward'],
  // in the middle of the lean, arms down
  startPoint: { x: 0.5, y: 0 },
  sequenceProblem: (ids) => sequenceProblem(ids),
  landmarks: DIVER_LANDMARKS,
  words: {
    athlete: 'diver',
    motion: 'dive',
    environment: 'platform',
    impact: 'the entry',
    phases: { platform: 'on the platform', flight: 'in flight', water: 'in the water' },
    figures: [{ label: 'COM height', measure: 'comHeight', unit: 'm' }],
  },
  metric: {
    label: ENTRY_LABELS.cost,
    symbol: 'C',
    meaning: ENTRY_COST_MEANING,
    costText,
    windowTolerance: FIVE_DEGREES,
    toleranceText: squaredDegreesText(FIVE_DEGREES),
  },
  cameras: [
    { id: 'side', label: 'side' },
    { id: 'front', label: 'front' },
    { id: 'follow', label: 'follow' },
    { id: 'orbit', label: 'orbit' },
  ],
  gallery: {
    dir: 'public/motions/diving',
    manifest: 'gallery.json',
    slots: DIVING_GALLERY_SLOTS,
    // dives whose motion does not yet make its number with takeoffs from the feet: made for earlier
    // takeoffs, not yet re-authored for the present ones (issue 9); each re-authored leaves the list.
    // From 10 m they need about 76 (405B) and 75 kg m^2/s (407C) with today's held tuck and pike (107C
    // turns 1234 deg with 75.6; a tuck as tight as real divers' would still need about 71, and the
    // pike, 7.8 kg m^2 spinning where the published one scaled to this 89.6 kg diver is 7.0, about 65
    // even at 7.0: tuckHold.ts, README). The ceiling, searched with the whole dive
    // (src/cli/searchInwardDive.ts: the circled inward row's twelve numbers, the presses, the tuck's
    // time and closing, about 9000 candidates on seven seeds): among honest takeoffs (the soles on
    // the top give all the angular and vertical impulse, no hop, 2.5-4 m/s up, at least 0.3 m/s out)
    // whose tucked diver then clears the platform (platformClearance.ts), at most 63.7 kg m^2/s,
    // leaving at 2.50 m/s up and 0.87 out, peak push 4.0 body weights, passing 1.7 cm from the
    // platform (a foot, 0.77 s after leaving; the gallery's 405C, 53.2, passes 2 mm from it with a
    // forearm): the circled row of actions.ts. What binds: the shoulders at their 100 N m (no
    // published figure for trained men's shoulders above it was found; young men's static flexion
    // averages 90 N m), the ankles at 225 of 250, the knees 270 of 300, the waist 221 of 300, the
    // vertical speed at its 2.5 floor, and the clearance: leaving slower toward the water turns more
    // (70.2 at 0.62 m/s out) but the tucked diver's head then comes down 0.3 m into the platform
    // 0.7 s after leaving; the searches' best dives that cleared all left at 0.79 m/s out or faster,
    // none in the 0.3-0.7 band. A quicker tuck strikes it where a slower one clears (the pad's
    // quickest closes in 0.22 s, the row's test's in 0.33). The whole dive searched for 407C under
    // these rules made at best an honest 405C (906 deg, 15 deg at first contact).
    pending: ['405B', '407C'],
  },
  presets: {
    dir: 'presets/diving',
    list: [
      { name: 'first-dive', title: '101A forward dive straight' },
      { name: 'back-dive', title: '201A back dive straight' },
      { name: 'inward-dive', title: '401B inward dive pike' },
      { name: 'back-dive-tuck', title: '201C back dive tuck' },
    ],
    guidedNote: 'on 5 m at a quarter of the speed',
    guided: 'first-dive',
  },
};
