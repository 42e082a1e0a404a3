/**
 * The water's reflection (src/view/waterReflection.ts) without a GPU: the pool's water mixes a
 * mirror texture into three's own standard shader (both places it patches exist in this three, so
 * an upgrade that moves them fails here, not silently on screen), the probe lies in the water's
 * plane facing up and is a screen effect (in the scene, not among the exported pieces), and the
 * reflection pass sees the sky, the lights, the tower and the diver but not the diver's silhouette
 * or the ghost.
 */
import { describe, expect, it } from 'vitest';
import {
  Mesh,
  MeshStandardMaterial,
  ShaderLib,
  Vector3,
  type WebGLProgramParametersWithUniforms,
} from 'three';
import { buildCharacter } from '../../src/sim/character/build';
import { characterGeometry } from '../../src/sim/character/geometry';
import { DIVER } from '../../src/sports/diving/diver';
import { createPool } from '../../src/view/venues/diving/pool';
import { createSky } from '../../src/view/sky';
import { createLights } from '../../src/view/lights';
import { AthleteModel, OUTLINE_WIDTH } from '../../src/view/athleteModel';
import { PALETTE } from '../../src/view/colors';
import { GhostAthlete } from '../../src/view/ghost';
import { DIVING_VENUE } from '../../src/view/venues/diving';
import { REFLECTED_LAYER } from '../../src/view/waterReflection';

const reflected = (o: { layers: { isEnabled(layer: number): boolean } }) =>
  o.layers.isEnabled(REFLECTED_LAYER);

describe("the water's reflection", () => {
  it("mixes the mirror texture into the water's standard shader by the Fresnel term", () => {
    const pool = createPool();
    const material = pool.water.material as MeshStandardMaterial;
    const shader = {
      uniforms: {},
      vertexShader: ShaderLib.physical.vertexShader,
      fragmentShader: ShaderLib.physical.fragmentShader,
    } as unknown as WebGLProgramParametersWithUniforms;
    material.onBeforeCompile(shader, undefined as never);
    expect(shader.vertexShader).toMatch(/#include <project_vertex>\s+vReflection = reflectionMatrix \*/);
    expect(shader.fragmentShader).toContain('texture2DProj( reflectionMap');
    expect(shader.fragmentShader).toMatch(
      /outgoingLight = mix\( outgoingLight, mirrored, fresnel \);[\s\S]*#include <opaque_fragment>/,
    );
    const uniforms = shader.uniforms as Record<string, { value: unknown }>;
    expect(uniforms.reflectionMap.value).toBe(
      (pool.reflection as unknown as { getRenderTarget(): { texture: unknown } }).getRenderTarget().texture,
    );
    expect(uniforms.reflectionMatrix.value).toBeDefined();
    // the patched program is its own, not shared with an unpatched standard material
    expect(material.customProgramCacheKey()).not.toBe(new MeshStandardMaterial().customProgramCacheKey());
    pool.dispose();
  });

  it('lies in the water, facing up, as a screen effect the exporters do not write', () => {
    const pool = createPool();
    pool.reflection.updateMatrixWorld(true);
    pool.water.updateMatrixWorld(true);
    expect(pool.reflection.matrixWorld.equals(pool.water.matrixWorld)).toBe(true);
    const up = new Vector3(0, 0, 1).transformDirection(pool.reflection.matrixWorld);
    expect(up.y).toBeCloseTo(1, 12);
    // nothing of it in the pool's own tree, which the glTF exporter copies
    let inPool = false;
    pool.object.traverse((o) => (inPool ||= o === pool.reflection));
    expect(inPool).toBe(false);
    const scenery = DIVING_VENUE.createScenery({ platform: 5 }, () => {});
    expect(scenery.effects?.()).toHaveLength(1);
    expect(scenery.pieces()).not.toContain(scenery.effects!()[0]);
    scenery.dispose();
    pool.dispose();
  });

  it('sees the sky, the lights, the tower and the diver, not the silhouette or the ghost', () => {
    expect(reflected(createSky().mesh)).toBe(true);
    const lights = createLights();
    expect(reflected(lights.sun)).toBe(true);
    const scenery = DIVING_VENUE.createScenery({ platform: 10 }, () => {});
    const [tower] = scenery.pieces();
    let towerMeshes = 0;
    tower.traverse((o) => {
      if (o instanceof Mesh) {
        towerMeshes++;
        expect(reflected(o)).toBe(true);
      }
    });
    expect(towerMeshes).toBeGreaterThan(3);
    const geometry = characterGeometry(buildCharacter(DIVER, 0.001));
    const diver = new AthleteModel(geometry, PALETTE);
    let shapes = 0;
    diver.root.traverse((o) => {
      if (!(o instanceof Mesh)) return;
      // a silhouette shell is a child of its shape, OUTLINE_WIDTH larger
      const shell = o.parent instanceof Mesh && o.scale.x > 1;
      expect(reflected(o), o.parent?.name ?? '').toBe(!shell);
      if (!shell) shapes++;
    });
    expect(shapes).toBeGreaterThan(13);
    expect(OUTLINE_WIDTH).toBeGreaterThan(0);
    const ghost = new GhostAthlete(geometry, PALETTE);
    ghost.root.traverse((o) => {
      if (o instanceof Mesh) expect(reflected(o)).toBe(false);
    });
    scenery.dispose();
  });
});
