/** Timeline edits: retiming keeps the order and whole ms, the first stand stays at 0, refusals change nothing. */
import { describe, expect, it } from 'vitest';
import {
  clampedTime,
  inserted,
  removed,
  repointed,
  retimed,
  sameEvents,
  sequenceOf,
} from '../../src/state/timelineEdits';
import type { MotionEventData } from '../../src/worker/protocol';

/** the rule of a dive on 5 m */
const rule = sequenceOf({ sport: 'diving', environment: { platform: 5 } });

const dive: MotionEventData[] = [
  { t: 0, action: 'stand-forward', x: 0.5, y: 0 },
  { t: 0.4, action: 'crouch-arms-up', x: 0.9, y: 0.2 },
  { t: 0.9, action: 'takeoff-forward', x: 0.4, y: 0.9 },
  { t: 1.3, action: 'tuck', x: 0.5, y: 0.5 },
];

describe('timeline edits', () => {
  it("follow the sport's own rule in its environment: a skier's start is the kicker's", () => {
    const jump: MotionEventData[] = [
      { t: 0, action: 'start-small', x: 0, y: 0.3 },
      { t: 5.2, action: 'crouch-arms-up', x: 0, y: 0 },
    ];
    const small = sequenceOf({ sport: 'aerials', environment: { kicker: 'small' } });
    expect(inserted(small, jump, 5.6, 'takeoff-forward', { x: 0.5, y: 0.5 })).toHaveProperty('events');
    expect(inserted(small, jump, 5.6, 'start-big', { x: 0.5, y: 0.5 })).toEqual({
      refused: 'event 3: "start big" (in-run) cannot follow "crouch arms-up" (crouch)',
    });
    // a diving action is no action of a jump
    expect(inserted(small, jump, 5.6, 'tuck', { x: 0, y: 0 })).toHaveProperty('refused');
    expect(inserted(rule, jump, 5.6, 'takeoff-forward', { x: 0, y: 0 })).toHaveProperty('refused');
  });

  it('retimes an event to whole milliseconds between its neighbours', () => {
    const r = retimed(rule, dive, 2, 0.7234);
    expect('events' in r && r.events[2].t).toBe(0.723);
    const early = retimed(rule, dive, 2, 0.1);
    expect('events' in early && early.events[2].t).toBe(0.401);
    const late = retimed(rule, dive, 2, 5);
    expect('events' in late && late.events[2].t).toBe(1.299);
    const last = retimed(rule, dive, 3, 9, 2.5);
    expect('events' in last && last.events[3].t).toBe(2.5);
    expect(clampedTime(dive, 0, 0.3)).toBe(0);
  });

  it('moves an event on its pad', () => {
    const r = repointed(rule, dive, 1, { x: 0.1, y: 0.3 });
    expect('events' in r && r.events[1]).toEqual({ t: 0.4, action: 'crouch-arms-up', x: 0.1, y: 0.3 });
  });

  it('refuses, with the reason, a deletion that breaks the sequence, and never changes its input', () => {
    const copy = structuredClone(dive);
    const r = removed(rule, dive, 2);
    expect('refused' in r && r.refused).toMatch(/event 3/);
    expect(removed(rule, dive, 9)).toEqual({ refused: 'there is no event 10' });
    expect(removed(rule, [dive[0]], 0)).toEqual({ refused: 'a motion needs at least its start' });
    expect(dive).toEqual(copy);
  });

  it('deletes an event whose removal leaves a valid dive', () => {
    const r = removed(rule, dive, 3);
    expect('events' in r && r.events.length).toBe(3);
  });

  it('compares events by time, action and point', () => {
    expect(sameEvents(dive, structuredClone(dive))).toBe(true);
    expect(sameEvents(dive, dive.slice(1))).toBe(false);
    const r = retimed(rule, dive, 1, 0.41);
    expect('events' in r && sameEvents(dive, r.events)).toBe(false);
  });
});

describe('inserting an action', () => {
  it('puts it in time order at whole ms, kept off its neighbours, or refuses it with the reason', () => {
    const r = inserted(rule, dive, 1.6004, 'straight-extend', { x: 0.2, y: 0.1 });
    expect('events' in r && r.events.map((e) => e.action)).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'takeoff-forward',
      'tuck',
      'straight-extend',
    ]);
    expect('events' in r && r.events[4]).toEqual({ t: 1.6, action: 'straight-extend', x: 0.2, y: 0.1 });
    const same = inserted(rule, dive, 1.3, 'straight-extend', { x: 0, y: 0 });
    expect('events' in same && same.events[4].t).toBe(1.301);
    expect(inserted(rule, dive, 0, 'tuck', { x: 0, y: 0 })).toEqual({
      refused: 'move the cursor past the start to insert an action',
    });
    const early = inserted(rule, dive, 0.2, 'tuck', { x: 0, y: 0 });
    expect('refused' in early && early.refused).toMatch(/^event 2: /);
  });
});
