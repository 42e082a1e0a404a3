/** Unit tests of the motion document validator, JSON reader and canonical writer. */
import { describe, expect, it, vi } from 'vitest';
import { DIVING_ACTION_IDS } from '../../src/sports/diving/actionIds';
import {
  MAX_MOTION_EVENTS,
  MAX_MOTION_JSON_LENGTH,
  MAX_MOTION_SECONDS,
  MAX_TITLE_LENGTH,
  MotionError,
  parseMotion,
  parseMotionJson,
  serializeMotion,
} from '../../src/motion/document';
import { VALID, copyOfValid } from './arbitraries';

/** The MotionError message parseMotion throws for input (fails the test if it accepts it). */
function rejection(input: unknown, parse: (input: never) => unknown = parseMotion): string {
  try {
    parse(input as never);
  } catch (error) {
    expect(error).toBeInstanceOf(MotionError);
    return (error as MotionError).message;
  }
  throw new Error('expected a MotionError, but the input was accepted');
}

function withEvent(index: number, change: Record<string, unknown>): unknown {
  const doc = copyOfValid();
  doc.events[index] = { ...doc.events[index], ...change };
  return doc;
}

const stand = { t: 0, action: 'stand-backward', x: 0, y: 1 };

describe('parseMotion accepts', () => {
  it('a valid document and returns an equal copy', () => {
    const input = copyOfValid();
    const doc = parseMotion(input);
    expect(doc).toEqual(VALID);
    expect(doc).not.toBe(input);
    expect(doc.events).not.toBe(input.events);
  });

  it('a title, the 5 m platform and the backward stand', () => {
    const input = { ...copyOfValid(), platform: 5, title: 'Inward tuck', events: [stand] };
    expect(parseMotion(input)).toEqual(input);
  });

  it('values on every bound: t = 0 and t = cap, x and y at 0 and 1, equal times, longest title', () => {
    const input = {
      ...copyOfValid(),
      title: 'é'.repeat(MAX_TITLE_LENGTH),
      events: [
        stand,
        { t: 0, action: 'pike', x: 1, y: 0 },
        { t: MAX_MOTION_SECONDS, action: 'tuck', x: 0, y: 1 },
      ],
    };
    expect(parseMotion(input)).toEqual(input);
  });

  it('every diving action after the start', () => {
    const events = [stand, ...DIVING_ACTION_IDS.map((action, i) => ({ t: i / 10, action, x: 0.5, y: 0.5 }))];
    expect(parseMotion({ ...copyOfValid(), events }).events.map((e) => e.action)).toEqual([
      'stand-backward',
      ...DIVING_ACTION_IDS,
    ]);
  });

  it(`exactly ${MAX_MOTION_EVENTS} events`, () => {
    const events = Array.from({ length: MAX_MOTION_EVENTS }, (_, i) => ({ ...stand, t: i / 100 }));
    expect(parseMotion({ ...copyOfValid(), events }).events).toHaveLength(MAX_MOTION_EVENTS);
  });
});

describe('parseMotion rejects, naming the problem and where', () => {
  it.each([
    ['a number', 5, 'motion must be an object with version, sport, platform, events, title (got 5)'],
    [
      'a string',
      'motion',
      'motion must be an object with version, sport, platform, events, title (got "motion")',
    ],
    ['null', null, 'motion must be an object with version, sport, platform, events, title (got null)'],
    [
      'undefined',
      undefined,
      'motion must be an object with version, sport, platform, events, title (got undefined)',
    ],
    [
      'an array',
      [VALID],
      'motion must be an object with version, sport, platform, events, title (got an array)',
    ],
  ])('a non-object: %s', (_, input, message) => {
    expect(rejection(input)).toBe(message);
  });

  it.each([
    ['version', 7, 'version 7 is not supported (this app reads version 1)'],
    ['version', '1', 'version "1" is not supported (this app reads version 1)'],
    ['sport', 'skiing', 'sport "skiing" is not supported (this app reads "diving")'],
    ['platform', 7.5, 'platform must be 5 or 10 (got 7.5)'],
    ['platform', '10', 'platform must be 5 or 10 (got "10")'],
    ['events', {}, 'events must be an array (got an object)'],
    ['title', 42, 'title must be a string (got 42)'],
    [
      'title',
      'x'.repeat(MAX_TITLE_LENGTH + 1),
      `title must be at most ${MAX_TITLE_LENGTH} characters long (got 201)`,
    ],
    ['speed', 3, 'speed is not allowed (a motion has version, sport, platform, events, title)'],
    ['odd key', 3, '["odd key"] is not allowed (a motion has version, sport, platform, events, title)'],
  ])('a wrong top-level value: %s = %j', (key, value, message) => {
    expect(rejection({ ...copyOfValid(), [key]: value })).toBe(message);
  });

  it('a version this app does not read, before looking at anything else', () => {
    expect(rejection({ version: 2, sport: 'snowboard', events: 'new format' })).toBe(
      'version 2 is not supported (this app reads version 1)',
    );
  });

  it.each(['version', 'sport', 'platform', 'events'])('a missing %s', (key) => {
    const doc = copyOfValid();
    delete doc[key];
    expect(rejection(doc)).toBe(`${key} is missing`);
  });

  it('an own "__proto__" key (as JSON.parse makes)', () => {
    const text = JSON.stringify(VALID).replace('{', '{"__proto__":{"platform":5},');
    expect(rejection(text, parseMotionJson)).toBe(
      '__proto__ is not allowed (a motion has version, sport, platform, events, title)',
    );
  });

  it.each([
    ['x', 1.5, 'events[3].x must be a number between 0 and 1 (got 1.5)'],
    ['x', -0.1, 'events[3].x must be a number between 0 and 1 (got -0.1)'],
    ['y', NaN, 'events[3].y must be a number between 0 and 1 (got NaN)'],
    ['y', Infinity, 'events[3].y must be a number between 0 and 1 (got Infinity)'],
    ['y', '0.5', 'events[3].y must be a number between 0 and 1 (got "0.5")'],
    ['t', NaN, 'events[3].t must be a number of seconds between 0 and 60 (got NaN)'],
    ['t', -Infinity, 'events[3].t must be a number of seconds between 0 and 60 (got -Infinity)'],
    ['t', -1, 'events[3].t must be a number of seconds between 0 and 60 (got -1)'],
    ['t', 60.001, 'events[3].t must be a number of seconds between 0 and 60 (got 60.001)'],
    [
      't',
      60.00000000000001,
      'events[3].t must be a number of seconds between 0 and 60 (got 60.00000000000001)',
    ],
    ['x', 1.0000000000000002, 'events[3].x must be a number between 0 and 1 (got 1.0000000000000002)'],
    ['x', -Number.MIN_VALUE, 'events[3].x must be a number between 0 and 1 (got -5e-324)'],
    ['t', 1e300, 'events[3].t must be a number of seconds between 0 and 60 (got 1e+300)'],
    ['t', null, 'events[3].t must be a number of seconds between 0 and 60 (got null)'],
    ['t', 10n, 'events[3].t must be a number of seconds between 0 and 60 (got 10n)'],
    ['action', 'somersault', 'events[3].action "somersault" is not a diving action'],
    ['action', 'Tuck', 'events[3].action "Tuck" is not a diving action'],
    ['action', 3, 'events[3].action 3 is not a diving action'],
    ['z', 0, 'events[3].z is not allowed (an event has t, action, x, y)'],
  ])('a wrong event value: %s = %s', (key, value, message) => {
    expect(rejection(withEvent(3, { [key]: value }))).toBe(message);
  });

  it('a long string, shortened in the message', () => {
    expect(rejection(withEvent(1, { action: 'a'.repeat(1000) }))).toBe(
      `events[1].action "${'a'.repeat(40)}"... (1000 characters) is not a diving action`,
    );
  });

  it.each(['t', 'action', 'x', 'y'])('an event without %s', (key) => {
    const doc = copyOfValid();
    delete doc.events[2][key];
    expect(rejection(doc)).toBe(`events[2].${key} is missing`);
  });

  it.each([
    [null, 'null'],
    [[0, 'tuck', 0.5, 0.5], 'an array'],
    ['tuck', '"tuck"'],
  ])('an event that is not an object: %j', (event, got) => {
    const doc = copyOfValid();
    doc.events[1] = event as never;
    expect(rejection(doc)).toBe(`events[1] must be an object with t, action, x, y (got ${got})`);
  });

  it(`more than ${MAX_MOTION_EVENTS} events, before looking at them`, () => {
    const events = Array.from({ length: MAX_MOTION_EVENTS + 1 }, (_, i) => ({ ...stand, t: i / 100 }));
    expect(rejection({ ...copyOfValid(), events })).toBe('events has 201 entries, more than the 200 allowed');
    // 100000 events that are not even objects: the count is the problem reported.
    expect(rejection({ ...copyOfValid(), events: new Array(100_000).fill('x') })).toBe(
      'events has 100000 entries, more than the 200 allowed',
    );
  });

  it('events out of time order', () => {
    expect(rejection(withEvent(2, { t: 0.2 }))).toBe(
      'events[2].t 0.2 is earlier than events[1].t 0.3 (events must be in time order)',
    );
  });

  it('a motion that does not start standing at t = 0', () => {
    const doc = copyOfValid();
    expect(rejection({ ...doc, events: [] })).toBe(
      `events must start with "stand-forward" or "stand-backward" at t = 0, the diver's start (got no events)`,
    );
    expect(rejection({ ...doc, events: doc.events.slice(1) })).toBe(
      `events[0].action must be "stand-forward" or "stand-backward", the diver's start (got "crouch-arms-up")`,
    );
    expect(rejection(withEvent(0, { t: 0.1 }))).toBe(`events[0].t must be 0, the diver's start (got 0.1)`);
  });

  it('a stand later in the motion is fine, but not a missing first stand', () => {
    expect(() => parseMotion(withEvent(2, { action: 'stand-forward' }))).not.toThrow();
    expect(rejection(withEvent(0, { action: 'tuck' }))).toMatch(
      /^events\[0\]\.action must be "stand-forward"/,
    );
  });

  it('an input whose properties throw when read', () => {
    const hostile = new Proxy(copyOfValid(), {
      get() {
        throw new TypeError('no reading');
      },
    });
    expect(rejection(hostile)).toBe('motion could not be read (no reading)');
  });
});

describe('parseMotionJson', () => {
  it('reads JSON text', () => {
    expect(parseMotionJson(JSON.stringify(VALID))).toEqual(VALID);
  });

  it.each(['', '{', '{"version": 1,}', 'NaN', "{'version': 1}"])('rejects non-JSON %j', (text) => {
    expect(rejection(text, parseMotionJson)).toMatch(/^not JSON: ./);
  });

  it('rejects JSON that is not a motion with the document message', () => {
    expect(rejection('[1, 2]', parseMotionJson)).toMatch(/^motion must be an object/);
    expect(rejection(JSON.stringify({ ...VALID, version: 7 }), parseMotionJson)).toBe(
      'version 7 is not supported (this app reads version 1)',
    );
  });

  it('rejects a non-string from untyped callers', () => {
    expect(rejection(VALID, parseMotionJson)).toBe('not JSON: expected text (got an object)');
  });

  it(`reads text of exactly ${MAX_MOTION_JSON_LENGTH} characters and rejects longer text without parsing it`, () => {
    const json = JSON.stringify(VALID);
    const longest = json + ' '.repeat(MAX_MOTION_JSON_LENGTH - json.length);
    expect(parseMotionJson(longest)).toEqual(VALID);
    const parse = vi.spyOn(JSON, 'parse');
    try {
      expect(rejection(longest + ' ', parseMotionJson)).toBe(
        `not JSON: the text is ${MAX_MOTION_JSON_LENGTH + 1} characters long, more than the ${MAX_MOTION_JSON_LENGTH} allowed`,
      );
      expect(parse).not.toHaveBeenCalled();
    } finally {
      parse.mockRestore();
    }
  });

  it('rejects deeply nested JSON with a MotionError', () => {
    const deep = '['.repeat(400_000) + ']'.repeat(400_000);
    expect(rejection(deep, parseMotionJson)).toMatch(/^(not JSON: |motion must be an object)/);
  });
});

describe('serializeMotion', () => {
  it('writes canonical text: fixed key order, one event per line', () => {
    const scrambled = {
      events: [
        { y: 0.5, x: 0.25, action: 'stand-forward', t: 0 },
        { action: 'tuck', y: 1, t: 0.1, x: 0 },
      ],
      title: 'Tuck "one"',
      platform: 5,
      sport: 'diving',
      version: 1,
    } as const;
    expect(serializeMotion(scrambled)).toBe(
      [
        '{',
        '  "version": 1,',
        '  "sport": "diving",',
        '  "platform": 5,',
        '  "title": "Tuck \\"one\\"",',
        '  "events": [',
        '    {"t":0,"action":"stand-forward","x":0.25,"y":0.5},',
        '    {"t":0.1,"action":"tuck","x":0,"y":1}',
        '  ]',
        '}',
        '',
      ].join('\n'),
    );
  });

  it('leaves out an absent or undefined title', () => {
    const text = serializeMotion(VALID);
    expect(text).not.toContain('title');
    expect(serializeMotion({ ...VALID, title: undefined })).toBe(text);
    expect(JSON.parse(text)).toEqual(VALID);
  });

  it('refuses to write an invalid document', () => {
    expect(rejection({ ...VALID, platform: 3 }, serializeMotion)).toBe('platform must be 5 or 10 (got 3)');
  });
});
