/**
 * A Node worker thread of `npm run author`: evaluates candidate motions (simulation, takeoff and
 * the gallery's targets, src/sports/diving/analysis/authoring.ts) one message at a time.
 */
import { parentPort } from 'node:worker_threads';
import { evaluateMotion } from '../sports/diving/analysis/authoring';
import type { AuthorReply, AuthorRequest } from './authorPool';

const port = parentPort!;
port.on('message', (m: AuthorRequest) => {
  const reply: AuthorReply = { id: m.id, evaluation: evaluateMotion(m.doc, m.code) };
  port.postMessage(reply);
});
