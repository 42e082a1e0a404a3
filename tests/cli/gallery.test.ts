/**
 * The gallery build per sport (src/cli/galleryBuild.ts, src/cli/galleries/): aerials' manifest is
 * what `npm run gallery` writes now, byte for byte; its entries carry the engine's report of each
 * jump in aerials' words (rounded, not mixed up: checked against a fresh simulation), each jump its
 * code, landed, with a DD from its source; its stick figure's skis stay their length through the
 * flight (the tip and tail are read off the ski's own link); its ?demo= names open its own files; the
 * codes not authored yet are exactly the thesis's others. Diving's build is held by
 * tests/sports/gallery.test.ts.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  buildGallery,
  manifestFile,
  manifestText,
  POSES_PER_STRIP,
  type BuiltGallery,
} from '../../src/cli/galleryBuild';
import { galleryBuildOf } from '../../src/cli/galleries';
import { simulateMotion } from '../../src/analysis/motionRun';
import { parseMotionFileText } from '../../src/motion/file';
import { motionOfSport } from '../../src/motion/document';
import { readManifest, type GalleryManifest } from '../../src/ui/gallery/galleryManifest';
import { AERIALS_GALLERY_VIEW, type AerialsGalleryEntry } from '../../src/ui/gallery/sports/aerials';
import { demoFile, demoUrl } from '../../src/ui/addressOptions';
import { AERIALS, THESIS_JUMPS } from '../../src/sports/aerials';
import { jumpDifficulty, parseJumpCode } from '../../src/sports/aerials/jumpCatalog';
import { SPORT_IDS, sportOf } from '../../src/sports';
import { SKIER } from '../../src/sports/aerials/skier';
import { buildCharacter } from '../../src/sim/character/build';
import { characterGeometry } from '../../src/sim/character/geometry';
import { STEP } from '../../src/sim/world';
import { GALLERY_VIEWS } from '../../src/ui/gallery/sports';

const FILE = manifestFile('aerials');
const committedText = readFileSync(FILE, 'utf8');
const read = (json: unknown) =>
  readManifest<AerialsGalleryEntry>(json, 'aerials', AERIALS_GALLERY_VIEW.check);

let rebuilt: BuiltGallery;
let jumps: readonly AerialsGalleryEntry[];

beforeAll(() => {
  rebuilt = buildGallery('aerials', galleryBuildOf('aerials'));
  jumps = rebuilt.manifest.entries as readonly AerialsGalleryEntry[];
}, 120_000);

/** mm between the ski link's frontmost and backmost spheres, from the skier's own geometry */
const SKI_SPHERES_APART = (() => {
  const character = buildCharacter(SKIER, STEP);
  const ski = character.links.findIndex((l) => l.name === 'skiL');
  const zs = characterGeometry(character)[ski].shapes.flatMap((s) => (s.kind === 'sphere' ? [s.offset] : []));
  const front = zs.reduce((a, b) => (b[2] > a[2] ? b : a));
  const back = zs.reduce((a, b) => (b[2] < a[2] ? b : a));
  return 1000 * Math.hypot(front[0] - back[0], front[1] - back[1], front[2] - back[2]);
})();

const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1]);

describe("aerials' gallery manifest", () => {
  it('is what npm run gallery writes now, byte for byte, its list named "jumps"', () => {
    expect(FILE).toBe('public/motions/aerials/gallery.json');
    expect(manifestText('aerials', rebuilt.manifest)).toBe(committedText);
    expect(Object.keys(JSON.parse(committedText))).toEqual(['version', 'about', 'figure', 'jumps']);
    expect(read(JSON.parse(committedText))).toEqual(rebuilt.manifest);
  });

  it("lists every slot of aerials' definition, in order, each recognized as its code and landed from a real take-off (the bad landing a crash, the bad take-off folded)", () => {
    expect(jumps.map((j) => j.file)).toEqual(AERIALS.gallery.slots.map((s) => s.file));
    expect(rebuilt.missing).toEqual([]);
    for (const j of jumps) {
      const what = `${j.file}: ${j.code} recognized as ${j.recognized}`;
      expect(j.recognized, what).toBe(j.code);
      expect(j.landed, what).toBe(j.bad !== 'landing');
      expect(j.crash === null, what).toBe(j.bad !== 'landing');
      expect(j.realTakeoff, what).toBe(j.bad !== 'takeoff');
      expect(j.poses).toHaveLength(POSES_PER_STRIP);
      const difficulty = jumpDifficulty(parseJumpCode(j.code)!);
      expect([j.dd, j.ddSource]).toEqual([difficulty.dd, difficulty.source]);
    }
    // the FIS list has the back layout; no source gives a front jump a DD
    expect(jumps.find((j) => j.code === 'bL')).toMatchObject({ dd: 2.05, ddSource: 'listed' });
    expect(jumps.find((j) => j.code === 'fT')).toMatchObject({ dd: null, ddSource: 'none known' });
  });

  it("carries the engine's report of a jump, rounded as the manifest writes it", () => {
    const j = jumps.find((e) => e.code === 'bPP')!;
    const doc = motionOfSport(
      parseMotionFileText(readFileSync(join(AERIALS.gallery.dir, j.file), 'utf8')),
      'aerials',
    );
    const { run, report } = simulateMotion(doc);
    expect(j.kicker).toBe(doc.environment.kicker);
    expect(j.trajectoryHash).toBe(report.trajectoryHash);
    expect(j.airTime).toBeCloseTo(report.airTime!, 3);
    expect(j.heightAboveTable).toBeCloseTo(report.heightAboveTable!, 2);
    expect(j.landingError).toBeCloseTo(report.landingErrorDeg!, 1);
    expect(j.takeoffSpeed).toBeCloseTo(report.takeoffSpeedKmh!, 1);
    // the pose strip spans the flight: from the skis leaving the kicker to the first touch of the snow
    const { moments } = run.simulation.recording;
    expect(j.poses[0].t).toBeCloseTo(moments.lastSupportContact!, 3);
    expect(j.poses[POSES_PER_STRIP - 1].t).toBeCloseTo(moments.touchdown!, 3);
  });

  it('draws each ski from tip to tail, the same length in every pose (the ski is rigid)', () => {
    const { figure } = rebuilt.manifest;
    for (const side of ['L', 'R']) {
      const tip = figure.points.indexOf(`tip${side}`);
      const tail = figure.points.indexOf(`tail${side}`);
      expect(figure.bones).toContainEqual([tail, tip]);
      const lengths = (of: typeof jumps) =>
        of.flatMap((j) => j.poses.map((p) => distance(p.points[tip], p.points[tail])));
      // mm: a side view shows the ski at most at its length, shorter only by the little it yaws or
      // rolls; a twisting jump (F in its code) turns the skis across the view
      expect(Math.max(...lengths(jumps))).toBeLessThanOrEqual(SKI_SPHERES_APART + 1);
      const untwisted = jumps.filter((j) => !j.code.slice(1).includes('F'));
      expect(Math.min(...lengths(untwisted))).toBeGreaterThan(0.97 * SKI_SPHERES_APART);
    }
  });

  it('gives each jump a ?demo= name that opens its own file in its own sport', () => {
    for (const j of jumps) {
      expect(j.demo).toBe(`aerials/${j.file.replace(/\.json$/, '')}`);
      expect(demoFile(j.demo)?.sport).toBe('aerials');
      const url = demoUrl('/', j.demo);
      expect(url).toBe(`/motions/aerials/${j.file}`);
      expect(existsSync(join('public', url))).toBe(true);
    }
  });

  it("leaves as not authored yet exactly the thesis's jumps that have no motion", () => {
    // a bad jump is not its code made
    const authored = jumps.filter((j) => !j.bad).map((j) => j.code);
    const unauthored = AERIALS.gallery.pending.filter((code) => !authored.includes(code));
    expect([...authored, ...unauthored].sort()).toEqual([...THESIS_JUMPS].sort());
    for (const code of unauthored) expect(AERIALS_GALLERY_VIEW.nameOf(code)).toMatch(/^(back|front) /);
  });

  it('refuses an aerials manifest whose jump has a field wrong, naming it', () => {
    const json = JSON.parse(committedText);
    const jump = json.jumps[0];
    const cases: [unknown, RegExp][] = [
      [{ ...json, jumps: undefined, dives: json.jumps }, /lists no jumps/],
      [{ ...json, jumps: [{ ...jump, kicker: 'medium' }] }, /bff\.json: no kicker/],
      [{ ...json, jumps: [{ ...jump, landed: 'yes' }] }, /no landed flag/],
      [{ ...json, jumps: [{ ...jump, airTime: '2.0' }] }, /airTime.* must be numbers or null/],
      [{ ...json, jumps: [{ ...jump, ddSource: 'guessed' }] }, /bad ddSource/],
    ];
    for (const [bad, message] of cases) expect(() => read(bad)).toThrow(message);
  });
});

describe('every registered sport has its manifest', () => {
  it("in its own gallery dir, read by its own view's check", () => {
    for (const sport of SPORT_IDS) {
      const file = manifestFile(sport);
      expect(file.startsWith(`${sportOf(sport).gallery.dir}/`)).toBe(true);
      const json: unknown = JSON.parse(readFileSync(file, 'utf8'));
      const manifest: GalleryManifest = readManifest(json, sport, GALLERY_VIEWS[sport].check);
      expect(manifest.entries.length, sport).toBeGreaterThan(0);
    }
  });
});
