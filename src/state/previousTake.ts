/**
 * The previous take ("what if"): while one motion is refined, each new recording of it (an edit,
 * undo/redo, an optimizer's apply, a resimulation, a new online dive from the same platform)
 * replaces the current take, and the one it replaces is kept as the previous take, so the view can
 * draw it as a ghost beside the current one and the result card can set the two outcomes side by
 * side. Opening a different motion (a link, a file, a demo, the gallery, a dive on the other
 * platform) starts afresh: there is nothing to compare with. Pure transitions plus a small zustand
 * store; a take's frames are held by reference (the recording is never copied or changed here, and
 * React reads only the reports).
 */
import { sameSetting, type SportSetting } from '../sports';
import { createStore } from 'zustand/vanilla';
import type { SportReportOf } from '../sports/engines';
import type { MotionEventData } from '../worker/protocol';

/** A whole recording: frameCount frames every `interval` s from t = 0, each bodies * 7 numbers. */
export interface TakeRecording {
  readonly states: Float32Array;
  /** s between frames */
  readonly interval: number;
  readonly frameCount: number;
  readonly bodies: number;
}

/** One simulated take of a motion: its events, its recording and its outcome. */
export interface Take {
  /** where it happened: a take from another setting is another motion */
  readonly setting: SportSetting;
  readonly events: readonly MotionEventData[];
  readonly recording: TakeRecording;
  readonly report: SportReportOf;
}

/**
 * Why the recording on the timeline is replaced:
 *   refined: the same motion resimulated (an edit, undo/redo, an apply, Resimulate);
 *   retake:  a new online dive, which continues the motion when it is from the same platform;
 *   opened:  another motion (a link, a file, a demo, the gallery, a recent motion).
 */
export type TakeCause = 'refined' | 'retake' | 'opened';

export interface TakesState {
  /** the take on screen (the timeline's recording) */
  readonly current: Take | null;
  /** the take it replaced, while the same motion is refined */
  readonly previous: Take | null;
  /** the user's "Show previous take" choice (on until turned off) */
  readonly show: boolean;
}

export const noTakes = (): TakesState => ({ current: null, previous: null, show: true });

/** Whether `next` continues the motion of the current take, given why it replaces it. */
export function continuesMotion(s: TakesState, next: Take, cause: TakeCause): boolean {
  if (!s.current || cause === 'opened') return false;
  // a dive from the other platform (another setting) is another motion (the two could not be
  // drawn side by side)
  return sameSetting(s.current.setting, next.setting);
}

/** A new recording on the timeline: the current take becomes the previous one if it is the same motion. */
export function tookRecording(s: TakesState, next: Take, cause: TakeCause): TakesState {
  return { ...s, current: next, previous: continuesMotion(s, next, cause) ? s.current : null };
}

/** The ghost is drawn and the outcomes compared: there is a previous take and the user wants it. */
export const showsPrevious = (s: TakesState): boolean => s.show && s.previous !== null;

export const createTakeStore = () => createStore<TakesState>()(noTakes);
export type TakeStore = ReturnType<typeof createTakeStore>;
