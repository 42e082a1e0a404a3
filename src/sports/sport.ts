/**
 * The sport seam, definition side: what a sport is as data and pure rules (its environment and the
 * choices of it, its palette of actions and which may follow which, the links that mark the
 * athlete's head, pelvis and supports, its words, camera framings and gallery). The motion
 * document, the stores and the UI read a sport only through this; it never loads cannon-es or
 * three, so every sport's definition can be in the main bundle. Its physics is the SportEngine
 * (engine.ts), its scenery the SportVenue (src/view/venues/).
 */
import type * as v from 'valibot';
import type { Phase } from '../sim/character/table';

/** One axis of a pad: the value at u in [0,1] is from + (to - from) u, in `unit`. */
export interface ActionAxis {
  readonly meaning: string;
  readonly unit: string;
  readonly from: number;
  readonly to: number;
}

/** One pad of the palette, as the palette and the document see it. */
export interface SportAction<Id extends string = string> {
  readonly id: Id;
  readonly label: string;
  readonly note: string;
  /** the step of the motion it belongs to (diving: stand, crouch, takeoff, aerial, extension) */
  readonly stage: string;
  /** the gains the character's joints take (table A's phases) */
  readonly phase: Phase;
  readonly x: ActionAxis | null;
  readonly y: ActionAxis | null;
}

/** One choice of environment the UI offers ("5 m", "big kicker"). */
export interface EnvironmentChoice<Env> {
  readonly label: string;
  readonly environment: Env;
}

/** Link names the shared code needs of the athlete, so none of it names a diver's links. */
export interface Landmarks {
  /** the link the view follows and the recognizer's "up" starts from (the pelvis) */
  readonly root: string;
  /** the highest link of the standing athlete (the head): somersaults are read on root -> head */
  readonly head: string;
  /** the links it stands on (the feet, the skis, a board) */
  readonly supports: readonly string[];
}

/** The fixed cameras of a sport's view; each frames the box of the motion for an environment. */
export interface CameraFraming {
  /** the view's framing (src/view/cameraFraming.ts) */
  readonly id: 'side' | 'front' | 'follow' | 'orbit';
  /** the camera's button, in the sport's words (where its venue puts that camera) */
  readonly label: string;
}

/** A motion file of the gallery and what it is meant to be. */
export interface GallerySlot {
  readonly file: string;
  /** the code the recognizer should give it */
  readonly code: string;
  /** a deliberately bad motion: which part of it is bad */
  readonly bad: string | null;
}

export interface SportGallery {
  /** the folder of its motion files, from the project's root */
  readonly dir: string;
  /** the manifest `npm run gallery` writes there */
  readonly manifest: string;
  readonly slots: readonly GallerySlot[];
  /**
   * codes whose gallery motion does not make its code yet (being re-authored): the conformance
   * suite holds every other slot to its code, and fails once one of these makes it, so the list
   * only shrinks
   */
  readonly pending: readonly string[];
}

/** The words the UI uses for the sport. */
export interface SportWords {
  /** "diver", "skier" */
  readonly athlete: string;
  /** the live phases the HUD names, by the worker's phase id */
  readonly phases: Readonly<Record<string, string>>;
  /** what a recognized motion is called ("dive", "jump") */
  readonly motion: string;
  /** what the environment choices choose ("platform", "kicker"): the chooser's name */
  readonly environment: string;
  /** the moment the motion is judged by, to watch for ("the entry", "the landing") */
  readonly impact: string;
  /** the live figures the HUD shows between the time and the rotation, in this order */
  readonly figures: readonly HudFigure[];
}

/** One live number of the HUD: which of the worker's measures, under what label, in which unit. */
export interface HudFigure {
  readonly label: string;
  /** the LiveStats field: the centre of mass's height above the sport's reference level, or its speed */
  readonly measure: 'comHeight' | 'speed';
  readonly unit: 'm' | 'm/s' | 'km/h';
}

/**
 * The optimizer's metric in the sport's words (its engine's SportMetric takes the label and the
 * tolerance from here): the symbol the panel writes before a cost, what it measures, and a cost
 * told with the angle or distance it amounts to.
 */
export interface MetricWords {
  readonly label: string;
  readonly symbol: string;
  readonly meaning: string;
  readonly costText: (cost: number) => string;
  /** in the cost's root's unit (rad, m): the timing window holds the values whose cost is within its square of the best */
  readonly windowTolerance: number;
  /** the tolerance's square in words, in its unit: "(5°)²", "(0.1 m)²" */
  readonly toleranceText: string;
}

/** A preset ("try this"): a motion to make on the pads, a sentence per press (src/motion/preset.ts). */
export interface SportPreset {
  /** its file's name, without .json */
  readonly name: string;
  /** the menu's words ("201A back dive straight") */
  readonly title: string;
}

export interface SportPresets {
  /** the folder of its preset files under public/ (`<dir>/<name>.json`) */
  readonly dir: string;
  /** in the order the "Try this" menu lists them */
  readonly list: readonly SportPreset[];
  /** the preset the guided first motion makes (one of the list's names) */
  readonly guided: string;
  /** where and how fast it is made, as the guide's offer says it ("on 5 m at a quarter of the speed") */
  readonly guidedNote: string;
}

export interface SportDefinition<Env = unknown, ActionId extends string = string> {
  readonly id: string;
  readonly title: string;
  readonly environment: {
    /** the valibot schema of the document's `environment` (a strict object, clear messages) */
    readonly schema: v.GenericSchema<unknown, Env>;
    readonly initial: Env;
    readonly choices: readonly EnvironmentChoice<Env>[];
    /** a fresh copy with its keys in canonical order (documents that are equal stringify alike) */
    readonly canonical: (env: Env) => Env;
    /** the choice's words for an environment ("5 m") */
    readonly label: (env: Env) => string;
  };
  /** in palette order */
  readonly actions: readonly SportAction<ActionId>[];
  /** the actions a motion may start with, at t = 0 */
  readonly startActions: readonly ActionId[];
  /** where on its pad the start is pressed when Start comes before any start action ([0,1]^2) */
  readonly startPoint: { readonly x: number; readonly y: number };
  /**
   * why this sequence of actions cannot be simulated, as "event 2: ..." (null when it can); with
   * the environment, also what the environment rules out (aerials: a start for the other kicker)
   */
  readonly sequenceProblem: (ids: readonly string[], environment?: Env) => string | null;
  readonly landmarks: Landmarks;
  readonly words: SportWords;
  readonly metric: MetricWords;
  readonly cameras: readonly CameraFraming[];
  readonly gallery: SportGallery;
  readonly presets: SportPresets;
}

/** An action's axis value in real units at u in [0,1]. */
export const axisValue = (axis: ActionAxis | null, u: number): number =>
  axis === null ? 0 : axis.from + (axis.to - axis.from) * u;
