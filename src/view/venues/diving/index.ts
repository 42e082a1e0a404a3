/**
 * The diving venue on the view's seam (./venue.ts): the tower with the active platform where the
 * physics has it, the pool, the splash at the water entry, and the fixed cameras framed on the
 * dive (./framing.ts).
 */
import type { DivingEnvironment } from '../../../sports/diving';
import { followFraming, frontFraming, orbitStart, sideFraming, standingCentre } from './framing';
import type { Palette } from '../../colors';
import { createPool } from './pool';
import { Splash } from './splash';
import { createTower } from './tower';
import { GHOST_LOOK, GHOST_OFFSET_X } from '../../ghost';
import type { SportVenue } from '../venue';
import type { Object3D } from 'three';
import { reflectedInWater } from '../../waterReflection';

/** the tower is seen in the water */
const reflected = <T extends { object: Object3D }>(tower: T): T => {
  reflectedInWater(tower.object);
  return tower;
};

export const DIVING_VENUE: SportVenue<DivingEnvironment> = {
  id: 'diving',
  createScenery(environment, swapped) {
    const pool = createPool();
    let platform = environment.platform;
    let tower = reflected(createTower(platform));
    let palette: Palette | null = null;
    return {
      pieces: () => [tower.object, pool.object],
      effects: () => [pool.reflection],
      setEnvironment(next) {
        if (next.platform === platform) return;
        platform = next.platform;
        const old = tower;
        // the tower is rebuilt round the other active platform; the pool stays
        tower = reflected(createTower(platform));
        if (palette) tower.setPalette(palette);
        swapped([old.object], [tower.object]);
        old.dispose();
      },
      setPalette(p) {
        palette = p;
        pool.setPalette(p);
        tower.setPalette(p);
      },
      dispose() {
        tower.dispose();
        pool.dispose();
      },
    };
  },
  createImpact: () => new Splash(),
  // the water's surface, y = 0, as the pool decides a contact: the diver is clear of it on the platform
  impactSurface: () => ({ level: true, heightAt: () => 0, clearance: 0 }),
  framing: {
    // a dive fits one frame: the side and front cameras stand still
    tracking: false,
    side: ({ platform }, aspect, fov) => sideFraming(platform, aspect, fov),
    front: ({ platform }, aspect, fov) => frontFraming(platform, aspect, fov),
    follow: (_environment, athlete) => followFraming(athlete),
    orbitStart: ({ platform }, aspect, fov) => orbitStart(platform, aspect, fov),
    standingCentre: ({ platform }) => standingCentre(platform),
    lightHeight: ({ platform }) => platform,
  },
  // beside the diver along the platform's edge, short of the other platform's (x = -1.8); pale on
  // the sky and the grey tower
  ghost: { offsetX: GHOST_OFFSET_X, look: GHOST_LOOK },
  // a one-piece swimsuit over the trunk; arms, legs and head bare
  athlete: { suit: ['pelvis', 'chest'] },
};
