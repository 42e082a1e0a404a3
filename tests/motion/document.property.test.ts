/**
 * Property tests of the motion validator: for random JSON values, random values of any kind and
 * random mutations of valid documents it throws nothing but MotionError, and it accepts exactly
 * what a hand-written reference check of the version-1 rules accepts.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DIVING_ACTION_IDS } from '../../src/sports/diving/actionIds';
import { MotionError, parseMotion, parseMotionJson, serializeMotion } from '../../src/motion/document';
import { arbMotion, arbMutated, arbValue } from './arbitraries';

const isRecord = (value: unknown): value is Record<string, unknown> =>
  typeof value === 'object' && value !== null && !Array.isArray(value);

const hasExactly = (value: Record<string, unknown>, required: string[], optional: string[] = []): boolean =>
  required.every((key) => key in value) &&
  Object.keys(value).every((key) => [...required, ...optional].includes(key));

const inRange = (value: unknown, min: number, max: number): boolean =>
  typeof value === 'number' && value >= min && value <= max;

/** The version-1 rules written out by hand, independently of the valibot schema. */
function isValidMotion(doc: unknown): boolean {
  if (!isRecord(doc) || !hasExactly(doc, ['version', 'sport', 'platform', 'events'], ['title'])) return false;
  if (doc.version !== 1 || doc.sport !== 'diving' || (doc.platform !== 5 && doc.platform !== 10))
    return false;
  if (doc.title !== undefined && (typeof doc.title !== 'string' || doc.title.length > 200)) return false;
  const events = doc.events;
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
  return true;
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

describe('motion validator properties', () => {
  it('accepts every valid document, returning an equal one that serializes to the same text', () => {
    fc.assert(
      fc.property(arbMotion, (doc) => {
        expect(parseMotion(doc)).toEqual(doc);
        const text = serializeMotion(doc);
        expect(serializeMotion(parseMotionJson(text))).toBe(text);
        expect(JSON.parse(text)).toEqual(JSON.parse(JSON.stringify(doc)));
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
      { numRuns: 3000 },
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

  it('reports a bad coordinate at its own path', () => {
    const bad = fc.oneof(
      fc.double().filter((x) => !(x >= 0 && x <= 1)),
      fc.constantFrom(null, '0.5', true, [], {}),
    );
    fc.assert(
      fc.property(arbMotion, fc.nat(), fc.constantFrom('x', 'y'), bad, (doc, n, key, value) => {
        const i = n % doc.events.length;
        const events = doc.events.map((e, j) => (j === i ? { ...e, [key]: value } : e));
        expect(() => parseMotion({ ...doc, events })).toThrow(
          new MotionError(
            `events[${i}].${key} must be a number between 0 and 1 (got ${describeForTest(value)})`,
          ),
        );
      }),
    );
  });
});

function describeForTest(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'object' && value !== null) return 'an object';
  return typeof value === 'string' ? JSON.stringify(value) : String(value);
}
