/**
 * A Web Worker of the optimizer pool: evaluates the samples of the plan it was given, each
 * simulated from its own saved state before the event (src/analysis/optimizePool.ts).
 */
import { serveOptimizer, type FromOptimizer, type ToOptimizer } from '../analysis/optimizePool';

const scope = self as unknown as {
  postMessage(message: FromOptimizer): void;
  onmessage: ((e: MessageEvent<ToOptimizer>) => void) | null;
};
const handle = serveOptimizer((m) => scope.postMessage(m));
scope.onmessage = (e) => handle(e.data);
