/**
 * The diving environment: the platform (5 m or 10 m; 6 m long, 2 m wide, front edge over the water
 * at z = 0, the water towards +z; World Aquatics minimums, ../shared/domain/reference.md) and the
 * pool, whose surface is the plane y = 0.
 *
 * Water model (simple and documented, not fluid dynamics): each body is treated by how much of its
 * bounding box is under the surface, a fraction s in [0, 1] from the depth of its centre relative
 * to its vertical half-extent. Under water it gets
 *   buoyancy  F = rho g (m / rho_body) s, up, at its centre of mass;
 *   drag      F = -1/2 rho Cd A s |v| v, A the mean face area of its box, Cd = 1;
 *   spin drag T = -1/2 rho Cd A r^3 s |w| w, r its largest half extent;
 * each capped so one step removes at most half the body's speed (explicit forces must not flip
 * the velocity at 1 ms). A diver entering at 10 m/s slows to a drift within about a metre.
 */
import { Body, Box, Vec3 } from 'cannon-es';
import type { Character, Link } from '../../sim/character/build';
import { GROUP_CHARACTER, GROUP_ENVIRONMENT } from '../../sim/character/build';
import type { PhysicsWorld, StepHook } from '../../sim/world';
import { GRAVITY } from '../../sim/world';
import type { RecordedMoments } from '../../sim/recording';

export const PLATFORM_HEIGHTS = [5, 10] as const;
export type PlatformHeight = (typeof PLATFORM_HEIGHTS)[number];

/** m */
export const PLATFORM_LENGTH = 6;
export const PLATFORM_WIDTH = 2;
export const PLATFORM_THICKNESS = 0.4;
/** kg/m^3 */
export const WATER_DENSITY = 1000;
export const BODY_DENSITY = 1000;
export const DRAG_COEFFICIENT = 1;
/** bodies whose submersion ends the entry (the thesis's "upper body fully under water") */
export const UPPER_BODY = ['pelvis', 'chest', 'head'] as const;

export function makePlatform(height: PlatformHeight): Body {
  const body = new Body({ mass: 0, type: Body.STATIC });
  body.addShape(new Box(new Vec3(PLATFORM_WIDTH / 2, PLATFORM_THICKNESS / 2, PLATFORM_LENGTH / 2)));
  body.position.set(0, height - PLATFORM_THICKNESS / 2, -PLATFORM_LENGTH / 2);
  body.collisionFilterGroup = GROUP_ENVIRONMENT;
  body.collisionFilterMask = GROUP_CHARACTER;
  return body;
}

/** The platform's surfaces, as the takeoff analysis tells them apart. */
export const PLATFORM_SURFACES = ['top', 'edge', 'front face'] as const;
/**
 * m: a contact point this close to the front edge's corner line, in height and in depth, is on the
 * edge (a box's corner resting on it); a sole sphere on the top has its point under its centre, so
 * it counts as on the top until its centre is over the corner and its normal tilts
 */
const EDGE_BAND = 0.003;
/** a contact normal within about 18 deg of vertical is on the top (cos 18 deg) */
const FACE_NORMAL = 0.95;

/**
 * Which platform surface a contact is on, from the contact point on the diver (m) and the normal
 * pushing the diver: the top (pushing up, back from the edge), the front face (pushing towards the
 * water, below the top) or the edge (the corner between them: a slanted normal, or a point at the
 * corner line).
 */
export function platformSurfaceOf(height: number) {
  return (_px: number, py: number, pz: number, _nx: number, ny: number, nz: number): number => {
    const atCorner = Math.abs(pz) < EDGE_BAND && Math.abs(py - height) < EDGE_BAND;
    if (ny > FACE_NORMAL && !atCorner) return 0;
    if (nz > FACE_NORMAL && !atCorner) return 2;
    return 1;
  };
}

/** Vertical half-extent (m) of a body's bounding box as it is turned now. */
function verticalExtent(link: Link): number {
  const q = link.body.quaternion;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const w = q.w;
  // indexed, not destructured: array destructuring runs the iterator protocol every step
  const h = link.halfExtents;
  return (
    Math.abs(2 * (x * y + w * z)) * h[0] +
    Math.abs(1 - 2 * (x * x + z * z)) * h[1] +
    Math.abs(2 * (y * z - w * x)) * h[2]
  );
}

interface WaterBody {
  link: Link;
  /** 1/2 rho Cd A, kg/m */
  drag: number;
  /** m */
  reach: number;
}

/** Water forces, and the moments of contact the analysis needs. */
export class Pool implements StepHook {
  readonly moments: RecordedMoments = {
    lastSupportContact: null,
    touchdown: null,
    upperBodyUnderWater: null,
  };
  /** s: first time every body was entirely under water */
  submergedAt: number | null = null;
  private readonly bodies: WaterBody[];
  private readonly upper: Link[];

  constructor(
    private readonly physics: PhysicsWorld,
    character: Character,
  ) {
    this.bodies = character.links.map((link) => {
      const [a, b, c] = link.halfExtents;
      const meanFace = (4 * (a * b + b * c + a * c)) / 3;
      return { link, drag: 0.5 * WATER_DENSITY * DRAG_COEFFICIENT * meanFace, reach: Math.max(a, b, c) };
    });
    this.upper = UPPER_BODY.map((n) => character.linkByName.get(n)!);
  }

  beforeStep(): void {
    const h = this.physics.h;
    const bodies = this.bodies;
    for (let i = 0; i < bodies.length; i++) {
      const { link, drag, reach } = bodies[i];
      const body = link.body;
      const ext = verticalExtent(link);
      const s = Math.min(1, Math.max(0, (ext - body.position.y) / (2 * ext)));
      if (s === 0) continue;
      body.force.y += WATER_DENSITY * GRAVITY * (link.mass / BODY_DENSITY) * s;
      const v = body.velocity;
      const speed = v.length();
      const k = Math.min(drag * s * speed, (0.5 * link.mass) / h);
      body.force.addScaledVector(-k, v, body.force);
      const w = body.angularVelocity;
      const spin = w.length();
      const minI = Math.min(link.inertia[0], link.inertia[1], link.inertia[2]);
      const kr = Math.min(drag * reach ** 3 * s * spin, (0.5 * minI) / h);
      body.torque.addScaledVector(-kr, w, body.torque);
    }
  }

  afterStep(time: number): void {
    if (this.physics.world.contacts.length > 0) this.moments.lastSupportContact = time;
    let anyWet = false;
    let allUnder = true;
    const bodies = this.bodies;
    for (let i = 0; i < bodies.length; i++) {
      const link = bodies[i].link;
      const ext = verticalExtent(link);
      const y = link.body.position.y;
      if (y - ext < 0) anyWet = true;
      if (y + ext >= 0) allUnder = false;
    }
    const m = this.moments;
    if (anyWet && m.touchdown === null) m.touchdown = time;
    if (m.upperBodyUnderWater === null && m.touchdown !== null) {
      let under = true;
      for (let i = 0; i < this.upper.length && under; i++) {
        const l = this.upper[i];
        under = l.body.position.y + verticalExtent(l) < 0;
      }
      if (under) m.upperBodyUnderWater = time;
    }
    if (allUnder && this.submergedAt === null) this.submergedAt = time;
  }

  snapshot(): { moments: RecordedMoments; submergedAt: number | null } {
    return { moments: { ...this.moments }, submergedAt: this.submergedAt };
  }

  restore(s: { moments: RecordedMoments; submergedAt: number | null }): void {
    Object.assign(this.moments, s.moments);
    this.submergedAt = s.submergedAt;
  }
}
