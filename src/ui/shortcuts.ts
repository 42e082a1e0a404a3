/**
 * Every keyboard shortcut, listed once: the keyboard help (`?`, KeyboardHelp.tsx) shows this list,
 * and the page-wide keys (Alt+K, Alt+L, Alt+J, Alt+R, `?`) are dispatched from it, so what the help
 * says is what the keys do. Keys that belong to one control (a pad, the timeline's cursor and
 * markers) are handled there and listed here under that control, in its words.
 */
export type ShortcutCommand = 'play' | 'step-forward' | 'step-back' | 'restart' | 'help';

export interface Shortcut {
  /** as shown, e.g. "Alt+K" */
  readonly keys: string;
  /** the aria-keyshortcuts value of the control it presses, when one does */
  readonly aria?: string;
  readonly does: string;
  /** page-wide shortcuts name their command; a control's own keys have none */
  readonly command?: ShortcutCommand;
}

export interface ShortcutGroup {
  readonly where: string;
  readonly shortcuts: readonly Shortcut[];
}

export const SHORTCUT_GROUPS: readonly ShortcutGroup[] = [
  {
    where: 'anywhere on the page',
    shortcuts: [
      {
        keys: 'Alt+K',
        aria: 'Alt+K',
        command: 'play',
        does: 'play or pause: starts the live motion, or plays the recording on the timeline',
      },
      {
        keys: 'Alt+L',
        aria: 'Alt+L',
        command: 'step-forward',
        does: 'step forward: 16 ms of a paused live motion, or one frame of the recording',
      },
      { keys: 'Alt+J', aria: 'Alt+J', command: 'step-back', does: 'step back one frame of the recording' },
      {
        keys: 'Alt+R',
        aria: 'Alt+R',
        command: 'restart',
        does: 'restart: a new live motion (in the classroom view, watch the recording again)',
      },
      { keys: 'Ctrl+Z', does: 'undo the last edit of the recording' },
      { keys: 'Shift+Ctrl+Z or Ctrl+Y', does: 'redo' },
      { keys: '?', command: 'help', does: 'open this keyboard help' },
      { keys: 'Escape', does: 'close the keyboard help or the guided dive' },
    ],
  },
  {
    where: 'on a pad (Tab to it)',
    shortcuts: [
      { keys: 'Arrow keys', does: "move the pad's point by 0.05" },
      { keys: 'Shift+Arrow keys', does: "move the pad's point by 0.25" },
      { keys: 'Enter or Space', does: 'press the pad at its point' },
    ],
  },
  {
    where: "on the timeline's cursor",
    shortcuts: [
      { keys: 'Left or Right arrow', does: 'move the cursor 10 ms' },
      { keys: 'Page Up or Page Down', does: 'move the cursor 250 ms' },
      { keys: 'Home or End', does: 'go to the start or the end of the recording' },
    ],
  },
  {
    where: 'on an event marker of the timeline',
    shortcuts: [
      { keys: 'Left or Right arrow', does: 'retime the event by 10 ms (Shift: 100 ms, Alt: 1 ms)' },
      { keys: 'Delete', does: 'remove the event' },
    ],
  },
];

/** The page-wide command a key press asks for, or null (a key typed into a text field is its own). */
export function shortcutCommand(e: {
  readonly key: string;
  readonly code: string;
  readonly altKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly inTextField: boolean;
}): ShortcutCommand | null {
  if (e.ctrlKey || e.metaKey || e.inTextField) return null;
  if (!e.altKey) return e.key === '?' ? 'help' : null;
  // by the key's place (e.code): Alt+letter types another character on some layouts (Alt+K is ˚ on a Mac)
  const byCode: Record<string, ShortcutCommand> = {
    KeyK: 'play',
    KeyL: 'step-forward',
    KeyJ: 'step-back',
    KeyR: 'restart',
  };
  return byCode[e.code] ?? null;
}
