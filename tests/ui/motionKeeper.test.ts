/**
 * Two tabs on one storage, the race the browser test once lost: this tab's debounced save comes due
 * just after another tab saved over its motion, before the storage event telling it so has
 * arrived. The save must not land (the other tab's motion would be lost unseen): the tab is told
 * at once instead, as the storage event would have told it.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { MotionLibrary, type MotionStorage } from '../../src/motion/library';
import { parseMotionJson, type MotionDocument } from '../../src/motion/document';
import { createOfflineStore } from '../../src/state/offlineStore';
import { createSessionStore } from '../../src/state/sessionStore';
import { AUTOSAVE_DELAY_MS, MotionKeeper } from '../../src/ui/motionKeeper';
import { MOTION_STORAGE_KEYS } from '../../src/motion/library';
import { VALID } from '../motion/arbitraries';

const storage = (): MotionStorage => {
  const items = new Map<string, string>();
  return {
    getItem: (k) => items.get(k) ?? null,
    setItem: (k, v) => void items.set(k, v),
    removeItem: (k) => void items.delete(k),
  };
};

/** A tab: its keeper over the shared storage, with the motion open on its timeline. */
function tab(shared: MotionStorage, doc: MotionDocument) {
  const offline = createOfflineStore();
  const keeper = new MotionKeeper(new MotionLibrary(shared), offline, createSessionStore());
  keeper.keepBeforeOpening(doc);
  offline.setState({ active: true, history: { past: [], present: doc.events, future: [] } as never });
  return { offline, keeper };
}

const withEvent = (t: number): MotionDocument => ({
  ...VALID,
  events: [...VALID.events, { t, action: 'straight-extend', x: 0.5, y: 0.5 }],
});
const storedEvents = (s: MotionStorage) =>
  parseMotionJson(s.getItem(MOTION_STORAGE_KEYS.current)!).events.length;

afterEach(() => vi.useRealTimers());

describe('the motion keeper between two tabs', () => {
  it('does not save over a motion another tab saved a moment before; it says so instead', () => {
    vi.useFakeTimers();
    const shared = storage();
    const mine = withEvent(2.1);
    const a = tab(shared, mine);
    // an edit in this tab: its save is due in AUTOSAVE_DELAY_MS
    const edited = [...mine.events, { t: 2.5, action: 'straight-extend', x: 0.4, y: 0.4 }];
    a.offline.setState({ history: { past: [], present: edited, future: [] } as never });
    // meanwhile another tab opens its own motion (its storage event has not reached this tab yet)
    const theirs = withEvent(2.3);
    tab(shared, theirs);
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS + 1);
    expect(storedEvents(shared)).toBe(theirs.events.length);
    expect(a.offline.getState().otherTab?.events).toEqual(theirs.events);
  });

  it('goes on saving its own edits while no other tab writes', () => {
    vi.useFakeTimers();
    const shared = storage();
    const mine = withEvent(2.1);
    const a = tab(shared, mine);
    for (const t of [2.5, 2.6]) {
      const present = [
        ...a.offline.getState().history.present,
        { t, action: 'straight-extend', x: 0.4, y: 0.4 },
      ];
      a.offline.setState({ history: { past: [], present, future: [] } as never });
      vi.advanceTimersByTime(AUTOSAVE_DELAY_MS + 1);
      expect(storedEvents(shared)).toBe(present.length);
    }
    expect(a.offline.getState().otherTab).toBeNull();
  });
});
