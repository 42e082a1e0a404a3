/**
 * Draws the diving tower: two concrete piers, each carrying a platform (5 m and 10 m). The platform the
 * dive uses is exactly where the physics has it (top at its height, front edge at z = 0, 6 m long
 * towards -z, 2 m wide centred on x = 0); the other stands beside it on the diver's right (-x),
 * so it never overlaps the dive. Each platform has a non-slip top, a light front edge, a column
 * under it and railings along its back half. Metres.
 */
import { BoxGeometry, Group, Mesh, MeshStandardMaterial, type Material } from 'three';
import type { PlatformHeight } from '../../../sports/diving/environment';
import type { Palette } from '../../colors';
import {
  CORE_BACK,
  CORE_FRONT,
  DECK_Y,
  OTHER_PLATFORM_X,
  PLATFORM_LENGTH,
  PLATFORM_THICKNESS,
  PLATFORM_WIDTH,
  otherPlatform,
} from './dimensions';

/** m */
const COLUMN_SIZE = 0.6;
const COLUMN_Z = -2.6;
const RAIL_HEIGHT = 1.0;
const RAIL_THICKNESS = 0.05;
const RAIL_FROM_Z = CORE_FRONT + 0.1;
const RAIL_TO_Z = -2.6;
/** the core's reach sideways beyond the platforms */
const CORE_MARGIN = 0.4;

export interface Tower {
  readonly object: Group;
  /** the platform mesh the dive uses (its box is exactly the physics' platform) */
  readonly activePlatform: Mesh;
  setPalette(palette: Palette): void;
  dispose(): void;
}

export function createTower(active: PlatformHeight): Tower {
  const object = new Group();
  object.name = 'tower';
  const concrete = new MeshStandardMaterial({ roughness: 0.92, metalness: 0 });
  const top = new MeshStandardMaterial({ roughness: 0.85, metalness: 0 });
  const edge = new MeshStandardMaterial({ roughness: 0.7, metalness: 0 });
  const rail = new MeshStandardMaterial({ roughness: 0.35, metalness: 0.6 });
  const materials: Material[] = [concrete, top, edge, rail];
  const geometries: BoxGeometry[] = [];

  const box = (
    sx: number,
    sy: number,
    sz: number,
    x: number,
    y: number,
    z: number,
    material: Material | Material[],
  ): Mesh => {
    const geometry = new BoxGeometry(sx, sy, sz);
    geometries.push(geometry);
    const mesh = new Mesh(geometry, material);
    mesh.position.set(x, y, z);
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    object.add(mesh);
    return mesh;
  };

  // faces in BoxGeometry's order: +x, -x, +y (the top), -y, +z (the front edge), -z
  const slabFaces = [concrete, concrete, top, concrete, edge, concrete];
  const platform = (height: number, x: number): Mesh => {
    const slab = box(
      PLATFORM_WIDTH,
      PLATFORM_THICKNESS,
      PLATFORM_LENGTH,
      x,
      height - PLATFORM_THICKNESS / 2,
      -PLATFORM_LENGTH / 2,
      slabFaces,
    );
    const columnHeight = height - PLATFORM_THICKNESS - DECK_Y;
    box(COLUMN_SIZE, columnHeight, COLUMN_SIZE, x, DECK_Y + columnHeight / 2, COLUMN_Z, concrete);
    for (const side of [-1, 1]) {
      const rx = x + side * (PLATFORM_WIDTH / 2 - RAIL_THICKNESS);
      const length = RAIL_TO_Z - RAIL_FROM_Z;
      for (const ry of [RAIL_HEIGHT, RAIL_HEIGHT / 2])
        box(RAIL_THICKNESS, RAIL_THICKNESS, length, rx, height + ry, (RAIL_FROM_Z + RAIL_TO_Z) / 2, rail);
      for (let k = 0; k <= 2; k++)
        box(
          RAIL_THICKNESS,
          RAIL_HEIGHT,
          RAIL_THICKNESS,
          rx,
          height + RAIL_HEIGHT / 2,
          RAIL_FROM_Z + (k * length) / 2,
          rail,
        );
    }
    return slab;
  };

  const other = otherPlatform(active);
  const activePlatform = platform(active, 0);
  activePlatform.name = `platform ${active} m (active)`;
  platform(other, OTHER_PLATFORM_X).name = `platform ${other} m`;

  // the core behind the platforms: a pier for each, from the deck to its platform's top, meeting
  // halfway between them (a stepped silhouette that shows the two heights)
  const split = OTHER_PLATFORM_X / 2;
  const outer = PLATFORM_WIDTH / 2 + CORE_MARGIN;
  const pier = (x0: number, x1: number, top: number): void => {
    box(
      x1 - x0,
      top - DECK_Y,
      CORE_FRONT - CORE_BACK,
      (x0 + x1) / 2,
      (DECK_Y + top) / 2,
      (CORE_FRONT + CORE_BACK) / 2,
      concrete,
    ).name = `tower pier ${top} m`;
  };
  const [ax0, ax1] = OTHER_PLATFORM_X < 0 ? [split, outer] : [-outer, split];
  const [ox0, ox1] =
    OTHER_PLATFORM_X < 0 ? [OTHER_PLATFORM_X - outer, split] : [split, OTHER_PLATFORM_X + outer];
  pier(ax0, ax1, active);
  pier(ox0, ox1, other);

  return {
    object,
    activePlatform,
    setPalette(p: Palette) {
      concrete.color.setHex(p.concrete);
      top.color.setHex(p.platformTop);
      edge.color.setHex(p.platformEdge);
      rail.color.setHex(p.railing);
    },
    dispose() {
      for (const g of geometries) g.dispose();
      for (const m of materials) m.dispose();
      object.removeFromParent();
    },
  };
}
