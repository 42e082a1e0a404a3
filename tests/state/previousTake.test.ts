/**
 * The previous take: pure transitions (an edit, undo/redo and a same-platform online dive keep the
 * take they replace; another motion or a dive from the other platform leaves none), and the
 * offline refiner driving them with real recordings (a fake worker client that runs the worker's
 * own OfflineMotion in Node): an edit keeps the recording before it with its report, undo and redo
 * keep the take each replaces, opening another motion clears it, a refused edit changes nothing.
 */
import type { SportSetting } from '../../src/sports';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { motionOfSport, parseMotionJson } from '../../src/motion/document';
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import {
  continuesMotion,
  noTakes,
  showsPrevious,
  tookRecording,
  type Take,
} from '../../src/state/previousTake';
import { createOfflineStore } from '../../src/state/offlineStore';
import { createSessionStore } from '../../src/state/sessionStore';
import { characterGeometry } from '../../src/sim/character/geometry';
import { OfflineRefiner } from '../../src/ui/offlineRefiner';
import { OnlineSessionDriver } from '../../src/ui/onlineSession';
import type { ResimulationAnswer, SimulationClient } from '../../src/worker/client';
import { OfflineMotion, type Resimulation } from '../../src/worker/offline';
import type { MotionEventData } from '../../src/worker/protocol';

const take = (platform: 5 | 10, entryAngle: number): Take => ({
  setting: { sport: 'diving', environment: { platform } },
  events: [{ t: 0, action: 'stand-forward', x: 0.5, y: 0 }],
  recording: { states: new Float32Array(7), interval: 0.008, frameCount: 1, bodies: 1 },
  report: { code: '101B', entryAngle } as MotionReport,
});

describe('previous take transitions', () => {
  it('a refinement keeps the take it replaces; the next one moves it along', () => {
    const a = take(5, 14);
    const b = take(5, 4);
    const c = take(5, 9);
    let s = tookRecording(noTakes(), a, 'opened');
    expect(s).toMatchObject({ current: a, previous: null });
    expect(showsPrevious(s)).toBe(false);
    s = tookRecording(s, b, 'refined');
    expect(s).toMatchObject({ current: b, previous: a });
    expect(showsPrevious(s)).toBe(true);
    // an undo brings a back as a new recording: the take before it is b
    s = tookRecording(s, c, 'refined');
    expect(s).toMatchObject({ current: c, previous: b });
  });

  it('another motion opened leaves no previous take', () => {
    let s = tookRecording(tookRecording(noTakes(), take(5, 14), 'opened'), take(5, 4), 'refined');
    const other = take(5, 30);
    s = tookRecording(s, other, 'opened');
    expect(s).toMatchObject({ current: other, previous: null });
  });

  it('a new online dive continues the motion from the same platform only', () => {
    const a = take(10, 14);
    const s = tookRecording(noTakes(), a, 'opened');
    const again = take(10, 3);
    expect(continuesMotion(s, again, 'retake')).toBe(true);
    expect(tookRecording(s, again, 'retake').previous).toBe(a);
    const fromFive = take(5, 3);
    expect(continuesMotion(s, fromFive, 'retake')).toBe(false);
    expect(tookRecording(s, fromFive, 'retake').previous).toBeNull();
    // the first dive of all has nothing before it
    expect(tookRecording(noTakes(), again, 'retake').previous).toBeNull();
  });

  it('the "show" choice outlives the takes and hides the comparison', () => {
    let s = { ...tookRecording(noTakes(), take(5, 14), 'opened'), show: false };
    s = tookRecording(s, take(5, 4), 'refined');
    expect(s.show).toBe(false);
    expect(s.previous).not.toBeNull();
    expect(showsPrevious(s)).toBe(false);
  });
});

/** A worker client in Node: the worker's own OfflineMotion answers load and edit. */
function nodeClient(): SimulationClient {
  let motion: OfflineMotion | null = null;
  const answer = (requestId: number, result: Resimulation): ResimulationAnswer => ({
    type: 'resimulated',
    requestId,
    fromFrame: result.fromFrame,
    frameCount: motion!.recording.frameCount,
    steps: result.steps,
    frames: motion!.frames(result.fromFrame),
    report: result.report,
    geometry: characterGeometry(motion!.simulation.character),
  });
  let request = 0;
  const client = {
    on: () => () => {},
    load(setting: SportSetting, events: MotionEventData[]) {
      try {
        motion = new OfflineMotion(setting, events);
      } catch (err) {
        return Promise.resolve({ type: 'refused', reason: String(err) } as ResimulationAnswer);
      }
      return Promise.resolve(
        answer(++request, { fromFrame: 0, steps: motion.simulation.stepCount, report: motion.report() }),
      );
    },
    edit(events: MotionEventData[]) {
      try {
        return Promise.resolve(answer(++request, motion!.edit(events)));
      } catch (err) {
        return Promise.resolve({ type: 'refused', reason: String(err) } as ResimulationAnswer);
      }
    },
  };
  return client as unknown as SimulationClient;
}

const DIVE = motionOfSport(
  parseMotionJson(readFileSync('public/motions/diving/101b.json', 'utf8')),
  'diving',
);
const OTHER = motionOfSport(
  parseMotionJson(readFileSync('public/motions/diving/101a.json', 'utf8')),
  'diving',
);

describe('the refiner keeps the previous take', () => {
  it('edit, undo, redo, a refused edit, another motion', async () => {
    const session = createSessionStore();
    const client = nodeClient();
    const refiner = new OfflineRefiner(
      client,
      new OnlineSessionDriver(client, session),
      createOfflineStore(),
      session,
    );
    const takes = () => refiner.takes.getState();
    expect(await refiner.open({ sport: 'diving', environment: { platform: 5 } }, [...DIVE.events])).toBe(
      true,
    );
    const first = takes().current!;
    expect(first.report.code).toBe('101B');
    expect(takes().previous).toBeNull();

    // the last event (the extension) 100 ms later: a new outcome, the first take kept as it was
    const last = DIVE.events.length - 1;
    expect(await refiner.retime(last, DIVE.events[last].t + 0.1)).toBe(true);
    const edited = takes().current!;
    expect(takes().previous).toBe(first);
    expect((edited.report as MotionReport).entryAngle).not.toBe((first.report as MotionReport).entryAngle);
    expect(edited.recording.states).not.toBe(first.recording.states);
    expect(session.getState().report).toBe(edited.report);
    // the frames before the change are shared, the later ones differ
    const n = Math.min(first.recording.states.length, edited.recording.states.length);
    let differ = 0;
    for (let i = 0; i < n; i++) if (first.recording.states[i] !== edited.recording.states[i]) differ++;
    expect(differ).toBeGreaterThan(0);
    expect(first.recording.states[0]).toBe(edited.recording.states[0]);

    // undo: the original outcome again, the edited take before it; redo: the other way round
    expect(await refiner.undo()).toBe(true);
    expect(takes().current!.report.trajectoryHash).toBe(first.report.trajectoryHash);
    expect(takes().previous).toBe(edited);
    const undoneTake = takes().current;
    expect(await refiner.redo()).toBe(true);
    expect(takes().current!.report.trajectoryHash).toBe(edited.report.trajectoryHash);
    expect(takes().previous).toBe(undoneTake);

    // a refused edit (the takeoff deleted) keeps both takes
    const before = takes();
    expect(await refiner.remove(2)).toBe(false);
    expect(takes()).toBe(before);

    // another motion: nothing to compare with
    expect(await refiner.open({ sport: 'diving', environment: { platform: 5 } }, [...OTHER.events])).toBe(
      true,
    );
    expect(takes().previous).toBeNull();
    expect(takes().current!.events).toEqual(OTHER.events);

    // a new online dive from the same platform compares with it, from the other one it does not
    const shown = takes().current;
    expect(
      await refiner.open({ sport: 'diving', environment: { platform: 5 } }, [...DIVE.events], {}, 'retake'),
    ).toBe(true);
    expect(takes().previous).toBe(shown);
    expect(
      await refiner.open({ sport: 'diving', environment: { platform: 10 } }, [...DIVE.events], {}, 'retake'),
    ).toBe(true);
    expect(takes().previous).toBeNull();
  });
});
