/**
 * The optimizer pool in the browser: each worker a module Web Worker (optimizer.worker.ts), as
 * many as the machine has cores but one (the page's), and two on a 2-core machine (poolSizeFor).
 * One pool for the page, its workers started at the first run and kept for the next ones.
 */
import { OptimizerPool, poolSizeFor, type FromOptimizer, type OptimizerPort } from '../analysis/optimizePool';

export function webOptimizerPort(): OptimizerPort {
  const worker = new Worker(new URL('./optimizer.worker.ts', import.meta.url), { type: 'module' });
  return {
    post: (m) => worker.postMessage(m),
    listen(receive, fail) {
      worker.onmessage = (e: MessageEvent<FromOptimizer>) => receive(e.data);
      worker.onerror = (e) => fail(e.message || 'the worker could not start');
    },
    terminate: () => worker.terminate(),
  };
}

let shared: OptimizerPool | null = null;

export function browserOptimizerPool(): OptimizerPool {
  shared ??= new OptimizerPool(webOptimizerPort, poolSizeFor(navigator.hardwareConcurrency));
  return shared;
}
