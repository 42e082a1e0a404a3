/**
 * Property tests of the motion validator: for random JSON values, random values of any kind and
 * random mutations of valid documents of every version it throws nothing but MotionError, and it
 * accepts exactly what a hand-written reference check of each version's rules accepts.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DIVING_ACTION_IDS, type DivingActionId } from '../../src/sports/diving/actionIds';
import { DIVING_ACTION_BY_ID, STAGE_SUCCESSORS } from '../../src/sports/diving/actions';
import { DiveSimulation } from '../../src/sports/diving/simulation';
import {
  MotionError,
  migrateV1ToV2,
  migrateV2ToV3,
  motionJson,
  parseMotion,
  parseMotionJson,
  serializeMotion,
  motionOfSport,
} from '../../src/motion/document';
import { VALID, arbMotion, arbMotionV1, arbMutated, arbNearCreated, arbValue } from './arbitraries';

const isRecord = (value: unknown): value is Record<string, unknown> =>
  typeof value === 'object' && value !== null && !Array.isArray(value);

const hasExactly = (value: Record<string, unknown>, required: string[], optional: string[] = []): boolean =>
  required.every((key) => Object.prototype.hasOwnProperty.call(value, key)) &&
  Object.keys(value).every((key) => [...required, ...optional].includes(key));

const inRange = (value: unknown, min: number, max: number): boolean =>
  typeof value === 'number' && value >= min && value <= max;

const isText = (value: unknown, max: number): boolean =>
  value === undefined || (typeof value === 'string' && value.length <= max);

const isPlatform = (value: unknown): boolean => value === 5 || value === 10;

/** The event rules, the same in both versions, written out by hand. */
function isValidEvents(events: unknown): boolean {
  if (!Array.isArray(events) || events.length < 1 || events.length > 200) return false;
  for (let i = 0; i < events.length; i++) {
    const e: unknown = events[i];
    if (!isRecord(e) || !hasExactly(e, ['t', 'action', 'x', 'y'])) return false;
    if (!inRange(e.t, 0, 60) || !inRange(e.x, 0, 1) || !inRange(e.y, 0, 1)) return false;
    if (!(DIVING_ACTION_IDS as readonly unknown[]).includes(e.action)) return false;
    if (i === 0 && (e.t !== 0 || (e.action !== 'stand-forward' && e.action !== 'stand-backward')))
      return false;
    if (i > 0 && (e.t as number) < (events[i - 1] as { t: number }).t) return false;
  }
  return followsTheActionOrder(events.map((e) => (e as { action: DivingActionId }).action));
}

/**
 * The action order, from the table's data: each action's stage may follow the one before (the
 * stage graph), and a stand keeps the first stand's facing (the diver cannot turn round).
 */
function followsTheActionOrder(ids: readonly DivingActionId[]): boolean {
  const first = DIVING_ACTION_BY_ID.get(ids[0])!;
  return ids.slice(1).every((id, i) => {
    const before = DIVING_ACTION_BY_ID.get(ids[i])!;
    const next = DIVING_ACTION_BY_ID.get(id)!;
    return (
      STAGE_SUCCESSORS[before.stage].includes(next.stage) && (!next.facing || next.facing === first.facing)
    );
  });
}

/** A real calendar date-time with seconds and an offset, checked through Date rather than by pattern alone. */
function isCreated(value: unknown): boolean {
  if (value === undefined) return true;
  if (typeof value !== 'string') return false;
  const m = /^(\d{4}-\d{2}-\d{2})T(\d{2}:\d{2}:\d{2})(\.\d{1,9})?(Z|[+-]\d{2}:\d{2})$/.exec(value);
  if (!m) return false;
  const [, date, time, , offset] = m;
  if (offset !== 'Z' && (Number(offset.slice(1, 3)) > 23 || Number(offset.slice(4)) > 59)) return false;
  // Date.UTC rolls 31 February over into March: a real date round-trips.
  const [y, mo, d] = date.split('-').map(Number);
  const [h, mi, s] = time.split(':').map(Number);
  if (mo < 1 || mo > 12 || h > 23 || mi > 59 || s > 59) return false;
  const utc = new Date(0);
  utc.setUTCFullYear(y, mo - 1, d);
  return utc.getUTCFullYear() === y && utc.getUTCMonth() === mo - 1 && utc.getUTCDate() === d;
}

/** The version-1 rules written out by hand, independently of the valibot schema. */
function isValidV1(doc: Record<string, unknown>): boolean {
  return (
    hasExactly(doc, ['version', 'sport', 'platform', 'events'], ['title']) &&
    doc.sport === 'diving' &&
    isPlatform(doc.platform) &&
    isText(doc.title, 200) &&
    isValidEvents(doc.events)
  );
}

/** The version-2 rules written out by hand. */
function isValidV2(doc: Record<string, unknown>): boolean {
  if (!hasExactly(doc, ['version', 'sport', 'environment', 'events', 'meta'])) return false;
  const { environment, meta } = doc;
  if (doc.sport !== 'diving' || !isRecord(environment) || !isRecord(meta)) return false;
  if (!hasExactly(environment, ['platform']) || !isPlatform(environment.platform)) return false;
  if (!hasExactly(meta, [], ['title', 'author', 'created', 'simulator', 'trajectoryHash'])) return false;
  const hash = meta.trajectoryHash;
  return (
    isText(meta.title, 200) &&
    isText(meta.author, 100) &&
    isText(meta.simulator, 100) &&
    isCreated(meta.created) &&
    (hash === undefined || (typeof hash === 'string' && /^[0-9a-f]{64}$/.test(hash))) &&
    isValidEvents(doc.events)
  );
}

function isValidMotion(doc: unknown): boolean {
  if (!isRecord(doc)) return false;
  if (doc.version === 1) return isValidV1(doc);
  // version 3 with diving, the one sport so far, has version 2's rules
  if (doc.version === 2 || doc.version === 3) return isValidV2(doc);
  return false;
}

/** Runs parse; returns true if it accepted, false if it threw a MotionError, and fails on any other throw. */
function accepts(parse: () => unknown): boolean {
  try {
    parse();
    return true;
  } catch (error) {
    if (!(error instanceof MotionError)) throw error;
    expect(error.message).toMatch(/^\S/);
    return false;
  }
}

/** JSON-normalized copy (drops undefined properties, -0 becomes 0). */
const plain = (value: unknown): unknown => JSON.parse(JSON.stringify(value));

describe('motion validator properties', () => {
  it('accepts every valid latest document, returning an equal one that serializes to the same text', () => {
    fc.assert(
      fc.property(arbMotion, (doc) => {
        expect(parseMotion(doc)).toEqual(doc);
        const text = serializeMotion(doc);
        expect(serializeMotion(parseMotionJson(text))).toBe(text);
        expect(plain(JSON.parse(text))).toEqual(plain(doc));
        expect(parseMotionJson(motionJson(doc))).toEqual(plain(doc));
      }),
      { numRuns: 300 },
    );
  });

  it('accepts every valid version-1 document as its migration, which is a valid latest document', () => {
    fc.assert(
      fc.property(arbMotionV1, (doc) => {
        const latest = parseMotion(doc);
        expect(latest).toEqual(migrateV2ToV3(migrateV1ToV2(doc)));
        expect(isValidV2(latest as never)).toBe(true);
        expect(parseMotion(latest)).toEqual(latest);
        expect(motionOfSport(latest, 'diving').environment.platform).toBe(doc.platform);
        expect(latest.meta.title).toBe(doc.title);
        expect(latest.events).toEqual(doc.events);
      }),
      { numRuns: 300 },
    );
  });

  it('throws only MotionError for random JSON values, and agrees with the reference rules', () => {
    fc.assert(
      fc.property(fc.jsonValue(), (value) => {
        expect(accepts(() => parseMotion(value))).toBe(isValidMotion(value));
      }),
      { numRuns: 1000 },
    );
  });

  it('throws only MotionError for random values of any kind, and agrees with the reference rules', () => {
    fc.assert(
      fc.property(arbValue, (value) => {
        expect(accepts(() => parseMotion(value))).toBe(isValidMotion(value));
      }),
      { numRuns: 1000 },
    );
  });

  it('throws only MotionError for random mutations of valid documents, and agrees with the reference rules', () => {
    fc.assert(
      fc.property(arbMutated, (value) => {
        expect(accepts(() => parseMotion(value))).toBe(isValidMotion(value));
      }),
      { numRuns: 5000 },
    );
  });

  it('throws only MotionError for random text and for JSON of mutated documents', () => {
    const text = fc.oneof(
      fc.string({ unit: 'binary' }),
      fc.json(),
      arbMutated.map((doc) => {
        try {
          return JSON.stringify(doc) ?? '';
        } catch {
          return ''; // BigInt and friends: not JSON
        }
      }),
    );
    fc.assert(
      fc.property(text, (json) => {
        let expected = false;
        try {
          expected = isValidMotion(JSON.parse(json));
        } catch {
          // not JSON: must be rejected
        }
        expect(accepts(() => parseMotionJson(json))).toBe(expected);
      }),
      { numRuns: 1000 },
    );
  });

  it('accepts meta.created exactly when it is a real date and time with seconds and an offset', () => {
    fc.assert(
      fc.property(arbNearCreated, (created) => {
        const doc = { ...VALID, meta: { created } };
        expect(accepts(() => parseMotion(doc))).toBe(isCreated(created));
      }),
      { numRuns: 3000 },
    );
  });

  it('reports a bad coordinate at its own path, in either version', () => {
    const bad = fc.oneof(
      fc.double().filter((x) => !(x >= 0 && x <= 1)),
      fc.constantFrom(null, '0.5', true, [], {}),
    );
    fc.assert(
      fc.property(
        fc.oneof(arbMotion, arbMotionV1),
        fc.nat(),
        fc.constantFrom('x', 'y'),
        bad,
        (doc, n, key, value) => {
          const i = n % doc.events.length;
          const events = doc.events.map((e, j) => (j === i ? { ...e, [key]: value } : e));
          expect(() => parseMotion({ ...doc, events })).toThrow(
            new MotionError(
              `events[${i}].${key} must be a number between 0 and 1 (got ${describeForTest(value)})`,
            ),
          );
        },
      ),
    );
  });
});

describe('one rule for the action order (issue 16)', () => {
  it('the decoder accepts exactly the action sequences the simulation accepts, with its sentence', () => {
    // any actions in any order after a stand: the simulation applies them one by one (the order
    // check is all apply does before stepping), the decoder reads them as a document
    const arbIds = fc.tuple(
      fc.constantFrom('stand-forward' as const, 'stand-backward' as const),
      fc.array(fc.constantFrom(...DIVING_ACTION_IDS), { maxLength: 8 }),
    );
    fc.assert(
      fc.property(arbIds, ([start, rest]) => {
        const ids = [start, ...rest];
        const events = ids.map((action, i) => ({ t: i / 10, action, x: 0.5, y: 0.5 }));
        let simulated: string | null = null;
        const sim = new DiveSimulation(5, events[0]);
        for (const [i, e] of events.entries()) {
          const problem = sim.problemWith(e.action);
          if (problem) {
            simulated = `event ${i + 1}: ${problem}`;
            break;
          }
          sim.apply(e.action, e.x, e.y);
        }
        let decoded: string | null = null;
        try {
          parseMotion({ ...VALID, events });
        } catch (error) {
          decoded = (error as MotionError).message;
        }
        expect(decoded).toBe(simulated);
        expect(followsTheActionOrder(ids)).toBe(simulated === null);
      }),
      { numRuns: 300 },
    );
  });
});

function describeForTest(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'object' && value !== null) return 'an object';
  return typeof value === 'string' ? JSON.stringify(value) : String(value);
}
