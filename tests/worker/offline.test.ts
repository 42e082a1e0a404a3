/**
 * Offline refinement: each kind of edit resimulates from the snapshot before the earliest changed
 * event, costs fewer steps than starting over, and gives exactly the trajectory of the edited
 * motion simulated from zero.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { motionOfSport, parseMotionJson } from '../../src/motion/document';
import { recordingHash } from '../../src/sports/diving/analysis/report';
import { simulateDive } from '../../src/sports/diving/simulateDive';
import type { DiveEvent } from '../../src/sports/diving/simulation';
import { firstChange, OfflineMotion } from '../../src/worker/offline';

const doc = motionOfSport(
  parseMotionJson(readFileSync('public/motions/diving/203c-10m.json', 'utf8')),
  'diving',
);
const platform = 10 as const;
const base: DiveEvent[] = doc.events.map((e) => ({ ...e }));
const fresh = (events: DiveEvent[]) => recordingHash(simulateDive({ platform, events }).simulation.recording);

describe('offline resimulation', () => {
  const edits: [string, (e: DiveEvent[]) => DiveEvent[]][] = [
    ['retime the last event', (e) => e.map((v, i) => (i === e.length - 1 ? { ...v, t: v.t + 0.05 } : v))],
    ['change a point', (e) => e.map((v, i) => (i === 3 ? { ...v, y: 0.6 } : v))],
    ['delete the last event', (e) => e.slice(0, -1)],
    [
      'insert an event',
      (e) => [...e.slice(0, 4), { t: e[3].t + 0.3, action: 'open-pike', x: 0.5, y: 0.2 }, ...e.slice(4)],
    ],
  ];
  for (const [name, change] of edits) {
    it(`${name}: from the snapshot, bit-identical to starting over`, () => {
      const motion = new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, base);
      const total = motion.recording.frameCount;
      const edited = change(base);
      const r = motion.edit(edited);
      expect(recordingHash(motion.recording)).toBe(fresh(edited));
      expect(r.fromFrame).toBeGreaterThan(0);
      expect(r.fromFrame).toBeLessThanOrEqual(total);
      expect(r.steps).toBeLessThan(simulateDive({ platform, events: edited }).simulation.stepCount);
      expect(r.report.trajectoryHash).toBe(recordingHash(motion.recording));
    });
  }

  it('a chain of edits stays exact, and no edit costs nothing', () => {
    const motion = new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, base);
    expect(motion.edit(base).steps).toBe(0);
    let events = base;
    for (const dt of [0.02, -0.04, 0.01]) {
      events = events.map((v, i) => (i === 2 ? { ...v, t: v.t + dt } : v));
      motion.edit(events);
    }
    expect(recordingHash(motion.recording)).toBe(fresh(events));
  });

  it('refuses an edit whose actions cannot follow each other, keeping the motion as it was', () => {
    const motion = new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, base);
    const hash = recordingHash(motion.recording);
    const bad = base.map((v, i) => (i === 1 ? { ...v, action: 'pike' as const } : v));
    expect(() => motion.edit(bad)).toThrow(/event 2: "pike" \(aerial\) cannot follow "stand backward"/);
    expect(recordingHash(motion.recording)).toBe(hash);
  });

  it('finds the first changed event', () => {
    expect(firstChange(base, base)).toBe(base.length);
    expect(firstChange(base, base.slice(0, 2))).toBe(2);
    expect(firstChange(base, [{ ...base[0], x: 0.1 }, ...base.slice(1)])).toBe(0);
  });
});

describe('events after the end of the dive (issue 16)', () => {
  const late = [...base, { t: 9, action: 'lateral-extend' as const, x: 0.5, y: 0.5 }];

  it('are not simulated to, and the report counts them', () => {
    const motion = new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, late);
    expect(motion.recording.duration).toBeLessThan(9 - 1);
    expect(recordingHash(motion.recording)).toBe(fresh(base));
    expect(motion.report().eventsAfterTheEnd).toBe(1);
    expect(
      new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, base).report()
        .eventsAfterTheEnd,
    ).toBe(0);
  });

  it('an edit beside them resimulates as from zero, and one brought into the dive is simulated', () => {
    const motion = new OfflineMotion({ sport: 'diving', environment: { platform: platform } }, late);
    const retimed = late.map((v, i) => (i === late.length - 2 ? { ...v, t: v.t + 0.02 } : v));
    expect(recordingHash(motion.edit(retimed) && motion.recording)).toBe(fresh(retimed));
    expect(motion.report().eventsAfterTheEnd).toBe(1);
    const broughtIn = retimed.map((v, i) =>
      i === late.length - 1 ? { ...v, t: base[base.length - 1].t + 0.1 } : v,
    );
    motion.edit(broughtIn);
    expect(recordingHash(motion.recording)).toBe(fresh(broughtIn));
    expect(motion.report().eventsAfterTheEnd).toBe(0);
  });
});
