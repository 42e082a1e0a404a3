/**
 * The HUD's numbers in words: time, the live figures each sport names in its definition (a height
 * above its reference level, a speed, in its units), rotation in half turns and degrees, the
 * action and the phase.
 */
import type { LiveStats } from '../worker/protocol';
import type { HudFigure, SportDefinition } from '../sports/sport';

export interface HudLine {
  readonly label: string;
  readonly value: string;
}

/** "2.9 half turns (521°)"; the direction follows when it is not zero. */
export function rotationText(degrees: number, positive: string, negative: string): string {
  const halves = Math.abs(degrees) / 180;
  const deg = Math.round(Math.abs(degrees));
  const direction = deg === 0 ? '' : ` ${degrees > 0 ? positive : negative}`;
  return `${halves.toFixed(1)} half turns (${deg}°${direction})`;
}

/** A value in SI units (m, m/s) as each unit is told: km/h to a tenth, m and m/s to a hundredth. */
const UNIT_TEXT: Readonly<Record<HudFigure['unit'], (v: number) => string>> = {
  m: (v) => `${v.toFixed(2)} m`,
  'm/s': (v) => `${v.toFixed(2)} m/s`,
  'km/h': (v) => `${(v * 3.6).toFixed(1)} km/h`,
};

const figureLine = (figure: HudFigure, s: LiveStats): HudLine => {
  const v = s[figure.measure];
  return { label: figure.label, value: Number.isFinite(v) ? UNIT_TEXT[figure.unit](v) : '–' };
};

/**
 * The HUD's lines in the sport's words; `standing`: the clock has not started (the worker's phase
 * is not measured yet: the athlete stands ready, the sport's first phase).
 */
export function hudLines(stats: LiveStats | null, standing: boolean, sport: SportDefinition): HudLine[] {
  const ready = Object.keys(sport.words.phases)[0];
  const s = stats ?? {
    time: 0,
    comHeight: NaN,
    speed: NaN,
    somersaultDegrees: 0,
    twistDegrees: 0,
    action: null,
    phase: ready,
  };
  const label = (id: string | null) => (id && sport.actions.find((a) => a.id === id)?.label) ?? '–';
  return [
    { label: 'time', value: `${s.time.toFixed(2)} s` },
    ...sport.words.figures.map((figure) => figureLine(figure, s)),
    { label: 'somersaults', value: rotationText(s.somersaultDegrees, 'forward', 'back') },
    { label: 'twists', value: rotationText(s.twistDegrees, 'anticlockwise', 'clockwise') },
    { label: 'action', value: label(s.action) },
    { label: 'phase', value: sport.words.phases[standing ? ready : s.phase] ?? s.phase },
  ];
}

/**
 * The HUD's lines while replaying a recording offline: the time at the cursor and the action in
 * force there (the last event at or before it); the live numbers are the online mode's.
 */
export function replayHudLines(
  cursor: number,
  events: readonly { t: number; action: string }[],
  sport: SportDefinition,
): HudLine[] {
  let action: string | null = null;
  for (const e of events) if (e.t <= cursor + 1e-9) action = e.action;
  const label = action === null ? '–' : (sport.actions.find((a) => a.id === action)?.label ?? action);
  return [
    { label: 'time', value: `${cursor.toFixed(2)} s` },
    { label: 'action', value: label },
    { label: 'phase', value: 'replaying the recording' },
  ];
}

/**
 * The slow-machine notice's sentence: the speeds in the same form ("0.63x instead of 1x"); when the
 * speed achieved over the last second still rounds to the one asked, or passes it (the clock fell
 * behind for a moment and is catching up), it says that rather than "runs at 1.00x instead of 1x"
 * or "cannot keep up ... 1.01x instead of 1x".
 */
export function slowdownText(asked: number, achieved: number): string {
  const speed = (v: number) => `${Number(v.toFixed(2))}x`;
  const lead =
    achieved >= asked || speed(achieved) === speed(asked)
      ? `This machine fell behind for a moment at ${speed(asked)}.`
      : `This machine cannot keep up: the simulation runs at ${speed(achieved)} instead of ${speed(asked)}.`;
  return `${lead} Simulated time is not skipped; the motion is just slower. A slower speed may run smoothly.`;
}
