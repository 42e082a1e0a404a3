/**
 * Freestyle aerial skiing's engine on the seam (src/sports/engine.ts): the skier of tables A.3/A.4
 * on the site's lane of the environment's kicker (./simulation.ts), run event by event as diving's
 * runner does, judged by ./analysis.ts, with the thesis's landing cost (4.3.2) as the optimizer's
 * metric. Registered in ENGINES (src/sports/engines.ts).
 */
import { schedulePushes } from '../../sim/push';
import { recordingHash } from '../../sim/recordingHash';
import { endStepOf, runEventsUntil } from '../runEvents';
import type { Recording } from '../../sim/recording';
import type { EngineEvent, SportEngine, SportSimulation } from '../engine';
import { AERIALS_ACTION_BY_ID } from './actions';
import { analyzeJump, JUMP_PROBLEM_KINDS, NO_LANDING_COST, type JumpAnalysis } from './analysis';
import type { KickerSize } from './data/site';
import { AERIALS, type AerialsEnvironment } from './index';
import { SKIER_BALANCE, SKIER_LANDMARKS } from './landmarks';
import { skierPose } from './pose';
import { AerialsSimulation, type AerialsSnapshot } from './simulation';
import { SKIER } from './skier';

/** What `npm run simulate` will print for a jump, and the result card reads. */
export interface AerialsReport extends JumpAnalysis {
  readonly sport: 'aerials';
  readonly kicker: KickerSize;
  /** s simulated */
  readonly duration: number;
  readonly wallSeconds: number;
  /** events after the jump was over, not simulated */
  readonly eventsAfterTheEnd: number;
  /** SHA-256 of the recorded states: the seam's report has it (share links, replays) */
  readonly trajectoryHash: string;
}

/** s simulated after the last event if the jump is not over by then */
export const AFTER_LAST_EVENT = 6;
/** s: no jump is simulated beyond this */
export const MAX_DURATION = 60;
/** rad (5 deg): the timing window holds the values whose cost is within its square of the best (diving's) */
export const LANDING_WINDOW_TOLERANCE = AERIALS.metric.windowTolerance;

const endStepFor = (events: readonly EngineEvent[], until?: number): number =>
  endStepOf(events, AFTER_LAST_EVENT, MAX_DURATION, until);

const asSkier = (simulation: SportSimulation): AerialsSimulation =>
  simulation as unknown as AerialsSimulation;

/**
 * The landing's cost is known: one recorded frame past the end of the landing area, the jump over,
 * or a crash. A part other than the skis on the snow before the end of the landing area makes the
 * jump a crash (analysis.ts firstOtherTouch), whose cost is the metric's worst whatever follows, so
 * an optimizer's sample stops there instead of simulating the fall (CRASH_MARGIN) or the rest of
 * the landing area: of bL's landing event's 22 samples (the present time and 21), 16 crashed.
 */
const landingMeasured = (simulation: SportSimulation): boolean => {
  const s = asSkier(simulation);
  const end = s.moments.landingAreaEnd;
  const crashed = s.crashedAt;
  if (crashed !== null && (end === null || crashed <= end)) return true;
  return s.finished || (end !== null && s.time >= end + s.recording.frameInterval);
};

type Stop = 'end' | 'finished' | 'measured';
const STOPS: Readonly<Record<Stop, (s: AerialsSimulation) => boolean>> = {
  end: () => false,
  finished: (s) => s.finished,
  measured: (s) => landingMeasured(s as unknown as SportSimulation),
};

/** From the simulation's state to endStep or the stop (../runEvents.ts). */
function runEvents(
  simulation: AerialsSimulation,
  events: readonly EngineEvent[],
  from: number,
  snapshots: AerialsSnapshot[],
  endStep: number,
  stopWhen: Stop,
): void {
  runEventsUntil(simulation, events, from, snapshots, endStep, STOPS[stopWhen]);
}

const createArena = ({ kicker }: AerialsEnvironment, start: EngineEvent): AerialsSimulation =>
  new AerialsSimulation(kicker, start);

export const AERIALS_ENGINE: SportEngine<AerialsEnvironment, AerialsReport> = {
  id: 'aerials',
  character: SKIER,
  balance: SKIER_BALANCE,
  landmarks: SKIER_LANDMARKS,
  createArena: (environment, start) => createArena(environment, start),
  simulate: (environment, events, options = {}) => {
    if (events.length === 0) throw new Error('a jump needs at least one event');
    const simulation = createArena(environment, events[0]);
    if (options.pushes?.length) schedulePushes(simulation, options.pushes);
    const snapshots: AerialsSnapshot[] = [];
    runEvents(
      simulation,
      events,
      0,
      snapshots,
      endStepFor(events, options.until),
      options.until === undefined ? 'finished' : 'end',
    );
    return { simulation, snapshots };
  },
  runFrom: (simulation, events, from, snapshots, stop) =>
    runEvents(
      asSkier(simulation),
      events,
      from,
      snapshots as AerialsSnapshot[],
      endStepFor(events),
      stop === 'measured' ? 'measured' : 'finished',
    ),
  verdict: (recording, { kicker }) => {
    const a = analyzeJump(recording, kicker);
    return {
      code: a.code,
      name: a.name,
      valid: a.landed && a.problemKind === null,
      problem: a.problem === null ? null : { kind: a.problemKind ?? JUMP_PROBLEM_KINDS[0], words: a.problem },
    };
  },
  report: (recording, { kicker }, wallSeconds, eventsAfterTheEnd) => ({
    sport: 'aerials',
    kicker,
    ...analyzeJump(recording, kicker),
    duration: recording.duration,
    wallSeconds,
    eventsAfterTheEnd,
    trajectoryHash: recordingHash(recording),
  }),
  metric: {
    label: AERIALS.metric.label,
    unit: 'rad²',
    worst: NO_LANDING_COST,
    // the thesis's landing cost, but a crash costs as much as no landing: a hand brushing the snow
    // just after the touchdown ends the jump early, and the error until then can be small (an fT
    // landed 0.2 s late was "fixed" into a hand drag at 7.9 deg RMS before this)
    cost: (recording: Recording, { kicker }) => {
      const a = analyzeJump(recording, kicker);
      return a.landed && a.landingCost !== null ? a.landingCost : NO_LANDING_COST;
    },
    windowTolerance: LANDING_WINDOW_TOLERANCE,
    measured: landingMeasured,
  },
  targetPose: (action, x, y) => {
    const a = AERIALS_ACTION_BY_ID.get(action);
    if (!a) throw new Error(`unknown action "${action}"`);
    const value = (axis: typeof a.x, u: number) =>
      axis === null ? 0 : axis.from + (axis.to - axis.from) * u;
    return skierPose(a.command(value(a.x, x), value(a.y, y)).pose);
  },
  live: {
    phase: (simulation) => {
      const s = asSkier(simulation);
      if (s.moments.touchdown !== null) return 'landed';
      return s.stepCount === 0 || !s.airborne ? 'in-run' : 'flight';
    },
    airborne: (simulation) => {
      const s = asSkier(simulation);
      return s.stepCount > 0 && s.airborne && s.moments.touchdown === null;
    },
    // every skier is built facing +z, down the site
    facing: () => 1,
    // the HUD's height is above the table, as a jump's height is told (analysis.ts heightAboveTable)
    heightReference: (simulation) => asSkier(simulation).site.tableHeight,
  },
};
