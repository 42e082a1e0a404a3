/**
 * The timeline's arithmetic: a time as a fraction of the track and back, the retiming keys (arrows
 * 10 ms, Shift 100 ms, Alt 1 ms), the cursor's keys (arrows 10 ms, PageUp/PageDown 250 ms, Home,
 * End) and the cursor's readable value.
 */

/** s the arrows move an event: Alt 1 ms, plain 10 ms, Shift 100 ms */
export function retimeStep(key: string, shift: boolean, alt: boolean): number | null {
  const sign =
    key === 'ArrowRight' || key === 'ArrowUp' ? 1 : key === 'ArrowLeft' || key === 'ArrowDown' ? -1 : 0;
  if (sign === 0) return null;
  return sign * (alt ? 0.001 : shift ? 0.1 : 0.01);
}

/** s the cursor moves a page */
export const CURSOR_PAGE = 0.25;
/** s the cursor moves with an arrow */
export const CURSOR_STEP = 0.01;

/** The cursor's time after a key, null when the key does not move it. */
export function cursorAfterKey(key: string, t: number, duration: number): number | null {
  const moved: Record<string, number> = {
    ArrowRight: t + CURSOR_STEP,
    ArrowUp: t + CURSOR_STEP,
    ArrowLeft: t - CURSOR_STEP,
    ArrowDown: t - CURSOR_STEP,
    PageUp: t + CURSOR_PAGE,
    PageDown: t - CURSOR_PAGE,
    Home: 0,
    End: duration,
  };
  const next = moved[key];
  return next === undefined ? null : Math.min(duration, Math.max(0, next));
}

/** The time under clientX on a track spanning `left` to `left + width` px. */
export function timeAtX(clientX: number, left: number, width: number, duration: number): number {
  if (!(width > 0)) return 0;
  return Math.min(1, Math.max(0, (clientX - left) / width)) * duration;
}

/** Where a time sits on the track, as a percentage of its width. */
export const trackPercent = (t: number, duration: number): string =>
  `${duration > 0 ? Math.min(100, Math.max(0, (t / duration) * 100)) : 0}%`;

/** "1.234 s" */
export const secondsText = (t: number): string => `${t.toFixed(3)} s`;
