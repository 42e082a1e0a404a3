/**
 * Draws the snow thrown up where skis meet the landing hill: a burst of snow grains flung forward
 * down the hill and up from the touchdown, falling back on simple ballistic arcs and vanishing as
 * they reach the snow under them (the site's profile) or fade. A purely visual effect driven by the
 * render loop's time step; strength in [0, 1] (a soft landing throws little, a hard one a cloud).
 */
import { BufferAttribute, BufferGeometry, Group, Points, PointsMaterial } from 'three';
import type { Palette } from './colors';
import type { ImpactEffect } from './venues/venue';
import { seededRandom } from '../sim/seededRandom';
import { BallisticGrains } from './grains';

/** m/s^2, only for the grains' arcs */
const GRAVITY = 9.81;
/** s: a grain fades over this */
const GRAIN_LIFE = 1.6;
/** m: drawn size of a grain */
const GRAIN_SIZE = 0.12;

export class SnowSpray implements ImpactEffect {
  readonly object = new Group();
  private readonly grains: BallisticGrains;
  private readonly geometry = new BufferGeometry();
  private readonly material = new PointsMaterial({
    size: GRAIN_SIZE,
    sizeAttenuation: true,
    transparent: true,
    depthWrite: false,
  });
  private seed = 1;

  /** heightAt: the snow's height under world z (the grains land on it) */
  constructor(
    private readonly heightAt: (z: number) => number,
    capacity = 1200,
  ) {
    this.object.name = 'snow-spray';
    this.grains = new BallisticGrains(capacity);
    this.geometry.setAttribute('position', new BufferAttribute(this.grains.positions, 3));
    const points = new Points(this.geometry, this.material);
    points.frustumCulled = false;
    points.renderOrder = 2;
    this.object.add(points);
  }

  get active(): boolean {
    return this.grains.active;
  }

  start(x: number, z: number, strength: number): void {
    const s = Math.min(1, Math.max(0, Number.isFinite(strength) ? strength : 0.5));
    const rand = seededRandom(this.seed++);
    const count = Math.round(200 + 800 * s);
    const y = this.heightAt(z);
    const { positions, velocities } = this.grains;
    for (let n = 0; n < count; n++) {
      const p = this.grains.throwOne() * 3;
      // from under each ski, a fan thrown to the sides, forward down the hill and up
      const side = rand() < 0.5 ? -1 : 1;
      positions[p] = x + side * (0.1 + 0.2 * rand());
      positions[p + 1] = y + 0.05;
      positions[p + 2] = z + (rand() - 0.5) * 0.8;
      velocities[p] = side * (0.5 + 2.5 * rand()) * (0.5 + s);
      velocities[p + 1] = (0.8 + 2.5 * rand()) * (0.4 + s);
      velocities[p + 2] = (1 + 5 * rand()) * (0.5 + s);
    }
    this.markDirty();
  }

  update(dt: number): void {
    if (!(dt > 0) || !this.grains.active) return;
    const { positions, velocities, ages } = this.grains;
    // a grain settles on the snow under it, or fades
    this.grains.fly(dt, GRAVITY, (i) => {
      const p = i * 3;
      const landed = velocities[p + 1] < 0 && positions[p + 1] < this.heightAt(positions[p + 2]);
      return landed || ages[i] > GRAIN_LIFE;
    });
    this.material.opacity = 0.9;
    this.markDirty();
  }

  clear(): void {
    this.grains.clear();
    this.markDirty();
  }

  setPalette(palette: Palette): void {
    this.material.color.setHex(palette.snowSpray);
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    this.object.removeFromParent();
  }

  private markDirty(): void {
    this.geometry.attributes.position.needsUpdate = true;
  }
}
