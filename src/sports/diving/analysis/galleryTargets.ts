/**
 * What a gallery dive must reach (the targets `npm run author` searches for) and one penalty that
 * says how far a simulated dive is from them:
 *   1. recognized as its own dive number, and a valid dive;
 *   2. a real takeoff, from the feet (src/sports/diving/analysis/takeoff.ts);
 *   3. the centre of mass rising at least MIN_RISE m after the last contact;
 *   4. at most MAX_ENTRY_ANGLE deg from vertical at first water contact;
 *   5. at most MAX_ENTRY_RMS deg through the water: sqrt(C), the thesis's entry cost as an RMS angle.
 *
 * The penalty is 0 when all hold, otherwise a sum of shortfalls each normalised by its threshold,
 * in order of weight: a wrong dive number or an invalid dive (large), then the takeoff's problems,
 * then the rise, then the angles. `score` orders every dive for a search: the penalty when it misses
 * a target (> 0), and -1 + rms / MAX_ENTRY_RMS (in [-1, 0]) when it meets them all, so a met dive
 * beats every unmet one and among met dives the smaller angle through the water wins.
 */
import { FROM_FEET_SHARE, HOP_TIME, JUMP_SPEED, MAX_FORCE_BW } from './takeoff';

/** m: least rise of the centre of mass above its height at the last contact */
export const MIN_RISE = 0.3;
/** deg: largest angle from vertical at first water contact */
export const MAX_ENTRY_ANGLE = 10;
/** deg RMS: largest sqrt(entry cost) */
export const MAX_ENTRY_RMS = 10;

/** penalty of a dive recognized as another number (or none); its distance from the wanted one is added */
export const WRONG_CODE_PENALTY = 20;
/** penalty of an invalid dive (e.g. the wrong entry for its somersaults) */
export const INVALID_PENALTY = 10;
/** penalty of a takeoff not from the feet; the shortfalls of its measures are added */
export const TAKEOFF_PENALTY = 1;
/** s: a strike on the support after the takeoff this long adds 1 to the takeoff's penalty */
export const STRUCK_SCALE = 0.05;
/** penalty of an entry angle that was never measured (no water contact), per angle */
export const NO_ENTRY_PENALTY = 5;

/** What the targets read of a report (MotionReport has all of it). */
export interface TargetReport {
  readonly code: string | null;
  readonly valid: boolean;
  /** deg */
  readonly entryAngle: number | null;
  /** rad^2 */
  readonly entryCost: number | null;
  /** half somersaults and half twists (only grade how far a wrong dive number is) */
  readonly somersaults?: number;
  readonly twists?: number;
}

/**
 * What the targets read of a takeoff analysis (TakeoffAnalysis has all of it): the rule's verdict
 * and the rise decide; the measures behind the verdict, where given, grade how far it is off.
 */
export interface TargetTakeoff {
  readonly fromFeet: boolean;
  /** m */
  readonly rise: number;
  readonly problem?: string | null;
  readonly soleVerticalShare?: number;
  readonly soleAngularShare?: number;
  /** s */
  readonly hop?: number;
  /** body weights */
  readonly peakForce?: number;
  /** m/s */
  readonly verticalSpeed?: number;
  /** s: touching the support after the takeoff */
  readonly struck?: number;
  /** m: peak height of the centre of mass above the standing one */
  readonly peakAboveStanding?: number;
}

export interface TargetResult {
  /** all five targets hold */
  readonly met: boolean;
  /** one sentence per missed target */
  readonly failures: string[];
  /** 0 when met, > 0 otherwise */
  readonly penalty: number;
  /** for a search to minimize: penalty when not met, -1 + rms / MAX_ENTRY_RMS when met */
  readonly score: number;
  /** deg: sqrt(entryCost), null without an entry */
  readonly entryRms: number | null;
}

/** The parts of a dive number, e.g. "405B" -> inward, 5 half somersaults, 0 half twists, pike. */
export interface ParsedDiveCode {
  readonly direction: number;
  readonly halfSomersaults: number;
  readonly halfTwists: number;
  readonly position: string;
}

const countDigit = (c: string): number => (c === 'X' ? 10 : Number(c));

/** "405B" and "5132D" into their parts; null if it is not a dive number. */
export function parseDiveCode(code: string): ParsedDiveCode | null {
  const c = code.toUpperCase();
  let m = /^([1-4])0([1-9X])([A-D])$/.exec(c);
  if (m) return { direction: Number(m[1]), halfSomersaults: countDigit(m[2]), halfTwists: 0, position: m[3] };
  m = /^5([1-4])([1-9X])([1-9X])([A-D])$/.exec(c);
  if (m)
    return {
      direction: Number(m[1]),
      halfSomersaults: countDigit(m[2]),
      halfTwists: countDigit(m[3]),
      position: m[4],
    };
  return null;
}

/** How far a recognized number (or none) is from the wanted one: 0 when equal, at least 1 otherwise. */
function codeDistance(report: TargetReport, wanted: string): number {
  if (report.code !== null && report.code.toUpperCase() === wanted.toUpperCase()) return 0;
  const want = parseDiveCode(wanted);
  const got = report.code === null ? null : parseDiveCode(report.code);
  if (!want) return 1;
  const somersaults = got?.halfSomersaults ?? report.somersaults ?? 0;
  const twists = got?.halfTwists ?? report.twists ?? 0;
  let d = Math.abs(want.halfSomersaults - somersaults) + Math.abs(want.halfTwists - twists);
  if (!got || got.direction !== want.direction) d += 2;
  if (!got || got.position !== want.position) d += 1;
  return Math.max(1, d);
}

const shortfall = (value: number | undefined, least: number): number =>
  value === undefined || !Number.isFinite(value) ? 0 : Math.max(0, least - value) / least;
const excess = (value: number | undefined, most: number): number =>
  value === undefined || !Number.isFinite(value) ? 0 : Math.max(0, value - most) / most;

const DEG = 180 / Math.PI;

/**
 * Whether a simulated dive meets the gallery's targets, why not, and its penalty and score.
 * `code` is the dive number it must be recognized as; without it any recognized number will do.
 */
export function galleryTargets(report: TargetReport, takeoff: TargetTakeoff, code?: string): TargetResult {
  const failures: string[] = [];
  let penalty = 0;

  const wanted = code ?? report.code;
  if (wanted === null || report.code === null || report.code.toUpperCase() !== wanted.toUpperCase()) {
    failures.push(
      `recognized as ${report.code ?? 'no dive number'}${wanted === null ? '' : `, not ${wanted.toUpperCase()}`}`,
    );
    penalty += WRONG_CODE_PENALTY + (wanted === null ? 1 : codeDistance(report, wanted));
  }
  if (!report.valid) {
    failures.push('not a valid dive');
    penalty += INVALID_PENALTY;
  }

  if (!takeoff.fromFeet) {
    failures.push(takeoff.problem ?? 'not a takeoff from the feet');
    const hop = takeoff.hop ?? 0;
    penalty +=
      TAKEOFF_PENALTY +
      shortfall(takeoff.soleVerticalShare, FROM_FEET_SHARE) +
      shortfall(takeoff.soleAngularShare, FROM_FEET_SHARE) +
      (hop > 0 ? Math.min(2, hop / HOP_TIME) : 0) +
      excess(takeoff.peakForce, MAX_FORCE_BW) +
      shortfall(takeoff.verticalSpeed, JUMP_SPEED) +
      Math.min(2, (takeoff.struck ?? 0) / STRUCK_SCALE) +
      Math.min(1, Math.max(0, -(takeoff.peakAboveStanding ?? 0)) / MIN_RISE);
  }

  if (!(takeoff.rise >= MIN_RISE)) {
    failures.push(`rise ${Number.isFinite(takeoff.rise) ? takeoff.rise.toFixed(3) : '?'} m < ${MIN_RISE} m`);
    penalty += Number.isFinite(takeoff.rise) ? Math.max(shortfall(takeoff.rise, MIN_RISE), 1e-9) : 1;
  }

  const angle = report.entryAngle;
  if (angle === null || !Number.isFinite(angle)) {
    failures.push('no entry angle (no water contact)');
    penalty += NO_ENTRY_PENALTY;
  } else if (angle > MAX_ENTRY_ANGLE) {
    failures.push(`entry angle ${angle.toFixed(1)}° > ${MAX_ENTRY_ANGLE}°`);
    penalty += excess(angle, MAX_ENTRY_ANGLE);
  }

  const cost = report.entryCost;
  const entryRms = cost === null || !Number.isFinite(cost) ? null : Math.sqrt(Math.max(0, cost)) * DEG;
  if (entryRms === null) {
    failures.push('no entry cost (no water contact)');
    penalty += NO_ENTRY_PENALTY;
  } else if (entryRms > MAX_ENTRY_RMS) {
    failures.push(`angle through the water ${entryRms.toFixed(1)}° RMS > ${MAX_ENTRY_RMS}°`);
    penalty += excess(entryRms, MAX_ENTRY_RMS);
  }

  const met = failures.length === 0;
  return {
    met,
    failures,
    penalty: met ? 0 : penalty,
    score: met ? -1 + entryRms! / MAX_ENTRY_RMS : penalty,
    entryRms,
  };
}
