/**
 * The aerials gallery's jumps (src/sports/aerials/index.ts AERIALS_GALLERY_SLOTS): each motion file
 * read as a user's file is, simulated through the engine, recognized as its code and landed (only
 * the skis on the snow from the first touch to the end of the landing area, upright at the end)
 * from a take-off the body did not give way in, with its landing error measured.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseMotionJson } from '../../../src/motion/document';
import { AERIALS, AERIALS_GALLERY_SLOTS, THESIS_JUMPS } from '../../../src/sports/aerials';
import { AERIALS_ENGINE } from '../../../src/sports/aerials/engine';
import type { AerialsEnvironment } from '../../../src/sports/aerials';
import { simulated } from '../../support/simulated';

/**
 * measured landing error (deg RMS, the thesis's metric) of each: bL as the search left it 32.8,
 * bPP 9.7, bTT 15.3, fTTT 7.9, fT 13.2, fTT 26.1, fPP 29.6; then the last event's time (and for bL, bPP and bTT its x and y)
 * tuned by the app's optimizer (21 samples of the landing cost, in turn; fT's and fTT's last);
 * fL, re-authored with its layout 8 ms later (6.1959 s: touching down 23.7 deg short where the
 * first, 21.0 deg RMS, came 36.6 short), 14.6 from the search, then its two landing events' x, y
 * and t tuned so (second x, y, t, x; first x, y; second x, y); fPP, re-authored with its second
 * pike 0.18 s earlier (7.5908 s) and opened by the twist and an arched layout just before the
 * landing (touching down 1.7 deg short, was 35.8), 16.7 from the search, then the layout's x and y
 * and the landing's x and y tuned
 */
const LANDING_ERROR: Readonly<Record<string, number>> = {
  // the search's own (a back take-off, the twist started in the air by the tilt: tilt.test.ts)
  bFF: 7.1,
  bL: 16.3,
  bLLT: 8.2,
  bLTL: 9.5,
  bPP: 3.8,
  bTT: 8.8,
  fF: 8.6,
  fL: 10.4,
  fPP: 11.4,
  fT: 5.7,
  fTT: 5.9,
  fTTT: 6.9,
};

describe('the aerials gallery', () => {
  const reportOf = (file: string) => {
    const doc = parseMotionJson(readFileSync(join(AERIALS.gallery.dir, file), 'utf8'));
    expect(doc.sport).toBe('aerials');
    const environment = doc.environment as AerialsEnvironment;
    const { run } = simulated(doc);
    const { recording } = run.simulation;
    return { ...AERIALS_ENGINE.report(recording, environment, 0, 0), touchdown: recording.moments.touchdown };
  };

  it.each(AERIALS_GALLERY_SLOTS.filter((s) => !s.bad))('$file is a $code that lands', (slot) => {
    const report = reportOf(slot.file);
    expect(report.code).toBe(slot.code);
    expect(report.landed, report.problem ?? '').toBe(true);
    // from a real take-off: no trunk or hip folded to its limit on the kicker (analysis.ts TakeoffFold)
    expect(report.takeoffFold!.atLimit, report.problem ?? '').toBe(false);
    expect(report.problemKind).toBeNull();
    expect(report.landingErrorDeg!).toBeCloseTo(LANDING_ERROR[slot.code], 1);
  });

  it('the bad landing of a back full-full (thesis figure 5.13) flies a bFF and falls forward after its skis touch', () => {
    expect(AERIALS_GALLERY_SLOTS.filter((s) => s.bad)).toEqual([
      { file: 'bff-bad-landing.json', code: 'bFF', bad: 'landing' },
      { file: 'ft-bad-takeoff.json', code: 'fT', bad: 'takeoff' },
    ]);
    const report = reportOf('bff-bad-landing.json');
    expect(report.code).toBe('bFF');
    expect(report.landed).toBe(false);
    expect(report.crash).toBe('fell forward');
    // the skis took the snow first and stood some 0.5 s: a landing gone wrong, not a flight that never arrived
    expect(report.crashAt! - report.touchdown!).toBeGreaterThan(0.4);
  });

  it("the bad take-off, the gallery's first fT, lands its front tuck from a trunk folded to its limit on the kicker", () => {
    const report = reportOf('ft-bad-takeoff.json');
    expect(report.code).toBe('fT');
    expect(report.landed).toBe(true);
    // measured: waist 60.7 deg on the kicker (its range ends at 60), hips 50
    expect(report.takeoffFold).toMatchObject({ atLimit: true, part: 'trunk' });
    expect(report.problemKind).toBe('folded take-off');
    expect(report.problem).toMatch(/^not a real take-off: the trunk folded/);
  });

  it('lists every thesis jump either as a good slot or as pending, never both', () => {
    const slotted = AERIALS_GALLERY_SLOTS.filter((s) => !s.bad).map((s) => s.code);
    for (const code of THESIS_JUMPS)
      expect(slotted.includes(code) !== AERIALS.gallery.pending.includes(code), code).toBe(true);
  });
});
