/**
 * Aerials as a sport definition (src/sports/aerials/index.ts) and its fourteen actions of table
 * B.2 with go limp and the tilt after them (actions.ts): the palette in the table's order with real units, the stage order of thesis
 * 5.4 and its words for a sequence that breaks it, the start for the other kicker refused, the
 * environment's schema with clear messages; and the engine's target poses for every action.
 */
import { describe, expect, it } from 'vitest';
import * as v from 'valibot';
import { AERIALS } from '../../../src/sports/aerials';
import { AERIALS_ACTIONS } from '../../../src/sports/aerials/actions';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import { startDistance } from '../../../src/sports/aerials/site';

describe('the aerials definition', () => {
  it('has the fourteen buttons of table B.2 in its order, then go limp and the tilt, each axis in real units', () => {
    expect(AERIALS_ACTIONS.map((a) => a.label)).toEqual([
      'start big',
      'start small',
      'crouch arms-up',
      'crouch arms-down',
      'takeoff forward',
      'takeoff backward',
      'takeoff twist fwd',
      'takeoff twist bwd',
      'pike',
      'tuck',
      'layout',
      'twist',
      'landing',
      'finish',
      'go limp',
      'tilt',
    ]);
    for (const a of AERIALS_ACTIONS)
      for (const axis of [a.x, a.y]) if (axis) expect(['m', 'deg', '%', 's', 'g']).toContain(axis.unit);
    const start = AERIALS_ACTIONS[1].x!;
    // x of the start: metres down the in-run, as site.ts startDistance reads it
    for (const u of [0, 0.5, 1])
      expect(start.from + (start.to - start.from) * u).toBeCloseTo(startDistance(u), 12);
    expect(AERIALS.startActions).toEqual(['start-big', 'start-small']);
    expect(AERIALS_ACTIONS.find((a) => a.id === 'landing')!.phase).toBe('landing');
  });

  it('follows the stages of thesis 5.4, and says why a sequence does not', () => {
    const ok = ['start-small', 'crouch-arms-down', 'takeoff-backward', 'tuck', 'layout', 'landing', 'finish'];
    expect(AERIALS.sequenceProblem(ok, { kicker: 'small' })).toBeNull();
    expect(AERIALS.sequenceProblem(['crouch-arms-up'])).toBe(
      'event 1: a jump starts with a start, not "crouch arms-up"',
    );
    expect(AERIALS.sequenceProblem(['start-small', 'takeoff-forward'])).toBe(
      'event 2: "takeoff forward" (takeoff) cannot follow "start small" (in-run)',
    );
    expect(AERIALS.sequenceProblem(['start-small', 'crouch-arms-up', 'start-small'])).toContain(
      'cannot follow',
    );
    expect(AERIALS.sequenceProblem(['start-big', 'crouch-arms-up'], { kicker: 'small' })).toBe(
      'event 1: "start big" is the start for the big kicker, and this jump is on the small kicker',
    );
    expect(AERIALS.sequenceProblem(['start-small', 'jump'])).toBe('event 2: unknown action "jump"');
  });

  it('reads its environment strictly, with clear messages', () => {
    const schema = AERIALS.environment.schema;
    expect(v.parse(schema, { kicker: 'big' })).toEqual({ kicker: 'big' });
    const bad = v.safeParse(schema, { kicker: 'huge' });
    expect(bad.success).toBe(false);
    expect(bad.issues![0].message).toContain('must be "small" or "big"');
    expect(v.safeParse(schema, { kicker: 'small', platform: 5 }).success).toBe(false);
    expect(AERIALS.environment.choices.map((c) => c.label)).toEqual(['small kicker', 'big kicker']);
    expect(AERIALS.environment.label({ kicker: 'big' })).toBe('big kicker');
    expect(AERIALS.words.athlete).toBe('skier');
    // the twelve thesis jumps: those authored are good slots (gallery.test.ts), the rest pending;
    // the bad bFF landing is a slot of its own
    const good = AERIALS.gallery.slots.filter((s) => !s.bad);
    expect(good.length + AERIALS.gallery.pending.length).toBe(12);
  });

  it('gives every action a target pose at the corners of its pad', () => {
    for (const a of AERIALS_ACTIONS)
      for (const [x, y] of [
        [0, 0],
        [1, 1],
      ]) {
        const pose = AERIALS_ENGINE.targetPose(a.id, x, y, []);
        for (const value of Object.values(pose)) expect(Number.isFinite(value)).toBe(true);
        expect(Object.keys(pose).length).toBeGreaterThan(5);
      }
  });
});
