/**
 * The motion document, version 2 (the latest): { version: 2, sport, environment: { platform },
 * events, meta: { title?, author?, created?, simulator?, trajectoryHash? } }, and its valibot schema.
 */
import * as v from 'valibot';
import { describeValue } from './error';
import { EventsSchema, type MotionEvent } from './events';
import { isIsoDateTime } from './isoDateTime';
import { MAX_AUTHOR_LENGTH, MAX_SIMULATOR_LENGTH, MAX_TITLE_LENGTH } from './limits';
import { got, record, stringUpTo } from './schema';

/** Where the motion happens. */
export interface MotionEnvironment {
  /** platform height, m */
  readonly platform: 5 | 10;
}

/** What the motion is and where it came from; every field is optional. */
export interface MotionMeta {
  readonly title?: string;
  readonly author?: string;
  /** when the motion was made: ISO 8601 date and time with seconds and offset, "2025-03-01T12:30:00.000Z" */
  readonly created?: string;
  /** what simulated it, e.g. "animation-palette 0.1.0 / cannon-es 0.20.0" */
  readonly simulator?: string;
  /** the trajectoryHash (SHA-256, 64 lowercase hex digits) of the recording this motion gave */
  readonly trajectoryHash?: string;
}

export interface MotionDocumentV2 {
  readonly version: 2;
  readonly sport: 'diving';
  readonly environment: MotionEnvironment;
  /** in non-decreasing time order; the first is a START_ACTION_IDS action at t = 0 */
  readonly events: readonly MotionEvent[];
  readonly meta: MotionMeta;
}

/** Keys of meta in their canonical order. */
export const META_KEYS = ['title', 'author', 'created', 'simulator', 'trajectoryHash'] as const;

const EnvironmentSchema = record(
  { platform: v.picklist([5, 10], (issue) => `must be 5 or 10 ${got(issue)}`) },
  'an environment',
);

export const MetaSchema = record(
  {
    title: v.optional(stringUpTo(MAX_TITLE_LENGTH)),
    author: v.optional(stringUpTo(MAX_AUTHOR_LENGTH)),
    created: v.optional(
      v.pipe(
        v.string((issue) => `must be a string ${got(issue)}`),
        v.check(
          isIsoDateTime,
          (issue) =>
            `must be an ISO 8601 date and time such as "2025-03-01T12:30:00Z" (got ${describeValue(issue.input)})`,
        ),
      ),
    ),
    simulator: v.optional(stringUpTo(MAX_SIMULATOR_LENGTH)),
    trajectoryHash: v.optional(
      v.pipe(
        v.string((issue) => `must be a string ${got(issue)}`),
        v.regex(/^[0-9a-f]{64}$/, (issue) => `must be 64 lowercase hex digits, a SHA-256 ${got(issue)}`),
      ),
    ),
  },
  'meta',
  `an object with any of ${META_KEYS.join(', ')}`,
);

/** The version-2 schema; runSchema reports its first issue. */
export const MotionSchemaV2 = record(
  {
    version: v.literal(2, (issue) => `${describeValue(issue.input)} is not version 2`),
    sport: v.literal(
      'diving',
      (issue) =>
        `${describeValue(issue.input)} is not supported in a version-2 motion (it is "diving" only; other sports are version 3)`,
    ),
    environment: EnvironmentSchema,
    events: EventsSchema,
    meta: MetaSchema,
  },
  'a motion',
);
