/**
 * The site's profile: the numbers of the reference (in-run, kicker heights of the along-the-surface
 * reading of Table 5.1, landing hill), a chain without kinks except at the kicker's back, the snow
 * of each piece, and the named places the analysis reads.
 */
import { describe, expect, it } from 'vitest';
import {
  buildSite,
  kickerProfile,
  SITE_MATERIALS,
  START_POSITIONS,
  startDistance,
} from '../../../src/sports/aerials/site';
import {
  INRUN,
  KICKER_LIP_STRAIGHT_M,
  KICKER_SIZES,
  KICKERS,
  LANDING,
  LIP_TO_KNOLL_M,
} from '../../../src/sports/aerials/data/site';
import { CHOPPED, GROOMED } from '../../../src/sports/aerials/snow';

const DEG = Math.PI / 180;
const heading = (t: readonly [number, number]) => Math.atan2(t[1], t[0]) / DEG;

describe.each(KICKER_SIZES)('the %s lane', (kicker) => {
  const site = buildSite(kicker);
  const { pieces } = site.chain;

  it("has the reference's in-run, kicker and landing hill", () => {
    // aerials_site.json proposed_profile: top 30.28 m over the table, lip 2.39 / 2.601 m
    expect(site.inrunTop.y).toBeCloseTo(30.281, 3);
    expect(site.kickerHeight).toBeCloseTo(kicker === 'small' ? 2.39 : 2.601, 3);
    expect(site.lip.angleDeg).toBe(KICKERS[kicker].segments[3][0]);
    expect(site.lip.z).toBeCloseTo(-LIP_TO_KNOLL_M, 12);
    expect(site.tableHeight).toBe(0);
    const inrun = pieces[site.chain.indexOf('in-run')];
    expect(inrun.length).toBe(INRUN.lengthM);
    expect(heading(inrun.startTangent)).toBeCloseTo(-INRUN.angleDeg, 10);
    const landing = pieces[site.chain.indexOf('landing hill')];
    expect(landing.length).toBe(LANDING.lengthM);
    expect(heading(landing.startTangent)).toBeCloseTo(-LANDING.angleDeg, 10);
    expect(site.landingArea.fromZ).toBe(0);
    expect(site.landingArea.toZ).toBeCloseTo(landing.end[0], 12);
  });

  it("rides one arc from the table to D's angle and a short straight at it, as high as Table 5.1's segments", () => {
    const { radius, height } = kickerProfile(kicker);
    // the radius the height, the angle and a 0.3 m straight leave (data/site.ts KICKER_LIP_STRAIGHT_M)
    expect(radius).toBeCloseTo(kicker === 'small' ? 6.048 : 5.524, 3);
    expect(site.kickerHeight).toBeCloseTo(height, 9);
    const toLip = pieces.slice(site.chain.indexOf('table'), site.chain.indexOf('kicker back'));
    expect(toLip.map((p) => p.name)).toEqual(['table', 'kicker transition', 'kicker lip']);
    expect(1 / toLip[1].curvature).toBeCloseTo(radius, 9);
    expect(heading(toLip[1].endTangent)).toBeCloseTo(KICKERS[kicker].segments[3][0], 10);
    const last = toLip[2];
    expect(last.curvature).toBe(0);
    expect(last.length).toBe(KICKER_LIP_STRAIGHT_M);
    expect(heading(last.startTangent)).toBeCloseTo(KICKERS[kicker].segments[3][0], 10);
  });

  it('is one continuous surface, smooth everywhere but at the kicker back (the lip and its foot)', () => {
    const back = site.chain.indexOf('kicker back');
    for (let i = 0; i + 1 < pieces.length; i++) {
      const a = pieces[i];
      const b = pieces[i + 1];
      expect(Math.hypot(a.end[0] - b.start[0], a.end[1] - b.start[1])).toBeLessThan(1e-12);
      const s = a.end[0];
      expect(Math.abs(site.chain.heightAt(s - 1e-9) - site.chain.heightAt(s + 1e-9))).toBeLessThan(1e-6);
      const turn = Math.abs(heading(a.endTangent) - heading(b.startTangent));
      if (i === back - 1 || i === back) expect(turn).toBeGreaterThan(60);
      else expect(turn).toBeLessThan(1e-9);
    }
    expect(site.chain.crests).toEqual([[site.lip.z, site.lip.y]]);
  });

  it('lays groomed snow to the knoll and chopped snow on the landing hill and out-run', () => {
    expect(SITE_MATERIALS).toEqual([GROOMED, CHOPPED]);
    const landing = site.chain.indexOf('landing hill');
    pieces.forEach((p, i) => expect(SITE_MATERIALS[p.material]).toBe(i >= landing ? CHOPPED : GROOMED));
  });

  it('names its start positions on the in-run, the top first', () => {
    const top = site.startPoint(0);
    expect(top.z).toBeCloseTo(site.inrunTop.z, 12);
    expect(top.y).toBeCloseTo(site.inrunTop.y, 12);
    for (const start of START_POSITIONS) {
      const p = site.startPoint(start.distanceDownM);
      expect(p.angleDeg).toBeCloseTo(-INRUN.angleDeg, 10);
      expect(site.chain.heightAt(p.z)).toBeCloseTo(p.y, 10);
    }
    expect(() => site.startPoint(INRUN.lengthM + 1)).toThrow();
    // the start action's x: 0 the single's start, 1 the top
    expect(startDistance(0)).toBe(START_POSITIONS[0].distanceDownM);
    expect(startDistance(1)).toBe(0);
    expect(startDistance(1 - 27 / 43)).toBeCloseTo(27, 10);
    expect(() => startDistance(1.5)).toThrow();
  });

  it('finds the surface under a point and its outward normal, also on arcs', () => {
    const hit = { piece: 0, s: 0, y: 0, ns: 0, ny: 0, distance: 0 };
    for (const name of ['transition', 'knoll', 'landing hill']) {
      const p = pieces[site.chain.indexOf(name)];
      const u = (p.from + p.to) / 2;
      const [s, y, ts, ty] = site.chain.pointAt(u);
      // 1 cm inside along the inward normal
      const inside = { s: s + 0.01 * ty, y: y - 0.01 * ts };
      expect(site.chain.closest(inside.s, inside.y, 1, hit)).toBe(true);
      expect(hit.distance).toBeCloseTo(-0.01, 9);
      expect(hit.ns).toBeCloseTo(-ty, 9);
      expect(hit.ny).toBeCloseTo(ts, 9);
      expect(site.chain.heightAt(s)).toBeCloseTo(y, 9);
      const n = site.normalAt(s);
      expect(n.x).toBe(0);
      expect(n.z).toBeCloseTo(-ty, 9);
      expect(n.y).toBeCloseTo(ts, 9);
    }
    // the landing hill's normal leans 37 deg downhill
    const n = site.normalAt((site.landingStart.z + site.landingEnd.z) / 2);
    expect(Math.atan2(n.z, n.y) / DEG).toBeCloseTo(LANDING.angleDeg, 10);
  });
});
