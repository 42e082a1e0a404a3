/**
 * The drawn venue agrees with the physics: the view's platform constants are the environment's,
 * the active platform's mesh is exactly the physics' platform box at either height, the other
 * platform stays clear of the dive, and the water covers where divers enter.
 */
import { describe, expect, it } from 'vitest';
import { Box3, Mesh, Vector3 } from 'three';
import * as physics from '../../src/sports/diving/environment';
import * as venue from '../../src/view/venues/diving/dimensions';
import { createTower } from '../../src/view/venues/diving/tower';
import { createPool } from '../../src/view/venues/diving/pool';

describe('the venue', () => {
  it("repeats the physics' platform sizes and heights", () => {
    expect(venue.PLATFORM_LENGTH).toBe(physics.PLATFORM_LENGTH);
    expect(venue.PLATFORM_WIDTH).toBe(physics.PLATFORM_WIDTH);
    expect(venue.PLATFORM_THICKNESS).toBe(physics.PLATFORM_THICKNESS);
    expect([...venue.PLATFORM_HEIGHTS]).toEqual([...physics.PLATFORM_HEIGHTS]);
    expect(venue.otherPlatform(5)).toBe(10);
    expect(venue.otherPlatform(10)).toBe(5);
  });

  for (const height of physics.PLATFORM_HEIGHTS)
    it(`draws the active ${height} m platform exactly where the physics has it`, () => {
      const tower = createTower(height);
      tower.object.updateMatrixWorld(true);
      const drawn = new Box3().setFromObject(tower.activePlatform);
      const body = physics.makePlatform(height);
      body.updateAABB();
      const { lowerBound: lo, upperBound: hi } = body.aabb;
      // to a micrometre: the drawn box is float32 geometry
      const near = (a: number[], b: number[]) => a.forEach((v, k) => expect(v).toBeCloseTo(b[k], 6));
      near(drawn.min.toArray(), [lo.x, lo.y, lo.z]);
      near(drawn.max.toArray(), [hi.x, hi.y, hi.z]);
      expect(drawn.max.y).toBeCloseTo(height, 6);
      expect(drawn.max.z).toBeCloseTo(0, 6);
      // nothing else of the tower reaches into the air in front of the platform or above it
      const dive = new Box3().set(new Vector3(-1.5, 0.5, 0.05), new Vector3(1.5, height + 4, 12));
      const overhead = new Box3().set(new Vector3(-1, height + 0.01, -2.4), new Vector3(1, height + 4, 0));
      tower.object.traverse((o) => {
        if (!(o instanceof Mesh) || o === tower.activePlatform) return;
        // the other platform stands beside the active one, on the diver's right
        if (o.name.startsWith('platform')) expect(new Box3().setFromObject(o).max.x).toBeLessThan(-1.5);
        const b = new Box3().setFromObject(o);
        expect(b.intersectsBox(dive), o.name).toBe(false);
        expect(b.intersectsBox(overhead), o.name).toBe(false);
      });
      tower.dispose();
    });

  it('has water (y = 0) wherever a diver can enter, from behind the platform edge to well beyond the entries', () => {
    const pool = createPool();
    pool.object.updateMatrixWorld(true);
    const water = new Box3().setFromObject(pool.water);
    expect(water.min.y).toBeCloseTo(0, 9);
    expect(water.max.y).toBeCloseTo(0, 9);
    expect(water.min.x).toBeLessThanOrEqual(-10);
    expect(water.max.x).toBeGreaterThanOrEqual(10);
    expect(water.min.z).toBeLessThanOrEqual(-1.5);
    expect(water.max.z).toBeGreaterThanOrEqual(20);
    pool.dispose();
  });
});
