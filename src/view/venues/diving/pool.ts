/**
 * Draws the pool: the water surface (the plane y = 0, slightly rippled, see-through so an entry
 * shows, reflecting the tower, the diver and the sky), the tiled diving well under the platforms (25 m square, 5 m deep, with floor markings,
 * from 1.5 m behind the platform's front edge), a shallower pool joining it on the diver's left,
 * the deck round the water and grass beyond. Metres.
 */
import {
  BoxGeometry,
  DataTexture,
  Group,
  LinearFilter,
  LinearMipmapLinearFilter,
  Mesh,
  MeshStandardMaterial,
  PlaneGeometry,
  RepeatWrapping,
  RGBAFormat,
  type BufferGeometry,
  type Material,
  type Object3D,
} from 'three';
import { createWaterReflection } from '../../waterReflection';
import type { Palette } from '../../colors';
import {
  DECK_BACK,
  DECK_MARGIN,
  DECK_Y,
  GROUND_REACH,
  POOL_BACK,
  POOL_FRONT,
  POOL_RIGHT_END,
  SHALLOW_DEPTH,
  WELL_DEPTH,
  WELL_HALF_WIDTH,
} from './dimensions';

/** texels of the ripple normal map, and metres of water one copy of it covers */
const RIPPLE_SIZE = 128;
const RIPPLE_METRES = 3;
/** m */
const MARKING_WIDTH = 0.25;
const GROUND_Y = DECK_Y - 0.05;

export interface Pool {
  readonly object: Group;
  readonly water: Mesh;
  /** the water's reflection pass (./waterReflection.ts): in the scene, not in an export */
  readonly reflection: Object3D;
  setPalette(palette: Palette): void;
  dispose(): void;
}

/** A tileable normal map of small ripples (a sum of waves with whole numbers of periods). */
export function rippleNormalMap(size = RIPPLE_SIZE): DataTexture {
  const data = new Uint8Array(size * size * 4);
  const waves = [
    [3, 1, 0.9, 0.0],
    [-2, 4, 0.7, 1.3],
    [5, -3, 0.45, 2.1],
    [1, 7, 0.3, 0.4],
    [-7, -5, 0.22, 2.8],
    [9, 2, 0.15, 1.7],
  ];
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const u = (2 * Math.PI * i) / size;
      const v = (2 * Math.PI * j) / size;
      let dx = 0;
      let dy = 0;
      for (const [a, b, amp, phase] of waves) {
        const c = Math.cos(a * u + b * v + phase) * amp * 0.06;
        dx += a * c;
        dy += b * c;
      }
      const len = Math.hypot(dx, dy, 1);
      const o = (j * size + i) * 4;
      data[o] = Math.round((-dx / len) * 127.5 + 127.5);
      data[o + 1] = Math.round((-dy / len) * 127.5 + 127.5);
      data[o + 2] = Math.round((1 / len) * 127.5 + 127.5);
      data[o + 3] = 255;
    }
  const texture = new DataTexture(data, size, size, RGBAFormat);
  texture.wrapS = RepeatWrapping;
  texture.wrapT = RepeatWrapping;
  texture.magFilter = LinearFilter;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}

export function createPool(): Pool {
  const object = new Group();
  object.name = 'pool';
  const geometries: BufferGeometry[] = [];
  const tile = new MeshStandardMaterial({ roughness: 0.35, metalness: 0 });
  const deck = new MeshStandardMaterial({ roughness: 0.95, metalness: 0 });
  const grass = new MeshStandardMaterial({ roughness: 1, metalness: 0 });
  const floor = new MeshStandardMaterial({ roughness: 0.5, metalness: 0 });
  const marking = new MeshStandardMaterial({ roughness: 0.5, metalness: 0 });
  const ripples = rippleNormalMap();
  const x0 = -WELL_HALF_WIDTH;
  const x1 = POOL_RIGHT_END;
  const z0 = POOL_BACK;
  const z1 = POOL_FRONT;
  ripples.repeat.set((x1 - x0) / RIPPLE_METRES, (z1 - z0) / RIPPLE_METRES);
  const waterMaterial = new MeshStandardMaterial({
    roughness: 0.05,
    metalness: 0,
    transparent: true,
    normalMap: ripples,
  });
  waterMaterial.normalScale.set(0.3, 0.3);
  const materials: Material[] = [tile, deck, grass, floor, marking, waterMaterial];

  const box = (
    xa: number,
    xb: number,
    ya: number,
    yb: number,
    za: number,
    zb: number,
    m: Material | Material[],
  ): Mesh => {
    const geometry = new BoxGeometry(xb - xa, yb - ya, zb - za);
    geometries.push(geometry);
    const mesh = new Mesh(geometry, m);
    mesh.position.set((xa + xb) / 2, (ya + yb) / 2, (za + zb) / 2);
    mesh.receiveShadow = true;
    object.add(mesh);
    return mesh;
  };
  /** four blocks round the hole [hx0, hx1] x [hz0, hz1] out to [ox0, ox1] x [oz0, oz1] */
  const surround = (
    hole: readonly [number, number, number, number],
    outer: readonly [number, number, number, number],
    ya: number,
    yb: number,
    m: Material | Material[],
  ): void => {
    const [hx0, hx1, hz0, hz1] = hole;
    const [ox0, ox1, oz0, oz1] = outer;
    box(ox0, ox1, ya, yb, oz0, hz0, m);
    box(ox0, ox1, ya, yb, hz1, oz1, m);
    box(ox0, hx0, ya, yb, hz0, hz1, m);
    box(hx1, ox1, ya, yb, hz0, hz1, m);
  };

  // the deck round the water: its inner faces are the pool walls (BoxGeometry's faces: +x, -x,
  // +y the top, -y, +z, -z)
  const bottom = -WELL_DEPTH - 0.2;
  const deckFaces = [tile, tile, deck, tile, tile, tile];
  const waterRect = [x0, x1, z0, z1] as const;
  const deckRect = [x0 - DECK_MARGIN, x1 + DECK_MARGIN, DECK_BACK, z1 + DECK_MARGIN] as const;
  surround(waterRect, deckRect, bottom, DECK_Y, deckFaces);
  const R = GROUND_REACH;
  surround(deckRect, [-R, R, -R, R], GROUND_Y - 0.5, GROUND_Y, grass);
  // the well's floor, the shallow pool's raised floor (its side is the wall between them)
  box(x0, x1, bottom, -WELL_DEPTH, z0, z1, floor);
  box(WELL_HALF_WIDTH, x1, -WELL_DEPTH, -SHALLOW_DEPTH, z0, z1, [tile, tile, floor, floor, tile, tile]);
  // markings on the well's floor: a line under each platform's centre and two cross lines
  const m = MARKING_WIDTH / 2;
  const y = -WELL_DEPTH;
  for (const x of [0, -WELL_HALF_WIDTH / 2, WELL_HALF_WIDTH / 2])
    box(x - m, x + m, y, y + 0.01, z0 + 1, z1 - 1, marking);
  for (const z of [z0 + 8, z1 - 4]) box(x0 + 1, WELL_HALF_WIDTH - 1, y, y + 0.01, z - m, z + m, marking);
  // lane lines in the shallow pool
  for (let x = WELL_HALF_WIDTH + 2.5; x < x1 - 1; x += 2.5)
    box(x - m, x + m, -SHALLOW_DEPTH, -SHALLOW_DEPTH + 0.01, z0 + 2, z1 - 2, marking);

  const waterGeometry = new PlaneGeometry(x1 - x0, z1 - z0);
  geometries.push(waterGeometry);
  const water = new Mesh(waterGeometry, waterMaterial);
  water.name = 'water';
  water.rotation.x = -Math.PI / 2;
  water.position.set((x0 + x1) / 2, 0, (z0 + z1) / 2);
  water.receiveShadow = true;
  object.add(water);
  const reflection = createWaterReflection(water, waterMaterial);

  return {
    object,
    water,
    reflection: reflection.probe,
    setPalette(p: Palette) {
      tile.color.setHex(p.poolTile);
      deck.color.setHex(p.deck);
      grass.color.setHex(p.grass);
      floor.color.setHex(p.poolFloor);
      marking.color.setHex(p.poolMarking);
      waterMaterial.color.setHex(p.water);
      waterMaterial.opacity = p.waterOpacity;
    },
    dispose() {
      for (const g of geometries) g.dispose();
      for (const mat of materials) mat.dispose();
      ripples.dispose();
      reflection.dispose();
      object.removeFromParent();
    },
  };
}
