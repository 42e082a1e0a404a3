/**
 * A Node worker thread of the optimizer pool (the bench and the CLI): evaluates samples of the
 * plan it was given, each simulated from its own saved state (src/analysis/optimizePool.ts).
 */
import { parentPort } from 'node:worker_threads';
import { serveOptimizer, type ToOptimizer } from '../analysis/optimizePool';

const port = parentPort!;
const handle = serveOptimizer((m) => port.postMessage(m));
port.on('message', (m: ToOptimizer) => handle(m));
