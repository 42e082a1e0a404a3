/** The preset reader: a shipped preset reads; its motion is checked as any motion; its own fields too. */
import { readFileSync, readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parsePreset, parsePresetJson } from '../../src/motion/preset';
import { rejection } from './rejection';
import { simulateMotion } from '../../src/analysis/motionRun';
import { motionOfSport } from '../../src/motion/document';
import { SPORT_IDS, sportOf } from '../../src/sports';
import type { AerialsReport } from '../../src/sports/aerials/engine';

const DIR = 'public/presets/diving';
const good = () => JSON.parse(readFileSync(`${DIR}/first-dive.json`, 'utf8')) as Record<string, unknown>;

describe('presets', () => {
  it('reads every shipped preset: one sentence per event, a speed of the time controls', () => {
    const names = readdirSync(DIR).filter((f) => f.endsWith('.json'));
    expect(names.length).toBeGreaterThanOrEqual(4);
    for (const name of names) {
      const p = parsePresetJson(readFileSync(`${DIR}/${name}`, 'utf8'));
      expect(p.say).toHaveLength(p.motion.events.length);
      expect(p.motion.events[0].t).toBe(0);
    }
  });

  it('every preset makes the valid dive its title names: a novice copying it gets that dive', () => {
    for (const name of readdirSync(DIR).filter((f) => f.endsWith('.json'))) {
      const p = parsePresetJson(readFileSync(`${DIR}/${name}`, 'utf8'));
      const code = /\b(\d{3,4}[A-D])\b/.exec(p.motion.meta.title ?? '')?.[1];
      const { report } = simulateMotion(motionOfSport(p.motion, 'diving'));
      expect([name, report.code, report.valid, report.problem]).toEqual([name, code, true, null]);
    }
  }, 120_000);

  it('the guided first dive is a forward dive on 5 m at a slow speed', () => {
    const p = parsePreset(good());
    expect(motionOfSport(p.motion, 'diving').environment.platform).toBe(5);
    expect(p.speed).toBeLessThanOrEqual(0.5);
    expect(p.motion.events.map((e) => e.action)).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'takeoff-forward',
      'straight-extend',
    ]);
  });

  it('refuses a bad motion with the motion reader’s sentence, and its own fields’ problems', () => {
    const events = (good().motion as { events: unknown[] }).events;
    const outOfOrder = {
      ...good(),
      motion: {
        ...(good().motion as object),
        events: [events[0], { ...(events[3] as object), action: 'pike' }],
      },
    };
    expect(rejection(outOfOrder, parsePreset)).toMatch(/cannot follow/);
    expect(rejection({ ...good(), speed: 2 }, parsePreset)).toMatch(
      /^speed must be one of 1, 0.5, 0.25, 0.1/,
    );
    expect(rejection({ ...good(), say: ['only one'] }, parsePreset)).toMatch(
      /one sentence per event: 4 events, 1 sentences/,
    );
    expect(rejection({ ...good(), extra: 1 }, parsePreset)).toMatch(/extra is not allowed/);
    expect(rejection('{"preset": 1,', parsePresetJson)).toMatch(/^not JSON/);
  });

  it.each(SPORT_IDS)(
    '%s: the definition lists its preset files, each a motion of the sport, the guided one among them',
    (sport) => {
      const { dir, list, guided } = sportOf(sport).presets;
      const files = readdirSync(`public/${dir}`).filter((f) => f.endsWith('.json'));
      expect(list.map((p) => `${p.name}.json`).sort()).toEqual(files.sort());
      expect(list.map((p) => p.name)).toContain(guided);
      for (const { name } of list) {
        const p = parsePresetJson(readFileSync(`public/${dir}/${name}.json`, 'utf8'));
        expect([name, p.motion.sport]).toEqual([name, sport]);
        // on whole milliseconds, as the live clock presses them (the guide's motion is the preset's)
        for (const e of p.motion.events) expect(Math.round(e.t * 1000) / 1000).toBe(e.t);
      }
    },
  );

  it('every aerials preset lands, as the jump its title names (the first, a straight jump, no somersault)', () => {
    const { dir, list } = sportOf('aerials').presets;
    for (const { name, title } of list) {
      const p = parsePresetJson(readFileSync(`public/${dir}/${name}.json`, 'utf8'));
      const code = /^(f|b)[A-Z]+\b/.exec(title)?.[0] ?? null;
      const doc = motionOfSport(p.motion, 'aerials');
      const report = simulateMotion(doc).report as AerialsReport;
      expect([name, report.code, report.landed, report.problem]).toEqual([name, code, true, null]);
      expect(doc.environment.kicker).toBe(title.endsWith('big kicker') ? 'big' : 'small');
    }
  }, 120_000);
});
