/**
 * The aerial site in a physics world: a lane's profile (./profile.ts, re-exported here) as the
 * terrain the skier's bodies meet, and the snow's friction on skis and on the rest of the body.
 */
import { Vec3, type Body } from 'cannon-es';
import { addTerrain, type TerrainInWorld } from '../../sim/contact';
import { CoulombFriction, type CoefficientsOf } from '../../sim/friction';
import type { PhysicsWorld } from '../../sim/world';
import type { AerialSite } from './profile';
import type { SnowMaterial } from './snow';

export * from './profile';

/** A lane's terrain in a world. */
export interface SiteInWorld extends TerrainInWorld {
  readonly site: AerialSite;
}

/** Puts a lane's terrain into a physics world (add the skier's bodies to `contact`). */
export function addSite(physics: PhysicsWorld, site: AerialSite): SiteInWorld {
  return { ...addTerrain(physics, site.chain), site };
}

/**
 * Coulomb friction of a ski (or anything that slides along its own axis) on the site's snow: the
 * material of each contact's piece, along and across the body's `localForward` axis, and the
 * torsional row (friction.ts) that keeps a ski from turning freely about the snow's normal.
 */
export function skiFriction(
  physics: PhysicsWorld,
  terrain: TerrainInWorld,
  body: Body,
  localForward: Vec3 = new Vec3(0, 0, 1),
): CoulombFriction {
  const of: CoefficientsOf = (c, out) => {
    const m = terrain.contact.materialOf(c) as SnowMaterial | undefined;
    out.forward = m?.along ?? 0;
    out.side = m?.across ?? 0;
  };
  const f = new CoulombFriction(physics, body, terrain.ground, 0, 0, localForward, of, { torsion: true });
  physics.world.addConstraint(f);
  physics.addHook(f);
  return f;
}

/** Coulomb friction of any other part of the body on the site's snow (clothing: the same every way). */
export function bodyFriction(physics: PhysicsWorld, terrain: TerrainInWorld, body: Body): CoulombFriction {
  const of: CoefficientsOf = (c, out) => {
    const m = terrain.contact.materialOf(c) as SnowMaterial | undefined;
    out.forward = out.side = m?.other ?? 0;
  };
  const f = new CoulombFriction(physics, body, terrain.ground, 0, 0, new Vec3(0, 0, 1), of);
  physics.world.addConstraint(f);
  physics.addHook(f);
  return f;
}
