/**
 * The motion document, version 1 (frozen: files and links made before version 2 are read with this
 * schema, then migrated): { version: 1, sport, platform, events, title? }.
 */
import * as v from 'valibot';
import { describeValue } from './error';
import { EventsSchema, type MotionEvent } from './events';
import { MAX_TITLE_LENGTH } from './limits';
import { got, record, stringUpTo } from './schema';

export interface MotionDocumentV1 {
  readonly version: 1;
  readonly sport: 'diving';
  /** platform height, m */
  readonly platform: 5 | 10;
  /** in non-decreasing time order; the first is a START_ACTION_IDS action at t = 0 */
  readonly events: readonly MotionEvent[];
  readonly title?: string;
}

/** The version-1 schema; runSchema reports its first issue. */
export const MotionSchemaV1 = record(
  {
    version: v.literal(1, (issue) => `${describeValue(issue.input)} is not version 1`),
    sport: v.literal(
      'diving',
      (issue) =>
        `${describeValue(issue.input)} is not supported in a version-1 motion (it is "diving" only; other sports are version 3)`,
    ),
    platform: v.picklist([5, 10], (issue) => `must be 5 or 10 ${got(issue)}`),
    events: EventsSchema,
    title: v.optional(stringUpTo(MAX_TITLE_LENGTH)),
  },
  'a motion',
);
