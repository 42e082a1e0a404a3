/**
 * The fourteen aerial-ski actions of table B.2 as data, the passive rag doll of thesis 3.2.2
 * ("go limp") and the arm tilt that starts a twist in the air (not in B.2: the thesis's diving
 * twist, B.1, "right hand to head"), each added at the end: every other action keeps its place
 * and every motion its hash. Each maps a press at (x, y) in [0,1]^2 on
 * its button to a target pose (./pose.ts), the time to reach it, balance targets, the posture its
 * air drag is measured for and (takeoffs) the legs' effort; each states its stage, phase and what
 * x and y mean in real units.
 *
 * Which action may follow which (figure 5.7, "States of Ski Jumping", is missing from the thesis
 * text; derived from 5.4's six stages "in-run, crouch, takeoff, aerial positions, stretch for
 * landing and finish", read as diving's 5.3 is):
 *   in-run   -> crouch                     (the start is the first action, and only the first)
 *   crouch   -> crouch, takeoff
 *   takeoff  -> aerial, landing
 *   aerial   -> aerial, landing            (pike, tuck, layout, twist in any order)
 *   landing  -> landing, finish, aerial    (opening for the landing, then folding again, as diving's extension)
 *   finish   -> finish
 *   limp     -> limp, aerial, landing     (go limp in the air, from a takeoff, aerial or landing stretch;
 *                                          a limp skier may take control again)
 * (the tilt is an aerial position: it follows and is followed as the others are)
 *
 * The two starts name the kicker ("start for the big kicker"), and the motion's environment names
 * it too: a start for the other kicker than the environment's is refused, in words, by the
 * sequence check given the environment (the seam's `sequenceProblem(ids, environment)`), and by
 * the arena. The alternative reading, one start whose kicker the environment alone sets, would
 * drop a button of the table.
 */
import type { BalanceSettings } from '../../sim/control/balance';
import { LIMP_GRAVITY, LIMP_STIFFNESS } from '../../sim/control/limp';
import type { ActionAxis, SportAction } from '../sport';
import { START_POSITIONS, type KickerSize } from './data/site';
import { ARMS_FORWARD, SKIER_POSES, type ArmPose, type SkierPose } from './pose';
import type { Posture } from './snow';

export const AERIALS_ACTION_IDS = [
  'start-big',
  'start-small',
  'crouch-arms-up',
  'crouch-arms-down',
  'takeoff-forward',
  'takeoff-backward',
  'takeoff-twist-forward',
  'takeoff-twist-backward',
  'pike',
  'tuck',
  'layout',
  'twist',
  'landing',
  'finish',
  'go-limp',
  'tilt',
] as const;
export type AerialsActionId = (typeof AERIALS_ACTION_IDS)[number];

export type AerialsStage = 'in-run' | 'crouch' | 'takeoff' | 'aerial' | 'landing' | 'finish' | 'limp';

export const STAGE_SUCCESSORS: Readonly<Record<AerialsStage, readonly AerialsStage[]>> = {
  'in-run': ['crouch'],
  crouch: ['crouch', 'takeoff'],
  takeoff: ['aerial', 'landing', 'limp'],
  aerial: ['aerial', 'landing', 'limp'],
  landing: ['landing', 'finish', 'aerial', 'limp'],
  finish: ['finish'],
  limp: ['limp', 'aerial', 'landing'],
};

export interface AerialsCommand {
  readonly pose: SkierPose;
  /** s to reach the pose (the targets ease in and out, src/sim/control/pose.ts) */
  readonly duration: number;
  readonly balance: BalanceSettings;
  /** the drag area the skier's posture has (snow.ts FRONTAL_AREA) */
  readonly posture: Posture;
  /** takeoffs: the legs are driven with this fraction of their strength (0..1) instead of tracked */
  readonly legEffort?: number;
}

export interface AerialsAction extends SportAction<AerialsActionId> {
  readonly stage: AerialsStage;
  /** starts only: the kicker the start is for */
  readonly kicker?: KickerSize;
  /** the passive rag doll (thesis 3.2.2): no pose is tracked, x and y set gravity and joint stiffness */
  readonly passive?: true;
  /** the command for x and y in real units (see x and y) */
  readonly command: (x: number, y: number) => AerialsCommand;
}

/** m down the in-run from its top: x = 0 the single's start (site.ts startDistance), 1 the top */
const START_POSITION: ActionAxis = {
  meaning: 'start position (distance down the in-run from its top)',
  unit: 'm',
  from: START_POSITIONS[0].distanceDownM,
  to: 0,
};
const ARM_RAISE: ActionAxis = {
  meaning: 'angle of arm raise (elevation in front)',
  unit: 'deg',
  from: -30,
  to: 60,
};
const HIP_BEND: ActionAxis = { meaning: 'hip bend (flexion)', unit: 'deg', from: 40, to: 90 };
const KNEE_BEND: ActionAxis = { meaning: 'knee bend (flexion)', unit: 'deg', from: 10, to: 50 };
const WAIST_BEND: ActionAxis = {
  meaning: 'waist bend (negative: arched back)',
  unit: 'deg',
  from: -30,
  to: 30,
};
const WAIST_TWIST: ActionAxis = {
  meaning: 'waist twist (+ turns the chest to the left)',
  unit: 'deg',
  from: -60,
  to: 60,
};
/** 0 %: the legs only track the takeoff pose with the takeoff gains; 100 %: their full strength */
const STRENGTH: ActionAxis = {
  meaning: "strength of jump (of the legs' strength)",
  unit: '%',
  from: 0,
  to: 100,
};
const REACH_TIME: ActionAxis = { meaning: 'time to reach pose', unit: 's', from: 0.08, to: 0.6 };
const LANDING_HIP: ActionAxis = { meaning: 'hip bend (flexion)', unit: 'deg', from: 10, to: 90 };
const LANDING_KNEE: ActionAxis = { meaning: 'knee bend (flexion)', unit: 'deg', from: 10, to: 70 };
const ARM_POSITION: ActionAxis = {
  meaning: 'arm position (elevation to the side)',
  unit: 'deg',
  from: -60,
  to: 90,
};
/**
 * deg: the left arm's elevation in the side plane, the right arm's its negative (0: both out to
 * the sides, as the layout holds them)
 */
const ARM_TILT: ActionAxis = {
  meaning: 'arm tilt (+ the left arm over the head, the right down by the side)',
  unit: 'deg',
  from: -90,
  to: 90,
};
const FINISH_TIME: ActionAxis = { meaning: 'time to reach pose', unit: 's', from: 0.2, to: 1.5 };

const upright: BalanceSettings = { lean: 0, lateral: 'hip' };
const none: BalanceSettings = { lean: null, lateral: null };

/** The in-run's start: the in-run crouch (pose.ts), the arms raised in front by y. */
function start(id: AerialsActionId, label: string, note: string, kicker: KickerSize): AerialsAction {
  return {
    id,
    label,
    note,
    kicker,
    stage: 'in-run',
    phase: 'stance',
    x: START_POSITION,
    y: ARM_RAISE,
    command: (_distance, arms) => ({
      pose: { ...SKIER_POSES.inrun, arms: { ...ARMS_FORWARD, elevation: arms } },
      duration: 0.4,
      balance: upright,
      // the in-run pose is a crouch (knees 20 deg, trunk over them): its drag area is the crouch's
      posture: 'crouch',
    }),
  };
}

function crouch(id: AerialsActionId, label: string, note: string, arms: ArmPose): AerialsAction {
  return {
    id,
    label,
    note,
    stage: 'crouch',
    phase: 'stance',
    x: HIP_BEND,
    y: KNEE_BEND,
    command: (hip, knee) => ({
      pose: { hip, knee, waist: 10, neck: -10, arms },
      duration: 0.4,
      balance: upright,
      posture: 'crouch',
    }),
  };
}

interface TakeoffShape {
  readonly arms: ArmPose;
  /** deg: the knees' target (a backward takeoff extends them less, B.2) */
  readonly knee: number;
  /** x is the waist's bend, or its twist */
  readonly x: 'bend' | 'twist';
}

/**
 * A takeoff extends the legs at the lip (driven with `strength` of their might) and swings the
 * arms; x bends (+ forward) or twists the waist, and the hips follow a bend to lead the rotation.
 */
function takeoff(id: AerialsActionId, label: string, note: string, shape: TakeoffShape): AerialsAction {
  return {
    id,
    label,
    note,
    stage: 'takeoff',
    phase: 'takeoff',
    x: shape.x === 'bend' ? WAIST_BEND : WAIST_TWIST,
    y: STRENGTH,
    command: (xv, strength) => {
      const bend = shape.x === 'bend' ? xv : 0;
      return {
        pose: {
          hip: Math.max(0, bend),
          knee: shape.knee,
          waist: bend,
          waistTwist: shape.x === 'twist' ? xv : 0,
          waistSide: 0,
          neck: 0,
          arms: shape.arms,
        },
        duration: 0.2,
        balance: none,
        posture: 'standing',
        ...(strength > 0 ? { legEffort: strength / 100 } : {}),
      };
    },
  };
}

function aerial(
  id: AerialsActionId,
  label: string,
  note: string,
  x: ActionAxis | null,
  pose: (x: number) => SkierPose,
): AerialsAction {
  return {
    id,
    label,
    note,
    stage: 'aerial',
    phase: 'flight',
    x,
    y: REACH_TIME,
    command: (xv, time) => ({ pose: pose(xv), duration: time, balance: none, posture: 'standing' }),
  };
}

/** Arms reaching forward and up at takeoff (a forward jump leads with them). */
const FORWARD_SWING: ArmPose = { plane: -90, elevation: 60, elbow: 0 };
/** Arms swung back and up over the head (a back jump opens the chest to the sky). */
const BACKWARD_SWING: ArmPose = { plane: -60, elevation: 110, elbow: 0 };

/** Every joint angle 0 (arms out to the sides): the pose a limp body's passive springs pull toward. */
const RELAXED: SkierPose = {
  hip: 0,
  knee: 0,
  waist: 0,
  waistTwist: 0,
  waistSide: 0,
  neck: 0,
  arms: { plane: 0, elevation: 0, elbow: 0 },
};

export const AERIALS_ACTIONS: readonly AerialsAction[] = [
  start('start-big', 'start big', 'start for the big kicker', 'big'),
  start('start-small', 'start small', 'start for the small kicker', 'small'),
  crouch('crouch-arms-up', 'crouch arms-up', 'bring the arms to the front, for a forward takeoff', {
    plane: -90,
    elevation: 30,
    elbow: 10,
  }),
  crouch('crouch-arms-down', 'crouch arms-down', 'swing the arms down, for a backward takeoff', {
    plane: -60,
    elevation: -60,
    elbow: 10,
  }),
  takeoff('takeoff-forward', 'takeoff forward', 'extend hips and knees', {
    arms: FORWARD_SWING,
    knee: 0,
    x: 'bend',
  }),
  takeoff('takeoff-backward', 'takeoff backward', 'extend hips, swing the arms back', {
    arms: BACKWARD_SWING,
    knee: 10,
    x: 'bend',
  }),
  takeoff('takeoff-twist-forward', 'takeoff twist fwd', 'extend hips and knees while twisting the waist', {
    arms: FORWARD_SWING,
    knee: 0,
    x: 'twist',
  }),
  takeoff(
    'takeoff-twist-backward',
    'takeoff twist bwd',
    'as above, swing the arms back, less knee extension',
    { arms: BACKWARD_SWING, knee: 10, x: 'twist' },
  ),
  aerial('pike', 'pike', 'fold at the hips, legs straight', null, () => ({
    hip: 120,
    knee: 0,
    waist: 20,
    neck: 10,
    arms: { plane: -90, elevation: -20, elbow: 0 },
  })),
  aerial('tuck', 'tuck', 'knees to the chest', null, () => ({
    hip: 125,
    knee: 120,
    waist: 20,
    neck: 10,
    arms: { plane: -90, elevation: -10, elbow: 90 },
  })),
  aerial('layout', 'layout', 'body straight, arms extended to the sides', WAIST_BEND, (waist) => ({
    hip: 0,
    knee: 0,
    waist,
    waistTwist: 0,
    neck: 0,
    arms: { plane: 0, elevation: 0, elbow: 0 },
  })),
  aerial('twist', 'twist', 'body straight, arms brought to the body', null, () => ({
    hip: 0,
    knee: 0,
    waist: 0,
    neck: 0,
    arms: { plane: 0, elevation: -80, elbow: 0 },
  })),
  {
    id: 'landing',
    label: 'landing',
    note: 'stretch for the landing, the hips and knees softened to absorb it (A.4 landing gains)',
    stage: 'landing',
    phase: 'landing',
    x: LANDING_HIP,
    y: LANDING_KNEE,
    command: (hip, knee) => ({
      pose: { hip, knee, waist: 10, waistTwist: 0, waistSide: 0, neck: -10, arms: ARMS_FORWARD },
      duration: 0.3,
      balance: upright,
      posture: 'standing',
    }),
  },
  {
    id: 'finish',
    label: 'finish',
    note: 'stand up and raise the arms',
    stage: 'finish',
    phase: 'landing',
    x: ARM_POSITION,
    y: FINISH_TIME,
    command: (arms, time) => ({
      pose: { ...SKIER_POSES.standing, arms: { plane: -20, elevation: arms, elbow: 0 } },
      duration: time,
      balance: upright,
      posture: 'standing',
    }),
  },
  {
    id: 'go-limp',
    label: 'go limp',
    note: 'a passive rag doll in the air: x sets gravity, y the joints’ stiffness',
    stage: 'limp',
    phase: 'flight',
    passive: true,
    x: { ...LIMP_GRAVITY },
    y: { ...LIMP_STIFFNESS },
    // the pose is the relaxed one every joint springs toward (all angles 0: the inset shows it);
    // the simulation tracks no pose but makes the joints passive springs (src/sim/control/limp.ts).
    // A tumbling body's mean frontal area is nearer the upright one than the crouch's.
    command: () => ({ pose: RELAXED, duration: 0, balance: none, posture: 'standing' }),
  },
  /**
   * The twist started in the air (the tilt twist): one arm swung up over the head and the other
   * down, in the side plane, turn the body the other way about its chest-to-back axis while the
   * somersault's angular momentum stays where it was, so the long axis tilts off the plane of the
   * somersault and part of that momentum becomes twist; the twist action then brings the arms in
   * to twist faster. The twisting takeoffs twist the waist on the kicker, where the snow holds the
   * skis and takes the turn back: from the big kicker they leave with at most 4.3 N m s about the
   * long axis, 1.8 at 18 deg of twist (a full twist in each of two somersaults asks some 8;
   * tests/sports/aerials/tilt.test.ts), where the tilt gave the gallery's bFF 787 deg of twist and
   * its fF 394.
   */
  aerial(
    'tilt',
    'tilt',
    'one arm over the head, the other down: tilts the body to start a twist',
    ARM_TILT,
    (tilt) => ({
      hip: 0,
      knee: 0,
      waist: 0,
      waistTwist: 0,
      waistSide: 0,
      neck: 0,
      armL: { plane: 0, elevation: tilt, elbow: 0 },
      armR: { plane: 0, elevation: -tilt, elbow: 0 },
    }),
  ),
];

export const AERIALS_ACTION_BY_ID: ReadonlyMap<string, AerialsAction> = new Map(
  AERIALS_ACTIONS.map((a) => [a.id, a]),
);

/** Why `next` cannot follow `previous` on this kicker (null when it can). */
export function transitionProblem(
  previous: AerialsAction | null,
  next: AerialsAction,
  kicker: KickerSize | null,
): string | null {
  if (previous === null) {
    if (next.stage !== 'in-run') return `a jump starts with a start, not "${next.label}"`;
    if (kicker !== null && next.kicker !== kicker)
      return `"${next.label}" is the start for the ${next.kicker} kicker, and this jump is on the ${kicker} kicker`;
    return null;
  }
  if (!STAGE_SUCCESSORS[previous.stage].includes(next.stage))
    return `"${next.label}" (${next.stage}) cannot follow "${previous.label}" (${previous.stage})`;
  return null;
}

/** Why a sequence of actions is not a jump that can be simulated on `kicker` (null when it is). */
export function sequenceProblem(ids: readonly string[], kicker: KickerSize | null = null): string | null {
  let previous: AerialsAction | null = null;
  for (const [i, id] of ids.entries()) {
    const next = AERIALS_ACTION_BY_ID.get(id);
    if (!next) return `event ${i + 1}: unknown action "${id}"`;
    const problem = transitionProblem(previous, next, kicker);
    if (problem) return `event ${i + 1}: ${problem}`;
    previous = next;
  }
  return null;
}
