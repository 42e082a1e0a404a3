/**
 * Half-pipe snowboarding as a sport of the seam (src/sports/sport.ts), thesis 5.5: the thesis's
 * pipe (15 deg) and the FIS 22 ft pipe (18 deg) as its environments, the six actions of table B.3
 * in palette order with the stage rule derived in ./actions.ts, the snowboarder's landmark links,
 * the HUD's words, the cameras and the gallery (the thesis's four tricks, each landed, and a crash).
 * Data and pure rules only (no cannon-es): the physics is ./engine.ts.
 */
import * as v from 'valibot';
import { got, record } from '../../motion/schema';
import type { SportDefinition } from '../sport';
import { HALFPIPE_ACTIONS, HALFPIPE_START_ACTIONS, sequenceProblem, type HalfpipeActionId } from './actions';
import { SNOWBOARDER_LANDMARKS } from './landmarks';
import { FIVE_DEGREES, landingCostText, squaredDegreesText } from '../metricWords';

/** The two pipes of ./pipe.ts, by name (repeated here so the definition loads no geometry). */
export const HALFPIPE_PIPES = ['thesis', 'fis22'] as const;
export type HalfpipePipe = (typeof HALFPIPE_PIPES)[number];

/** Where a run happens: which pipe. */
export interface HalfpipeEnvironment {
  readonly pipe: HalfpipePipe;
}

/** The four tricks the thesis made (5.5), as the recognizer codes them (./analysis.ts trickName). */
export const THESIS_TRICKS: readonly string[] = ['back-360', 'back-360-grab', 'front-grab', 'back-grab'];

/** The part of a deliberately bad run that is bad. */
export type HalfpipeBadPart = 'landing';

/**
 * The gallery's runs so far, each a file in public/motions/halfpipe: the crash landing of a back
 * grab (thesis figure 5.19), recognized as a back grab and a crash, and the back grab landed (the
 * left hand on the heel edge 0.30 s; found by npm run author-halfpipe near the landed straight
 * air: 4 of 60 samples landed), and the front grab landed (the right hand on the toe edge held
 * 0.32 s: npm run author-halfpipe --min-hold 0.2, the first landed sample in 18; its first version
 * held it 0.03 s, a touch the recognizer no longer reads as a grab, analysis.ts GRAB_MIN_HOLD).
 * And the back 360 landed (back-360.json: the spin takeoff, actions.ts SPIN_TAKEOFF, from a crouch
 * twisted 53 deg; 398 deg about the board's normal in 1.20 s of air; npm run author-halfpipe
 * --min-spin 330, 1 landed sample in 500 of a narrow template round the latest crash). And the back
 * 360 with grab landed (back-360-grab.json: the back 360's spin takeoff, the left hand on the heel
 * edge held 0.25 s, pressed 0.10 s after leaving the wall and let go at the top, 0.72 s before the
 * touchdown; 376 deg backside in 1.19 s of air: 1 landed of 3,000 random samples round the back
 * 360's takeoff, then rounds of small changes round the best, 222 landed of 10,800 in all).
 */
export const HALFPIPE_GALLERY_SLOTS: readonly {
  readonly file: string;
  readonly code: string;
  readonly bad: HalfpipeBadPart | null;
}[] = [
  { file: 'back-360.json', code: 'back-360', bad: null },
  { file: 'back-360-grab.json', code: 'back-360-grab', bad: null },
  { file: 'front-grab.json', code: 'front-grab', bad: null },
  { file: 'back-grab.json', code: 'back-grab', bad: null },
  { file: 'back-grab-crash.json', code: 'back-grab', bad: 'landing' },
];

export const HALFPIPE_ENVIRONMENT_SCHEMA = record(
  { pipe: v.picklist(HALFPIPE_PIPES, (issue) => `must be "thesis" or "fis22" ${got(issue)}`) },
  'an environment',
);

const PIPE_LABELS: Readonly<Record<HalfpipePipe, string>> = {
  thesis: 'thesis pipe (15°)',
  fis22: 'FIS 22 ft pipe (18°)',
};

export const HALFPIPE: SportDefinition<HalfpipeEnvironment, HalfpipeActionId> = {
  id: 'halfpipe',
  title: 'Half-pipe snowboarding',
  environment: {
    schema: HALFPIPE_ENVIRONMENT_SCHEMA,
    initial: { pipe: 'thesis' },
    choices: HALFPIPE_PIPES.map((pipe) => ({ label: PIPE_LABELS[pipe], environment: { pipe } })),
    canonical: ({ pipe }) => ({ pipe }),
    label: ({ pipe }) => PIPE_LABELS[pipe],
  },
  actions: HALFPIPE_ACTIONS,
  startActions: [...HALFPIPE_START_ACTIONS],
  // in the crouch untwisted, balanced over the board's middle
  startPoint: { x: 0, y: 0.5 },
  sequenceProblem: (ids) => sequenceProblem(ids),
  landmarks: SNOWBOARDER_LANDMARKS,
  words: {
    athlete: 'rider',
    motion: 'trick',
    environment: 'pipe',
    impact: 'the landing',
    phases: { riding: 'riding the pipe', air: 'in the air', landed: 'landed' },
    figures: [
      { label: 'speed', measure: 'speed', unit: 'km/h' },
      { label: 'height above the lip', measure: 'comHeight', unit: 'm' },
    ],
  },
  metric: {
    label: 'landing cost',
    symbol: 'E²',
    meaning:
      "E²: from the touchdown over 1 s, the mean of the squared angle between the board's normal and the snow's " +
      "plus the squared angle between the rider's long axis and the board's normal, in rad² (lower is a cleaner landing).",
    costText: landingCostText,
    windowTolerance: FIVE_DEGREES,
    toleranceText: squaredDegreesText(FIVE_DEGREES),
  },
  cameras: [
    { id: 'side', label: 'side' },
    { id: 'follow', label: 'follow' },
    { id: 'front', label: 'deck' },
  ],
  gallery: {
    dir: 'public/motions/halfpipe',
    manifest: 'gallery.json',
    slots: HALFPIPE_GALLERY_SLOTS,
    // the tricks not landed yet: each leaves the list as its motion lands as its code
    pending: THESIS_TRICKS.filter((code) => !HALFPIPE_GALLERY_SLOTS.some((s) => s.code === code && !s.bad)),
  },
  presets: {
    dir: 'presets/halfpipe',
    list: [{ name: 'first-air', title: 'ride at the wall and take off' }],
    guidedNote: 'on the thesis pipe at half speed',
    guided: 'first-air',
  },
};
