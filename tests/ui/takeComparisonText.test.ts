/**
 * The outcome of a take in a few words: the dive number, the entry's two angles to 0.1° (at first
 * contact, through the water), the entry's verdict, all from the report in entryWords' vocabulary.
 */
import { describe, expect, it } from 'vitest';
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import type { Take } from '../../src/state/previousTake';
import { comparisonText, takeOutcomeText } from '../../src/ui/takeComparisonText';
import { diveVerdictWords } from '../../src/ui/results/divingOutcome';

const takeVerdict = (t: Take) => diveVerdictWords(t.report as MotionReport);

const take = (r: Partial<MotionReport>): Take => ({
  setting: { sport: 'diving', environment: { platform: 5 } },
  events: [{ t: 0, action: 'stand-forward', x: 0.5, y: 0 }],
  recording: { states: new Float32Array(0), interval: 0.008, frameCount: 0, bodies: 13 },
  report: {
    sport: 'diving',
    code: '105B',
    valid: true,
    problem: null,
    somersaults: 5,
    entryAngle: 4.14,
    entryContactSense: 'over',
    entryRmsAngle: 8.26,
    entrySense: 'over',
    entryVerdict: 'clean',
    ...r,
  } as MotionReport,
});

describe('take outcome text', () => {
  it('a clean entry: both angles, named', () => {
    expect(takeOutcomeText(take({}))).toBe(
      '105B, first contact 4.1° over, through the water 8.3° RMS over (clean)',
    );
  });

  it("the report's verdict, not one of its own", () => {
    expect(takeVerdict(take({ entryVerdict: 'over-rotated' }))).toBe('over-rotated');
    expect(takeVerdict(take({ entryVerdict: 'short', entrySense: 'short' }))).toBe('short (under-rotated)');
    expect(takeVerdict(take({ entryVerdict: 'acceptable', entryRmsAngle: 19.4 }))).toBe('acceptable');
  });

  it('a dive that never reached the water, and one with no number', () => {
    expect(
      takeOutcomeText(
        take({
          entryAngle: null,
          entryRmsAngle: null,
          entryVerdict: null,
          code: null,
          valid: false,
          problem: 'never reached the water',
        }),
      ),
    ).toBe('no dive number, no water entry (no entry)');
  });

  it('names which is which', () => {
    expect(comparisonText(take({ entryRmsAngle: 37.9, entryVerdict: 'over-rotated' }), take({}))).toBe(
      'previous: 105B, first contact 4.1° over, through the water 37.9° RMS over (over-rotated) · now: 105B, first contact 4.1° over, through the water 8.3° RMS over (clean)',
    );
  });
});
