/**
 * Draws the diver: one three.js group per link, placed at the link's centre of mass with its
 * orientation from a frame, holding one mesh per collision shape (boxes with slightly rounded
 * edges, spheres) in the link's own frame. A foot, which collides through small sole spheres only,
 * is drawn as one box round them. The head carries goggles and a nose towards its +z, so the
 * face's direction shows. Each link has its own colour (palette), with an optional silhouette.
 * A ghost (the previous take, src/view/ghost.ts) is the same model in one light colour, translucent,
 * without silhouette or shadows. Metres; no physics here: the model only shows the states it is given.
 */
import {
  BackSide,
  BoxGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
  type BufferGeometry,
} from 'three';
import { RoundedBoxGeometry } from 'three/examples/jsm/geometries/RoundedBoxGeometry.js';
import type { LinkGeometry, ShapeGeometry } from '../sim/character/geometry';
import { FRAME_BODY_STRIDE } from '../worker/protocol';
import { linkColor, type Palette } from './colors';

/** m: thickness of the silhouette round each shape */
export const OUTLINE_WIDTH = 0.012;
/** m: largest rounding of a box's edges */
const MAX_EDGE_RADIUS = 0.03;
/** the neck drawn under the head: radius and length in head radii (it reaches from the sphere's
 * middle to about the neck joint, 2 radii below it on the diver's table) */
const NECK_RADIUS = 0.42;
const NECK_LENGTH = 1.3;

/** A drawn solid in a link's frame: a box (centre, half extents) or a sphere. */
export type DrawnShape =
  | { kind: 'box'; centre: [number, number, number]; halfExtents: [number, number, number] }
  | { kind: 'sphere'; centre: [number, number, number]; radius: number };

/**
 * What to draw for a link: its boxes and spheres as they are, except a link made only of several
 * spheres (a foot's sole contacts), drawn as one box spanning them in x and z, its bottom at the
 * spheres' lowest point (flush with the sole, so the foot never sinks into the platform) and
 * 2 * halfExtents[1] tall.
 */
export function drawnShapes(link: LinkGeometry): DrawnShape[] {
  const spheres = link.shapes.filter(
    (s): s is Extract<ShapeGeometry, { kind: 'sphere' }> => s.kind === 'sphere',
  );
  if (spheres.length >= 2 && spheres.length === link.shapes.length) {
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const s of spheres)
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k], s.offset[k] - s.radius);
        hi[k] = Math.max(hi[k], s.offset[k] + s.radius);
      }
    const hy = link.halfExtents[1];
    return [
      {
        kind: 'box',
        centre: [(lo[0] + hi[0]) / 2, lo[1] + hy, (lo[2] + hi[2]) / 2],
        halfExtents: [(hi[0] - lo[0]) / 2, hy, (hi[2] - lo[2]) / 2],
      },
    ];
  }
  return link.shapes.map((s): DrawnShape =>
    s.kind === 'box'
      ? { kind: 'box', centre: [...s.offset], halfExtents: [...s.halfExtents] }
      : { kind: 'sphere', centre: [...s.offset], radius: s.radius },
  );
}

/** m^3 of a link's drawn shapes: with one density, a stand-in for its mass. */
export function drawnVolume(shapes: readonly DrawnShape[]): number {
  return shapes.reduce(
    (v, s) =>
      v +
      (s.kind === 'box'
        ? 8 * s.halfExtents[0] * s.halfExtents[1] * s.halfExtents[2]
        : (4 / 3) * Math.PI * s.radius ** 3),
    0,
  );
}

/** A translucent diver of one colour with a faint silhouette: casts and takes no shadow, writes no depth. */
export interface GhostLook {
  /** sRGB hex */
  readonly color: number;
  /** in (0, 1) */
  readonly opacity: number;
}

interface DrawnLink {
  readonly name: string;
  readonly group: Group;
  readonly material: MeshStandardMaterial;
  /** weight in the centre of mass */
  readonly weight: number;
}

export class DiverModel {
  /** add this to the scene */
  readonly root = new Group();
  private readonly links: DrawnLink[] = [];
  private readonly geometries = new Map<string, BufferGeometry>();
  private readonly outlineMaterial = new MeshBasicMaterial({ side: BackSide });
  private readonly faceMaterial = new MeshStandardMaterial({ roughness: 0.25, metalness: 0.1 });
  private readonly outlines: Mesh[] = [];
  private readonly totalWeight: number;
  private posed = false;

  /**
   * geometry: the links in the order of the bodies in a frame (the worker's 'ready' message).
   * masses (kg, same order) weight the centre of mass; without them the drawn volumes do.
   */
  constructor(
    readonly geometry: readonly LinkGeometry[],
    palette: Palette,
    masses?: readonly number[],
    /** drawn as a ghost (default: the solid, coloured diver) */
    private readonly ghost?: GhostLook,
  ) {
    if (masses && masses.length !== geometry.length)
      throw new RangeError(`${masses.length} masses for ${geometry.length} links`);
    this.root.name = 'diver';
    for (const [i, link] of geometry.entries()) {
      const group = new Group();
      group.name = link.name;
      const material = new MeshStandardMaterial({ roughness: 0.55, metalness: 0 });
      const shapes = drawnShapes(link);
      for (const shape of shapes) this.addShape(group, shape, material);
      if (link.name === 'head') this.addFace(group, shapes, material);
      group.visible = false;
      this.root.add(group);
      this.links.push({ name: link.name, group, material, weight: masses ? masses[i] : drawnVolume(shapes) });
    }
    this.totalWeight = this.links.reduce((s, l) => s + l.weight, 0);
    if (ghost) this.makeGhost(ghost);
    this.setPalette(palette);
  }

  /**
   * Translucent: transparent materials that write no depth (the ghost never hides the diver or the
   * venue behind it), no shadows. The silhouette shells are drawn first (render order 1, the fill
   * 2), as translucent as the fill: over them the fill covers all but a dark rim, which keeps a
   * light ghost readable against a light sky or a grey tower. Both come after the water (0), which
   * writes depth: a ghost below the surface is hidden, as the water hides the diver's colours.
   */
  private makeGhost(look: GhostLook): void {
    for (const m of [...this.links.map((l) => l.material), this.faceMaterial, this.outlineMaterial]) {
      m.transparent = true;
      m.opacity = look.opacity;
      m.depthWrite = false;
    }
    this.root.traverse((o) => {
      o.castShadow = false;
      o.receiveShadow = false;
      o.renderOrder = 2;
    });
    for (const outline of this.outlines) outline.renderOrder = 1;
  }

  /** Numbers in one frame. */
  get frameSize(): number {
    return this.links.length * FRAME_BODY_STRIDE;
  }

  /** The group drawing a link, by name (its children are the shape meshes). */
  linkGroup(name: string): Group | undefined {
    return this.links.find((l) => l.name === name)?.group;
  }

  /** Places every link from the frame starting at states[offset]. */
  setPose(states: ArrayLike<number>, offset = 0): void {
    if (offset < 0 || states.length < offset + this.frameSize)
      throw new RangeError(
        `a frame of ${this.frameSize} numbers at ${offset} needs ${offset + this.frameSize}`,
      );
    for (const [i, { group }] of this.links.entries()) {
      const o = offset + i * FRAME_BODY_STRIDE;
      group.position.set(states[o], states[o + 1], states[o + 2]);
      group.quaternion.set(states[o + 3], states[o + 4], states[o + 5], states[o + 6]);
      group.visible = true;
    }
    this.posed = true;
  }

  /** Whether a pose has been set (before that the diver is hidden). */
  get hasPose(): boolean {
    return this.posed;
  }

  /** The centre of mass of the current pose (m, world frame). */
  centreOfMass(out: Vector3): Vector3 {
    out.set(0, 0, 0);
    for (const { group, weight } of this.links) out.addScaledVector(group.position, weight);
    return out.multiplyScalar(this.totalWeight > 0 ? 1 / this.totalWeight : 0);
  }

  setPalette(palette: Palette): void {
    for (const link of this.links)
      link.material.color.setHex(this.ghost ? this.ghost.color : linkColor(palette, link.name));
    this.faceMaterial.color.setHex(palette.face);
    this.outlineMaterial.color.setHex(palette.outline);
    // a ghost's silhouette is as translucent as the rest of it
    this.outlineMaterial.opacity = this.ghost ? this.ghost.opacity : palette.outlineOpacity;
    this.outlineMaterial.transparent = this.outlineMaterial.opacity < 1;
    for (const outline of this.outlines) outline.visible = palette.outlineOpacity > 0;
  }

  dispose(): void {
    for (const g of this.geometries.values()) g.dispose();
    for (const l of this.links) l.material.dispose();
    this.outlineMaterial.dispose();
    this.faceMaterial.dispose();
    this.root.removeFromParent();
  }

  private addShape(group: Group, shape: DrawnShape, material: MeshStandardMaterial): void {
    const w = OUTLINE_WIDTH;
    let mesh: Mesh;
    let outline: Mesh;
    if (shape.kind === 'box') {
      const [hx, hy, hz] = shape.halfExtents;
      const geometry = this.roundedBox(hx, hy, hz);
      mesh = new Mesh(geometry, material);
      outline = new Mesh(geometry, this.outlineMaterial);
      outline.scale.set((hx + w) / hx, (hy + w) / hy, (hz + w) / hz);
    } else {
      const geometry = this.sphere(shape.radius);
      mesh = new Mesh(geometry, material);
      outline = new Mesh(geometry, this.outlineMaterial);
      outline.scale.setScalar((shape.radius + w) / shape.radius);
    }
    mesh.position.set(...shape.centre);
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    mesh.add(outline);
    this.outlines.push(outline);
    group.add(mesh);
  }

  /**
   * Goggles and a nose on the head's sphere, towards the link's +z (the way the face looks), and
   * a neck below it (the head link carries the neck's mass but collides with the sphere only).
   */
  private addFace(group: Group, shapes: readonly DrawnShape[], material: MeshStandardMaterial): void {
    const head = shapes.find((s) => s.kind === 'sphere');
    if (!head || head.kind !== 'sphere') return;
    const r = head.radius;
    const [cx, cy, cz] = head.centre;
    const neck = new Mesh(this.cylinder(r * NECK_RADIUS, r * NECK_LENGTH), material);
    neck.position.set(cx, cy - r * (NECK_LENGTH / 2 + 0.5), cz - r * 0.1);
    neck.castShadow = true;
    neck.receiveShadow = true;
    group.add(neck);
    const goggles = new Mesh(this.box(r * 0.68, r * 0.16, r * 0.3), this.faceMaterial);
    goggles.position.set(cx, cy + r * 0.18, cz + r * 0.8);
    const nose = new Mesh(this.box(r * 0.13, r * 0.22, r * 0.2), this.faceMaterial);
    nose.position.set(cx, cy - r * 0.12, cz + r * 0.98);
    for (const m of [goggles, nose]) {
      m.castShadow = true;
      group.add(m);
    }
  }

  private roundedBox(hx: number, hy: number, hz: number): BufferGeometry {
    const radius = Math.min(MAX_EDGE_RADIUS, 0.4 * Math.min(hx, hy, hz));
    return this.cached(
      `rbox ${hx} ${hy} ${hz}`,
      () => new RoundedBoxGeometry(2 * hx, 2 * hy, 2 * hz, 2, radius),
    );
  }

  private box(hx: number, hy: number, hz: number): BufferGeometry {
    return this.cached(`box ${hx} ${hy} ${hz}`, () => new BoxGeometry(2 * hx, 2 * hy, 2 * hz));
  }

  private cylinder(r: number, length: number): BufferGeometry {
    return this.cached(`cylinder ${r} ${length}`, () => new CylinderGeometry(r, r, length, 20));
  }

  private sphere(r: number): BufferGeometry {
    return this.cached(`sphere ${r}`, () => new SphereGeometry(r, 28, 18));
  }

  private cached(key: string, make: () => BufferGeometry): BufferGeometry {
    let g = this.geometries.get(key);
    if (!g) {
      g = make();
      this.geometries.set(key, g);
    }
    return g;
  }
}
