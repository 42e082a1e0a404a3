/**
 * Half-pipe snowboarding's engine on the seam (src/sports/engine.ts): the snowboarder of tables
 * A.5/A.6 riding the environment's pipe (./simulation.ts), run event by event as every sport's
 * runner does, recognized by ./analysis.ts, with its landing cost (the board's alignment with the
 * slope and the body's with the board from the touchdown) as the optimizer's metric. Registered in
 * ENGINES (src/sports/engines.ts).
 */
import { Vec3 } from 'cannon-es';
import { schedulePushes } from '../../sim/push';
import { recordingHash } from '../../sim/recordingHash';
import { endStepOf, runEventsUntil } from '../runEvents';
import type { EngineEvent, SportEngine, SportReport, SportSimulation } from '../engine';
import { axisValue } from '../sport';
import { HALFPIPE_ACTION_BY_ID } from './actions';
import { analyzeRun, HALFPIPE_PROBLEM_KINDS, NO_LANDING_COST, type HalfpipeAnalysis } from './analysis';
import { HALFPIPE, type HalfpipeEnvironment, type HalfpipePipe } from './index';
import { SNOWBOARDER_LANDMARKS } from './landmarks';
import { pipeFrame } from './pipe';
import { snowboarderPose } from './pose';
import { HalfpipeSimulation, RIDE_ON, type HalfpipeSnapshot } from './simulation';
import { SNOWBOARDER } from './snowboarder';

/** What `npm run simulate` prints for a run, and the result card reads. */
export interface HalfpipeReport extends Omit<HalfpipeAnalysis, 'code' | 'problem'>, SportReport {
  readonly sport: 'halfpipe';
  readonly pipe: HalfpipePipe;
  /** s simulated */
  readonly duration: number;
  readonly wallSeconds: number;
}

/** s simulated after the last event if the run is not over by then */
export const AFTER_LAST_EVENT = 4;
/** s: no run is simulated beyond this */
export const MAX_DURATION = 60;
/** rad (5 deg): the timing window holds the values whose cost is within its square of the best (the other sports') */
export const LANDING_WINDOW_TOLERANCE = HALFPIPE.metric.windowTolerance;

const endStepFor = (events: readonly EngineEvent[], until?: number): number =>
  endStepOf(events, AFTER_LAST_EVENT, MAX_DURATION, until);

const asRun = (simulation: SportSimulation): HalfpipeSimulation =>
  simulation as unknown as HalfpipeSimulation;

/** The landing's cost is known: a crash (its cost is the worst whatever follows), or RIDE_ON s ridden from the touchdown. */
const landingMeasured = (simulation: SportSimulation): boolean => {
  const s = asRun(simulation);
  if (s.crashedAt !== null || s.finished) return true;
  const down = s.moments.touchdown;
  return down !== null && s.time >= down + RIDE_ON + s.recording.frameInterval;
};

type Stop = 'end' | 'finished' | 'measured';
const STOPS: Readonly<Record<Stop, (s: HalfpipeSimulation) => boolean>> = {
  end: () => false,
  finished: (s) => s.finished,
  measured: (s) => landingMeasured(s as unknown as SportSimulation),
};

const analyze = (simulation: { recording: HalfpipeSimulation['recording'] }, pipe: HalfpipePipe) =>
  analyzeRun(simulation.recording, pipe);

export const HALFPIPE_ENGINE: SportEngine<HalfpipeEnvironment, HalfpipeReport> = {
  id: 'halfpipe',
  character: SNOWBOARDER,
  // the board balance is the sport's own (./balance.ts), not the shared BalanceController
  balance: null,
  landmarks: SNOWBOARDER_LANDMARKS,
  createArena: ({ pipe }, start) => new HalfpipeSimulation(pipe, start),
  simulate: ({ pipe }, events, options = {}) => {
    if (events.length === 0) throw new Error('a run needs at least one event');
    const simulation = new HalfpipeSimulation(pipe, events[0]);
    if (options.pushes?.length) schedulePushes(simulation, options.pushes);
    const snapshots: HalfpipeSnapshot[] = [];
    runEventsUntil(
      simulation,
      events,
      0,
      snapshots,
      endStepFor(events, options.until),
      STOPS[options.until === undefined ? 'finished' : 'end'],
    );
    return { simulation, snapshots };
  },
  runFrom: (simulation, events, from, snapshots, stop) =>
    runEventsUntil(
      asRun(simulation),
      events,
      from,
      snapshots as HalfpipeSnapshot[],
      endStepFor(events),
      STOPS[stop === 'measured' ? 'measured' : 'finished'],
    ),
  verdict: (recording, { pipe }) => {
    const a = analyze({ recording }, pipe);
    return {
      code: a.code,
      name: a.name,
      valid: a.landed,
      problem:
        a.problem === null ? null : { kind: a.problemKind ?? HALFPIPE_PROBLEM_KINDS[0], words: a.problem },
    };
  },
  report: (recording, { pipe }, wallSeconds, eventsAfterTheEnd) => ({
    sport: 'halfpipe',
    pipe,
    ...analyze({ recording }, pipe),
    dd: null,
    duration: recording.duration,
    wallSeconds,
    eventsAfterTheEnd,
    trajectoryHash: recordingHash(recording),
  }),
  metric: {
    label: HALFPIPE.metric.label,
    unit: 'rad²',
    worst: NO_LANDING_COST,
    cost: (recording, { pipe }) => {
      const a = analyze({ recording }, pipe);
      return a.landed && a.landingCost !== null ? a.landingCost : NO_LANDING_COST;
    },
    windowTolerance: LANDING_WINDOW_TOLERANCE,
    measured: landingMeasured,
  },
  targetPose: (action, x, y) => {
    const a = HALFPIPE_ACTION_BY_ID.get(action);
    if (!a) throw new Error(`unknown action "${action}"`);
    return snowboarderPose(a.command(axisValue(a.x, x), axisValue(a.y, y)).pose);
  },
  live: {
    phase: (simulation) => {
      const s = asRun(simulation);
      if (s.moments.touchdown !== null) return 'landed';
      return s.stepCount > 0 && s.airborne ? 'air' : 'riding';
    },
    airborne: (simulation) => {
      const s = asRun(simulation);
      return s.stepCount > 0 && s.airborne && s.moments.touchdown === null;
    },
    facing: () => 1,
    // the HUD's height is above the lip where the rider is along the pipe (the pipe drops along its length)
    heightReference: (simulation) => {
      const s = asRun(simulation);
      const at = s.ride.boardInPipe();
      const spec = s.ride.pipe.spec;
      return pipeFrame(spec).vmult(new Vec3(at.x, s.ride.pipe.lipHeight, at.z)).y;
    },
  },
};
