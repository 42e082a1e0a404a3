/**
 * A jump resimulated from a snapshot replays bit for bit: the straight jump run once, then rewound
 * to the state before its takeoff and run on through the engine's runFrom, gives the same frames
 * (every number of every body's state), the same moments and the same contact log; a second run
 * from nothing gives them too.
 */
import { describe, expect, it } from 'vitest';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import type { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { STRAIGHT_JUMP } from './skierHelpers';

const frames = (s: AerialsSimulation) => {
  const r = s.recording;
  return Array.from(r.states.subarray(0, r.frameCount * 13 * r.bodies.length));
};
const contacts = (s: AerialsSimulation) => {
  const c = s.recording.contacts!;
  return Array.from(c.data.subarray(0, c.frameCount * c.stride));
};

describe('a jump resimulated from a snapshot', () => {
  it('replays the same frames, moments and contacts, bit for bit', () => {
    const env = { kicker: 'small' } as const;
    const until = { until: 7.2 };
    const first = AERIALS_ENGINE.simulate(env, STRAIGHT_JUMP, until);
    const s = first.simulation as unknown as AerialsSimulation;
    const states = frames(s);
    const moments = { ...s.recording.moments };
    const log = contacts(s);
    expect(s.recording.moments.lastSupportContact).toBeGreaterThan(5.6);

    s.restore(first.snapshots[2] as never);
    const snapshots = first.snapshots.slice(0, 2);
    AERIALS_ENGINE.runFrom(s, STRAIGHT_JUMP, 2, snapshots, 'finished');
    // runFrom runs to the motion's own end: compare the frames up to the first run's
    expect(frames(s).slice(0, states.length)).toEqual(states);
    expect(contacts(s).slice(0, log.length)).toEqual(log);
    for (const [k, t] of Object.entries(moments))
      if (t !== null && t <= 7.2) expect(s.recording.moments[k]).toBe(t);

    const again = AERIALS_ENGINE.simulate(env, STRAIGHT_JUMP, until)
      .simulation as unknown as AerialsSimulation;
    expect(frames(again)).toEqual(states);
    expect(again.recording.moments).toEqual(moments);
  });
});
