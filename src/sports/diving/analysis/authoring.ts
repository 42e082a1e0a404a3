/**
 * Re-authoring a dive by search (`npm run author`): the motion's events as a vector of variables
 * (the gaps between event times, and each event's x and y where its action reads them), the
 * document a vector stands for (rounded as files are: times to 1 ms, x and y to 3 decimals, so
 * what the search scores is exactly what is written), and one evaluation: simulate, analyse the
 * takeoff, and score against the gallery's targets (galleryTargets.ts).
 */
import { MAX_MOTION_SECONDS, type MotionEvent } from '../../../motion/document';
import type { DivingMotion } from '..';
import { DIVING_ACTION_BY_ID } from '../actions';
import { galleryTargets, type TargetResult } from './galleryTargets';
import { simulateMotion } from '../../../analysis/motionRun';
import type { SearchSpace } from '../../../analysis/search';

/** s: the least gap between two events' times */
export const MIN_GAP = 0.01;
/** s: the largest gap the search tries */
export const MAX_GAP = 5;
/** a step of 1 moves a gap this many seconds (x and y: the whole button) */
export const TIME_SCALE = 0.5;

/** One searched variable: a gap before event `index`, or its x or y. */
export interface Variable {
  readonly index: number;
  readonly kind: 'gap' | 'x' | 'y';
}

/** The variables of a list of events: every gap after the first event, and the x and y actions read. */
export function variablesOf(events: readonly MotionEvent[]): Variable[] {
  const vars: Variable[] = [];
  events.forEach((event, index) => {
    const action = DIVING_ACTION_BY_ID.get(event.action);
    if (index > 0) vars.push({ index, kind: 'gap' });
    if (action?.x) vars.push({ index, kind: 'x' });
    if (action?.y) vars.push({ index, kind: 'y' });
  });
  return vars;
}

export const encodeEvents = (events: readonly MotionEvent[], vars: readonly Variable[]): number[] =>
  vars.map(({ index, kind }) =>
    kind === 'gap' ? Math.max(MIN_GAP, events[index].t - events[index - 1].t) : events[index][kind],
  );

export function searchSpace(vars: readonly Variable[]): SearchSpace {
  return {
    lower: vars.map((v) => (v.kind === 'gap' ? MIN_GAP : 0)),
    upper: vars.map((v) => (v.kind === 'gap' ? MAX_GAP : 1)),
    scale: vars.map((v) => (v.kind === 'gap' ? TIME_SCALE : 1)),
  };
}

const round3 = (v: number): number => Math.round(v * 1000) / 1000;
const clamp01 = (v: number): number => Math.min(1, Math.max(0, v));

/**
 * The events a vector stands for, rounded as a file holds them: times in whole ms, increasing, at
 * least MIN_GAP apart and within [0, MAX_MOTION_SECONDS]; x and y to 3 decimals in [0, 1]. The
 * actions, and x or y an action does not read, stay as in `base`.
 */
export function decodeEvents(
  base: readonly MotionEvent[],
  vars: readonly Variable[],
  vector: readonly number[],
): MotionEvent[] {
  const minGapMs = Math.round(MIN_GAP * 1000);
  const gapsMs = base.map((e, i) => (i === 0 ? 0 : Math.round((e.t - base[i - 1].t) * 1000)));
  const xs = base.map((e) => e.x);
  const ys = base.map((e) => e.y);
  vars.forEach(({ index, kind }, j) => {
    const v = vector[j];
    if (kind === 'gap') gapsMs[index] = Math.round(v * 1000);
    else if (kind === 'x') xs[index] = v;
    else ys[index] = v;
  });
  const last = base.length - 1;
  const maxMs = MAX_MOTION_SECONDS * 1000;
  let t = 0;
  return base.map((e, i) => {
    if (i > 0) {
      const gap = Number.isFinite(gapsMs[i]) ? Math.max(minGapMs, gapsMs[i]) : minGapMs;
      // room for the events still to come, each a least gap on
      t = Math.min(t + gap, maxMs - (last - i) * minGapMs);
    }
    return { t: t / 1000, action: e.action, x: round3(clamp01(xs[i])), y: round3(clamp01(ys[i])) };
  });
}

/** What one candidate dive did: the report's figures, the takeoff's, and the targets. */
export interface Evaluation {
  readonly code: string | null;
  readonly valid: boolean;
  readonly problem: string | null;
  /** deg */
  readonly entryAngle: number | null;
  /** deg RMS, sqrt(entryCost) */
  readonly entryRms: number | null;
  /** rad^2 */
  readonly entryCost: number | null;
  readonly flightTime: number | null;
  readonly maxHeight: number | null;
  readonly takeoff: {
    readonly fromFeet: boolean;
    readonly problem: string | null;
    readonly rise: number;
    readonly verticalSpeed: number;
    readonly peakForce: number;
    readonly hop: number;
    readonly soleVerticalShare: number;
    readonly soleAngularShare: number;
  } | null;
  readonly targets: TargetResult;
  /** set when the simulation or the analysis threw */
  readonly error?: string;
  readonly trajectoryHash?: string;
}

/** score of a candidate whose simulation failed: worse than any dive that ran */
export const FAILED_SCORE = 1e6;

/** Simulates a motion and scores it against the gallery's targets as dive number `code`. */
export function evaluateMotion(doc: DivingMotion, code: string): Evaluation {
  try {
    const { report } = simulateMotion(doc);
    const t = report.takeoff;
    if (!t) throw new Error('the simulation kept no contact log, so its takeoff cannot be judged');
    const targets = galleryTargets(report, t, code);
    return {
      code: report.code,
      valid: report.valid,
      problem: report.problem,
      entryAngle: report.entryAngle,
      entryRms: targets.entryRms,
      entryCost: report.entryCost,
      flightTime: report.flightTime,
      maxHeight: report.maxHeight,
      takeoff: {
        fromFeet: t.fromFeet,
        problem: t.problem,
        rise: t.rise,
        verticalSpeed: t.verticalSpeed,
        peakForce: t.peakForce,
        hop: t.hop,
        soleVerticalShare: t.soleVerticalShare,
        soleAngularShare: t.soleAngularShare,
      },
      targets,
      trajectoryHash: report.trajectoryHash,
    };
  } catch (e) {
    const error = e instanceof Error ? e.message : String(e);
    return {
      code: null,
      valid: false,
      problem: error,
      entryAngle: null,
      entryRms: null,
      entryCost: null,
      flightTime: null,
      maxHeight: null,
      takeoff: null,
      targets: {
        met: false,
        failures: [`simulation failed: ${error}`],
        penalty: FAILED_SCORE,
        score: FAILED_SCORE,
        entryRms: null,
      },
      error,
    };
  }
}

/** The document with these events (and platform), everything else as in `doc`. */
export const withEvents = (
  doc: DivingMotion,
  events: readonly MotionEvent[],
  platform?: 5 | 10,
): DivingMotion => ({
  ...doc,
  environment: { ...doc.environment, platform: platform ?? doc.environment.platform },
  events,
});

/** A version-1 motion file's text (the gallery's format): title kept, one-space indent, newline at the end. */
export function versionOneText(doc: DivingMotion): string {
  const file = {
    version: 1,
    sport: doc.sport,
    platform: doc.environment.platform,
    ...(doc.meta.title === undefined ? {} : { title: doc.meta.title }),
    events: doc.events.map(({ t, action, x, y }) => ({ t, action, x, y })),
  };
  return `${JSON.stringify(file, null, 1)}\n`;
}

/** The dive number a gallery file stands for: "405b.json" -> "405B", "105b-10m.json" -> "105B"; else the title's first word. */
export function codeFromFile(path: string, title?: string): string | null {
  const name = path.split(/[\\/]/).pop() ?? '';
  const fromName = /^(\d{3,4}[a-dA-D])(?=[-.])/.exec(name)?.[1];
  if (fromName) return fromName.toUpperCase();
  const fromTitle = /^(\d{3,4}[A-Da-d])\b/.exec(title ?? '')?.[1];
  return fromTitle ? fromTitle.toUpperCase() : null;
}
