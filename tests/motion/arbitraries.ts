/** Shared fixtures and fast-check arbitraries for the motion tests: valid documents and mutations of them. */
import fc from 'fast-check';
import { DIVING_ACTION_IDS } from '../../src/sports/diving/actionIds';
import {
  MAX_MOTION_EVENTS,
  MAX_MOTION_SECONDS,
  MAX_TITLE_LENGTH,
  type MotionDocument,
} from '../../src/motion/document';

/** A small valid document; tests copy it with structuredClone before changing it. */
export const VALID: MotionDocument = {
  version: 1,
  sport: 'diving',
  platform: 10,
  events: [
    { t: 0, action: 'stand-forward', x: 0.5, y: 0.5 },
    { t: 0.3, action: 'crouch-arms-up', x: 0.2, y: 0.8 },
    { t: 0.7, action: 'takeoff-forward', x: 1, y: 0 },
    { t: 1.1, action: 'tuck', x: 0.25, y: 0.75 },
  ],
};

export const copyOfValid = (): Record<string, unknown> & { events: Record<string, unknown>[] } =>
  structuredClone(VALID) as unknown as Record<string, unknown> & { events: Record<string, unknown>[] };

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const time = fc.double({ min: 0, max: MAX_MOTION_SECONDS, noNaN: true });

/** Any valid version-1 document. */
export const arbMotion: fc.Arbitrary<MotionDocument> = fc
  .record({
    platform: fc.constantFrom(5 as const, 10 as const),
    start: fc.record({
      t: fc.constant(0),
      action: fc.constantFrom('stand-forward' as const, 'stand-backward' as const),
      x: unit,
      y: unit,
    }),
    rest: fc.array(fc.record({ t: time, action: fc.constantFrom(...DIVING_ACTION_IDS), x: unit, y: unit }), {
      maxLength: MAX_MOTION_EVENTS - 1,
    }),
    title: fc.option(fc.string({ maxLength: MAX_TITLE_LENGTH }), { nil: undefined }),
  })
  .map(({ platform, start, rest, title }) => ({
    version: 1 as const,
    sport: 'diving' as const,
    platform,
    events: [start, ...rest.sort((a, b) => a.t - b.t)],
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
  ),
  fc.constantFrom(...DIVING_ACTION_IDS, 'somersault', 'diving', ''),
);

const arbKey = fc.oneof(
  fc.constantFrom('version', 'sport', 'platform', 'events', 'title', 't', 'action', 'x', 'y', '__proto__'),
  fc.string({ maxLength: 8 }),
);

type Mutation = (doc: Record<string, unknown> & { events: unknown[] }) => void;

/** Sets an own property, even "__proto__", without touching the prototype. */
function put(target: object, key: string, value: unknown): void {
  Object.defineProperty(target, key, { value, enumerable: true, writable: true, configurable: true });
}

const eventAt = (doc: { events: unknown[] }, n: number): unknown => doc.events[n % doc.events.length];

const arbMutation: fc.Arbitrary<Mutation> = fc.oneof(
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
  fc.tuple(fc.nat(), arbKey, arbValue).map(([n, key, value]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (typeof event === 'object' && event !== null) put(event, key, value);
  }),
  fc.tuple(fc.nat(), time).map(([n, t]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (typeof event === 'object' && event !== null) put(event, 't', t);
  }),
  fc.tuple(fc.nat(), arbKey).map(([n, key]): Mutation => (doc) => {
    const event = eventAt(doc, n);
    if (typeof event === 'object' && event !== null) delete (event as Record<string, unknown>)[key];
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

/** A valid document changed by one to three random mutations (it may or may not still be valid). */
export const arbMutated: fc.Arbitrary<unknown> = fc
  .tuple(arbMotion, fc.array(arbMutation, { minLength: 1, maxLength: 3 }))
  .map(([doc, mutations]) => {
    const copy = structuredClone(doc) as unknown as Record<string, unknown> & { events: unknown[] };
    for (const mutate of mutations) {
      if (Array.isArray(copy.events) && copy.events.length > 0) mutate(copy);
    }
    return copy;
  });
