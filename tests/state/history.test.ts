/** The undo/redo history: record, undo, redo, a new edit forgets the redo, the limit, a dropped edit. */
import { describe, expect, it } from 'vitest';
import {
  canRedo,
  canUndo,
  dropped,
  HISTORY_LIMIT,
  historyOf,
  recorded,
  redone,
  undone,
} from '../../src/state/history';

describe('history', () => {
  it('undoes and redoes every edit in order', () => {
    let h = historyOf(0);
    h = recorded(recorded(recorded(h, 1), 2), 3);
    expect(h.present).toBe(3);
    h = undone(undone(h));
    expect(h.present).toBe(1);
    expect(canRedo(h)).toBe(true);
    h = redone(h);
    expect(h.present).toBe(2);
    h = undone(undone(h));
    expect(h.present).toBe(0);
    expect(canUndo(h)).toBe(false);
    expect(undone(h)).toBe(h);
    h = redone(redone(redone(h)));
    expect(h.present).toBe(3);
    expect(redone(h)).toBe(h);
  });

  it('forgets what was undone when a new edit is recorded', () => {
    const h = recorded(undone(recorded(recorded(historyOf('a'), 'b'), 'c')), 'd');
    expect(h.present).toBe('d');
    expect(canRedo(h)).toBe(false);
    expect(undone(h).present).toBe('b');
  });

  it('keeps at most HISTORY_LIMIT edits to undo', () => {
    let h = historyOf(0);
    for (let i = 1; i <= HISTORY_LIMIT + 50; i++) h = recorded(h, i);
    expect(h.past.length).toBe(HISTORY_LIMIT);
    expect(h.past[0]).toBe(50);
  });

  it('drops a refused edit without making it redoable', () => {
    const h = dropped(recorded(historyOf(1), 2));
    expect(h.present).toBe(1);
    expect(canRedo(h)).toBe(false);
    expect(dropped(historyOf(1)).present).toBe(1);
  });

  it('never changes the history it is given', () => {
    const h = recorded(historyOf([1]), [2]);
    const copy = JSON.stringify(h);
    undone(h);
    redone(undone(h));
    recorded(h, [3]);
    expect(JSON.stringify(h)).toBe(copy);
  });
});
