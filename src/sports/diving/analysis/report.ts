/**
 * A motion document simulated and analysed: what `npm run simulate` prints and what the app shows
 * at the end of a dive. The same function runs in Node and in the worker.
 */
import { recordingHash } from '../../../sim/recordingHash';
import type { Recording } from '../../../sim/recording';
import type { DiveInput } from '../simulateDive';
import type { DiveEvent } from '../simulation';
import type { PlatformHeight } from '../environment';
import { analyzeDive, type DiveAnalysis } from './diveAnalysis';
import { judgeEntry, type EntryVerdict } from './entryVerdict';
import { entrySummary } from './entryWords';
import type { TakeoffAnalysis } from './takeoff';

export interface MotionReport {
  sport: 'diving';
  platform: number;
  code: string | null;
  name: string;
  dd: number | null;
  valid: boolean;
  problem: string | null;
  /** half somersaults and half twists, as dive numbers count them */
  somersaults: number;
  twists: number;
  /** deg: signed rotation behind those counts (+ forward somersault) */
  somersaultDegrees: number;
  twistDegrees: number;
  /** the entry the somersault count calls for, and the one the diver made */
  expectedEntry: DiveAnalysis['expectedEntry'];
  entry: DiveAnalysis['entry'];
  /** s: first water contact */
  entryTime: number | null;
  position: DiveAnalysis['position'];
  /** deg: the smallest hip angle (180 straight) and the largest knee flexion (0 straight) held 0.15 s in flight */
  heldHipAngle: number;
  heldKneeFlexion: number;
  /** s */
  flightTime: number | null;
  /** m above the water */
  maxHeight: number;
  /** deg from vertical at first water contact */
  entryAngle: number | null;
  /** rad^2, thesis 4.3.2 */
  entryCost: number | null;
  /** deg RMS: the angle through the water, sqrt(entryCost) (src/sports/diving/analysis/entryWords.ts names them all) */
  entryRmsAngle: number | null;
  /** deg: the largest angle from vertical through the water */
  entryMaxAngle: number | null;
  /** deg, signed in the somersault plane at first contact: + over (past vertical), - short */
  entryContactRotation: number | null;
  /** over, short or sideways: at first contact, and through the water */
  entryContactSense: DiveAnalysis['entryContactSense'];
  entrySense: DiveAnalysis['entrySense'];
  /** one verdict from both angles (src/sports/diving/analysis/entryVerdict.ts) */
  entryVerdict: EntryVerdict | null;
  /** the entry in words, e.g. "first contact 3° over; through the water 22° RMS over, at most 41°: acceptable" */
  entrySummary: string | null;
  /** the takeoff: where the push came from, speeds, rise, peak force, hops; null if not measured */
  takeoff: TakeoffAnalysis | null;
  /** events timed after the dive was over (in the water, or fallen on the platform): not simulated */
  eventsAfterTheEnd: number;
  simulatedSeconds: number;
  wallSeconds: number;
  /** simulated seconds per wall second */
  realtimeFactor: number;
  /** SHA-256 of the recorded states */
  trajectoryHash: string;
}

export { recordingHash } from '../../../sim/recordingHash';

/**
 * The report of a recorded dive; wallSeconds is how long simulating it took (0 if unknown),
 * eventsAfterTheEnd how many of its events came after the dive was over.
 */
export function reportFor(
  rec: Recording,
  platform: number,
  wallSeconds: number,
  eventsAfterTheEnd = 0,
): MotionReport {
  const a = analyzeDive(rec, platform);
  return {
    sport: 'diving',
    platform,
    code: a.code,
    name: a.name,
    dd: a.dd,
    valid: a.valid,
    problem: a.problem,
    somersaults: a.somersaults,
    twists: a.twists,
    somersaultDegrees: a.somersaultDegrees,
    twistDegrees: a.twistDegrees,
    expectedEntry: a.expectedEntry,
    entry: a.entry,
    entryTime: a.entryTime,
    position: a.position,
    heldHipAngle: a.heldHipAngle,
    heldKneeFlexion: a.heldKneeFlexion,
    flightTime: a.flightTime,
    maxHeight: a.maxHeight,
    entryAngle: a.entryAngle,
    entryCost: a.entryCost,
    ...entryFields(a),
    simulatedSeconds: rec.duration,
    wallSeconds,
    realtimeFactor: wallSeconds > 0 ? rec.duration / wallSeconds : 0,
    takeoff: a.takeoff,
    eventsAfterTheEnd,
    trajectoryHash: recordingHash(rec),
  };
}

/** The entry's fields of the report: its angles, their senses, the verdict and the words. */
function entryFields(a: DiveAnalysis) {
  const figures = {
    entryRmsAngle: a.entryRmsAngle,
    entryMaxAngle: a.entryMaxAngle,
    entryContactRotation: a.entryContactRotation,
    entryContactSense: a.entryContactSense,
    entrySense: a.entrySense,
    entryVerdict: judgeEntry(a),
  };
  return { ...figures, entrySummary: entrySummary({ ...figures, entryAngle: a.entryAngle }) };
}

/** What the diving simulation needs of a diving motion document: the platform height and the events. */
export const diveInput = (doc: {
  environment: { platform: PlatformHeight };
  events: readonly DiveEvent[];
}): DiveInput => ({
  platform: doc.environment.platform,
  events: doc.events,
});
