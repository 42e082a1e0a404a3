/**
 * A straight jump from the small kicker through the engine, as a motion document's events make it:
 * start (single), crouch on the table, takeoff forward before the kicker, layout, landing in the
 * air. It leaves the lip, flies, touches down past it and lands: only the skis on the snow to the
 * end of the landing area, upright at the end; the verdict and the live reading say the same.
 */
import { describe, expect, it } from 'vitest';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import { AERIALS } from '../../../src/sports/aerials';
import type { AerialsSimulation } from '../../../src/sports/aerials/simulation';
import { STRAIGHT_JUMP } from './skierHelpers';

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

  // measured: it leaves at 39.2 km/h, flies 2.02 s, its COM 6.5 m above the table at the top, turns
  // 49 deg forward (the kicker sent it off leaning back), touches down at 8.23 s and lands, 7.4
  // deg RMS from the snow's normal to the end of the landing area (a hand touches the snow in the
  // out-run's transition 0.45 s later, which is no longer the landing's)
  it('lands: no crash, a landing error, read as no somersault', () => {
    expect(report.landed).toBe(true);
    expect(report.crash).toBeNull();
    expect(report.code).toBeNull();
    expect(report.landingErrorDeg!).toBeLessThan(10);
    const verdict = AERIALS_ENGINE.verdict(s.recording, { kicker: 'small' });
    expect(verdict.valid).toBe(true);
    expect(verdict.code).toBe(report.code);
    expect(AERIALS_ENGINE.metric.cost(s.recording, { kicker: 'small' })).toBeLessThan(
      AERIALS_ENGINE.metric.worst,
    );
    expect(AERIALS.words.phases[AERIALS_ENGINE.live.phase(s as never)]).toBe('landed');
  });
});
