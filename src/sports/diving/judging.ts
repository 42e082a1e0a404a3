/**
 * Platform diving's judges on the seam (src/sports/judge.ts): a panel of seven awarding 0 to 10
 * in half points, the 2 highest and 2 lowest dropped, the middle 3 summed and multiplied by the
 * dive's DD (World Aquatics Competition Regulations; a panel of 5 drops the highest and lowest:
 * ../shared/domain/reference.md A3). The DD is the dive catalogue's for the platform
 * (../shared/domain/dives.json, src/sports/diving/analysis/diveCatalog.ts), as the report carries it.
 *
 * The rules judge the take-off ("bold, high, a safe distance"), the flight ("position shapes crisp,
 * held long enough to identify") and the entry ("vertical or nearly so, body straight"), and give
 * 0 to a failed dive. No official numbers map these to points (the rules give the bands only:
 * completely failed 0, unsatisfactory 0.5-2, deficient 2.5-4.5, satisfactory 5-6, good 6.5-8,
 * very good 8.5-10), so the mapping below is ours, stated as tables:
 * - take-off: the centre of mass's rise above its height at the last push (m); a hop costs 2;
 * - flight: the shape held for 0.15 s (the recognizer's hold): straight (A, and a free D) by how far
 *   the hips stayed from 180 deg, pike (B) by how closed the hips were, tuck (C) by the hips and
 *   the knees' flexion together;
 * - entry: the mean of the angle from vertical at first contact and the RMS angle through the
 *   water (deg, src/sports/diving/analysis/entryWords.ts).
 * A dive the analysis calls invalid (no real take-off, the wrong end first, flat) is a failed dive.
 * Each judge weighs the three parts differently (the panel table): real panels differ, and
 * dropping the extremes is the rule's answer to that.
 */
import { clamp, markAt, panelScore, toStep, type MarkTable } from '../../analysis/judgesPanel';
import type { MotionReport } from './analysis/report';
import type { DivePosition } from './analysis/diveCatalog';
import { contactText, waterText } from './analysis/entryWords';
import type { ScoreElement, SportJudge, SportScore } from '../judge';

/** points for the rise (m) */
export const TAKEOFF_MARKS: MarkTable = [
  [0, 2],
  [0.15, 5],
  [0.3, 7.5],
  [0.45, 9.5],
  [0.55, 10],
];
/** points off the take-off for a hop before the last push */
export const HOP_DEDUCTION = 2;

/** the straight body: points for how far the hips bent from straight (deg, 180 - hip angle) */
const STRAIGHT_MARKS: MarkTable = [
  [0, 10],
  [10, 9],
  [20, 8],
  [40, 5],
  [60, 3],
];
/** pike and tuck: points for the hip angle held (deg, 0 closed) */
const CLOSED_HIP_MARKS: MarkTable = [
  [45, 10],
  [60, 9],
  [90, 7],
  [120, 5],
];
/** tuck: points for the knees' flexion held (deg, 0 straight) */
const TUCK_KNEE_MARKS: MarkTable = [
  [60, 6],
  [90, 8],
  [120, 10],
];

/** The flight's mark by the position the dive was recognized in: hip angle and knee flexion held (deg). */
const FLIGHT_MARKS: Readonly<Record<DivePosition, (hip: number, knee: number) => number>> = {
  A: (hip) => markAt(STRAIGHT_MARKS, 180 - hip),
  B: (hip) => markAt(CLOSED_HIP_MARKS, hip),
  C: (hip, knee) => (markAt(CLOSED_HIP_MARKS, hip) + markAt(TUCK_KNEE_MARKS, knee)) / 2,
  // free position (twisting dives): judged as straight, the shape twisting dives hold
  D: (hip) => markAt(STRAIGHT_MARKS, 180 - hip),
};

/** points for the angle from vertical at first contact (deg) */
export const CONTACT_MARKS: MarkTable = [
  [0, 10],
  [5, 9.5],
  [10, 8.5],
  [20, 6.5],
  [30, 5],
  [45, 2],
  [60, 0],
];
/** points for the RMS angle through the water (deg) */
export const THROUGH_WATER_MARKS: MarkTable = [
  [0, 10],
  [5, 9.5],
  [10, 9],
  [15, 8],
  [25, 6],
  [45, 2],
  [60, 0],
];

/** The panel: each judge's weights of take-off, flight and entry (each row sums to 1). */
export const DIVING_PANEL: readonly (readonly [number, number, number])[] = [
  [0.2, 0.3, 0.5],
  [0.25, 0.25, 0.5],
  [0.2, 0.2, 0.6],
  [0.3, 0.3, 0.4],
  [0.2, 0.4, 0.4],
  [0.25, 0.35, 0.4],
  [0.15, 0.25, 0.6],
];
/** awards dropped at each end: 2 of 7 (a panel of 5 would drop 1) */
export const DIVING_DROP = 2;
export const DIVING_RULES =
  'World Aquatics: 7 judges award 0-10 in half points; the 2 highest and 2 lowest are dropped, the middle 3 summed × DD';

/** whole degrees, as the card shows the entry's angles */
const deg = (x: number) => `${x.toFixed(0)}°`;

/** The three parts' marks (0-10) and the measurements behind them. */
export function diveElements(r: MotionReport): ScoreElement[] {
  const rise = r.takeoff?.rise ?? 0;
  const hop = (r.takeoff?.hop ?? 0) > 0;
  const hip = Number.isFinite(r.heldHipAngle) ? r.heldHipAngle : 180;
  const knee = Number.isFinite(r.heldKneeFlexion) ? r.heldKneeFlexion : 0;
  const contact = r.entryAngle ?? 90;
  const water = r.entryRmsAngle ?? 90;
  const shape =
    r.position === 'C'
      ? `tuck held at hips ${deg(hip)}, knees bent ${deg(knee)}`
      : r.position === 'B'
        ? `pike held at hips ${deg(hip)}`
        : `${r.position === 'D' ? 'free' : 'straight'}, hips at most ${deg(180 - hip)} from straight`;
  return [
    {
      id: 'takeoff',
      label: 'take-off',
      measured: `rose ${rise.toFixed(2)} m${hop ? ', with a hop' : ''}`,
      mark: clamp(markAt(TAKEOFF_MARKS, rise) - (hop ? HOP_DEDUCTION : 0), 0, 10),
      max: 10,
    },
    { id: 'flight', label: 'flight', measured: shape, mark: FLIGHT_MARKS[r.position](hip, knee), max: 10 },
    {
      id: 'entry',
      label: 'entry',
      measured:
        r.entryAngle === null
          ? 'no entry'
          : // the entry's angles in the card's own words (src/sports/diving/analysis/entryWords.ts)
            `${contactText(r.entryAngle, r.entryContactSense)} at first contact, ${waterText(r.entryRmsAngle, r.entrySense)} through the water`,
      mark: (markAt(CONTACT_MARKS, contact) + markAt(THROUGH_WATER_MARKS, water)) / 2,
      max: 10,
    },
  ];
}

export function scoreDive(r: MotionReport): SportScore {
  const elements = diveElements(r);
  const failed = r.valid ? null : `failed dive: ${r.problem ?? 'not a valid dive'}`;
  const awards = DIVING_PANEL.map((weights) => {
    const parts = weights.map((w, i) => (failed ? 0 : w * elements[i].mark));
    return {
      award: toStep(
        parts.reduce((s, p) => s + p, 0),
        0.5,
      ),
      parts,
    };
  });
  return panelScore(DIVING_RULES, elements, awards, DIVING_DROP, r.dd, failed);
}

export const DIVING_JUDGE: SportJudge<MotionReport> = { score: scoreDive };
