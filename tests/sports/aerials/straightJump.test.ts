/**
 * A straight jump from the small kicker through the engine, as a motion document's events make it:
 * start (single), crouch on the table, takeoff forward at moderate strength before the kicker,
 * landing in the air. It leaves the lip, flies, touches down past it, and its report either says
 * it landed or names the crash; the verdict and the live reading say the same.
 */
import { describe, expect, it } from 'vitest';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import { AERIALS } from '../../../src/sports/aerials';
import type { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import type { CrashKind } from '../../../src/sports/aerials/landing';
import { STRAIGHT_JUMP } from './skierHelpers';

const CRASHES: readonly CrashKind[] = [
  'hand drag',
  'back-slap',
  'fell forward',
  'fell on the side',
  'sat down',
  'not upright',
];

describe('a straight jump from the small kicker', () => {
  const run = AERIALS_ENGINE.simulate({ kicker: 'small' }, STRAIGHT_JUMP);
  const s = run.simulation as unknown as AerialsSimulation;
  const report = AERIALS_ENGINE.report(s.recording, { kicker: 'small' }, 0, 0);

  it('is a sequence the definition accepts', () => {
    expect(
      AERIALS.sequenceProblem(
        STRAIGHT_JUMP.map((e) => e.action),
        { kicker: 'small' },
      ),
    ).toBeNull();
    expect(run.snapshots.length).toBe(STRAIGHT_JUMP.length);
  });

  it('leaves the lip, flies and comes down past it', () => {
    const m = s.recording.moments;
    expect(m.lastSupportContact).not.toBeNull();
    expect(m.touchdown).not.toBeNull();
    expect(m.touchdown!).toBeGreaterThan(m.lastSupportContact!);
    expect(report.airTime!).toBeGreaterThan(1);
    expect(report.heightAboveTable!).toBeGreaterThan(s.site.kickerHeight);
    expect(report.takeoffSpeedKmh!).toBeGreaterThan(35);
    expect(s.finished).toBe(true);
  });

  // measured: it leaves at 39.2 km/h, flies 2.13 s, its COM 6.9 m above the table at the top,
  // and crashes: "hand drag", the hands on the snow at 8.35 s
  it('says whether it landed, or names the crash', () => {
    if (report.landed) {
      expect(report.crash).toBeNull();
      expect(report.landingErrorDeg).not.toBeNull();
    } else {
      expect(CRASHES).toContain(report.crash);
      expect(report.problem).toContain(report.crash!);
    }
    const verdict = AERIALS_ENGINE.verdict(s.recording, { kicker: 'small' });
    expect(verdict.valid).toBe(report.landed);
    expect(verdict.code).toBe(report.code);
    expect(AERIALS_ENGINE.metric.cost(s.recording, { kicker: 'small' })).toBeLessThan(
      AERIALS_ENGINE.metric.worst,
    );
    expect(AERIALS.words.phases[AERIALS_ENGINE.live.phase(s as never)]).toBe('landed');
  });
});
