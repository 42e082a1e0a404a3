/**
 * The undo/redo history of the offline edits: the present value, the values before it (most recent
 * last) and the values undone (next to redo last). Pure: every change returns a new history.
 */

export interface History<T> {
  readonly past: readonly T[];
  readonly present: T;
  readonly future: readonly T[];
}

/** edits kept for undo at most (older ones are forgotten) */
export const HISTORY_LIMIT = 200;

export const historyOf = <T>(present: T): History<T> => ({ past: [], present, future: [] });

/** A new edit: the present goes to the past, and what was undone can no longer be redone. */
export const recorded = <T>(h: History<T>, next: T): History<T> => ({
  past: [...h.past, h.present].slice(-HISTORY_LIMIT),
  present: next,
  future: [],
});

export const canUndo = <T>(h: History<T>): boolean => h.past.length > 0;
export const canRedo = <T>(h: History<T>): boolean => h.future.length > 0;

export function undone<T>(h: History<T>): History<T> {
  if (!canUndo(h)) return h;
  return { past: h.past.slice(0, -1), present: h.past[h.past.length - 1], future: [...h.future, h.present] };
}

export function redone<T>(h: History<T>): History<T> {
  if (!canRedo(h)) return h;
  return {
    past: [...h.past, h.present],
    present: h.future[h.future.length - 1],
    future: h.future.slice(0, -1),
  };
}

/** The last edit taken back without a redo (an edit the worker refused after all). */
export function dropped<T>(h: History<T>): History<T> {
  if (!canUndo(h)) return h;
  return { past: h.past.slice(0, -1), present: h.past[h.past.length - 1], future: h.future };
}
