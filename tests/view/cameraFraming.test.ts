/**
 * The fixed cameras frame what they promise: the side (judges') view looks along -x at the dive's
 * plane and holds the platform's front and the air down to the water at any aspect ratio; the
 * front view stands over the water looking back; the follow camera stays above the surface.
 */
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import { CAMERA_FOV, type Framing } from '../../src/view/cameraFraming';
import {
  DIVE_BOX,
  frontFraming,
  followFraming,
  orbitStart,
  sideFraming,
} from '../../src/view/venues/diving/framing';
import {
  POOL_BACK,
  POOL_FRONT,
  POOL_RIGHT_END,
  WELL_HALF_WIDTH,
} from '../../src/view/venues/diving/dimensions';

function cameraAt(f: Framing, aspect: number): PerspectiveCamera {
  const camera = new PerspectiveCamera(CAMERA_FOV, aspect, 0.1, 1000);
  camera.position.set(...f.position);
  camera.lookAt(...f.target);
  camera.updateMatrixWorld(true);
  return camera;
}

/** whether the point is inside the camera's view */
function sees(camera: PerspectiveCamera, p: [number, number, number]): boolean {
  const v = new Vector3(...p).project(camera);
  return Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1 && v.z < 1 && v.z > -1;
}

function diveCorners(platform: 5 | 10, x = 0): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (const y of [DIVE_BOX.yMin, platform + DIVE_BOX.aboveTop])
    for (const z of [DIVE_BOX.zMin, DIVE_BOX.zMax]) out.push([x, y, z]);
  return out;
}

describe('camera framings', () => {
  for (const platform of [5, 10] as const)
    for (const aspect of [4 / 3, 16 / 9, 0.6])
      it(`side view at ${platform} m, aspect ${aspect.toFixed(2)}: level along -x, the whole dive in view`, () => {
        const f = sideFraming(platform, aspect);
        expect(f.position[0]).toBeGreaterThan(5);
        expect([f.position[1], f.position[2]]).toEqual([f.target[1], f.target[2]]);
        expect(f.target[0]).toBe(0);
        const camera = cameraAt(f, aspect);
        for (const c of diveCorners(platform)) expect(sees(camera, c), String(c)).toBe(true);
        // the diver standing at the edge and a diver entering the water
        expect(sees(camera, [0, platform + 0.92, -0.21])).toBe(true);
        expect(sees(camera, [0, 0, 3])).toBe(true);
      });

  for (const platform of [5, 10] as const)
    it(`front view at ${platform} m: over the water, looking back at the platform`, () => {
      const f = frontFraming(platform, 4 / 3);
      expect(f.position[2]).toBeGreaterThan(3);
      expect(f.position[2]).toBeLessThan(POOL_FRONT);
      expect(f.position[1]).toBeGreaterThan(0);
      expect(f.target[2]).toBeLessThan(f.position[2]);
      const camera = cameraAt(f, 4 / 3);
      for (const p of [
        [0, platform + 2.2, -0.2],
        [0, platform, 0],
        [0, 0, 2],
        [-1, platform, 0],
        [1, platform, 0],
      ] as [number, number, number][])
        expect(sees(camera, p), String(p)).toBe(true);
    });

  it('side and front cameras stand over the water, not inside the tower', () => {
    for (const platform of [5, 10] as const) {
      const side = sideFraming(platform, 4 / 3).position;
      expect(side[0]).toBeGreaterThan(WELL_HALF_WIDTH - 5);
      expect(side[0]).toBeLessThan(POOL_RIGHT_END);
      expect(side[2]).toBeGreaterThan(POOL_BACK);
    }
  });

  it('follow keeps its offset from the centre of mass, above the water', () => {
    const air = followFraming([0, 8, 2]);
    expect(air.target).toEqual([0, 8, 2]);
    expect(air.position[0]).toBeGreaterThan(3);
    const under = followFraming([0, -3, 3]);
    expect(under.position[1]).toBeGreaterThan(0.5);
    expect(under.target[1]).toBeGreaterThan(-1);
    const orbit = orbitStart(10, 4 / 3);
    expect(orbit.position[1]).toBeGreaterThan(0);
  });
});
