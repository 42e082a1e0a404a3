/** Shared fixtures and fast-check arbitraries for the motion tests: valid documents of each version and mutations of them. */
import fc from 'fast-check';
import { sportOf, type SportId } from '../../src/sports';
import { DIVING_ACTION_IDS } from '../../src/sports/diving/actionIds';
import { DIVING_ACTION_BY_ID, DIVING_ACTIONS, transitionProblem } from '../../src/sports/diving/actions';
import {
  MAX_AUTHOR_LENGTH,
  MAX_MOTION_EVENTS,
  MAX_MOTION_SECONDS,
  MAX_SIMULATOR_LENGTH,
  MAX_TITLE_LENGTH,
  type MotionDocument,
  type MotionDocumentV1,
  type MotionEvent,
  type MotionMeta,
  type SportMotionDocument,
} from '../../src/motion/document';

const EVENTS: MotionEvent[] = [
  { t: 0, action: 'stand-forward', x: 0.5, y: 0.5 },
  { t: 0.3, action: 'crouch-arms-up', x: 0.2, y: 0.8 },
  { t: 0.7, action: 'takeoff-forward', x: 1, y: 0 },
  { t: 1.1, action: 'tuck', x: 0.25, y: 0.75 },
];

/** A small valid latest-version document; tests copy it with copyOfValid before changing it. */
export const VALID: SportMotionDocument<'diving'> = {
  version: 3,
  sport: 'diving',
  environment: { platform: 10 },
  events: EVENTS,
  meta: {},
};

/** The same motion as a version-1 document. */
export const VALID_V1: MotionDocumentV1 = { version: 1, sport: 'diving', platform: 10, events: EVENTS };

/** Every meta field filled in. */
export const FULL_META: MotionMeta = {
  title: '105B forward 2½ somersaults pike',
  author: 'Ada',
  created: '2025-03-01T12:30:00.000Z',
  simulator: 'animation-palette 0.1.0 / cannon-es 0.20.0',
  trajectoryHash: 'e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855',
};

type Loose = Record<string, unknown> & { events: Record<string, unknown>[] };
export const copyOfValid = (): Loose & {
  environment: Record<string, unknown>;
  meta: Record<string, unknown>;
} => structuredClone(VALID) as never;
export const copyOfValidV1 = (): Loose => structuredClone(VALID_V1) as never;

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const time = fc.double({ min: 0, max: MAX_MOTION_SECONDS, noNaN: true });

/**
 * Valid events: a stand at t = 0, then actions in time order, each one the action-order table lets
 * follow the one before (picked by index among those allowed).
 */
export const arbEvents = (maxLength = MAX_MOTION_EVENTS): fc.Arbitrary<MotionEvent[]> =>
  fc
    .tuple(
      fc.record({
        t: fc.constant(0),
        action: fc.constantFrom('stand-forward' as const, 'stand-backward' as const),
        x: unit,
        y: unit,
      }),
      fc.array(fc.record({ t: time, pick: fc.nat(), x: unit, y: unit }), { maxLength: maxLength - 1 }),
    )
    .map(([start, rest]) => {
      const facing = DIVING_ACTION_BY_ID.get(start.action)!.facing!;
      const events: MotionEvent[] = [start];
      for (const { t, pick, x, y } of rest.sort((a, b) => a.t - b.t)) {
        const before = DIVING_ACTION_BY_ID.get(events[events.length - 1].action)!;
        const allowed = DIVING_ACTIONS.filter((a) => transitionProblem(before, a, facing) === null);
        events.push({ t, action: allowed[pick % allowed.length].id, x, y });
      }
      return events;
    });

const platform = fc.constantFrom(5 as const, 10 as const);
const optional = <T>(arb: fc.Arbitrary<T>) => fc.option(arb, { nil: undefined });

/** Valid ISO 8601 date-times as toISOString writes them, and with offsets. */
export const arbCreated: fc.Arbitrary<string> = fc.oneof(
  fc
    .date({
      min: new Date('0001-01-01T00:00:00Z'),
      max: new Date('9999-12-31T23:59:59Z'),
      noInvalidDate: true,
    })
    .map((d) => d.toISOString()),
  fc
    .tuple(
      fc.date({
        min: new Date('1970-01-01T00:00:00Z'),
        max: new Date('2200-01-01T00:00:00Z'),
        noInvalidDate: true,
      }),
      fc.constantFrom('+01:00', '-05:30', '+00:00', '+14:00'),
    )
    .map(([d, offset]) => d.toISOString().slice(0, 19) + offset),
);

const arbMeta: fc.Arbitrary<MotionMeta> = fc
  .record({
    // any code points, cut to the cap in code units (a cut may leave a lone surrogate: still a valid string)
    title: optional(
      fc.string({ maxLength: MAX_TITLE_LENGTH, unit: 'binary' }).map((s) => s.slice(0, MAX_TITLE_LENGTH)),
    ),
    author: optional(fc.string({ maxLength: MAX_AUTHOR_LENGTH })),
    created: optional(arbCreated),
    simulator: optional(fc.string({ maxLength: MAX_SIMULATOR_LENGTH })),
    trajectoryHash: optional(fc.stringMatching(/^[0-9a-f]{64}$/)),
  })
  .map((meta) => Object.fromEntries(Object.entries(meta).filter(([, value]) => value !== undefined)));

/** Any valid latest-version document. */
export const arbMotion: fc.Arbitrary<MotionDocument> = fc
  .record({ platform, events: arbEvents(), meta: arbMeta })
  .map(({ platform, events, meta }) => ({
    version: 3 as const,
    sport: 'diving' as const,
    environment: { platform },
    events,
    meta,
  }));

/** Any valid version-1 document. */
export const arbMotionV1: fc.Arbitrary<MotionDocumentV1> = fc
  .record({ platform, events: arbEvents(), title: optional(fc.string({ maxLength: MAX_TITLE_LENGTH })) })
  .map(({ platform, events, title }) => ({
    version: 1 as const,
    sport: 'diving' as const,
    platform,
    events,
    ...(title === undefined ? {} : { title }),
  }));

/** Values a mutation may put anywhere: anything at all, plus values close to the rules' edges. */
export const arbValue: fc.Arbitrary<unknown> = fc.oneof(
  fc.anything({
    withBigInt: true,
    withBoxedValues: true,
    withDate: true,
    withMap: true,
    withSet: true,
    withNullPrototype: true,
    withObjectString: true,
    withSparseArray: true,
    withTypedArray: true,
  }),
  fc.double(),
  fc.constantFrom(
    0,
    -0,
    1,
    2,
    3,
    5,
    10,
    60,
    60.000001,
    -1e-300,
    1.5,
    NaN,
    Infinity,
    -Infinity,
    '1',
    '0',
    null,
    undefined,
    {},
    { platform: 5 },
    { platform: 7 },
    { title: 'x' },
    '2025-02-29T00:00:00Z',
    '2024-02-29T23:59:59Z',
    '2025-03-01T12:30:00',
    'A'.repeat(64),
    'a'.repeat(64),
    'a'.repeat(63),
  ),
  fc.constantFrom(...DIVING_ACTION_IDS, 'somersault', 'diving', ''),
  fc.string({ maxLength: 3 }).map((s) => `2025-03-01T12:30:0${s}Z`),
  fc.string({ maxLength: MAX_TITLE_LENGTH + 5 }),
);

const arbKey = fc.oneof(
  fc.constantFrom(
    'version',
    'sport',
    'platform',
    'environment',
    'events',
    'meta',
    'title',
    'author',
    'created',
    'simulator',
    'trajectoryHash',
    't',
    'action',
    'x',
    'y',
    '__proto__',
  ),
  fc.string({ maxLength: 8 }),
);

type Doc = Record<string, unknown> & { events: unknown[] };
type Mutation = (doc: Doc) => void;

/** Sets an own property, even "__proto__", without touching the prototype. */
function put(target: object, key: string, value: unknown): void {
  Object.defineProperty(target, key, { value, enumerable: true, writable: true, configurable: true });
}

const eventAt = (doc: { events: unknown[] }, n: number): unknown => doc.events[n % doc.events.length];
const isObject = (value: unknown): value is Record<string, unknown> =>
  typeof value === 'object' && value !== null;

const pad = (n: number, width = 2) => String(n).padStart(width, '0');

/** Mostly `valid`, sometimes `edge`. */
const mostly = <T>(valid: fc.Arbitrary<T>, edge: fc.Arbitrary<T>) =>
  fc.oneof({ arbitrary: valid, weight: 6 }, { arbitrary: edge, weight: 1 });

/**
 * Date-time strings on and around the edges of the ISO 8601 rule: 29-31 of every month in leap and
 * other years, month 13, hour 24, second 60, a space for T, a missing offset...
 */
export const arbNearCreated: fc.Arbitrary<string> = fc
  .record({
    year: fc.constantFrom(0, 1900, 2000, 2023, 2024, 2100, 9999),
    month: mostly(fc.integer({ min: 1, max: 12 }), fc.constantFrom(0, 13)),
    day: mostly(fc.constantFrom(1, 15, 28, 29, 30, 31), fc.constantFrom(0, 32)),
    hour: mostly(fc.constantFrom(0, 12, 23), fc.constant(24)),
    minute: mostly(fc.constantFrom(0, 59), fc.constant(60)),
    second: mostly(fc.constantFrom(0, 59), fc.constant(60)),
    fraction: mostly(fc.constantFrom('', '.5', '.000', '.123456789'), fc.constantFrom('.1234567890', '.')),
    separator: mostly(fc.constant('T'), fc.constantFrom(' ', 't')),
    offset: mostly(
      fc.constantFrom('Z', '+01:00', '-23:59', '+00:00'),
      fc.constantFrom('+24:00', '+01:60', '+0100', 'z', ''),
    ),
  })
  .map(
    (d) =>
      `${pad(d.year, 4)}-${pad(d.month)}-${pad(d.day)}${d.separator}${pad(d.hour)}:${pad(d.minute)}:${pad(d.second)}${d.fraction}${d.offset}`,
  );

/** Values for one meta or environment key on and around its rule's edges. */
const arbNearPart: fc.Arbitrary<['environment' | 'meta', string, unknown]> = fc.oneof(
  fc.tuple(
    fc.constant('environment' as const),
    fc.constant('platform'),
    fc.constantFrom(5, 10, 7, 0, '5', null),
  ),
  fc.tuple(fc.constant('meta' as const), fc.constant('created'), fc.oneof(arbCreated, arbNearCreated)),
  fc.tuple(
    fc.constant('meta' as const),
    fc.constant('trajectoryHash'),
    fc.oneof(
      fc.stringMatching(/^[0-9a-f]{63,65}$/),
      fc.stringMatching(/^[0-9a-fA-F]{64}$/),
      fc.stringMatching(/^[0-9a-g]{64}$/),
    ),
  ),
  fc
    .tuple(
      fc.constantFrom(
        ['title', MAX_TITLE_LENGTH] as const,
        ['author', MAX_AUTHOR_LENGTH] as const,
        ['simulator', MAX_SIMULATOR_LENGTH] as const,
      ),
      fc.integer({ min: -1, max: 1 }),
    )
    .map(([[key, cap], d]): ['meta', string, unknown] => ['meta', key, 'é'.repeat(cap + d)]),
);

const arbMutation: fc.Arbitrary<Mutation> = fc.oneof(
  arbNearPart.map(([part, key, value]): Mutation => (doc) => {
    const target = doc[part];
    if (isObject(target)) put(target, key, value);
  }),
  fc.tuple(arbKey, arbValue).map(
    ([key, value]): Mutation =>
      (doc) =>
        put(doc, key, value),
  ),
  arbKey.map(
    (key): Mutation =>
      (doc) =>
        delete doc[key],
  ),
  // inside environment or meta (version 2)
  fc
    .tuple(fc.constantFrom('environment', 'meta'), arbKey, arbValue)
    .map(([part, key, value]): Mutation => (doc) => {
      const target = doc[part];
      if (isObject(target)) put(target, key, value);
    }),
  fc.tuple(fc.constantFrom('environment', 'meta'), arbKey).map(([part, key]): Mutation => (doc) => {
    const target = doc[part];
    if (isObject(target)) delete target[key];
  }),
  fc.tuple(fc.nat(), arbKey, arbValue).map(([n, key, value]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (isObject(event)) put(event, key, value);
  }),
  fc.tuple(fc.nat(), time).map(([n, t]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (isObject(event)) put(event, 't', t);
  }),
  fc.tuple(fc.nat(), arbKey).map(([n, key]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (isObject(event)) delete event[key];
  }),
  fc.tuple(fc.nat(), arbValue).map(([n, value]): Mutation => (doc) => {
    doc.events[n % doc.events.length] = value;
  }),
  fc.tuple(fc.nat(), fc.nat()).map(([i, j]): Mutation => (doc) => {
    const n = doc.events.length;
    [doc.events[i % n], doc.events[j % n]] = [doc.events[j % n], doc.events[i % n]];
  }),
  fc.nat().map(
    (n): Mutation =>
      (doc) =>
        void doc.events.splice(n % doc.events.length, 1),
  ),
  fc.tuple(fc.nat(), fc.nat()).map(([n, copies]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    doc.events.push(...Array.from({ length: copies % 300 }, () => structuredClone(event)));
  }),
);

/** A valid document of either version changed by one to three random mutations (it may or may not still be valid). */
export const arbMutated: fc.Arbitrary<unknown> = fc
  .tuple(fc.oneof(arbMotion, arbMotionV1), fc.array(arbMutation, { minLength: 1, maxLength: 3 }))
  .map(([doc, mutations]) => {
    const copy = structuredClone(doc) as unknown as Doc;
    for (const mutate of mutations) {
      if (Array.isArray(copy.events) && copy.events.length > 0) mutate(copy);
    }
    return copy;
  });

/**
 * Any valid latest-version document of any registered sport: one of its environment choices, a
 * start action at t = 0, then actions its own rule lets follow (picked by index among those
 * allowed), so the conformance suite draws every sport's actions, not only diving's.
 */
export const arbSportMotion = (sport: SportId, maxLength = 12): fc.Arbitrary<MotionDocument> => {
  const def = sportOf(sport);
  return fc
    .record({
      env: fc.constantFrom(...def.environment.choices.map((c) => c.environment)),
      pick0: fc.nat(),
      rest: fc.array(fc.record({ t: time, pick: fc.nat(), x: unit, y: unit }), { maxLength: maxLength - 1 }),
      x: unit,
      y: unit,
      meta: arbMeta,
    })
    .map(({ env, pick0, rest, x, y, meta }) => {
      // a start the environment allows (an aerials start names its kicker)
      const starts = def.startActions.filter((id) => def.sequenceProblem([id], env) === null);
      const start = starts[pick0 % starts.length];
      const ids: string[] = [start];
      const events = [{ t: 0, action: start, x, y }];
      for (const { t, pick, x: px, y: py } of rest.sort((a, b) => a.t - b.t)) {
        const allowed = def.actions.filter((a) => def.sequenceProblem([...ids, a.id], env) === null);
        if (allowed.length === 0) break;
        const action = allowed[pick % allowed.length].id;
        ids.push(action);
        events.push({ t, action, x: px, y: py });
      }
      return { version: 3, sport, environment: env, events, meta } as unknown as MotionDocument;
    });
};
