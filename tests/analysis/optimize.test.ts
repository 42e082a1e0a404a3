/** The timing optimizer: golden section, the timing window, and a late extension brought back. */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseMotionJson } from '../../src/motion/document';
import {
  bracket,
  goldenSection,
  optimizeEvent,
  timingWindow,
  WINDOW_TOLERANCE,
} from '../../src/analysis/optimize';
import { simulateMotion } from '../../src/analysis/report';

describe('the optimizer', () => {
  it("samples an event's time only where the timeline can put it: a step clear of its neighbours", () => {
    const events = [
      { t: 0, action: 'stand-forward', x: 0.5, y: 0.5 },
      { t: 0.4, action: 'crouch-arms-up', x: 0.5, y: 0.5 },
      { t: 0.45, action: 'takeoff-forward', x: 0.5, y: 0.5 },
      { t: 0.5, action: 'pike', x: 0.5, y: 0.5 },
    ] as const;
    const [lo, hi] = bracket(events, 2, 't', 0.15);
    expect(lo).toBeCloseTo(0.401, 12);
    expect(hi).toBeCloseTo(0.499, 12);
    expect(bracket(events, 3, 't', 0.15)[0]).toBeCloseTo(0.451, 12);
    expect(bracket(events, 2, 'x', 0.8)).toEqual([0, 1]);
  });

  it('golden-section search finds the minimum of a parabola to the tolerance', () => {
    let calls = 0;
    const best = goldenSection(
      (x) => {
        calls++;
        return (x - 0.3217) ** 2;
      },
      0,
      1,
      1e-4,
    );
    expect(Math.abs(best.value - 0.3217)).toBeLessThan(1e-4);
    expect(calls).toBeLessThan(30);
  });

  it('the timing window is the contiguous range of samples within the tolerance of the best', () => {
    const tol = WINDOW_TOLERANCE ** 2;
    const samples = [0, 1, 2, 3, 4, 5, 6].map((value) => ({
      value,
      cost: [9, tol * 2, tol / 2, 0, tol, 9, 0.5 * tol][value],
    }));
    expect(timingWindow(samples, 0)).toEqual({ from: 2, to: 4 });
  });

  it('brings a dive whose extension came 0.1 s late back within 10 degrees of vertical', () => {
    const doc = parseMotionJson(readFileSync('public/motions/diving/203c-10m.json', 'utf8'));
    const last = doc.events.length - 1;
    const late = doc.events.map((e, i) => (i === last ? { ...e, t: e.t + 0.1 } : e));
    const lateReport = simulateMotion({ ...doc, events: late }).report;
    expect(lateReport.entryAngle!).toBeGreaterThan(15);
    const r = optimizeEvent(doc.environment.platform, late, last, 't');
    expect(r.samples).toHaveLength(21);
    expect(r.after.cost).toBeLessThan(r.before.cost);
    expect(r.window.from).toBeLessThanOrEqual(r.after.value);
    expect(r.window.to).toBeGreaterThanOrEqual(r.after.value);
    // times stay on the 1 ms grid and between the neighbouring events
    expect(Math.abs(r.after.value * 1000 - Math.round(r.after.value * 1000))).toBeLessThan(1e-6);
    expect(r.after.value).toBeGreaterThanOrEqual(late[last - 1].t);
    const fixed = simulateMotion({ ...doc, events: r.events }).report;
    expect(fixed.code).toBe('203C');
    expect(fixed.entryAngle!).toBeLessThan(10);
    // the cost the optimizer saw is the cost of the full simulation
    expect(fixed.entryCost!).toBeCloseTo(r.after.cost, 6);
  });

  it('optimizes an x or y too (which the thesis did not)', () => {
    const doc = parseMotionJson(readFileSync('public/motions/diving/101a.json', 'utf8'));
    const last = doc.events.length - 1;
    const r = optimizeEvent(doc.environment.platform, doc.events, last, 'x', { samples: 5, refine: false });
    const x = doc.events[last].x;
    const [lo, hi] = [Math.max(0, x - 0.5), Math.min(1, x + 0.5)];
    r.samples.forEach((s, k) => expect(s.value).toBeCloseTo(lo + ((hi - lo) * k) / 4, 12));
    expect(r.after.cost).toBeLessThanOrEqual(r.before.cost);
  });
});
