/**
 * Which aerial jump a flight was: its somersaults counted whole, each named by the body position
 * held in it or the twist done in it, as the FIS code writes them (./jumpCatalog.ts). Works on the
 * flight's samples (from the skis leaving the kicker to the first touch of the snow), read off a
 * recording by the engine; pure, so constructed flights test it.
 *
 * Where one somersault ends: at each whole turn of the somersault angle (a triple's first somersault
 * is its first 360 deg). The twist in it is the twist at its end less the twist at its start, each
 * rounded first (to whole twists between somersaults, to half twists at the landing), so the
 * somersaults' twists add up to the jump's however a twist straddles a boundary, and an odd half
 * twist falls in the last somersault. A somersault's position is the most folded one held for
 * POSITION_HOLD s inside it; a twisting somersault is named by its twist (F is a layout with a full
 * twist, and a twist is not done folded).
 */
import { formatJumpCode, somersaultToken, type JumpCode, type SomersaultToken } from './jumpCatalog';

/** One instant of the flight. */
export interface FlightSample {
  /** s */
  readonly t: number;
  /** rad, + forward (the head going over the skis' tips), 0 at the takeoff */
  readonly somersault: number;
  /** rad about the body's long axis, 0 at the takeoff */
  readonly twist: number;
  /** deg, the angle between trunk and thighs: 180 straight */
  readonly hip: number;
  /** deg of knee flexion: 0 straight */
  readonly knee: number;
}

export type BodyPosition = 'T' | 'P' | 'L';

export interface SomersaultRead {
  readonly position: BodyPosition;
  readonly halfTwists: number;
  /** the code's token; null for a twist the glossary has no name for (more than a triple full) */
  readonly token: SomersaultToken | null;
}

export interface JumpRead {
  /** deg, + forward */
  readonly somersaultDegrees: number;
  /** deg */
  readonly twistDegrees: number;
  readonly somersaults: readonly SomersaultRead[];
  /** null for an upright jump (no whole somersault) or a twist without a name */
  readonly code: JumpCode | null;
}

/** s: a position counts when held this long (as diving's recognizer) */
export const POSITION_HOLD = 0.15;
/** deg: the hips are folded (pike or tuck) below this angle */
export const HIP_FOLDED = 120;
/** deg: the knees are tucked beyond this flexion */
export const KNEE_TUCKED = 60;

const TURN = 2 * Math.PI;

/** The most folded position held for POSITION_HOLD s among the samples (layout if none is). */
function heldPosition(samples: readonly FlightSample[]): BodyPosition {
  const held = (folded: (s: FlightSample) => boolean): boolean => {
    let since: number | null = null;
    for (const s of samples) {
      if (!folded(s)) since = null;
      else if (since === null) since = s.t;
      if (since !== null && s.t - since >= POSITION_HOLD - 1e-9) return true;
    }
    return false;
  };
  if (held((s) => s.hip < HIP_FOLDED && s.knee > KNEE_TUCKED)) return 'T';
  if (held((s) => s.hip < HIP_FOLDED)) return 'P';
  return 'L';
}

/** The twist (rad) where the somersault angle first reaches `angle` in magnitude (linear between samples). */
function twistWhenTurned(samples: readonly FlightSample[], angle: number): number {
  for (let i = 1; i < samples.length; i++) {
    const a = Math.abs(samples[i - 1].somersault);
    const b = Math.abs(samples[i].somersault);
    if (b >= angle && a < angle) {
      const f = (angle - a) / (b - a);
      return samples[i - 1].twist + f * (samples[i].twist - samples[i - 1].twist);
    }
  }
  return samples[samples.length - 1].twist;
}

/** Reads a flight's samples (in time order, from takeoff to the first touch of the snow). */
export function readJump(samples: readonly FlightSample[]): JumpRead {
  if (samples.length === 0) throw new Error('a flight needs samples');
  const last = samples[samples.length - 1];
  const total = last.somersault;
  const count = Math.round(Math.abs(total) / TURN);
  const halfTurns = (twist: number) => Math.round(Math.abs(twist) / Math.PI);
  const wholeTurns = (twist: number) => 2 * Math.round(Math.abs(twist) / TURN);
  // somersault k spans |angle| in [k, k + 1] of total / count: whole turns, the last taking the rest
  const step = count > 0 ? Math.abs(total) / count : 0;
  const somersaults: SomersaultRead[] = [];
  for (let k = 0; k < count; k++) {
    const from = k * step;
    const to = (k + 1) * step;
    const inside = samples.filter((s) => Math.abs(s.somersault) >= from && Math.abs(s.somersault) <= to);
    const twistFrom = k === 0 ? 0 : wholeTurns(twistWhenTurned(samples, from));
    const twistTo = k === count - 1 ? halfTurns(last.twist) : wholeTurns(twistWhenTurned(samples, to));
    const halfTwists = Math.max(0, twistTo - twistFrom);
    const position = heldPosition(inside);
    somersaults.push({ position, halfTwists, token: somersaultToken(halfTwists, position) });
  }
  const tokens = somersaults.map((s) => s.token);
  const named = count > 0 && tokens.every((t): t is SomersaultToken => t !== null);
  const code: JumpCode | null = named ? { direction: total > 0 ? 'f' : 'b', somersaults: tokens } : null;
  return {
    somersaultDegrees: (total * 180) / Math.PI,
    twistDegrees: (last.twist * 180) / Math.PI,
    somersaults,
    code,
  };
}

/** The code's text, or null. */
export const jumpCodeText = (read: JumpRead): string | null => (read.code ? formatJumpCode(read.code) : null);
