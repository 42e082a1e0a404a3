/**
 * The inset's small figure: the diver's shapes, posed, seen from the side (the judges' view, the
 * water to the right) as flat outlines: each box's corners projected onto the z-y plane and
 * wrapped in their convex hull, each sphere a circle. Far-side links first, so the near ones
 * cover them.
 */
import type { LinkGeometry } from '../sim/character/geometry';
import { FRAME_BODY_STRIDE } from '../worker/protocol';

export type Point2 = readonly [number, number];

export type FigurePart =
  | { readonly link: string; readonly kind: 'polygon'; readonly points: readonly Point2[] }
  | { readonly link: string; readonly kind: 'circle'; readonly centre: Point2; readonly radius: number };

export interface Figure {
  readonly parts: readonly FigurePart[];
  /** bounds of every part: min z, min y, max z, max y (m) */
  readonly bounds: readonly [number, number, number, number];
}

type V3 = [number, number, number];

/** v turned by the unit quaternion (x, y, z, w). */
function rotate(v: readonly number[], x: number, y: number, z: number, w: number): V3 {
  // t = 2 q.xyz x v; v' = v + w t + q.xyz x t
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [
    v[0] + w * tx + (y * tz - z * ty),
    v[1] + w * ty + (z * tx - x * tz),
    v[2] + w * tz + (x * ty - y * tx),
  ];
}

/** Convex hull (Andrew's monotone chain), anticlockwise. */
export function convexHull(points: readonly Point2[]): Point2[] {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o: Point2, a: Point2, b: Point2) =>
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list: Point2[]) => {
    const h: Point2[] = [];
    for (const q of list) {
      while (h.length >= 2 && cross(h[h.length - 2], h[h.length - 1], q) <= 0) h.pop();
      h.push(q);
    }
    h.pop();
    return h;
  };
  return [...half(p), ...half([...p].reverse())];
}

/** The figure of a pose: `states` holds one frame (bodies * FRAME_BODY_STRIDE numbers). */
export function sideFigure(geometry: readonly LinkGeometry[], states: ArrayLike<number>): Figure {
  const placed = geometry.map((link, b) => {
    const o = b * FRAME_BODY_STRIDE;
    const [px, py, pz, qx, qy, qz, qw] = Array.from({ length: 7 }, (_, k) => states[o + k]);
    const world = (v: readonly number[]): V3 => {
      const r = rotate(v, qx, qy, qz, qw);
      return [px + r[0], py + r[1], pz + r[2]];
    };
    const parts: FigurePart[] = link.shapes.map((shape) => {
      if (shape.kind === 'sphere') {
        const c = world(shape.offset);
        return { link: link.name, kind: 'circle', centre: [c[2], c[1]], radius: shape.radius };
      }
      const [hx, hy, hz] = shape.halfExtents;
      const corners: Point2[] = [];
      for (const sx of [-1, 1])
        for (const sy of [-1, 1])
          for (const sz of [-1, 1]) {
            const c = world([
              shape.offset[0] + sx * hx,
              shape.offset[1] + sy * hy,
              shape.offset[2] + sz * hz,
            ]);
            corners.push([c[2], c[1]]);
          }
      return { link: link.name, kind: 'polygon', points: convexHull(corners) };
    });
    return { depth: px, parts };
  });
  // the viewer stands on the diver's right (-x): links further to +x are further away
  const parts = placed.sort((a, b) => b.depth - a.depth).flatMap((p) => p.parts);
  const bounds: [number, number, number, number] = [Infinity, Infinity, -Infinity, -Infinity];
  const grow = (z: number, y: number, r = 0) => {
    bounds[0] = Math.min(bounds[0], z - r);
    bounds[1] = Math.min(bounds[1], y - r);
    bounds[2] = Math.max(bounds[2], z + r);
    bounds[3] = Math.max(bounds[3], y + r);
  };
  for (const part of parts)
    if (part.kind === 'circle') grow(part.centre[0], part.centre[1], part.radius);
    else for (const [z, y] of part.points) grow(z, y);
  return { parts, bounds };
}
