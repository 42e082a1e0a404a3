/**
 * The half-pipe on the seam: the gallery's back grabs are recognized as back grabs (the left hand on
 * the heel edge, held), above the lip, one landed and one a crash, upside down on its hands (thesis
 * figure 5.19), its front grab as a front grab, landed, its back 360 as a backside 360 and its back
 * 360 with grab as one with the left hand on the heel edge, both landed; a hand's touch shorter
 * than the minimum hold is no grab; a run resimulated from its take-off's snapshot gives the same
 * trajectory, bit for bit; the trick's names from spin, direction and grab; a run that never leaves
 * the snow is no trick. The spin is read about the board's own normal (analysis.ts): the back
 * grab's recording with its board turned once about its take-off normal (horizontal, the wall's, at
 * the lip) through the air reads 360, where the vertical's reading (the first one) read none.
 */
import { describe, expect, it } from 'vitest';
import { Quaternion, Vec3 } from 'cannon-es';
import { STATE_STRIDE, type Recording } from '../../../src/sim/recording';
import { recordingHash } from '../../../src/sim/recordingHash';
import { HALFPIPE_ENGINE, type HalfpipeReport } from '../../../src/sports/halfpipe/engine';
import { analyzeRun, GRAB_MIN_HOLD, trickName } from '../../../src/sports/halfpipe/analysis';
import type { HalfpipeSimulation } from '../../../src/sports/halfpipe/simulation';
import { simulatedFile } from '../../support/simulated';

const GALLERY = 'public/motions/halfpipe';

describe('the half-pipe engine', () => {
  it('recognizes the gallery back grab: left hand on the heel edge, above the lip, crashed upside down', () => {
    const { run, report } = simulatedFile(`${GALLERY}/back-grab-crash.json`);
    const r = report as HalfpipeReport;
    // measured: 1.22 s in the air from 1.151 s, 0.89 m above the lip, -24 deg about the board's
    // normal (named none; -38 about the vertical), the grab held 0.50 s; 177 deg from upright, on its hands at the touchdown (on
    // its head before the takeoff held no lean and the landing set the board in the air; taken off
    // at 0.78 s, x 0.25, once the takeoff held the lean it has, it spun a back 180 with grab: the
    // file's takeoff is now at 0.80 s, x 0.35)
    expect(r.code).toBe('back-grab');
    expect(r.grab).toMatchObject({ hand: 'left', edge: 'heel' });
    expect(r.grab!.held).toBeGreaterThan(0.3);
    expect(r.amplitude!).toBeGreaterThan(0.5);
    expect(r.spinNamed).toBe(0);
    expect(r.landed).toBe(false);
    expect(r.inverted).toBe(true);
    expect(r.crashPart).toBe('hands');
    expect(r.problemKind).toBe('crash');
    const verdict = HALFPIPE_ENGINE.verdict(run.simulation.recording, { pipe: 'thesis' });
    expect(verdict).toMatchObject({ code: 'back-grab', valid: false, problem: { kind: 'crash' } });
    // the landing metric of a crash is the worst
    expect(HALFPIPE_ENGINE.metric.cost(run.simulation.recording, { pipe: 'thesis' })).toBe(
      HALFPIPE_ENGINE.metric.worst,
    );
  });

  it('recognizes the gallery back and front grabs, landed: the left hand on the heel edge, the right on the toe edge', () => {
    // measured: the back grab 0.82 m above the lip, -49 deg about the board's normal (-12 about the
    // vertical), held 0.30 s, landing cost 0.085 rad^2; the front grab 0.81 m, -33 deg (-7), held
    // 0.32 s, 0.147
    for (const [file, code, grab, held] of [
      ['back-grab.json', 'back-grab', { hand: 'left', edge: 'heel' }, 0.2],
      ['front-grab.json', 'front-grab', { hand: 'right', edge: 'toe' }, 0.2],
    ] as const) {
      const r = simulatedFile(`${GALLERY}/${file}`).report as HalfpipeReport;
      expect(r.code).toBe(code);
      expect(r.grab).toMatchObject(grab);
      expect(r.grab!.held).toBeGreaterThan(held);
      expect(r.amplitude!).toBeGreaterThan(0.5);
      expect(r.landed).toBe(true);
      expect(r.problemKind).toBeNull();
      expect(r.spinNamed).toBe(0);
    }
  });

  it("reads the spin about the board's normal: a turn about the wall's normal at the lip is a 360", () => {
    const { run } = simulatedFile(`${GALLERY}/back-grab.json`);
    const recorded = run.simulation.recording;
    const straight = analyzeRun(recorded, 'thesis');
    /** the recording with the board turned `turns` times about its take-off normal through the air */
    const turned = (turns: number): Recording => {
      const rec = { ...recorded, states: recorded.states.slice(), moments: { ...recorded.moments } };
      const board = rec.bodies.findIndex((b) => b.name === 'board');
      const at = (k: number) => (k * rec.bodies.length + board) * STATE_STRIDE;
      const from = Math.round(straight.takeoff! / rec.frameInterval);
      const to = Math.round(straight.touchdown! / rec.frameInterval);
      const s = rec.states;
      const q0 = new Quaternion(s[at(from) + 3], s[at(from) + 4], s[at(from) + 5], s[at(from) + 6]);
      const normal = q0.vmult(new Vec3(0, 1, 0));
      const rate = (turns * 2 * Math.PI) / ((to - from) * rec.frameInterval);
      for (let k = from; k <= to; k++) {
        const q = new Quaternion().setFromAxisAngle(normal, rate * (k - from) * rec.frameInterval).mult(q0);
        s.set([q.x, q.y, q.z, q.w], at(k) + 3);
        s.set([rate * normal.x, rate * normal.y, rate * normal.z], at(k) + 10);
      }
      return rec;
    };
    // the normal leaves horizontal (the wall's at the lip): about the vertical this is no turn at all
    const back = analyzeRun(turned(-1), 'thesis');
    expect(back.spinDegrees!).toBeCloseTo(-360, 0);
    expect(back.spinNamed).toBe(360);
    // riding up the wall nose first, clockwise about its own up is backside (a regular rider)
    expect(back.direction).toBe('backside');
    expect(back.code!.startsWith('back-360')).toBe(true);
    const front = analyzeRun(turned(1), 'thesis');
    expect(front.direction).toBe('frontside');
    expect(front.code!.startsWith('front-360')).toBe(true);
  });

  it('recognizes the gallery back 360 and back 360 with grab, landed: backside about the board normal, ridden away', () => {
    // measured: the back 360 -398 deg about the board's normal in 1.20 s of air, 0.96 m above the
    // lip, landing cost 0.91 rad^2 (the board touches 2.9 m up the wall heading 23 deg from tail
    // first); the back 360 with grab -376 deg in 1.19 s, 0.77 m above the lip, the left hand on the
    // heel edge 0.25 s (pressed 0.10 s after leaving, let go at the top), landing cost 0.67 rad^2,
    // the rider up to 54 deg from the board in the second after the touchdown
    for (const [file, code, grab] of [
      ['back-360.json', 'back-360', null],
      ['back-360-grab.json', 'back-360-grab', { hand: 'left', edge: 'heel' }],
    ] as const) {
      const r = simulatedFile(`${GALLERY}/${file}`).report as HalfpipeReport;
      expect(r.code).toBe(code);
      expect(r.spinNamed).toBe(360);
      expect(r.direction).toBe('backside');
      expect(Math.abs(r.spinDegrees! + 360)).toBeLessThan(45);
      expect(r.amplitude!).toBeGreaterThan(0.5);
      if (grab === null) expect(r.grab).toBeNull();
      else {
        expect(r.grab).toMatchObject(grab);
        // held, not brushed: twice the shortest hold the recognizer reads as a grab
        expect(r.grab!.held).toBeGreaterThanOrEqual(2 * GRAB_MIN_HOLD);
      }
      expect(r.landed).toBe(true);
      expect(r.problemKind).toBeNull();
    }
  });

  it('reads a hand that only touches an edge as no grab (GRAB_MIN_HOLD)', () => {
    // the front grab as first authored: the right hand on the toe edge for 0.03 s, landed
    const touch = HALFPIPE_ENGINE.simulate({ pipe: 'thesis' }, [
      { t: 0, action: 'crouch-left', x: 0, y: 0.0112 },
      { t: 0.7815, action: 'takeoff', x: 0.5211, y: 0.2 },
      { t: 1.4833, action: 'grab-front', x: 0, y: 0.3891 },
      { t: 1.7776, action: 'landing', x: 0.4086, y: 0.4741 },
    ]);
    const r = HALFPIPE_ENGINE.report(touch.simulation.recording, { pipe: 'thesis' }, 1, 0) as HalfpipeReport;
    expect(GRAB_MIN_HOLD).toBe(0.1);
    expect(r.grab).toBeNull();
    expect(r.code).toBe('straight-air');
    expect(r.landed).toBe(true);
  });

  it('resimulates from the take-off press to the same trajectory, bit for bit', () => {
    const events = [
      { t: 0, action: 'crouch-left', x: 0, y: 0.5 },
      { t: 0.78, action: 'takeoff', x: 0.25, y: 0.2 },
      { t: 1.5, action: 'landing', x: 0.3, y: 0.5 },
    ];
    const env = { pipe: 'thesis' } as const;
    const first = HALFPIPE_ENGINE.simulate(env, events);
    const hash = recordingHash(first.simulation.recording);
    const sim = first.simulation as unknown as HalfpipeSimulation;
    sim.restore(first.snapshots[1] as Parameters<HalfpipeSimulation['restore']>[0]);
    const snapshots = first.snapshots.slice(0, 1);
    HALFPIPE_ENGINE.runFrom(first.simulation, events, 1, snapshots, 'finished');
    expect(recordingHash(first.simulation.recording)).toBe(hash);
    expect(first.simulation.recording.moments.lastSupportContact).not.toBeNull();
  });

  it('names tricks by spin, direction and grab', () => {
    const heel = { hand: 'left', edge: 'heel', held: 0.4 } as const;
    const toe = { hand: 'right', edge: 'toe', held: 0.4 } as const;
    expect(trickName(360, 'backside', null)).toEqual({ code: 'back-360', name: 'back 360' });
    expect(trickName(360, 'backside', heel).name).toBe('back 360 with grab');
    expect(trickName(0, null, toe)).toEqual({ code: 'front-grab', name: 'front grab' });
    expect(trickName(0, null, heel).code).toBe('back-grab');
    expect(trickName(540, 'frontside', null).name).toBe('front 540');
    expect(trickName(0, null, null).code).toBe('straight-air');
  });

  it('a ride that never leaves the snow is no trick', () => {
    const run = HALFPIPE_ENGINE.simulate(
      { pipe: 'thesis' },
      [{ t: 0, action: 'crouch-left', x: 0, y: 0.5 }],
      {
        until: 0.6,
      },
    );
    const v = HALFPIPE_ENGINE.verdict(run.simulation.recording, { pipe: 'thesis' });
    expect(v).toMatchObject({ code: null, valid: false, problem: { kind: 'no-air' } });
  });
});
