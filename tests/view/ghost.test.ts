/**
 * The previous take's ghost: the diver model in one light colour, translucent, writing no depth,
 * without shadows, set off along x from the pose it is given and hidden without one; the solid
 * diver's look is unchanged by the ghost option.
 */
import { describe, expect, it } from 'vitest';
import { Mesh, MeshStandardMaterial, Scene, Vector3 } from 'three';
import { buildCharacter } from '../../src/sim/character/build';
import { characterGeometry } from '../../src/sim/character/geometry';
import { DIVER } from '../../src/sports/diving/diver';
import { DiverModel } from '../../src/view/diverModel';
import { GHOST_LOOK, GHOST_OFFSET_X, GhostDiver, ghostProbe } from '../../src/view/ghost';
import { PALETTE, linkColor } from '../../src/view/colors';
import { FRAME_BODY_STRIDE } from '../../src/worker/protocol';

const geometry = characterGeometry(buildCharacter(DIVER, 0.001));

const meshes = (root: { traverse: (f: (o: unknown) => void) => void }) => {
  const found: Mesh[] = [];
  root.traverse((o) => {
    if (o instanceof Mesh) found.push(o);
  });
  return found;
};

/** a frame: link i at (0.1 i, 2, 0.05 i), unrotated */
const frame = () => {
  const f = new Float32Array(geometry.length * FRAME_BODY_STRIDE);
  for (let i = 0; i < geometry.length; i++) f.set([i * 0.1, 2, 0.05 * i, 0, 0, 0, 1], i * FRAME_BODY_STRIDE);
  return f;
};

describe('the ghost of the previous take', () => {
  it('is translucent, one colour, writes no depth and casts no shadow', () => {
    const ghost = new GhostDiver(geometry, PALETTE);
    const all = meshes(ghost.root);
    expect(all.length).toBeGreaterThan(13);
    for (const m of all) {
      const material = m.material as MeshStandardMaterial;
      expect(material.transparent).toBe(true);
      expect(material.opacity).toBe(GHOST_LOOK.opacity);
      expect(material.depthWrite).toBe(false);
      expect(m.castShadow).toBe(false);
      expect(m.receiveShadow).toBe(false);
    }
    for (const link of geometry) {
      const group = ghost.model.linkGroup(link.name)!;
      const shape = group.children[0] as Mesh;
      expect((shape.material as MeshStandardMaterial).color.getHex()).toBe(GHOST_LOOK.color);
    }
  });

  it('stands GHOST_OFFSET_X beside the pose it is given, and hides without one', () => {
    const scene = new Scene();
    const solid = new DiverModel(geometry, PALETTE);
    const ghost = new GhostDiver(geometry, PALETTE);
    scene.add(solid.root, ghost.root);
    expect(ghostProbe(scene).visible).toBe(false);
    const f = frame();
    solid.setPose(f);
    ghost.setPose(f);
    const probe = ghostProbe(scene);
    expect(probe.visible).toBe(true);
    const pelvis = geometry.findIndex((l) => l.name === 'pelvis');
    const at = new Vector3(...f.subarray(pelvis * FRAME_BODY_STRIDE, pelvis * FRAME_BODY_STRIDE + 3));
    expect(probe.ghostPelvis![0]).toBeCloseTo(at.x + GHOST_OFFSET_X, 6);
    expect(probe.ghostPelvis![1]).toBeCloseTo(at.y, 6);
    expect(probe.diverPelvis![0]).toBeCloseTo(at.x, 6);
    expect(probe.opacity).toBe(GHOST_LOOK.opacity);
    ghost.setPose(null);
    expect(ghostProbe(scene).visible).toBe(false);
    ghost.dispose();
    expect(ghostProbe(scene).visible).toBe(false);
  });

  it('leaves the solid diver as it was: opaque, its colours, shadows, depth', () => {
    const solid = new DiverModel(geometry, PALETTE);
    for (const link of geometry) {
      const shape = solid.linkGroup(link.name)!.children[0] as Mesh;
      const material = shape.material as MeshStandardMaterial;
      expect(material.transparent).toBe(false);
      expect(material.opacity).toBe(1);
      expect(material.depthWrite).toBe(true);
      expect(material.color.getHex()).toBe(linkColor(PALETTE, link.name));
      expect(shape.castShadow).toBe(true);
      expect(shape.renderOrder).toBe(0);
    }
  });
});
