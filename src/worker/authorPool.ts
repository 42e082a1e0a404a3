/**
 * Evaluating candidate motions for `npm run author` on worker threads (or in this thread with one
 * worker). Each thread registers tsx's loader before importing authorThread.ts, as the optimizer's
 * threads do (src/worker/optimizerNode.ts). A batch's evaluations come back in the order asked,
 * whichever thread ran them, and the simulation is deterministic, so the results do not depend on
 * the number of workers.
 */
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import { evaluateMotion, type Evaluation } from '../sports/diving/analysis/authoring';
import type { DivingMotion } from '../sports/diving';

export interface AuthorRequest {
  readonly id: number;
  readonly doc: DivingMotion;
  readonly code: string;
}

export interface AuthorReply {
  readonly id: number;
  readonly evaluation: Evaluation;
}

const tsxApi = pathToFileURL(
  join(dirname(createRequire(import.meta.url).resolve('tsx/package.json')), 'dist/esm/api/index.mjs'),
).href;
const entry = new URL('./authorThread.ts', import.meta.url).href;
const bootstrap = `import(${JSON.stringify(tsxApi)}).then((tsx) => { tsx.register(); return import(${JSON.stringify(entry)}); });`;

export interface AuthorPool {
  /** the evaluations of the documents, in their order */
  evaluate(docs: readonly DivingMotion[], code: string): Promise<Evaluation[]>;
  close(): void;
}

/** In this thread, one after another. */
export const localAuthorPool = (): AuthorPool => ({
  evaluate: (docs, code) => Promise.resolve(docs.map((doc) => evaluateMotion(doc, code))),
  close: () => undefined,
});

/** `size` worker threads; each takes the next waiting document as soon as it is free. */
export function threadAuthorPool(size: number): AuthorPool {
  const workers = Array.from({ length: size }, () => new Worker(bootstrap, { eval: true }));
  let nextId = 0;
  const pending = new Map<number, { resolve: (e: Evaluation) => void; reject: (e: Error) => void }>();
  const queue: AuthorRequest[] = [];
  const idle: Worker[] = [...workers];
  let failure: Error | null = null;

  const pump = () => {
    while (idle.length > 0 && queue.length > 0) idle.shift()!.postMessage(queue.shift()!);
  };
  for (const worker of workers) {
    worker.on('message', (m: AuthorReply) => {
      const job = pending.get(m.id);
      pending.delete(m.id);
      idle.push(worker);
      job?.resolve(m.evaluation);
      pump();
    });
    worker.on('error', (e) => {
      failure = e;
      for (const job of pending.values()) job.reject(e);
      pending.clear();
    });
  }
  return {
    evaluate(docs, code) {
      if (failure) return Promise.reject(failure);
      const jobs = docs.map(
        (doc) =>
          new Promise<Evaluation>((resolve, reject) => {
            const id = nextId++;
            pending.set(id, { resolve, reject });
            queue.push({ id, doc, code });
          }),
      );
      pump();
      return Promise.all(jobs);
    },
    close() {
      for (const worker of workers) void worker.terminate();
    },
  };
}

export const authorPool = (workers: number): AuthorPool =>
  workers <= 1 ? localAuthorPool() : threadAuthorPool(workers);
