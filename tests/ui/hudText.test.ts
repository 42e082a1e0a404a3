/** The HUD's words: rotation in half turns and degrees, the phase, the current action. */
import { describe, expect, it } from 'vitest';
import { hudLines, replayHudLines, rotationText } from '../../src/ui/hudText';

describe('the HUD', () => {
  it('says rotation in half turns and degrees, with its direction', () => {
    expect(rotationText(540, 'forward', 'back')).toBe('3.0 half turns (540° forward)');
    expect(rotationText(-275.4, 'forward', 'back')).toBe('1.5 half turns (275° back)');
    expect(rotationText(0.2, 'forward', 'back')).toBe('0.0 half turns (0°)');
  });

  it('lists time, COM height, somersaults, twists, action and phase', () => {
    const lines = hudLines(
      {
        time: 1.234,
        comHeight: 9.87,
        somersaultDegrees: 200,
        twistDegrees: -90,
        action: 'pike',
        phase: 'flight',
      },
      false,
    );
    expect(Object.fromEntries(lines.map((l) => [l.label, l.value]))).toEqual({
      time: '1.23 s',
      'COM height': '9.87 m',
      somersaults: '1.1 half turns (200° forward)',
      twists: '0.5 half turns (90° clockwise)',
      action: 'pike',
      phase: 'in flight',
    });
    // before the clock starts the diver stands on the platform
    expect(hudLines(null, true).find((l) => l.label === 'phase')?.value).toBe('on the platform');
  });
});

describe('the replay HUD', () => {
  it('shows the cursor time and the action in force there', () => {
    const events = [
      { t: 0, action: 'stand-forward' as const },
      { t: 0.5, action: 'tuck' as const },
    ];
    expect(replayHudLines(0.4, events).map((l) => l.value)).toEqual([
      '0.40 s',
      'stand forward',
      'replaying the recording',
    ]);
    expect(replayHudLines(0.5, events)[1].value).toBe('tuck');
  });
});
