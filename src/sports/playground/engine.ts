/**
 * The playground's engine on the seam (src/sports/engine.ts): the diver's body on the playground
 * (./simulation.ts), run event by event as every sport's runner does, described by ./analysis.ts.
 * Its optimizer's metric is where the motion ends: the squared distance (m^2) of the root from the
 * block's centre at the end, so a fall can be timed to land on the block.
 */
import { recordingHash } from '../../sim/recordingHash';
import type { Recording } from '../../sim/recording';
import { endStepOf, runEventsUntil } from '../runEvents';
import { schedulePushes } from '../../sim/push';
import type { EngineEvent, SportEngine, SportReport, SportSimulation } from '../engine';
import { axisValue } from '../sport';
import { DIVER } from '../diving/diver';
import { PLAYGROUND_ACTION_BY_ID, walkCommand } from './actions';
import { analyzePlayground, type PlaygroundAnalysis } from './analysis';
import { clipPose } from './clips';
import { PLAYGROUND, type PlaygroundEnvironment } from './index';
import { PLAYGROUND_LANDMARKS } from './landmarks';
import { AFTER_LAST_PRESS, FALL_BRACE, PlaygroundSimulation, type PlaygroundSnapshot } from './simulation';

export interface PlaygroundReport extends Omit<PlaygroundAnalysis, 'code'>, SportReport {
  readonly sport: 'playground';
  readonly code: PlaygroundAnalysis['code'];
  /** s simulated */
  readonly duration: number;
  readonly wallSeconds: number;
}

/** s simulated after the last event at most: the simulation's own end (simulation.ts AFTER_LAST_PRESS) */
export const AFTER_LAST_EVENT = AFTER_LAST_PRESS;
/** s: no motion is simulated beyond this */
export const MAX_DURATION = 60;
/** m: the timing window holds the values whose squared end distance is within its square of the best */
export const END_WINDOW_TOLERANCE = PLAYGROUND.metric.windowTolerance;
/** m^2: the cost of a motion with no end to measure (never: every recording has one) */
const WORST = 1e4;

const endStepFor = (events: readonly EngineEvent[], until?: number): number =>
  endStepOf(events, AFTER_LAST_EVENT, MAX_DURATION, until);

const asPlayground = (simulation: SportSimulation): PlaygroundSimulation =>
  simulation as unknown as PlaygroundSimulation;

type Stop = 'end' | 'finished';
const STOPS: Readonly<Record<Stop, (s: PlaygroundSimulation) => boolean>> = {
  end: () => false,
  finished: (s) => s.finished,
};

const analyze = (recording: Recording) => analyzePlayground(recording, PLAYGROUND_LANDMARKS.root);

export const PLAYGROUND_ENGINE: SportEngine<PlaygroundEnvironment, PlaygroundReport> = {
  id: 'playground',
  character: DIVER,
  // no balance controller: standing and walking are posed, falling is simulated
  balance: null,
  landmarks: PLAYGROUND_LANDMARKS,
  createArena: (_environment, start) => new PlaygroundSimulation(start),
  simulate: (_environment, events, options = {}) => {
    if (events.length === 0) throw new Error('a playground motion needs at least one event');
    const simulation = new PlaygroundSimulation(events[0]);
    // a push lands on the simulated body; while a clip poses it, the clip's next pose overrides it
    if (options.pushes?.length) schedulePushes(simulation, options.pushes);
    const snapshots: PlaygroundSnapshot[] = [];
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
  runFrom: (simulation, events, from, snapshots) =>
    runEventsUntil(
      asPlayground(simulation),
      events,
      from,
      snapshots as PlaygroundSnapshot[],
      endStepFor(events),
      STOPS.finished,
    ),
  verdict: (recording) => {
    const a = analyze(recording);
    return { code: a.code, name: a.name, valid: true, problem: null };
  },
  report: (recording, _environment, wallSeconds, eventsAfterTheEnd) => ({
    sport: 'playground',
    ...analyze(recording),
    dd: null,
    problem: null,
    duration: recording.duration,
    wallSeconds,
    eventsAfterTheEnd,
    trajectoryHash: recordingHash(recording),
  }),
  metric: {
    label: PLAYGROUND.metric.label,
    unit: 'm²',
    worst: WORST,
    cost: (recording) => analyze(recording).endFromBlock ** 2,
    windowTolerance: END_WINDOW_TOLERANCE,
    measured: (simulation) => simulation.finished,
  },
  targetPose: (action, x, y) => {
    const a = PLAYGROUND_ACTION_BY_ID.get(action);
    if (!a) throw new Error(`unknown action "${action}"`);
    const base = { x: 0, z: 0, heading: 0, t0: 0 };
    switch (a.id) {
      case 'walk':
        return clipPose({ ...base, kind: 'walk', speed: walkCommand(x, y).speed, phase0: 0 }, 0).angles;
      case 'point':
        return clipPose({ ...base, kind: 'point', plane: axisValue(a.x, x), elevation: axisValue(a.y, y) }, 0)
          .angles;
      case 'wave':
        return clipPose({ ...base, kind: 'wave', rate: axisValue(a.x, x), elevation: axisValue(a.y, y) }, 0)
          .angles;
      case 'fall':
        return FALL_BRACE;
      case 'go-limp':
        return {};
      default:
        return clipPose({ ...base, kind: 'stand' }, 0).angles;
    }
  },
  live: {
    phase: (simulation) => (asPlayground(simulation).segments ? 'kinematic' : 'simulated'),
    airborne: () => false,
    facing: () => 1,
    // the ground is y = 0 (site.ts)
    heightReference: () => 0,
  },
};
