/**
 * A push by hand in the simulation core: it replays bit for bit (twice, and in a fresh process
 * through the CLI), it changes the whole body's momentum by its impulse within its step, in flight
 * (the centre of mass's velocity by J / M), and a push after the motion's end is not given.
 */
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseMotionFileText } from '../../src/motion/file';
import { serializeMotion, type MotionDocument, type PushEvent } from '../../src/motion/document';
import { simulateMotion } from '../../src/analysis/motionRun';
import { engineOf } from '../../src/sports/engines';
import { pushStep, stepWithPushes } from '../../src/sim/push';
import type { SportSimulation } from '../../src/sports/engine';
import { OnlineSession } from '../../src/worker/session';
import { OfflineMotion } from '../../src/worker/offline';
import type { SportSetting } from '../../src/sports';
import { recordingHash } from '../../src/sports/diving/analysis/report';
import { EventEvaluator, planOptimization } from '../../src/analysis/optimize';
import { runCli } from '../support/cli';

const gallery = (path: string): MotionDocument =>
  parseMotionFileText(readFileSync(`public/motions/${path}`, 'utf8'));

/** 105B, pushed on the left forearm 1.3 s in, in flight */
const PUSH: PushEvent = { t: 1.3, link: 'forearmL', point: [0, 0.05, 0.02], impulse: [8, 3, -20] };
const pushed = (doc: MotionDocument, pushes: PushEvent[]): MotionDocument =>
  ({ ...doc, pushes }) as MotionDocument;

/** kg m/s: the whole body's linear momentum */
function momentum(sim: SportSimulation): [number, number, number] {
  const p: [number, number, number] = [0, 0, 0];
  for (const l of sim.character.links) {
    p[0] += l.mass * l.body.velocity.x;
    p[1] += l.mass * l.body.velocity.y;
    p[2] += l.mass * l.body.velocity.z;
  }
  return p;
}

describe('a push by hand', () => {
  const dive = gallery('diving/105b.json');
  const plain = simulateMotion(dive).report.trajectoryHash;

  it('replays with the same hash twice and in a fresh process, and changes the trajectory', () => {
    const doc = pushed(dive, [PUSH]);
    const first = simulateMotion(doc).report.trajectoryHash;
    expect(simulateMotion(doc).report.trajectoryHash).toBe(first);
    expect(first).not.toBe(plain);
    const dir = mkdtempSync(join(tmpdir(), 'push-'));
    const file = join(dir, 'pushed.json');
    writeFileSync(file, serializeMotion(doc));
    const out = runCli('simulate', file);
    expect(out.status, out.stderr).toBe(0);
    expect(JSON.parse(out.stdout).trajectoryHash).toBe(first);
  });

  it.each([
    // N s: what else changes the momentum in the step differs with the push: nothing for the
    // diver; the skier's air drag, larger on the pushed, faster body (about 0.6 mN s here)
    ['diving', 'diving/105b.json', PUSH, 1e-7],
    [
      'aerials',
      'aerials/bl.json',
      { t: 7.2, link: 'chest', point: [0.02, 0.1, 0], impulse: [0, 30, 15] },
      2e-3,
    ],
  ] as const)(
    'changes the %s athlete’s momentum by its impulse within its step, in flight',
    (sport, path, push, within) => {
      const doc = gallery(path);
      const engine = engineOf(doc.sport);
      const run = (pushes: readonly PushEvent[]) => {
        const { simulation } = engine.simulate(doc.environment, doc.events, { until: push.t, pushes });
        expect(simulation.stepCount).toBe(pushStep(push.t));
        expect(engine.live.airborne(simulation)).toBe(true);
        const before = momentum(simulation);
        stepWithPushes(simulation);
        const after = momentum(simulation);
        return after.map((a, k) => a - before[k]);
      };
      const alone = run([]);
      const withPush = run([push]);
      const mass = engineOf(doc.sport).simulate(doc.environment, doc.events.slice(0, 1), { until: 0 })
        .simulation.character.totalMass;
      // the step's gravity is in both; the push adds exactly J (the joints' impulses are internal)
      for (let k = 0; k < 3; k++) {
        expect(Math.abs(withPush[k] - alone[k] - push.impulse[k])).toBeLessThan(within);
        // m/s: the centre of mass's velocity changes by J / M
        expect(Math.abs((withPush[k] - alone[k]) / mass - push.impulse[k] / mass)).toBeLessThan(
          within / mass,
        );
      }
      expect(sport).toBe(doc.sport);
    },
  );

  it('is given only at its step: one after the motion is over changes nothing', () => {
    const late = pushed(dive, [{ ...PUSH, t: 59 }]);
    expect(simulateMotion(late).report.trajectoryHash).toBe(plain);
  });

  it('given live (the worker’s session) replays as its document does', () => {
    const session = new OnlineSession(dive, dive.events[0]);
    const rest = dive.events.slice(1);
    for (const e of rest) {
      while (session.time < e.t - 1e-9) session.step();
      session.apply(e.action, e.x, e.y);
      // pushed live at 1.3 s, between the pike and the extension
      if (e.action === 'pike') {
        while (session.time < PUSH.t - 1e-9) session.step();
        const push = session.push(PUSH.link, [...PUSH.point], [...PUSH.impulse]);
        expect(push.t).toBeCloseTo(PUSH.t, 9);
      }
    }
    while (!session.over) session.step();
    const live = session.report().trajectoryHash;
    const doc = pushed(dive, [{ ...session.pushes[0] }]);
    expect(simulateMotion({ ...doc, events: session.events } as MotionDocument).report.trajectoryHash).toBe(
      live,
    );
    expect(live).not.toBe(plain);
    // refused live with the document's message, naming it; the session goes on
    expect(() => session.push('tail', [0, 0, 0], [1, 0, 0])).toThrow(/over/);
    const fresh = new OnlineSession(dive, dive.events[0]);
    expect(() => fresh.push('head', [0, 0, 0], [0, 0, 80])).toThrow(
      "the push's impulse is 80 N s, more than a hand's push (at most 60 N s)",
    );
    expect(() => fresh.push('tail', [0, 0, 0], [1, 0, 0])).toThrow(
      /^the push's link "tail" is not a link of the diver/,
    );
    expect(fresh.pushes).toEqual([]);
  });

  it('offline: added, moved and removed, each resimulation is the motion simulated whole', () => {
    const setting = { sport: dive.sport, environment: dive.environment } as SportSetting;
    const motion = new OfflineMotion(setting, dive.events);
    expect(recordingHash(motion.recording)).toBe(plain);
    const hashOf = (pushes: PushEvent[]) => simulateMotion(pushed(dive, pushes)).report.trajectoryHash;
    const added = { ...PUSH, point: [...PUSH.point], impulse: [...PUSH.impulse] } as PushEvent & {
      point: [number, number, number];
      impulse: [number, number, number];
    };
    motion.edit(dive.events, [added]);
    expect(recordingHash(motion.recording)).toBe(hashOf([added]));
    // an event edited after it keeps the push (the snapshot's resimulation gives it again)
    const later = dive.events.map((e, i) => (i === dive.events.length - 1 ? { ...e, t: e.t + 0.05 } : e));
    const r = motion.edit(later);
    expect(r.fromFrame).toBeGreaterThan(0);
    expect(recordingHash(motion.recording)).toBe(
      simulateMotion({ ...pushed(dive, [added]), events: later } as MotionDocument).report.trajectoryHash,
    );
    motion.edit(later, []);
    expect(recordingHash(motion.recording)).toBe(
      simulateMotion({ ...dive, events: later } as MotionDocument).report.trajectoryHash,
    );
    // a push out of range is refused, and the motion is as it was
    expect(() => motion.edit(later, [{ ...added, impulse: [0, 0, 61] }])).toThrow(
      "pushes[0].impulse is 61 N s, more than a hand's push (at most 60 N s)",
    );
    expect(() => new OfflineMotion(setting, dive.events, [{ ...added, link: 'skiL' }])).toThrow(
      /^pushes\[0\]\.link "skiL" is not a link of the diver/,
    );
  });

  it('is given in the optimizer’s samples as in the motion', () => {
    const setting = { sport: dive.sport, environment: dive.environment } as SportSetting;
    const last = dive.events.length - 1;
    const plan = planOptimization(setting, dive.events, last, 't', { samples: 3, pushes: [PUSH] });
    const evaluator = EventEvaluator.forPlan(plan);
    const engine = engineOf('diving');
    const whole = (pushes: readonly PushEvent[]) =>
      engine.metric.cost(
        simulateMotion(pushed(dive, [...pushes])).run.simulation.recording,
        dive.environment,
      );
    expect(evaluator.cost(plan.current)).toBe(whole([PUSH]));
    expect(whole([PUSH])).not.toBe(whole([]));
  });
});
