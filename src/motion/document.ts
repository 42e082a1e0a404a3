/**
 * The motion document, version 1: the small JSON record of a designed dive (which action buttons
 * the user pressed, where and when) that replays deterministically and travels in links and files.
 * Holds the document type, its valibot schema, the validators parseMotion / parseMotionJson (which
 * throw only MotionError, with a message naming the problem and where) and the canonical writer.
 */
import * as v from 'valibot';
import { DIVING_ACTION_IDS, type DivingActionId } from '../sports/diving/actionIds';

/** The document version this code reads and writes. */
export const MOTION_VERSION = 1;
/** Latest event time (simulated seconds from the start of the motion). */
export const MAX_MOTION_SECONDS = 60;
/** Most events one document may hold. */
export const MAX_MOTION_EVENTS = 200;
/** Longest title, in UTF-16 code units (String.length). */
export const MAX_TITLE_LENGTH = 200;
/** Longest JSON text parseMotionJson reads, in UTF-16 code units (1 MB of ASCII). */
export const MAX_MOTION_JSON_LENGTH = 1_000_000;
/** Actions a motion may (and must) start with: the diver standing on the platform at t = 0. */
export const START_ACTION_IDS = [
  'stand-forward',
  'stand-backward',
] as const satisfies readonly DivingActionId[];

/** One press of an action button. */
export interface MotionEvent {
  /** simulated seconds from the start of the motion, 0..MAX_MOTION_SECONDS */
  readonly t: number;
  readonly action: DivingActionId;
  /** where in the action's 2D button the user pressed, each 0..1 */
  readonly x: number;
  readonly y: number;
}

export interface MotionDocument {
  readonly version: typeof MOTION_VERSION;
  readonly sport: 'diving';
  /** platform height, m */
  readonly platform: 5 | 10;
  /** in non-decreasing time order; the first is a START_ACTION_IDS action at t = 0 */
  readonly events: readonly MotionEvent[];
  readonly title?: string;
}

/** An input that is not a valid motion document; the message names the problem and where. */
export class MotionError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'MotionError';
  }
}

/** A short, never-throwing description of any value for messages: 1.5, "tuck", an object. */
function describe(value: unknown): string {
  switch (typeof value) {
    case 'number':
      return Object.is(value, -0) ? '-0' : String(value);
    case 'string':
      return value.length <= 40
        ? JSON.stringify(value)
        : `${JSON.stringify(value.slice(0, 40))}... (${value.length} characters)`;
    case 'bigint':
      return `${value}n`;
    case 'boolean':
    case 'undefined':
      return String(value);
    case 'object':
      return value === null ? 'null' : Array.isArray(value) ? 'an array' : 'an object';
    default:
      return `a ${typeof value}`;
  }
}

const got = (issue: v.BaseIssue<unknown>): string => `(got ${describe(issue.input)})`;

const isRecord = (value: unknown): value is Record<string, unknown> =>
  typeof value === 'object' && value !== null && !Array.isArray(value);

/** A strict object that also rejects arrays, with messages for a missing or an unknown key. */
function record<const TEntries extends v.ObjectEntries>(entries: TEntries, what: string) {
  const keys = Object.keys(entries).join(', ');
  return v.pipe(
    v.custom<Record<string, unknown>>(isRecord, (issue) => `must be an object with ${keys} ${got(issue)}`),
    v.strictObject(entries, (issue) =>
      issue.expected === 'never' ? `is not allowed (${what} has ${keys})` : 'is missing',
    ),
  );
}

function numberIn(min: number, max: number, what: string) {
  const message = (issue: v.BaseIssue<unknown>) => `must be ${what} between ${min} and ${max} ${got(issue)}`;
  return v.pipe(v.number(message), v.finite(message), v.minValue(min, message), v.maxValue(max, message));
}

const EventSchema = record(
  {
    t: numberIn(0, MAX_MOTION_SECONDS, 'a number of seconds'),
    action: v.picklist(DIVING_ACTION_IDS, (issue) => `${describe(issue.input)} is not a diving action`),
    x: numberIn(0, 1, 'a number'),
    y: numberIn(0, 1, 'a number'),
  },
  'an event',
);

/** Where a rawCheck issue lies inside the events array: events[index].key. */
function eventPath(
  events: readonly Record<string, unknown>[],
  index: number,
  key: string,
): [v.IssuePathItem, v.IssuePathItem] {
  const event = events[index];
  return [
    { type: 'array', origin: 'value', input: events, key: index, value: event },
    { type: 'object', origin: 'value', input: event, key, value: event[key] },
  ];
}

const STARTS = `"${START_ACTION_IDS.join('" or "')}"`;

const EventsSchema = v.pipe(
  // Array and length first, so a huge array is rejected before any of its items is looked at.
  v.custom<unknown[]>(Array.isArray, (issue) => `must be an array ${got(issue)}`),
  v.maxLength(
    MAX_MOTION_EVENTS,
    (issue) => `has ${issue.input.length} entries, more than the ${MAX_MOTION_EVENTS} allowed`,
  ),
  v.array(EventSchema),
  v.rawCheck<v.InferOutput<typeof EventSchema>[]>(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const events = dataset.value;
    if (events.length === 0) {
      addIssue({ message: `must start with ${STARTS} at t = 0, the diver's start (got no events)` });
      return;
    }
    const first = events[0];
    if (!(START_ACTION_IDS as readonly string[]).includes(first.action)) {
      addIssue({
        message: `must be ${STARTS}, the diver's start (got "${first.action}")`,
        path: eventPath(events, 0, 'action'),
      });
      return;
    }
    if (first.t !== 0) {
      addIssue({ message: `must be 0, the diver's start (got ${first.t})`, path: eventPath(events, 0, 't') });
      return;
    }
    const i = events.findIndex((event, j) => j > 0 && event.t < events[j - 1].t);
    if (i > 0) {
      addIssue({
        message: `${events[i].t} is earlier than events[${i - 1}].t ${events[i - 1].t} (events must be in time order)`,
        path: eventPath(events, i, 't'),
      });
    }
  }),
);

/** The version-1 motion document schema; parseMotion runs it with abortEarly and reports the first issue. */
export const MotionSchema = record(
  {
    version: v.literal(
      MOTION_VERSION,
      (issue) => `${describe(issue.input)} is not supported (this app reads version ${MOTION_VERSION})`,
    ),
    sport: v.literal(
      'diving',
      (issue) => `${describe(issue.input)} is not supported (this app reads "diving")`,
    ),
    platform: v.picklist([5, 10], (issue) => `must be 5 or 10 ${got(issue)}`),
    events: EventsSchema,
    title: v.optional(
      v.pipe(
        v.string((issue) => `must be a string ${got(issue)}`),
        v.maxLength(
          MAX_TITLE_LENGTH,
          (issue) => `must be at most ${MAX_TITLE_LENGTH} characters long (got ${issue.input.length})`,
        ),
      ),
    ),
  },
  'a motion',
);

/** `events[3].x`, `title`, `["odd key"]`; the whole document is `motion`. */
function formatPath(path: readonly v.IssuePathItem[] | undefined): string {
  if (!path?.length) return 'motion';
  return path
    .map((item, i) => {
      const key = item.key;
      if (typeof key === 'number') return `[${key}]`;
      if (typeof key === 'string' && /^[A-Za-z_$][\w$]*$/.test(key)) return i === 0 ? key : `.${key}`;
      return `[${typeof key === 'string' ? JSON.stringify(key) : describe(key)}]`;
    })
    .join('');
}

/** Checks any value as a motion document and returns a fresh copy of it; throws only MotionError. */
export function parseMotion(input: unknown): MotionDocument {
  let result;
  try {
    result = v.safeParse(MotionSchema, input, { abortEarly: true });
  } catch (error) {
    // Only exotic inputs get here (a throwing getter or proxy trap): not a plain JSON value.
    throw new MotionError(
      `motion could not be read (${error instanceof Error ? error.message : describe(error)})`,
    );
  }
  if (result.success) return result.output satisfies MotionDocument;
  const issue = result.issues[0];
  throw new MotionError(`${formatPath(issue.path)} ${issue.message}`);
}

/** Parses JSON text (at most MAX_MOTION_JSON_LENGTH long) as a motion document; throws only MotionError. */
export function parseMotionJson(text: string): MotionDocument {
  if (typeof text !== 'string') throw new MotionError(`not JSON: expected text (got ${describe(text)})`);
  if (text.length > MAX_MOTION_JSON_LENGTH) {
    throw new MotionError(
      `not JSON: the text is ${text.length} characters long, more than the ${MAX_MOTION_JSON_LENGTH} allowed`,
    );
  }
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    throw new MotionError(`not JSON: ${error instanceof Error ? error.message : describe(error)}`);
  }
  return parseMotion(value);
}

/**
 * The canonical file text of a motion: keys in a fixed order (version, sport, platform, title,
 * events; each event t, action, x, y), one event per line, newline at the end. Equal documents
 * give equal text. Validates first, so it never writes a document that cannot be read back.
 */
export function serializeMotion(doc: MotionDocument): string {
  const { version, sport, platform, title, events } = parseMotion(doc);
  const head = JSON.stringify({ version, sport, platform, title }, null, 2).slice(0, -2);
  const lines = events.map(({ t, action, x, y }) => `    ${JSON.stringify({ t, action, x, y })}`);
  return `${head},\n  "events": [\n${lines.join(',\n')}\n  ]\n}\n`;
}
