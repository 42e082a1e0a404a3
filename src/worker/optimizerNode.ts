/**
 * The optimizer pool in Node: each worker a worker_threads thread running optimizerThread.ts. The
 * thread registers tsx's loader before importing it (tsx's command-line flags do not carry into
 * worker threads on Node 20), so the same TypeScript runs under `tsx` and under vitest.
 */
import { createRequire } from 'node:module';
import { availableParallelism } from 'node:os';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import { OptimizerPool, type FromOptimizer, type OptimizerPort } from '../analysis/optimizePool';

const tsxApi = pathToFileURL(
  join(dirname(createRequire(import.meta.url).resolve('tsx/package.json')), 'dist/esm/api/index.mjs'),
).href;
const entry = new URL('./optimizerThread.ts', import.meta.url).href;
const bootstrap = `import(${JSON.stringify(tsxApi)}).then((tsx) => { tsx.register(); return import(${JSON.stringify(entry)}); });`;

export function nodeOptimizerPort(): OptimizerPort {
  const worker = new Worker(bootstrap, { eval: true });
  return {
    post: (m) => worker.postMessage(m),
    listen(receive, fail) {
      worker.on('message', (m: FromOptimizer) => receive(m));
      worker.on('error', (e) => fail(e.message));
    },
    terminate: () => void worker.terminate(),
  };
}

/** A pool of worker threads; by default one per core (os.availableParallelism()). */
export const nodeOptimizerPool = (size = availableParallelism()): OptimizerPool =>
  new OptimizerPool(nodeOptimizerPort, size);
