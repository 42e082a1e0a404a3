/** The outcome of a take in a few words: dive number, entry angle to 0.1°, the entry's verdict. */
import { describe, expect, it } from 'vitest';
import type { MotionReport } from '../../src/analysis/report';
import type { Take } from '../../src/state/previousTake';
import type { EntryPose } from '../../src/state/sessionStore';
import { comparisonText, takeOutcomeText, takeVerdict } from '../../src/ui/takeComparisonText';

const take = (
  r: Partial<MotionReport>,
  entryPose: EntryPose | null = null,
  stand = 'stand-forward',
): Take => ({
  platform: 5,
  events: [{ t: 0, action: stand as Take['events'][number]['action'], x: 0.5, y: 0 }],
  recording: { states: new Float32Array(0), interval: 0.008, frameCount: 0, bodies: 13 },
  report: {
    code: '105B',
    valid: true,
    problem: null,
    somersaults: 5,
    entryAngle: 4.14,
    ...r,
  } as MotionReport,
  entryPose,
});

/** head-first, upright in the somersault plane but `over` deg further round (forward), pelvis at z = 3 */
const pose = (over: number): EntryPose => {
  const a = ((180 * 5 + over) * Math.PI) / 180;
  return {
    pelvis: [0, 0, 3],
    head: [0, 0.6 * Math.cos(a), 3 + 0.6 * Math.sin(a)],
    feet: [0, -Math.cos(a), 3 - Math.sin(a)],
  };
};

describe('take outcome text', () => {
  it('a clean entry', () => {
    expect(takeOutcomeText(take({}, pose(2)))).toBe('105B, entry 4.1° (clean)');
  });

  it('names the worst fault: over-rotated, short', () => {
    expect(takeVerdict(take({ entryAngle: 24 }, pose(24)))).toBe('over-rotated');
    expect(takeVerdict(take({ entryAngle: 24 }, pose(-24)))).toBe('short');
    // without the pose the angle alone: not straight
    expect(takeOutcomeText(take({ entryAngle: 14.25 + 10 }))).toBe('105B, entry 24.3° (not straight)');
  });

  it('a dive that never reached the water, and one with no number', () => {
    expect(
      takeOutcomeText(
        take({ entryAngle: null, code: null, valid: false, problem: 'never reached the water' }),
      ),
    ).toBe('no dive number, no entry angle (no entry)');
  });

  it('names which is which', () => {
    expect(comparisonText(take({ entryAngle: 24 }, pose(24)), take({}, pose(2)))).toBe(
      'previous: 105B, entry 24.0° (over-rotated) · now: 105B, entry 4.1° (clean)',
    );
  });
});
