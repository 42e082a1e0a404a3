/**
 * The registry of sport engines, keyed by the motion document's `sport`: the worker, the CLI, the
 * bench, the gallery and the optimizer simulate a document through ENGINES[doc.sport]. Loads
 * cannon-es; the main bundle reads only ./index.ts (definitions).
 */
import type { SportId } from './index';
import type { SportEngine } from './engine';
import { AERIALS_ENGINE, type AerialsReport } from './aerials/engine';
import type { AerialsEnvironment } from './aerials';
import { DIVING_ENGINE } from './diving/engine';
import type { DivingEnvironment } from './diving';
import { HALFPIPE_ENGINE, type HalfpipeReport } from './halfpipe/engine';
import type { HalfpipeEnvironment } from './halfpipe';
import { PLAYGROUND_ENGINE, type PlaygroundReport } from './playground/engine';
import type { PlaygroundEnvironment } from './playground';
import type { MotionReport } from './diving/analysis/report';

/** Each sport's environment and report types, by id. */
export interface SportTypes {
  diving: { environment: DivingEnvironment; report: MotionReport };
  aerials: { environment: AerialsEnvironment; report: AerialsReport };
  playground: { environment: PlaygroundEnvironment; report: PlaygroundReport };
  halfpipe: { environment: HalfpipeEnvironment; report: HalfpipeReport };
}

/** The report of any registered sport, told apart by its `sport` (what the worker sends the UI). */
export type SportReportOf<S extends SportId = SportId> = SportTypes[S]['report'];

export const ENGINES: {
  readonly [S in SportId]: SportEngine<SportTypes[S]['environment'], SportTypes[S]['report']>;
} = {
  diving: DIVING_ENGINE,
  aerials: AERIALS_ENGINE,
  playground: PLAYGROUND_ENGINE,
  halfpipe: HALFPIPE_ENGINE,
};

/** A sport's engine, with its types widened to the seam's (for code that serves every sport). */
export const engineOf = (id: SportId): SportEngine => ENGINES[id] as unknown as SportEngine;
