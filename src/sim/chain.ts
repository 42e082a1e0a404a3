/**
 * A terrain profile as a chain of pieces, each with its own surface material (Box2D v3's chain
 * shapes with a b2SurfaceMaterial per segment are the model). The profile lies in a vertical
 * plane: s is the horizontal distance along it (m, increasing in the direction the chain runs),
 * y the height (m); the terrain is solid below the chain and extends without end across the
 * plane. A piece is a straight line or a circular arc, so a curve such as a transition is exact
 * rather than a polygon whose every corner would kick a sliding body: where two pieces meet with
 * the same heading the surface and its normal are continuous, and a kink exists only where the
 * chain was built with one (`turn`).
 *
 * Every piece runs forward in s (headings strictly between -90 and +90 deg), so the surface is a
 * height function y = f(s): a point is inside the terrain exactly when it is below f, with no
 * ambiguity at corners. The depth and normal of a point inside come from the closest point of the
 * nearby pieces (the closest feature), which is continuous across joints of equal heading.
 *
 * Geometry is computed once when the chain is built (sin and cos from detmath: the same bits in
 * every engine); a query needs only + - * / and sqrt, which IEEE 754 rounds exactly everywhere.
 */
import { cos, sin } from './detmath';

/** One piece of the chain, as built (metres; headings as unit vectors, +s forward, +y up). */
export interface ChainPiece {
  readonly name: string;
  /** index into the chain's materials */
  readonly material: number;
  /** 1/m: 0 for a line; > 0 turns up (concave, a valley), < 0 turns down (convex, a crest) */
  readonly curvature: number;
  /** m along the surface */
  readonly length: number;
  /** m: where the piece starts and ends along the profile's total surface length */
  readonly from: number;
  readonly to: number;
  readonly start: readonly [number, number];
  readonly end: readonly [number, number];
  /** unit tangents at the start and the end (cos, sin of the heading) */
  readonly startTangent: readonly [number, number];
  readonly endTangent: readonly [number, number];
  /** an arc's centre (the line's start for a line) */
  readonly centre: readonly [number, number];
}

/** The closest surface point to a query point and the surface's outward normal there. */
export interface SurfaceHit {
  /** index of the piece */
  piece: number;
  /** m: the closest point on the surface */
  s: number;
  y: number;
  /** outward unit normal (out of the terrain) */
  ns: number;
  ny: number;
  /** m: signed distance of the query point along the normal (negative: inside) */
  distance: number;
}

export class TerrainChain {
  /** the pieces in order of s */
  readonly pieces: readonly ChainPiece[];
  /** m: surface length of the whole chain */
  readonly length: number;
  /**
   * The chain's convex kinks (s, y): joints where the heading turns down (a lip's edge). A body's
   * flat face can rest on such an edge between its contact points, so they are tested against
   * faces as well (contact.ts).
   */
  readonly crests: readonly (readonly [number, number])[];

  constructor(
    pieces: readonly ChainPiece[],
    /** the surface materials the pieces index, in any shape the user of the chain wants */
    readonly materials: readonly unknown[],
  ) {
    if (pieces.length === 0) throw new Error('a chain needs at least one piece');
    this.pieces = pieces;
    this.length = pieces[pieces.length - 1].to;
    const crests: [number, number][] = [];
    for (let i = 0; i + 1 < pieces.length; i++) {
      const [as, ay] = pieces[i].endTangent;
      const [bs, by] = pieces[i + 1].startTangent;
      if (as * by - ay * bs < -1e-9) crests.push([pieces[i].end[0], pieces[i].end[1]]);
    }
    this.crests = crests;
  }

  /** Index of the piece over horizontal position s (the first or last beyond the ends). */
  pieceAt(s: number): number {
    const p = this.pieces;
    let lo = 0;
    let hi = p.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (p[mid].end[0] < s) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** m: the surface's height over s (beyond the ends, the end pieces' lines or arcs continued). */
  heightAt(s: number): number {
    const piece = this.pieces[this.pieceAt(s)];
    if (piece.curvature === 0) {
      const ts = piece.startTangent[0];
      const ty = piece.startTangent[1];
      return piece.start[1] + ((s - piece.start[0]) * ty) / ts;
    }
    const r = 1 / Math.abs(piece.curvature);
    const ds = s - piece.centre[0];
    const root = Math.sqrt(Math.max(0, r * r - ds * ds));
    // a valley's centre is above the surface, a crest's below
    return piece.curvature > 0 ? piece.centre[1] - root : piece.centre[1] + root;
  }

  /** The surface's outward unit normal over s, [n_s, n_y] (beyond the ends, the end pieces'). */
  normalAt(s: number): [number, number] {
    const piece = this.pieces[this.pieceAt(s)];
    if (piece.curvature === 0) return [-piece.startTangent[1], piece.startTangent[0]];
    const r = 1 / Math.abs(piece.curvature);
    const ds = (s - piece.centre[0]) / r;
    const dy = Math.sqrt(Math.max(0, 1 - ds * ds));
    // a valley's surface faces its centre (above it), a crest's away from it (below it)
    return piece.curvature > 0 ? [-ds, dy] : [ds, dy];
  }

  /**
   * The point of the surface nearest (s, y) among the pieces within `reach` (m) of s horizontally,
   * written into `out`; false when no piece is that near.
   */
  closest(s: number, y: number, reach: number, out: SurfaceHit): boolean {
    const q = this.query;
    q[0] = s;
    q[1] = y;
    q[2] = reach;
    return this.closestToQuery(out);
  }

  /**
   * The query (s, y, a third number) of the methods below, for the contact code that asks them
   * hundreds of times a step: numbers passed as arguments to a function V8 does not inline are
   * boxed, a heap allocation each, and those in a typed array are not.
   */
  readonly query = new Float64Array(3);

  /** Whether the query's point is at or above the surface: y >= heightAt(s). */
  queryAtOrAbove(): boolean {
    const q = this.query;
    return q[1] >= this.heightAt(q[0]);
  }

  /** Whether the query's point is more than its third number above the surface: y - heightAt(s) > clearance. */
  queryClearOf(): boolean {
    const q = this.query;
    return q[1] - this.heightAt(q[0]) > q[2];
  }

  /** closest(s, y, reach, out) with s, y and reach from the query. */
  closestToQuery(out: SurfaceHit): boolean {
    const q = this.query;
    const s = q[0];
    const y = q[1];
    const reach = q[2];
    const p = this.pieces;
    let best = Infinity;
    let i = this.pieceAt(s - reach);
    for (; i < p.length && p[i].start[0] <= s + reach; i++) {
      const piece = p[i];
      let cs: number;
      let cy: number;
      let ns: number;
      let ny: number;
      if (piece.curvature === 0) {
        const ts = piece.startTangent[0];
        const ty = piece.startTangent[1];
        const u = Math.min(piece.length, Math.max(0, (s - piece.start[0]) * ts + (y - piece.start[1]) * ty));
        cs = piece.start[0] + u * ts;
        cy = piece.start[1] + u * ty;
        // the left normal of the direction of travel points out of the terrain
        ns = -ty;
        ny = ts;
      } else {
        const r = 1 / Math.abs(piece.curvature);
        const xs = piece.centre[0];
        const xy = piece.centre[1];
        let rs = s - xs;
        let ry = y - xy;
        const d = Math.sqrt(rs * rs + ry * ry);
        if (d > 1e-12) {
          rs /= d;
          ry /= d;
        } else {
          rs = piece.startTangent[1];
          ry = -piece.startTangent[0];
        }
        // within the arc's span: the radial direction lies between the start and end radii
        const as = (piece.start[0] - xs) / r;
        const ay = (piece.start[1] - xy) / r;
        const bs = (piece.end[0] - xs) / r;
        const by = (piece.end[1] - xy) / r;
        const sign = piece.curvature > 0 ? 1 : -1;
        const afterStart = sign * (as * ry - ay * rs) >= 0;
        const beforeEnd = sign * (rs * by - ry * bs) >= 0;
        if (afterStart && beforeEnd) {
          cs = xs + r * rs;
          cy = xy + r * ry;
        } else {
          // beyond the span: the nearer end
          const da = (s - piece.start[0]) ** 2 + (y - piece.start[1]) ** 2;
          const db = (s - piece.end[0]) ** 2 + (y - piece.end[1]) ** 2;
          const nearer = da <= db ? piece.start : piece.end;
          cs = nearer[0];
          cy = nearer[1];
          rs = (cs - xs) / r;
          ry = (cy - xy) / r;
        }
        // a valley's surface faces its centre, a crest's away from it
        ns = -sign * rs;
        ny = -sign * ry;
      }
      const dist2 = (s - cs) ** 2 + (y - cy) ** 2;
      if (dist2 < best) {
        best = dist2;
        out.piece = i;
        out.s = cs;
        out.y = cy;
        out.ns = ns;
        out.ny = ny;
        out.distance = (s - cs) * ns + (y - cy) * ny;
      }
    }
    return best < Infinity;
  }

  /** The point at surface distance `u` (m) from the chain's start: [s, y, tangent s, tangent y]. */
  pointAt(u: number): [number, number, number, number] {
    const p = this.pieces;
    let k = 0;
    while (k < p.length - 1 && p[k].to < u) k++;
    const piece = p[k];
    const a = u - piece.from;
    if (piece.curvature === 0) {
      const [ts, ty] = piece.startTangent;
      return [piece.start[0] + a * ts, piece.start[1] + a * ty, ts, ty];
    }
    const turn = a * piece.curvature;
    const [ts, ty] = piece.startTangent;
    const c = cos(turn);
    const sn = sin(turn);
    // the start's radius from the centre, turned by the arc's angle so far
    const ox = piece.start[0] - piece.centre[0];
    const oy = piece.start[1] - piece.centre[1];
    return [
      piece.centre[0] + ox * c - oy * sn,
      piece.centre[1] + ox * sn + oy * c,
      ts * c - ty * sn,
      ts * sn + ty * c,
    ];
  }

  /** Index of the first piece with this name. */
  indexOf(name: string): number {
    const i = this.pieces.findIndex((p) => p.name === name);
    if (i < 0) throw new Error(`no piece "${name}" in the chain`);
    return i;
  }
}

/**
 * Builds a chain as a turtle draws it: from a start point and heading, lines and arcs that carry
 * the heading on (so they meet tangentially) and, only where asked, a kink (`turn`).
 */
export class ChainBuilder {
  private readonly pieces: ChainPiece[] = [];
  private s: number;
  private y: number;
  /** rad */
  private heading: number;
  private surface = 0;
  private readonly marks = new Map<string, [number, number]>();

  constructor(start: readonly [number, number], headingRad: number) {
    this.s = start[0];
    this.y = start[1];
    this.heading = headingRad;
  }

  /** A straight piece of `length` m. */
  line(name: string, material: number, length: number): this {
    if (length < 0) throw new Error(`piece "${name}": negative length ${length}`);
    if (length === 0) return this;
    const ts = cos(this.heading);
    const ty = sin(this.heading);
    const start: [number, number] = [this.s, this.y];
    this.s += length * ts;
    this.y += length * ty;
    this.push(name, material, 0, length, start, [ts, ty], [ts, ty], start);
    return this;
  }

  /** A circular arc of `radius` m that turns the heading to `toHeadingRad` (up: a valley). */
  arcTo(name: string, material: number, radius: number, toHeadingRad: number): this {
    const turn = toHeadingRad - this.heading;
    if (turn === 0) return this;
    const sign = turn > 0 ? 1 : -1;
    const ts = cos(this.heading);
    const ty = sin(this.heading);
    // the centre is on the left of the direction of travel for a valley, on the right for a crest
    const centre: [number, number] = [this.s - sign * radius * ty, this.y + sign * radius * ts];
    const start: [number, number] = [this.s, this.y];
    const te: [number, number] = [cos(toHeadingRad), sin(toHeadingRad)];
    this.s = centre[0] + sign * radius * te[1];
    this.y = centre[1] - sign * radius * te[0];
    this.heading = toHeadingRad;
    this.push(name, material, sign / radius, radius * Math.abs(turn), start, [ts, ty], te, centre);
    return this;
  }

  /** A kink: the next piece leaves at `headingRad` from where the last one ended. */
  turn(headingRad: number): this {
    this.heading = headingRad;
    return this;
  }

  /** Remembers the current point under a name (see `at`). */
  mark(name: string): this {
    this.marks.set(name, [this.s, this.y]);
    return this;
  }

  /** A marked point. */
  at(name: string): [number, number] {
    const m = this.marks.get(name);
    if (!m) throw new Error(`no mark "${name}"`);
    return [m[0], m[1]];
  }

  /** The chain, moved so that `origin` (a point of the profile) is at (0, 0). */
  build(materials: readonly unknown[], origin: readonly [number, number] = [0, 0]): TerrainChain {
    const [ds, dy] = origin;
    const move = (p: readonly [number, number]): [number, number] => [p[0] - ds, p[1] - dy];
    return new TerrainChain(
      this.pieces.map((p) => ({
        ...p,
        start: move(p.start),
        end: move(p.end),
        centre: move(p.centre),
      })),
      materials,
    );
  }

  private push(
    name: string,
    material: number,
    curvature: number,
    length: number,
    start: [number, number],
    startTangent: [number, number],
    endTangent: [number, number],
    centre: [number, number],
  ): void {
    if (endTangent[0] <= 0 || startTangent[0] <= 0) {
      throw new Error(`piece "${name}" does not run forward (the chain must be a height function)`);
    }
    const from = this.surface;
    this.surface += length;
    this.pieces.push({
      name,
      material,
      curvature,
      length,
      from,
      to: this.surface,
      start,
      end: [this.s, this.y],
      startTangent,
      endTangent,
      centre,
    });
  }
}
