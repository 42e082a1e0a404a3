/**
 * Diving's coaching (src/sports/diving/coaching.ts through src/analysis/coaching.ts): the failure kinds the recognizer names, a hint for each, candidate edits that are
 * timeline edits in the right direction, and the choice of the one change most likely to help
 * (only if it beats the dive as it is), with a real simulation for a shipped bad entry.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { adviseWith } from '../../src/analysis/coaching';
import {
  candidates,
  DIVING_COACH,
  failureKind,
  HINTS,
  outcomeScore,
  type FailureKind,
} from '../../src/sports/diving/coaching';
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import type { MotionEventData } from '../../src/worker/protocol';
import { motionOfSport, parseMotionJson } from '../../src/motion/document';
/** The report of a dive on 5 m (diving's coaching reads diving's report) */
const divingReport = (events: MotionEventData[]) =>
  new OfflineMotion({ sport: 'diving', environment: { platform: 5 } }, events).report() as MotionReport;
import { OfflineMotion } from '../../src/worker/offline';

const EVENTS: MotionEventData[] = [
  { t: 0, action: 'stand-forward', x: 0.9, y: 0 },
  { t: 0.4, action: 'crouch-arms-up', x: 1, y: 0.2 },
  { t: 0.9, action: 'takeoff-forward', x: 0.4, y: 1 },
  { t: 1.3, action: 'straight-extend', x: 0.2, y: 0.3 },
];

/** A report with just what coaching reads. */
const report = (r: Partial<MotionReport>): MotionReport =>
  ({
    sport: 'diving',
    valid: false,
    problem: null,
    code: '101A',
    entryVerdict: null,
    entrySense: null,
    entryContactSense: null,
    entryCost: 0.1,
    entrySummary: null,
    takeoff: null,
    ...r,
  }) as MotionReport;

describe('coaching', () => {
  it('names every failure kind the recognizer gives, and has a hint for each', () => {
    const cases: [Partial<MotionReport>, FailureKind][] = [
      [{ problem: 'never took off' }, 'never-took-off'],
      [{ problem: 'never reached the water' }, 'no-water'],
      [
        { problem: 'not a real takeoff: the shins struck the platform’s edge and pushed' },
        'not-a-real-takeoff',
      ],
      [{ problem: 'feet-first entry after 1 half somersault (head-first expected)' }, 'wrong-entry'],
      [{ problem: 'flat on the back' }, 'flat'],
      [{ problem: 'no somersault rotation: a jump, not a dive' }, 'a-jump'],
      [{ valid: true, entryVerdict: 'over-rotated' }, 'over-rotated'],
      [{ valid: true, entryVerdict: 'short' }, 'short'],
      [{ valid: true, entryVerdict: 'twisted' }, 'twisted'],
      [{ valid: true, entryVerdict: 'clean' }, 'valid'],
    ];
    for (const [r, kind] of cases) expect(failureKind(report(r))).toBe(kind);
    for (const hint of Object.values(HINTS)) expect(hint.length).toBeGreaterThan(20);
    // each failure's hint names something the user can do with a pad: a press, earlier or later,
    // harder, a point on a pad, or the time the dive needs
    const failures = Object.entries(HINTS).filter(([kind]) => kind !== 'valid');
    expect(failures.map(([kind]) => kind).sort()).toEqual(
      cases
        .map(([, kind]) => kind)
        .filter((k) => k !== 'valid')
        .sort(),
    );
    for (const [kind, hint] of failures)
      expect(hint, kind).toMatch(
        /\b(press|extend|take off|taking off|bend|twist less|lean less|hold|give it time)\b.*\b(earlier|later|harder|higher|larger|less|longer|time|further)\b/i,
      );
  });

  it('tries the extension earlier for an over-rotated entry, later for a short one, never moving the first stand', () => {
    const over = candidates(
      EVENTS,
      report({ valid: true, entryVerdict: 'over-rotated', entrySense: 'over' }),
    );
    expect(over.map((c) => c.words)).toEqual([
      'extend 0.04 s earlier',
      'extend 0.08 s earlier',
      'extend 0.12 s earlier',
    ]);
    expect(over[1].events[3].t).toBeCloseTo(1.22, 9);
    expect(over.every((c) => c.events[0] === EVENTS[0])).toBe(true);
    const short = candidates(EVENTS, report({ valid: true, entryVerdict: 'short', entrySense: 'short' }));
    expect(short.map((c) => c.words).slice(0, 3)).toEqual([
      'extend 0.04 s later',
      'extend 0.08 s later',
      'extend 0.12 s later',
    ]);
    // a takeoff that was no real one: earlier, or less lean; an over-rotated entry besides: both
    const both = candidates(
      EVENTS,
      report({ problem: 'not a real takeoff: x', entryVerdict: 'over-rotated', entrySense: 'over' }),
    );
    expect(both.map((c) => c.words)).toContain('take off 0.05 s earlier');
    expect(both.map((c) => c.words)).toContain('extend 0.08 s earlier');
    // an edit past a neighbour is not offered
    const tight = EVENTS.map((e, i) => (i === 3 ? { ...e, t: 0.93 } : e));
    expect(
      candidates(tight, report({ valid: true, entryVerdict: 'over-rotated' })).map((c) => c.words),
    ).toEqual([]);
  });

  it('advises the best candidate only if it beats the dive as it is', () => {
    const now = report({ valid: true, entryVerdict: 'over-rotated', entrySense: 'over', entryCost: 0.2 });
    // a fake simulation: the earlier the extension, the better, down to 1.22 s
    const simulate = (events: MotionEventData[]) =>
      report({ valid: true, entryVerdict: 'clean', entryCost: Math.abs(events[3].t - 1.22) + 0.01 });
    const advice = adviseWith(DIVING_COACH, EVENTS, now, simulate)!;
    expect(advice.words).toBe('extend 0.08 s earlier');
    expect(advice.after.entryCost).toBeCloseTo(0.01, 9);
    // nothing better: no advice
    expect(adviseWith(DIVING_COACH, EVENTS, now, () => report({ valid: true, entryCost: 0.5 }))).toBeNull();
    // a valid dive beats any invalid one, whatever their entries
    expect(outcomeScore(report({ valid: true, entryCost: 1 }), '101A')).toBeLessThan(
      outcomeScore(report({ problem: 'flat on the back', entryCost: 0 }), '101A'),
    );
  });

  it('for the shipped bad entry, what it advises is what the simulation gives that change', () => {
    const doc = motionOfSport(
      parseMotionJson(readFileSync('public/motions/diving/403b-bad-entry.json', 'utf8')),
      'diving',
    );
    const events = doc.events.map((e) => ({ ...e }));
    const before = divingReport(events);
    const advice = adviseWith(DIVING_COACH, events, before, (edited) => divingReport(edited));
    if (advice === null) {
      // every candidate was tried and none beat it
      for (const c of candidates(events, before))
        expect(outcomeScore(divingReport(c.events), before.code)).toBeGreaterThanOrEqual(
          outcomeScore(before, before.code) - 1e-6,
        );
      return;
    }
    const again = divingReport(advice.events);
    expect(advice.after.entryCost).toBe(again.entryCost);
    expect(advice.after.code).toBe(again.code);
    expect(outcomeScore(again, before.code)).toBeLessThan(outcomeScore(before, before.code));
  });
});
