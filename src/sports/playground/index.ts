/**
 * The playground as a sport of the seam (src/sports/sport.ts), the setting of thesis chapter 3's
 * figures 3.2 and 3.3: the diver's body on flat ground beside a block and a tree, its palette of
 * kinematic actions (Stand, Walk, Point, Wave) and dynamic ones (Fall, Go limp), any of which may
 * follow any other through the four transitions, and its gallery. Data and pure rules only (no
 * cannon-es): the physics is ./engine.ts.
 */
import * as v from 'valibot';
import { got, record } from '../../motion/schema';
import type { SportDefinition } from '../sport';
import {
  PLAYGROUND_ACTIONS,
  PLAYGROUND_START_ACTIONS,
  sequenceProblem,
  type PlaygroundActionId,
} from './actions';
import { PLAYGROUND_LANDMARKS } from './landmarks';

/** The playground has one layout: the block ahead of the start, the tree ahead on the left. */
export interface PlaygroundEnvironment {
  readonly obstacles: 'block-and-tree';
}

export const PLAYGROUND_ENVIRONMENT_SCHEMA = record(
  { obstacles: v.picklist(['block-and-tree'] as const, (issue) => `must be "block-and-tree" ${got(issue)}`) },
  'an environment',
);

/** The gallery's motions (public/motions/playground), each with the code its recording shows. */
export const PLAYGROUND_GALLERY_SLOTS: readonly {
  readonly file: string;
  readonly code: string;
  readonly bad: null;
}[] = [
  { file: 'walk-fall-block.json', code: 'fall-on-block', bad: null },
  { file: 'walk-point-limp.json', code: 'limp', bad: null },
  { file: 'walk-turn.json', code: 'turn', bad: null },
];

export const PLAYGROUND: SportDefinition<PlaygroundEnvironment, PlaygroundActionId> = {
  id: 'playground',
  title: 'Playground (kinematic and dynamic actions)',
  environment: {
    schema: PLAYGROUND_ENVIRONMENT_SCHEMA,
    initial: { obstacles: 'block-and-tree' },
    choices: [{ label: 'block and tree', environment: { obstacles: 'block-and-tree' } }],
    canonical: ({ obstacles }) => ({ obstacles }),
    label: () => 'block and tree',
  },
  actions: PLAYGROUND_ACTIONS,
  startActions: PLAYGROUND_START_ACTIONS,
  // Stand has no x or y
  startPoint: { x: 0.5, y: 0.5 },
  sequenceProblem: (ids) => sequenceProblem(ids),
  landmarks: PLAYGROUND_LANDMARKS,
  words: {
    athlete: 'character',
    motion: 'motion',
    environment: 'layout',
    impact: 'the fall',
    phases: {
      kinematic: 'posed (kinematic)',
      simulated: 'simulated (dynamic); a kinematic action now cuts to its pose',
    },
    figures: [
      { label: 'speed', measure: 'speed', unit: 'm/s' },
      { label: 'COM height', measure: 'comHeight', unit: 'm' },
    ],
  },
  metric: {
    label: 'end distance from the block, squared',
    symbol: 'd²',
    meaning:
      "d²: the square of the character's root's distance on the ground from the block's centre at the end of the motion, in m² (lower ends nearer the block).",
    costText: (cost) => `${cost.toFixed(3)} m² (${Math.sqrt(cost).toFixed(2)} m from the block)`,
    // m: the end's distance within which the timing window holds
    windowTolerance: 0.1,
    toleranceText: '(0.1 m)²',
  },
  cameras: [
    { id: 'side', label: 'side' },
    { id: 'front', label: 'front' },
    { id: 'follow', label: 'follow' },
    { id: 'orbit', label: 'orbit' },
  ],
  gallery: {
    dir: 'public/motions/playground',
    manifest: 'gallery.json',
    slots: PLAYGROUND_GALLERY_SLOTS,
    pending: [],
  },
  presets: {
    dir: 'presets/playground',
    list: [{ name: 'first-walk', title: 'walk, then fall over the block' }],
    guidedNote: 'at half speed',
    guided: 'first-walk',
  },
};
