/**
 * "Nothing is lost": the current motion and a short list of recent motions, kept in an injected
 * Storage-like object (localStorage in the app, a Map in tests). The current motion is saved as it
 * changes (the caller debounces) and restored after a reload; opening a link or a file first puts
 * the current motion at the top of the recent list, and replaces nothing if that fails. Everything
 * read back is validated and migrated like a link or a file; an entry that cannot be read gets a
 * message, the rest is kept, and its text is set aside rather than overwritten (a newer version
 * of the app may have written it). No method throws: failures come back as a problem message.
 */
import * as v from 'valibot';
import { motionJson, parseMotion, parseMotionJson, type MotionDocument } from './document';
import { messageOf } from './error';
import { isIsoDateTime } from './isoDateTime';

/** The part of the Web Storage interface this uses. */
export interface MotionStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** How many recent motions are kept, newest first. */
export const MAX_RECENT_MOTIONS = 20;
/** lines of problems a recent list gives at most: the rest are counted in the last */
const MAX_UNREADABLE_LINES = 5;

/** The storage keys. */
export const MOTION_STORAGE_KEYS = {
  /** the current motion: its canonical JSON */
  current: 'animation-palette.motion.current',
  /** the recent motions: a JSON array of { savedAt, motion }, newest first */
  recent: 'animation-palette.motion.recent',
  /** the text of a current motion that could not be read, set aside before it is replaced */
  unreadableCurrent: 'animation-palette.motion.current.unreadable',
  /** the text of a recent list that could not be read, set aside before it is replaced */
  unreadableRecent: 'animation-palette.motion.recent.unreadable',
} as const;

export interface RecentMotion {
  readonly motion: MotionDocument;
  /** when it went into the list: ISO 8601, "2025-03-01T12:30:00.000Z" */
  readonly savedAt: string;
}

export interface MotionLibraryState {
  /** the motion to restore, or null if none was saved (or it could not be read) */
  readonly current: MotionDocument | null;
  /** newest first, at most MAX_RECENT_MOTIONS */
  readonly recent: readonly RecentMotion[];
  /** one message for each thing that could not be read; everything else was kept */
  readonly problems: readonly string[];
}

export type LibraryResult = { readonly ok: true } | { readonly ok: false; readonly problem: string };

export type OpenResult =
  /** kept: the previous current motion, now at the top of the recent list (null if there was none or it was the same) */
  | { readonly ok: true; readonly kept: MotionDocument | null }
  | { readonly ok: false; readonly problem: string };

export interface MotionLibraryOptions {
  /** the clock for savedAt, ms since 1970 (default Date.now) */
  readonly now?: () => number;
}

/**
 * What makes a motion the same motion: its sport, environment and events in canonical JSON. The
 * metadata is left out, so the same dive with and without a trajectory hash, or renamed, is one
 * entry in the recent list, not two near-duplicates.
 */
const motionKey = (doc: MotionDocument): string => motionJson({ ...doc, meta: {} });

/** Whether two motions are the same dive (metadata aside). */
export const sameMotion = (a: MotionDocument, b: MotionDocument): boolean => motionKey(a) === motionKey(b);

/** A stored entry around its motion (the motion itself is checked by parseMotion). */
const EntrySchema = v.strictObject({
  savedAt: v.pipe(v.string(), v.check(isIsoDateTime)),
  motion: v.unknown(),
});

type Current =
  | { readonly kind: 'none' }
  | { readonly kind: 'readable'; readonly motion: MotionDocument }
  | { readonly kind: 'unreadable'; readonly text: string; readonly problem: string };

/** The recent list as stored: readable entries, and raw entries this version cannot read (kept, after the others). */
interface Recent {
  readonly entries: RecentMotion[];
  readonly unreadable: unknown[];
  readonly problems: string[];
  /** the stored text if the list as a whole could not be read */
  readonly unreadableText?: string;
}

export class MotionLibrary {
  private readonly now: () => number;

  constructor(
    private readonly storage: MotionStorage,
    options: MotionLibraryOptions = {},
  ) {
    this.now = options.now ?? Date.now;
  }

  /** What is saved: the current motion to restore, the recent list, and what could not be read. */
  load(): MotionLibraryState {
    const problems: string[] = [];
    let current: MotionDocument | null = null;
    try {
      const state = this.readCurrent();
      if (state.kind === 'readable') current = state.motion;
      if (state.kind === 'unreadable') {
        const restored = `the saved motion could not be restored (${state.problem})`;
        const setAside = this.attempt('set it aside', () => this.setAsideIfUnreadable(state));
        problems.push(
          setAside.ok
            ? `${restored}; its text was set aside under "${MOTION_STORAGE_KEYS.unreadableCurrent}"`
            : `${restored}; ${setAside.problem}`,
        );
      }
    } catch (error) {
      problems.push(`the saved motion could not be read from this browser (${messageOf(error)})`);
    }
    let recent: RecentMotion[] = [];
    try {
      const stored = this.readRecent();
      recent = stored.entries;
      problems.push(...stored.problems);
    } catch (error) {
      problems.push(`the recent motions could not be read from this browser (${messageOf(error)})`);
    }
    return { current, recent, problems };
  }

  /** The current motion as stored now (another tab may have saved it), or null when none is readable. */
  storedCurrent(): MotionDocument | null {
    try {
      const current = this.readCurrent();
      return current.kind === 'readable' ? current.motion : null;
    } catch {
      return null;
    }
  }

  /** Saves the current motion (call it, debounced, as the motion changes). */
  save(doc: MotionDocument): LibraryResult {
    return this.attempt('save the motion', () => {
      const json = motionJson(doc);
      this.setAsideIfUnreadable(this.readCurrent());
      this.makingRoom(() => this.storage.setItem(MOTION_STORAGE_KEYS.current, json));
    });
  }

  /**
   * Runs a write; if the storage refuses it (full), gives up the oldest recent motions one by one
   * and tries again: they go before the current motion does. Throws if even a recent list of one
   * (the newest) leaves no room.
   */
  private makingRoom(write: () => void): void {
    for (;;) {
      try {
        write();
        return;
      } catch (error) {
        // the newest recent motion stays: it may be the one just moved there to make way
        const stored = this.readRecent();
        if (stored.entries.length <= 1) throw error;
        this.storeRecent(stored, stored.entries.slice(0, -1));
      }
    }
  }

  /**
   * Makes doc (from a link, a file, a demo, the recent list) the current motion. The previous
   * current motion, if there is one and it is another dive, first goes to the top of the recent list;
   * if that fails nothing is replaced, and the problem comes back.
   */
  open(doc: MotionDocument): OpenResult {
    let kept: MotionDocument | null = null;
    const result = this.attempt('open the motion', () => {
      const previous = this.readCurrent();
      if (previous.kind === 'readable' && !sameMotion(previous.motion, doc)) {
        this.writeRecent(previous.motion);
        kept = previous.motion;
      }
      this.setAsideIfUnreadable(previous);
      this.makingRoom(() => this.storage.setItem(MOTION_STORAGE_KEYS.current, motionJson(doc)));
    });
    return result.ok ? { ok: true, kept } : result;
  }

  /** Puts doc at the top of the recent list (an equal motion already there moves up). */
  remember(doc: MotionDocument): LibraryResult {
    return this.attempt('keep the motion', () => this.writeRecent(parseMotion(doc)));
  }

  /** Takes every motion that is the same dive as doc out of the recent list. */
  forget(doc: MotionDocument): LibraryResult {
    return this.attempt('forget the motion', () => {
      const stored = this.readRecent();
      this.storeRecent(
        stored,
        stored.entries.filter((entry) => !sameMotion(entry.motion, doc)),
      );
    });
  }

  private attempt(what: string, action: () => void): LibraryResult {
    try {
      action();
      return { ok: true };
    } catch (error) {
      return { ok: false, problem: `could not ${what} in this browser (${messageOf(error)})` };
    }
  }

  /** The stored current motion; throws if the storage itself fails. */
  private readCurrent(): Current {
    const text = this.storage.getItem(MOTION_STORAGE_KEYS.current);
    if (text === null) return { kind: 'none' };
    try {
      return { kind: 'readable', motion: parseMotionJson(text) };
    } catch (error) {
      return { kind: 'unreadable', text, problem: messageOf(error) };
    }
  }

  private setAsideIfUnreadable(current: Current): void {
    if (current.kind === 'unreadable')
      this.storage.setItem(MOTION_STORAGE_KEYS.unreadableCurrent, current.text);
  }

  /** The stored recent list, each entry checked; throws if the storage itself fails. */
  private readRecent(): Recent {
    const empty = { entries: [], unreadable: [] };
    const text = this.storage.getItem(MOTION_STORAGE_KEYS.recent);
    if (text === null) return { ...empty, problems: [] };
    let list: unknown;
    try {
      list = JSON.parse(text);
    } catch (error) {
      return {
        ...empty,
        problems: [`the list of recent motions could not be read (not JSON: ${messageOf(error)})`],
        unreadableText: text,
      };
    }
    if (!Array.isArray(list)) {
      return {
        ...empty,
        problems: ['the list of recent motions could not be read (it is not a list)'],
        unreadableText: text,
      };
    }
    const recent: Recent = { entries: [], unreadable: [], problems: [] };
    list.forEach((raw: unknown, i) => {
      try {
        if (!v.is(EntrySchema, raw)) throw new Error('it is not { savedAt, motion }');
        // the cap holds on reading too: a list stored longer shows its newest only
        if (recent.entries.length < MAX_RECENT_MOTIONS)
          recent.entries.push({ savedAt: raw.savedAt, motion: parseMotion(raw.motion) });
      } catch (error) {
        recent.unreadable.push(raw);
        recent.problems.push(
          `recent motion ${i + 1} could not be read (${messageOf(error)}); it was left out`,
        );
      }
    });
    // many unreadable entries: one line for all, not one each (10,000 gave a notice of 868,892 characters)
    if (recent.problems.length > MAX_UNREADABLE_LINES) {
      const n = recent.problems.length;
      recent.problems.splice(
        MAX_UNREADABLE_LINES - 1,
        n,
        `${n - MAX_UNREADABLE_LINES + 1} more recent motions could not be read (${n} in all); they were left out, their text kept in the stored list`,
      );
    }
    return recent;
  }

  /** Puts doc first in the stored list, without any copy of the same dive further down. */
  private writeRecent(doc: MotionDocument): void {
    const stored = this.readRecent();
    const entry: RecentMotion = { savedAt: new Date(this.now()).toISOString(), motion: doc };
    this.storeRecent(stored, [entry, ...stored.entries.filter((e) => !sameMotion(e.motion, doc))]);
  }

  /** Writes entries, then the unreadable raw entries, up to MAX_RECENT_MOTIONS; an unreadable list is set aside first. */
  private storeRecent(stored: Recent, entries: readonly RecentMotion[]): void {
    if (stored.unreadableText !== undefined) {
      this.storage.setItem(MOTION_STORAGE_KEYS.unreadableRecent, stored.unreadableText);
    }
    const raw = entries.map(({ savedAt, motion }) => ({ savedAt, motion: JSON.parse(motionJson(motion)) }));
    // every unreadable entry is kept, after the readable ones the cap allows
    let kept = raw.slice(0, MAX_RECENT_MOTIONS);
    // full: the oldest go first, the newest (the motion being kept) last
    for (;;) {
      try {
        this.storage.setItem(MOTION_STORAGE_KEYS.recent, JSON.stringify([...kept, ...stored.unreadable]));
        return;
      } catch (error) {
        if (kept.length <= 1) throw error;
        kept = kept.slice(0, -1);
      }
    }
  }
}
