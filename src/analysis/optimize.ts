/**
 * Timing optimization (thesis 4.3.2), and more: an event's time is sampled at regular intervals
 * bracketing its current value, each sample simulated from one saved state (taken at the earliest
 * sample time) to the end of the metric's window; then golden-section search refines around the
 * best sample to 1 ms. The samples also give the timing window: the range of times whose cost
 * stays within a tolerance of the best, i.e. how forgiving the timing is. An event's x or y can be
 * optimized the same way (the thesis tuned only times).
 *
 * Metric: the thesis's entry cost C = mean of E^2 from first water contact to the upper body under
 * water (rad^2), E the body's angle from vertical.
 */
import { STEP } from '../sim/world';
import { MAX_MOTION_SECONDS } from '../motion/document';
import { analyzeDive } from './diveAnalysis';
import { simulateDive, runEvents, stepOf, endStepFor } from '../sports/diving/simulateDive';
import type { DiveEvent, DiveSimulation, SimulationSnapshot } from '../sports/diving/simulation';

/** rad^2: the cost of a motion that never enters the water (worse than any entry: E <= pi) */
export const NO_ENTRY_COST = Math.PI * Math.PI;
/** rad^2 above the best cost still inside the timing window: an RMS entry error 5 deg worse */
export const WINDOW_TOLERANCE = (5 * Math.PI) / 180;
const GOLDEN = (Math.sqrt(5) - 1) / 2;

export type Parameter = 't' | 'x' | 'y';

export interface Sample {
  /** the parameter's value: s for t, [0,1] for x and y */
  value: number;
  /** rad^2 */
  cost: number;
}

export interface OptimizeOptions {
  /** samples over the bracket (default 21) */
  samples?: number;
  /** half-width of the bracket: s for t (default 0.15), [0,1] units for x and y (default 0.5) */
  range?: number;
  /** explicit sample values instead of the regular grid (a worker pool splits them so) */
  values?: number[];
  /** whether to refine around the best sample (default true) */
  refine?: boolean;
}

export interface OptimizeResult {
  index: number;
  parameter: Parameter;
  before: Sample;
  after: Sample;
  samples: Sample[];
  /** values whose cost is within WINDOW_TOLERANCE^2 of the best, contiguous around it */
  window: { from: number; to: number };
  /** simulations run */
  evaluations: number;
  /** the events with the optimized value applied */
  events: DiveEvent[];
}

/** The entry cost of a simulated dive (rad^2). */
export function entryCost(sim: DiveSimulation, platform: number): number {
  return analyzeDive(sim.recording, platform).entryCost ?? NO_ENTRY_COST;
}

/** Evaluates the cost of events[index] at other values, all from one saved state. */
export class EventEvaluator {
  private readonly base: DiveSimulation;
  private readonly start: SimulationSnapshot;
  private readonly memo = new Map<number, number>();
  evaluations = 0;

  constructor(
    readonly platform: 5 | 10,
    readonly events: readonly DiveEvent[],
    readonly index: number,
    readonly parameter: Parameter,
    /** s: the saved state is taken here (for t: the earliest sample; else the event's time) */
    startTime: number,
  ) {
    if (index < 1 || index >= events.length)
      throw new Error(`event ${index} cannot be optimized (1..${events.length - 1})`);
    const run = simulateDive({ platform, events: events.slice(0, index) }, { until: startTime });
    this.base = run.simulation;
    this.start = this.base.snapshot();
  }

  /** Events with events[index]'s parameter set to value (t kept in order, x and y in [0,1]). */
  withValue(value: number): DiveEvent[] {
    return this.events.map((e, i) => (i === this.index ? { ...e, [this.parameter]: value } : e));
  }

  cost(value: number): number {
    const key = this.parameter === 't' ? stepOf(value) : value;
    const known = this.memo.get(key);
    if (known !== undefined) return known;
    const events = this.withValue(this.parameter === 't' ? key * STEP : value);
    this.base.restore(this.start);
    runEvents(this.base, events, this.index, [], endStepFor(events), 'entered');
    const cost = entryCost(this.base, this.platform);
    this.memo.set(key, cost);
    this.evaluations++;
    return cost;
  }
}

/** The bracket a parameter may take: t stays between its neighbours' times, x and y in [0,1]. */
export function bracket(
  events: readonly DiveEvent[],
  index: number,
  parameter: Parameter,
  range: number,
): [number, number] {
  const e = events[index];
  if (parameter === 't') {
    const lo = Math.max(events[index - 1].t, e.t - range);
    const hi = Math.min(events[index + 1]?.t ?? MAX_MOTION_SECONDS, e.t + range);
    return [stepOf(lo) * STEP, stepOf(hi) * STEP];
  }
  return [Math.max(0, e[parameter] - range), Math.min(1, e[parameter] + range)];
}

export function gridValues(lo: number, hi: number, n: number, parameter: Parameter): number[] {
  const values = Array.from({ length: n }, (_, k) => (n === 1 ? lo : lo + ((hi - lo) * k) / (n - 1)));
  return parameter === 't' ? values.map((v) => stepOf(v) * STEP) : values;
}

/** The contiguous run of samples around the best whose cost is within the tolerance. */
export function timingWindow(samples: readonly Sample[], best: number): { from: number; to: number } {
  const sorted = [...samples].sort((a, b) => a.value - b.value);
  const limit = best + WINDOW_TOLERANCE * WINDOW_TOLERANCE;
  let i = sorted.findIndex((s) => s.cost === Math.min(...sorted.map((q) => q.cost)));
  let j = i;
  while (i > 0 && sorted[i - 1].cost <= limit) i--;
  while (j < sorted.length - 1 && sorted[j + 1].cost <= limit) j++;
  return { from: sorted[i].value, to: sorted[j].value };
}

/** Golden-section search for the minimum of f on [a, b] down to `tolerance`. */
export function goldenSection(f: (x: number) => number, a: number, b: number, tolerance: number): Sample {
  let c = b - GOLDEN * (b - a);
  let d = a + GOLDEN * (b - a);
  let fc = f(c);
  let fd = f(d);
  while (b - a > tolerance) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - GOLDEN * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + GOLDEN * (b - a);
      fd = f(d);
    }
  }
  return fc <= fd ? { value: c, cost: fc } : { value: d, cost: fd };
}

export function optimizeEvent(
  platform: 5 | 10,
  events: readonly DiveEvent[],
  index: number,
  parameter: Parameter,
  options: OptimizeOptions = {},
): OptimizeResult {
  const n = options.samples ?? 21;
  const range = options.range ?? (parameter === 't' ? 0.15 : 0.5);
  const [lo, hi] = bracket(events, index, parameter, range);
  const startTime = parameter === 't' ? lo : events[index].t;
  const evaluator = new EventEvaluator(platform, events, index, parameter, startTime);
  const current = events[index][parameter];
  const before: Sample = { value: current, cost: evaluator.cost(current) };
  const values = options.values ?? gridValues(lo, hi, n, parameter);
  const samples = values.map((value) => ({ value, cost: evaluator.cost(value) }));
  let best = [...samples, before].reduce((a, b) => (b.cost < a.cost ? b : a));
  if (options.refine !== false && samples.length > 1) {
    const spacing = (hi - lo) / Math.max(1, values.length - 1);
    const a = Math.max(lo, best.value - spacing);
    const b = Math.min(hi, best.value + spacing);
    const resolution = parameter === 't' ? STEP : 0.001;
    const refined = goldenSection((v) => evaluator.cost(v), a, b, resolution);
    if (parameter === 't') refined.value = stepOf(refined.value) * STEP;
    if (refined.cost < best.cost) best = refined;
  }
  return {
    index,
    parameter,
    before,
    after: best,
    samples,
    window: timingWindow(samples, best.cost),
    evaluations: evaluator.evaluations,
    events: evaluator.withValue(best.value),
  };
}
