/**
 * A motion document simulated and judged by its own sport's engine (ENGINES[doc.sport]): what
 * `npm run simulate` prints, the gallery builds and the tests replay. The same function runs in
 * Node and in the worker.
 */
import type { MotionDocument } from '../motion/document';
import { engineOf, type SportTypes } from '../sports/engines';
import type { SportRun } from '../sports/engine';
import { recordingHash } from '../sports/diving/analysis/report';

/** Hash of every recorded state of a run. */
export const runHash = (run: SportRun): string => recordingHash(run.simulation.recording);

export function simulateMotion<D extends MotionDocument>(
  doc: D,
): {
  run: SportRun;
  report: SportTypes[D['sport']]['report'];
} {
  const engine = engineOf(doc.sport);
  const start = performance.now();
  const run = engine.simulate(doc.environment, doc.events, { pushes: doc.pushes ?? [] });
  const wallSeconds = (performance.now() - start) / 1000;
  const notSimulated = doc.events.length - run.snapshots.length;
  const report = engine.report(run.simulation.recording, doc.environment, wallSeconds, notSimulated);
  return { run, report: report as SportTypes[D['sport']]['report'] };
}
