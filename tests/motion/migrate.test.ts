/**
 * Every document version stays readable: the sample of each version (tests/motion/samples) reads
 * as its expected latest document, the migrations are pure, and the shipped motion files (version
 * 1 on disk) load through them.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { shippedMotionFiles } from './shippedMotions';
import { describe, expect, it } from 'vitest';
import {
  KNOWN_MOTION_VERSIONS,
  MOTION_VERSION,
  migrateV1ToV2,
  migrateV2ToV3,
  parseMotion,
  parseMotionJson,
  serializeMotion,
  type MotionDocument,
  type MotionDocumentV1,
  motionOfSport,
} from '../../src/motion/document';
import { VALID_V1 } from './arbitraries';

const sample = (version: number): string => readFileSync(`tests/motion/samples/v${version}.json`, 'utf8');

/** The samples of versions 2 and 3 are the same motion (version 3 adds other sports). */
const V2_AND_V3: MotionDocument = {
  version: 3,
  sport: 'diving',
  environment: { platform: 10 },
  meta: {
    title: '203C back 1½ somersaults tuck, 10 m',
    author: 'Animation Palette',
    created: '2026-12-13T20:00:00.000Z',
    simulator: 'animation-palette 0.1.0 / cannon-es 0.20.0',
    trajectoryHash: '17480f50eed63e8ee9301f79010b3cb82e60c123dde380e8258bdd2453d5322d',
  },
  events: [
    { t: 0, action: 'stand-backward', x: 0.2, y: 0.5 },
    { t: 0.4, action: 'crouch-arms-down', x: 0, y: 0.4 },
    { t: 0.7, action: 'takeoff-backward', x: 0, y: 1 },
    { t: 0.9, action: 'tuck', x: 0, y: 0.3 },
    { t: 2.05, action: 'straight-extend', x: 0.6, y: 0.2 },
  ],
};

/** What each version's sample must read as. */
const EXPECTED: Record<number, MotionDocument> = {
  1: {
    version: 3,
    sport: 'diving',
    environment: { platform: 10 },
    meta: { title: '5132D forward 1½ somersaults 1 twist free, 10 m' },
    events: [
      { t: 0, action: 'stand-forward', x: 0.9, y: 0 },
      { t: 0.4, action: 'crouch-arms-up', x: 0.7, y: 0 },
      { t: 0.9, action: 'takeoff-forward', x: 1, y: 1 },
      { t: 1, action: 'pike', x: 0, y: 0 },
      { t: 1.3, action: 'twist', x: 0.5, y: 0 },
      { t: 2.2, action: 'straight-extend', x: 0, y: 0.2 },
    ],
  },
  2: V2_AND_V3,
  3: V2_AND_V3,
};

describe('document versions', () => {
  it('keeps a sample and an expected latest document for every known version', () => {
    expect(KNOWN_MOTION_VERSIONS).toEqual([1, 2, 3]);
    expect(MOTION_VERSION).toBe(KNOWN_MOTION_VERSIONS[KNOWN_MOTION_VERSIONS.length - 1]);
    expect(readdirSync('tests/motion/samples').sort()).toEqual(
      KNOWN_MOTION_VERSIONS.map((v) => `v${v}.json`),
    );
    expect(Object.keys(EXPECTED).map(Number)).toEqual([...KNOWN_MOTION_VERSIONS]);
  });

  it.each(KNOWN_MOTION_VERSIONS)('the version-%i sample reads as its expected latest document', (version) => {
    const text = sample(version);
    expect(JSON.parse(text).version).toBe(version);
    const doc = parseMotionJson(text);
    expect(doc).toEqual(EXPECTED[version]);
    // and the latest document is a fixed point: written and read back unchanged
    expect(parseMotionJson(serializeMotion(doc))).toEqual(doc);
  });
});

describe('migrateV1ToV2', () => {
  it('moves the platform into environment and the title into meta', () => {
    const v1: MotionDocumentV1 = { ...VALID_V1, platform: 5, title: 'Inward' };
    expect(migrateV1ToV2(v1)).toEqual({
      version: 2,
      sport: 'diving',
      environment: { platform: 5 },
      events: VALID_V1.events,
      meta: { title: 'Inward' },
    });
    expect(migrateV1ToV2(VALID_V1).meta).toEqual({});
    expect('title' in migrateV1ToV2(VALID_V1).meta).toBe(false);
  });

  it('is pure: the input is unchanged and shares nothing with the output', () => {
    const v1: MotionDocumentV1 = structuredClone({ ...VALID_V1, title: 'T' });
    const before = structuredClone(v1);
    const v2 = migrateV1ToV2(Object.freeze(v1));
    expect(v1).toEqual(before);
    expect(v2.events).not.toBe(v1.events);
    v2.events.forEach((event, i) => expect(event).not.toBe(v1.events[i]));
    expect(migrateV1ToV2(v1)).toEqual(v2);
  });

  it('is what parseMotion returns for a version-1 document', () => {
    expect(parseMotion(VALID_V1)).toEqual(migrateV2ToV3(migrateV1ToV2(VALID_V1)));
  });
});

describe('the shipped motion files', () => {
  const files = shippedMotionFiles();

  it.each(files)('%s is version 1 on disk and loads as the latest version', (file) => {
    const text = readFileSync(`public/motions/diving/${file}`, 'utf8');
    const raw = JSON.parse(text);
    expect(raw.version).toBe(1);
    const doc = parseMotionJson(text);
    expect(doc.version).toBe(MOTION_VERSION);
    expect(motionOfSport(doc, 'diving').environment.platform).toBe(raw.platform);
    expect(doc.meta).toEqual({ title: raw.title });
    expect(doc.events).toEqual(raw.events);
  });
});
