/**
 * The drawn aerial site agrees with the physics: the view draws the physics' own profile
 * (src/view/venues/aerialsSite.ts), the drawn kicker's face is the ridden one, the impact surface is
 * the snow, and the cameras stay above the snow and keep the skier in front of them.
 */
import { describe, expect, it } from 'vitest';
import { Box3, Mesh, PerspectiveCamera, Vector3 } from 'three';
import { buildSite } from '../../src/sports/aerials/site';
import { KICKER_SIZES } from '../../src/sports/aerials/data/site';
import { siteProfile } from '../../src/view/venues/aerialsSite';
import { AERIALS_VENUE } from '../../src/view/venues/aerials';
import { PALETTE } from '../../src/view/colors';
import { CAMERA_FOV } from '../../src/view/cameraFraming';

describe('the aerial venue', () => {
  for (const kicker of KICKER_SIZES) {
    it(`lands the ${kicker} kicker's impacts on the snow the skis ride`, () => {
      const physics = buildSite(kicker);
      const view = siteProfile(kicker);
      // the impact surface is the snow the skis land on
      const surface = AERIALS_VENUE.impactSurface({ kicker });
      for (const z of [view.knoll.z, 5, 15, view.landingEnd.z])
        expect(surface.heightAt(z)).toBeCloseTo(physics.chain.heightAt(z), 9);
    });
  }

  it("draws the environment's kicker at x = 0 with the lip at the physics' height, and the other beside it", () => {
    const scenery = AERIALS_VENUE.createScenery({ kicker: 'small' }, () => undefined);
    scenery.setPalette(PALETTE);
    const [site] = scenery.pieces();
    site.updateMatrixWorld(true);
    const active = site.getObjectByName('kicker-small') as Mesh;
    const other = site.getObjectByName('kicker-big') as Mesh;
    const box = new Box3().setFromObject(active);
    const lip = buildSite('small').lip;
    // the ramp's top is the lip (float32 geometry)
    expect(box.max.y).toBeCloseTo(lip.y, 4);
    expect(box.min.y).toBeCloseTo(0, 4);
    expect(box.getCenter(new Vector3()).x).toBeCloseTo(0, 4);
    expect(new Box3().setFromObject(other).getCenter(new Vector3()).x).toBeLessThan(-3);
    // the other kicker's environment swaps the lanes in the same group
    scenery.setEnvironment({ kicker: 'big' });
    site.updateMatrixWorld(true);
    const big = new Box3().setFromObject(site.getObjectByName('kicker-big')!);
    expect(big.getCenter(new Vector3()).x).toBeCloseTo(0, 4);
    expect(big.max.y).toBeCloseTo(buildSite('big').lip.y, 4);
    scenery.dispose();
  });

  it('frames the skier from every camera, each above the snow', () => {
    const env = { kicker: 'small' } as const;
    const snow = AERIALS_VENUE.impactSurface(env).heightAt;
    const profile = siteProfile('small');
    const athletes: [number, number, number][] = [
      AERIALS_VENUE.framing.standingCentre(env),
      [0, profile.lip.y + 1, profile.lip.z],
      [0, 6, 0],
      [0, profile.landingEnd.y + 1, profile.landingEnd.z],
    ];
    const f = AERIALS_VENUE.framing;
    for (const athlete of athletes)
      for (const framing of [
        f.side(env, 16 / 9, CAMERA_FOV, athlete),
        f.front(env, 16 / 9, CAMERA_FOV, athlete),
        f.follow(env, athlete),
      ]) {
        expect(framing.position[1]).toBeGreaterThan(snow(framing.position[2]) + 1);
        const camera = new PerspectiveCamera(CAMERA_FOV, 16 / 9, 0.1, 1000);
        camera.position.set(...framing.position);
        camera.lookAt(...framing.target);
        camera.updateMatrixWorld();
        const p = new Vector3(...athlete).project(camera);
        // the skier is on screen, in front of the camera
        expect(Math.abs(p.x)).toBeLessThan(1);
        expect(Math.abs(p.y)).toBeLessThan(1);
        expect(p.z).toBeLessThan(1);
      }
  });
});
