/**
 * The authoring tool's encoding (src/sports/diving/analysis/authoring.ts): a gallery file's events as variables
 * and back, rounded as files are (times increasing in whole ms at least 10 ms apart within 60 s, x
 * and y to 3 decimals in [0, 1]); the version-1 file text reads back as the same motion; the dive
 * number from a file name; one evaluation of a gallery dive agrees with the targets it reports.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  MIN_GAP,
  codeFromFile,
  decodeEvents,
  encodeEvents,
  evaluateMotion,
  searchSpace,
  variablesOf,
  versionOneText,
  withEvents,
} from '../../src/sports/diving/analysis/authoring';
import { motionOfSport, parseMotionJson } from '../../src/motion/document';

const doc = motionOfSport(parseMotionJson(readFileSync('public/motions/diving/405b.json', 'utf8')), 'diving');

describe('authoring variables', () => {
  it('are the gaps and the x and y each action reads', () => {
    const vars = variablesOf(doc.events);
    // 5 gaps; stand, 2 crouches, takeoff: x and y; pike: y only; extend: x and y
    expect(vars.filter((v) => v.kind === 'gap')).toHaveLength(5);
    expect(vars).toHaveLength(5 + 2 * 4 + 1 + 2);
    expect(vars.some((v) => v.index === 4 && v.kind === 'x')).toBe(false);
    const space = searchSpace(vars);
    expect(space.lower).toHaveLength(vars.length);
  });

  it('decode(encode(events)) is the file itself', () => {
    const vars = variablesOf(doc.events);
    expect(decodeEvents(doc.events, vars, encodeEvents(doc.events, vars))).toEqual(doc.events);
  });

  it('decodes any vector to rounded, ordered, bounded events with the same actions', () => {
    const vars = variablesOf(doc.events);
    const wild = vars.map((v, i) =>
      v.kind === 'gap' ? [0.0004, -3, 0.01234, 1e9, 0.3][i % 5] : [-0.2, 1.7, 0.12345][i % 3],
    );
    const events = decodeEvents(doc.events, vars, wild);
    expect(events.map((e) => e.action)).toEqual(doc.events.map((e) => e.action));
    expect(events[0].t).toBe(0);
    for (let i = 1; i < events.length; i++) {
      expect(events[i].t - events[i - 1].t).toBeGreaterThanOrEqual(MIN_GAP - 1e-9);
      expect(events[i].t).toBeLessThanOrEqual(60);
    }
    for (const e of events) {
      for (const v of [e.t, e.x, e.y]) expect(Math.round(v * 1000) / 1000).toBe(v);
      for (const v of [e.x, e.y]) expect(v >= 0 && v <= 1).toBe(true);
    }
    // the document is valid: it parses back
    expect(() => parseMotionJson(versionOneText(withEvents(doc, events)))).not.toThrow();
  });

  it('writes a version-1 file with the title that reads back as the same motion', () => {
    const text = versionOneText(withEvents(doc, doc.events, 5));
    const file = JSON.parse(text);
    expect(file).toMatchObject({ version: 1, sport: 'diving', platform: 5, title: doc.meta.title });
    expect(text.endsWith('}\n')).toBe(true);
    const back = parseMotionJson(text);
    expect(back.events).toEqual(doc.events);
    expect(motionOfSport(back, 'diving').environment.platform).toBe(5);
  });

  it('reads the dive number from a gallery file name or the title', () => {
    expect(codeFromFile('public/motions/diving/405b.json')).toBe('405B');
    expect(codeFromFile('x/105b-10m.json')).toBe('105B');
    expect(codeFromFile('x/5132d.json')).toBe('5132D');
    expect(codeFromFile('/tmp/mine.json', '203C back 1½ somersaults tuck, 10 m')).toBe('203C');
    expect(codeFromFile('/tmp/mine.json')).toBeNull();
  });
});

describe('evaluateMotion', () => {
  it('simulates a gallery dive and reports the targets consistently', () => {
    const e = evaluateMotion(doc, '405B');
    expect(e.error).toBeUndefined();
    expect(e.targets.met).toBe(e.targets.failures.length === 0);
    expect(e.targets.met ? e.targets.score <= 0 : e.targets.score > 0).toBe(true);
    expect(e.takeoff).not.toBeNull();
    expect(e.entryRms).toBeCloseTo(Math.sqrt(e.entryCost!) * (180 / Math.PI), 9);
    if (e.code !== '405B') expect(e.targets.failures[0]).toMatch(/recognized as/);
  });
});
