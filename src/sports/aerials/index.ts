/**
 * Freestyle aerial skiing as a sport of the seam (src/sports/sport.ts): the small and big kickers
 * of Table 5.1, the fourteen actions of table B.2 and go limp in palette order with the stage rule of thesis
 * 5.4, the skier's landmark links, the words of the HUD, the cameras and the gallery of the
 * thesis's twelve jumps (those authored so far). Data and pure rules only (no cannon-es): the
 * physics is ./engine.ts.
 */
import * as v from 'valibot';
import { got, record } from '../../motion/schema';
import type { SportDefinition } from '../sport';
import { AERIALS_ACTIONS, sequenceProblem, type AerialsActionId } from './actions';
import { KICKER_SIZES, type KickerSize } from './data/site';
import { SKIER_LANDMARKS } from './landmarks';
import { FIVE_DEGREES, landingCostText, squaredDegreesText } from '../metricWords';

/** Where a jump happens: the lane of the small or the big kicker. */
export interface AerialsEnvironment {
  readonly kicker: KickerSize;
}

/** The twelve jumps the thesis made (5.4), in its order. */
export const THESIS_JUMPS: readonly string[] = [
  'bFF',
  'bL',
  'bLLT',
  'bLTL',
  'bPP',
  'bTT',
  'fF',
  'fL',
  'fPP',
  'fT',
  'fTT',
  'fTTT',
];

/** The part of a deliberately bad jump that is bad. */
export type AerialsBadPart = 'landing' | 'takeoff';

/**
 * The gallery's jumps authored so far, each a file <code, lower case>.json in public/motions/aerials
 * (found by a search over the times and parameters of the app's actions, npm run author-jump):
 * recognized as its code and landed from a real take-off; the bad landing of a back full-full
 * (thesis figure 5.13), a file of its own: recognized as bFF, and a crash; and a bad take-off, the
 * gallery's first fT, whose forward turn came from the trunk folding to its limit on the kicker
 * (analysis.ts TakeoffFold): it lands, and is not a real take-off (tests/sports/aerials/gallery.test.ts).
 */
export const AERIALS_GALLERY_SLOTS: readonly {
  readonly file: string;
  readonly code: string;
  readonly bad: AerialsBadPart | null;
}[] = [
  ...['bFF', 'bL', 'bLLT', 'bLTL', 'bPP', 'bTT', 'fF', 'fL', 'fPP', 'fT', 'fTT', 'fTTT'].map((code) => ({
    file: `${code.toLowerCase()}.json`,
    code,
    bad: null,
  })),
  { file: 'bff-bad-landing.json', code: 'bFF', bad: 'landing' },
  { file: 'ft-bad-takeoff.json', code: 'fT', bad: 'takeoff' },
];

export const AERIALS_ENVIRONMENT_SCHEMA = record(
  {
    kicker: v.picklist(KICKER_SIZES, (issue) => `must be "small" or "big" ${got(issue)}`),
  },
  'an environment',
);

export const AERIALS: SportDefinition<AerialsEnvironment, AerialsActionId> = {
  id: 'aerials',
  title: 'Freestyle aerial skiing',
  environment: {
    schema: AERIALS_ENVIRONMENT_SCHEMA,
    initial: { kicker: 'small' },
    choices: [
      { label: 'small kicker', environment: { kicker: 'small' } },
      { label: 'big kicker', environment: { kicker: 'big' } },
    ],
    canonical: ({ kicker }) => ({ kicker }),
    label: ({ kicker }) => `${kicker} kicker`,
  },
  actions: AERIALS_ACTIONS,
  startActions: ['start-big', 'start-small'],
  // the lowest start (the single's, the gentlest first jump), arms low
  startPoint: { x: 0, y: 0.3 },
  sequenceProblem: (ids, environment) => sequenceProblem(ids, environment?.kicker ?? null),
  landmarks: SKIER_LANDMARKS,
  words: {
    athlete: 'skier',
    motion: 'jump',
    environment: 'kicker',
    impact: 'the landing',
    phases: { 'in-run': 'on the in-run', flight: 'in flight', landed: 'landed' },
    figures: [
      { label: 'speed', measure: 'speed', unit: 'km/h' },
      { label: 'height above the table', measure: 'comHeight', unit: 'm' },
    ],
  },
  metric: {
    label: 'landing cost',
    symbol: 'E²',
    meaning:
      "E²: the mean of the squared angle between the skier's long axis and the snow's normal from the first " +
      'touch of the snow to the end of the landing area, in rad² (lower is a cleaner landing); its square ' +
      'root is the landing error, in ° RMS.',
    costText: landingCostText,
    windowTolerance: FIVE_DEGREES,
    toleranceText: squaredDegreesText(FIVE_DEGREES),
  },
  cameras: [
    { id: 'side', label: 'side' },
    { id: 'follow', label: 'follow' },
    { id: 'front', label: 'front' },
  ],
  gallery: {
    dir: 'public/motions/aerials',
    manifest: 'gallery.json',
    slots: AERIALS_GALLERY_SLOTS,
    // the jumps not authored yet: each leaves the list as its motion makes its code and lands
    pending: THESIS_JUMPS.filter((code) => !AERIALS_GALLERY_SLOTS.some((s) => s.code === code && !s.bad)),
  },
  // the straight jump first (tests/sports/aerials/skierHelpers.ts STRAIGHT_JUMP: no somersault,
  // landed), then two of the gallery's jumps (its forward ones are not presets until they take
  // off for real: analysis.ts TakeoffFold)
  presets: {
    dir: 'presets/aerials',
    list: [
      { name: 'first-jump', title: 'straight jump (no somersault), small kicker' },
      { name: 'back-layout', title: 'bL back layout, small kicker' },
      { name: 'back-pike-pike', title: 'bPP back pike-pike, big kicker' },
    ],
    guidedNote: 'on the small kicker at half speed',
    guided: 'first-jump',
  },
};
