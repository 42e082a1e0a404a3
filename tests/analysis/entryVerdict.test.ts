/**
 * The entry judged through the water: the angles measured on synthetic dives (a body rotating on
 * past vertical after a vertical first contact, one short of it, a back dive for the sign), the
 * one verdict from both angles on constructed numbers at and around its limits, and the words the
 * card, the optimizer and the CLI share.
 */
import { describe, expect, it } from 'vitest';
import { analyzeDive } from '../../src/sports/diving/analysis/diveAnalysis';
import { senseOf } from '../../src/sports/diving/analysis/entryMeasures';
import {
  ACCEPTABLE_CONTACT_ANGLE,
  ACCEPTABLE_WATER_ANGLE,
  CLEAN_CONTACT_ANGLE,
  CLEAN_WATER_ANGLE,
  FLAT_CONTACT_ANGLE,
  judgeEntry,
  type EntryNumbers,
} from '../../src/sports/diving/analysis/entryVerdict';
import {
  ENTRY_LABELS,
  contactText,
  costText,
  entrySummary,
  verdictText,
  waterText,
} from '../../src/sports/diving/analysis/entryWords';
import { reportFor } from '../../src/sports/diving/analysis/report';
import { steadyRotation, syntheticDive, type DiveSpec } from './syntheticDive';

/** s: about when the head of the synthetic diver reaches the water */
const ENTRY = 1.78;
const DEG = 180 / Math.PI;

/** A straight dive of one half somersault, rotating `after` rad/s faster from ENTRY on. */
const rotatingOn = (after: number, facing: 'forward' | 'backward' = 'forward'): DiveSpec => {
  const sign = facing === 'forward' ? 1 : -1;
  return {
    facing,
    somersault: (t) => sign * ((Math.PI * t) / ENTRY + (t > ENTRY ? after * (t - ENTRY) : 0)),
  };
};

describe('the entry measured through the water', () => {
  it('a steady 101A: near vertical at first contact and through the water, clean', () => {
    const a = analyzeDive(syntheticDive({ somersault: steadyRotation(1, ENTRY) }), 10);
    expect(a.entryAngle!).toBeLessThan(3);
    expect(a.entryRmsAngle!).toBeLessThan(CLEAN_WATER_ANGLE);
    // the angle through the water is the thesis's C as an angle
    expect(a.entryRmsAngle!).toBeCloseTo(Math.sqrt(a.entryCost!) * DEG, 9);
    expect(a.entryMaxAngle!).toBeGreaterThanOrEqual(a.entryRmsAngle!);
    expect(a.entrySense).toBe('over');
    expect(judgeEntry(a)).toBe('clean');
  });

  it('vertical at first contact but rotating on through the water is over-rotated, not clean', () => {
    const rec = syntheticDive(rotatingOn(12));
    const a = analyzeDive(rec, 10);
    expect(a.entryAngle!).toBeLessThan(CLEAN_CONTACT_ANGLE);
    expect(a.entryContactRotation!).toBeGreaterThan(0);
    expect(a.entryRmsAngle!).toBeGreaterThan(ACCEPTABLE_WATER_ANGLE);
    expect(a.entryMeanRotation!).toBeGreaterThan(0);
    expect(a.entryMaxAngle!).toBeGreaterThan(a.entryRmsAngle!);
    expect(a.entrySense).toBe('over');
    expect(judgeEntry(a)).toBe('over-rotated');
    // the report carries the same verdict and says both angles
    const r = reportFor(rec, 10, 0);
    expect(r.entryVerdict).toBe('over-rotated');
    expect(r.entrySummary).toBe(
      `first contact ${Math.round(a.entryAngle!)}° over; through the water ${Math.round(a.entryRmsAngle!)}° RMS over, at most ${Math.round(a.entryMaxAngle!)}°: over-rotated`,
    );
  });

  it('a back dive rotating on is over too: the sense follows the rotation, not the world', () => {
    const a = analyzeDive(syntheticDive(rotatingOn(12, 'backward')), 10);
    expect(a.code).toBe('201A');
    expect(a.entryContactRotation!).toBeGreaterThan(0);
    expect(a.entrySense).toBe('over');
    expect(judgeEntry(a)).toBe('over-rotated');
  });

  it('too slow a rotation is short, at first contact and through the water', () => {
    const a = analyzeDive(syntheticDive({ somersault: steadyRotation(1, 2.3) }), 10);
    expect(a.entryContactRotation!).toBeLessThan(-ACCEPTABLE_CONTACT_ANGLE);
    expect(a.entryContactSense).toBe('short');
    expect(a.entrySense).toBe('short');
    expect(judgeEntry(a)).toBe('short');
  });

  it('no water entry: no angles through the water and no verdict', () => {
    const rec = syntheticDive({ somersault: steadyRotation(1, ENTRY), duration: 1 });
    const a = analyzeDive(rec, 10);
    expect(a.entryAngle).toBeNull();
    expect(a).toMatchObject({ entryRmsAngle: null, entryMaxAngle: null, entrySense: null });
    expect(judgeEntry(a)).toBeNull();
    expect(entrySummary({ ...reportFor(rec, 10, 0) })).toBeNull();
  });
});

describe('the sense of an angle', () => {
  it('over, short, or sideways when the lean out of the somersault plane is the larger part', () => {
    expect(senseOf(5, 1)).toBe('over');
    expect(senseOf(-5, 1)).toBe('short');
    expect(senseOf(2, -6)).toBe('sideways');
  });
});

describe('one verdict from both angles', () => {
  const n = (o: Partial<EntryNumbers>): EntryNumbers => ({
    entry: 'head-first',
    expectedEntry: 'head-first',
    entryAngle: 2,
    entryContactSense: 'over',
    entryRmsAngle: 5,
    entrySense: 'over',
    ...o,
  });

  it('clean within both clean limits, acceptable within both acceptable ones', () => {
    expect(judgeEntry(n({}))).toBe('clean');
    expect(judgeEntry(n({ entryAngle: CLEAN_CONTACT_ANGLE, entryRmsAngle: CLEAN_WATER_ANGLE }))).toBe(
      'clean',
    );
    expect(judgeEntry(n({ entryRmsAngle: CLEAN_WATER_ANGLE + 0.1 }))).toBe('acceptable');
    expect(judgeEntry(n({ entryAngle: CLEAN_CONTACT_ANGLE + 0.1 }))).toBe('acceptable');
    expect(
      judgeEntry(n({ entryAngle: ACCEPTABLE_CONTACT_ANGLE, entryRmsAngle: ACCEPTABLE_WATER_ANGLE })),
    ).toBe('acceptable');
  });

  it('a fine first contact with a large angle through the water is not clean: its sense names the fault', () => {
    expect(judgeEntry(n({ entryAngle: 1, entryRmsAngle: 38, entrySense: 'over' }))).toBe('over-rotated');
    expect(judgeEntry(n({ entryAngle: 1, entryRmsAngle: 30, entrySense: 'short' }))).toBe('short');
    expect(judgeEntry(n({ entryAngle: 1, entryRmsAngle: 30, entrySense: 'sideways' }))).toBe('twisted');
    // the number past its limit names the fault: here the first contact, short
    expect(
      judgeEntry(n({ entryAngle: 30, entryContactSense: 'short', entryRmsAngle: 20, entrySense: 'over' })),
    ).toBe('short');
  });

  it('flat beyond the flat limit at first contact, whatever came after', () => {
    expect(judgeEntry(n({ entryAngle: FLAT_CONTACT_ANGLE + 0.3, entryRmsAngle: 10 }))).toBe('flat');
    expect(judgeEntry(n({ entryAngle: FLAT_CONTACT_ANGLE, entryRmsAngle: 10 }))).toBe('over-rotated');
  });

  it('the wrong way up is a half somersault off, not flat; without a look through the water, first contact alone', () => {
    expect(
      judgeEntry(
        n({ entry: 'feet-first', entryAngle: 160, entryContactSense: 'short', entrySense: 'short' }),
      ),
    ).toBe('short');
    expect(judgeEntry(n({ entryRmsAngle: null, entrySense: null }))).toBe('clean');
    expect(judgeEntry(n({ entryAngle: null }))).toBeNull();
  });
});

describe('the words', () => {
  it('names each angle for when it is measured, with its unit and sense', () => {
    expect(ENTRY_LABELS).toMatchObject({
      contact: 'angle at first contact',
      water: 'angle through the water',
    });
    expect(contactText(3.2, 'over')).toBe('3° over');
    expect(contactText(0.3, 'sideways')).toBe('0°');
    expect(contactText(null, null)).toBe('–');
    expect(waterText(22.4, 'over')).toBe('22° RMS over');
    expect(waterText(19.39, 'short', 1)).toBe('19.4° RMS short');
  });

  it('an angle just past a limit is not shown rounded onto it', () => {
    expect(contactText(45.25, 'over')).toBe('45.3° over');
    expect(contactText(45, 'over')).toBe('45° over');
    // either side of a limit: a tenth more
    expect(waterText(24.8, 'over')).toBe('24.8° RMS over');
    expect(waterText(23.8, 'over')).toBe('24° RMS over');
    expect(waterText(25.2, 'over')).toBe('25.2° RMS over');
  });

  it('C as the angle through the water, and the entry in one line', () => {
    expect(costText(((20 * Math.PI) / 180) ** 2)).toBe('0.122 rad² (20.0° RMS through the water)');
    expect(
      entrySummary({
        entryAngle: 3,
        entryContactSense: 'over',
        entryRmsAngle: 22,
        entrySense: 'over',
        entryMaxAngle: 41,
        entryVerdict: 'acceptable',
      }),
    ).toBe('first contact 3° over; through the water 22° RMS over, at most 41°: acceptable');
    expect(verdictText('over-rotated')).toBe(
      'Over-rotated: the body went past vertical, beyond the acceptable limits.',
    );
    expect(verdictText('clean')).toBe(
      `Clean entry: within ${CLEAN_CONTACT_ANGLE}° of vertical at first contact and ${CLEAN_WATER_ANGLE}° RMS through the water.`,
    );
  });
});
