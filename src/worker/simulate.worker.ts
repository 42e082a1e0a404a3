/**
 * A Web Worker that hosts the simulation core: it receives a motion document, validates it,
 * simulates it and answers with the analysis. (The online-mode worker of issue 3 grows from here.)
 */
import { MotionError, parseMotion } from '../motion/document';
import { simulateMotion, type MotionReport } from '../analysis/report';

export type SimulateRequest = { motion: unknown };
export type SimulateResponse = { ok: true; report: MotionReport } | { ok: false; error: string };

self.onmessage = (event: MessageEvent<SimulateRequest>) => {
  let response: SimulateResponse;
  try {
    response = { ok: true, report: simulateMotion(parseMotion(event.data.motion)).report };
  } catch (e) {
    response = { ok: false, error: e instanceof MotionError ? e.message : String(e) };
  }
  self.postMessage(response);
};
