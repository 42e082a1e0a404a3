/**
 * The takeoff analysis on constructed cases (a synthetic flight with a hand-written contact log:
 * what the analysis must call each one), and on simulated dives: the new user's back "takeoff" that
 * only pivots off the platform, and the contact log's replay from a snapshot.
 */
import { describe, expect, it } from 'vitest';
import { CONTACT_FRAME_HEADER, CONTACT_SLOT, type ContactFrames } from '../../src/sim/contactLog';
import type { Recording } from '../../src/sim/recording';
import { analyzeTakeoff, FROM_FEET_SHARE, MAX_FORCE_BW } from '../../src/sports/diving/analysis/takeoff';
import { simulateMotion } from '../../src/analysis/motionRun';
import { motionOfSport, parseMotion } from '../../src/motion/document';

const parseDivingMotion = (input: unknown) => motionOfSport(parseMotion(input), 'diving');
import { runEvents, simulateDive } from '../../src/sports/diving/simulateDive';
import { stepOf } from '../../src/sports/runEvents';
import { syntheticDive, steadyRotation } from './syntheticDive';

const GROUPS = ['soles', 'shins', 'others'];
const SURFACES = ['top', 'edge', 'front face'];
/** N s and N m s a frame: [jx, jy, jz, angular x, y, z] */
type Push = Partial<Record<`${string}/${string}`, readonly number[]>>;

/** A recording flying a parabola from (0, 6, 0) at `v0`, with contacts in the frames given. */
function withContacts(v0: [number, number, number], frames: Record<number, Push>): Recording {
  const rec = syntheticDive({
    somersault: steadyRotation(3, 1.2),
    com0: [0, 6, 0],
    comVelocity0: v0,
    duration: 1.4,
  });
  const stride = CONTACT_FRAME_HEADER + GROUPS.length * SURFACES.length * CONTACT_SLOT;
  const data = new Float64Array(stride * rec.frameCount);
  for (const [frame, push] of Object.entries(frames)) {
    const k = Number(frame);
    data[k * stride] = 10;
    for (const [slot, values] of Object.entries(push)) {
      const [g, s] = slot.split('/');
      const o =
        k * stride +
        CONTACT_FRAME_HEADER +
        (GROUPS.indexOf(g) * SURFACES.length + SURFACES.indexOf(s)) * CONTACT_SLOT;
      values!.forEach((v, i) => (data[o + i] = v));
    }
  }
  const contacts: ContactFrames = {
    groups: GROUPS,
    surfaces: SURFACES,
    stride,
    data,
    frameCount: rec.frameCount,
  };
  return { ...rec, contacts };
}

/** frames 1..n each with the same contacts */
const stance = (n: number, push: Push, from = 1): Record<number, Push> =>
  Object.fromEntries(Array.from({ length: n }, (_, i) => [from + i, push]));

/** a push of about 2.3 body weights over 10 ms frames, turning forward */
const SOLES: Push = { 'soles/top': [0, 20, 2, 1, 0, 0] };

describe('the takeoff analysis on constructed cases', () => {
  it('a clean standing jump from the soles is a real takeoff', () => {
    const t = analyzeTakeoff(withContacts([0, 3, 1], stance(3, SOLES)), 1.4);
    expect(t.problem).toBeNull();
    expect(t.fromFeet).toBe(true);
    expect(t.soleVerticalShare).toBe(1);
    expect(t.soleAngularShare).toBe(1);
    expect(t.peakForce).toBeLessThan(MAX_FORCE_BW);
    expect(t.verticalSpeed).toBeGreaterThan(2.5);
    expect(t.rise).toBeGreaterThan(0.3);
  });

  it('a push that the shins give on the platform edge is named for what it is', () => {
    const shins: Push = { 'soles/top': [0, 10, 0, 0.5, 0, 0], 'shins/edge': [0, 20, 0, 1, 0, 0] };
    const t = analyzeTakeoff(withContacts([0, 3, 1], stance(3, shins)), 1.4);
    expect(t.fromFeet).toBe(false);
    expect(t.soleVerticalShare).toBeLessThan(FROM_FEET_SHARE);
    expect(t.problem).toMatch(/shins struck the platform’s edge/);
    expect(t.hint).toBeTruthy();
  });

  it('feet that kick the front face are named', () => {
    const kick: Push = { 'soles/top': [0, 10, 0, 0.2, 0, 0], 'soles/front face': [0, 0, 30, 1, 0, 0] };
    const t = analyzeTakeoff(withContacts([0, 3, 1], stance(3, kick)), 1.4);
    expect(t.problem).toMatch(/front face/);
  });

  it('a pivot off the toes with no jump is a fall, not a takeoff', () => {
    const t = analyzeTakeoff(withContacts([0, 0.2, 0.6], stance(3, SOLES)), 1.4);
    expect(t.soleVerticalShare).toBe(1);
    expect(t.fromFeet).toBe(false);
    expect(t.problem).toMatch(/fell off the platform without jumping/);
  });

  it('a hop before the last push is named, and its length measured', () => {
    const frames = { ...stance(3, SOLES), ...stance(3, SOLES, 7) };
    const t = analyzeTakeoff(withContacts([0, 3, 1], frames), 1.4);
    expect(t.hop).toBeCloseTo(0.03, 6);
    expect(t.problem).toMatch(/hopped \(off the platform 30 ms\)/);
  });

  it('a body that hits the platform on its way down struck it: the takeoff is the push before', () => {
    // frame 120 (1.2 s): the centre of mass is 0.46 + 3.6 - 7.06 m below where it stood
    const frames = { ...stance(3, SOLES), 120: { 'soles/top': [0, 5, 0, 0, 0, 0] } };
    const t = analyzeTakeoff(withContacts([0, 3, 1], frames), 1.4);
    expect(t.takeoffTime).toBeCloseTo(0.03, 9);
    expect(t.hop).toBe(0);
    expect(t.struck).toBeCloseTo(0.01, 9);
    expect(t.problem).toMatch(/hit the platform after leaving it/);
  });

  it('a push stronger than legs can make is named', () => {
    const slam: Push = { 'soles/top': [0, 60, 0, 1, 0, 0] };
    const t = analyzeTakeoff(withContacts([0, 3, 1], stance(3, slam)), 1.4);
    expect(t.peakForce).toBeGreaterThan(MAX_FORCE_BW);
    expect(t.problem).toMatch(/body weights, more than legs can make/);
  });
});

/** the back dive a new user made (issue 9): a "takeoff" that pivots off the platform */
const NEW_USER_BACK_DIVE = parseDivingMotion({
  version: 3,
  sport: 'diving',
  environment: { platform: 5 },
  meta: {},
  events: [
    { t: 0, action: 'stand-backward', x: 0.2, y: 0.6 },
    { t: 0.4, action: 'crouch-arms-down', x: 0.1, y: 0.25 },
    { t: 0.9, action: 'takeoff-backward', x: 0.3, y: 0.75 },
    { t: 1.75, action: 'straight-extend', x: 0.5, y: 0.5 },
  ],
});

describe('the takeoff analysis on simulated dives', () => {
  it("the new user's back dive is not a real takeoff, and the dive is not valid", () => {
    const { report } = simulateMotion(NEW_USER_BACK_DIVE);
    expect(report.takeoff?.fromFeet).toBe(false);
    expect(report.problem).toMatch(/^not a real takeoff: /);
    expect(report.valid).toBe(false);
    expect(report.name).toMatch(/^not a valid dive: not a real takeoff/);
  });

  it.each([5, 10] as const)('a lone stand that topples in from %i m is a fall, not a dive', (platform) => {
    // issue 9: a topple from 10 m was named 102A; issue 16: a lone stand at (0, 1) a valid 5421D
    const lone = parseDivingMotion({
      version: 3,
      sport: 'diving',
      environment: { platform },
      meta: {},
      // leaning 12 deg, the centre of mass ahead of the toes: flat feet cannot hold it
      events: [{ t: 0, action: 'stand-forward', x: 1, y: platform === 5 ? 1 : 0.5 }],
    });
    const { report } = simulateMotion(lone);
    expect(report.valid).toBe(false);
    expect(report.problem).toBe('not a real takeoff: the diver fell off the platform without jumping');
  });

  it('the contact log replays bit for bit from a snapshot, as the recording does', () => {
    const input = { platform: 5 as const, events: NEW_USER_BACK_DIVE.events };
    const run = simulateDive(input);
    const log = run.simulation.recording.contacts!;
    const whole = log.data.slice(0, log.frameCount * log.stride);
    const endStep = run.simulation.stepCount;
    for (const i of [1, 2, 3]) {
      run.simulation.restore(run.snapshots[i]);
      expect(run.simulation.stepCount).toBe(stepOf(input.events[i].t));
      runEvents(run.simulation, input.events, i, run.snapshots, endStep, 'end');
      expect(log.data.slice(0, log.frameCount * log.stride)).toEqual(whole);
    }
  });
});
