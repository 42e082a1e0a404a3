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

/** m/s^2, only for the grains' arcs */
const GRAVITY = 9.81;
/** s: a grain fades over this */
const GRAIN_LIFE = 1.6;
/** m: drawn size of a grain */
const GRAIN_SIZE = 0.12;
/** grains are parked here when not flying (m) */
const HIDDEN_Y = -500;

export class SnowSpray implements ImpactEffect {
  readonly object = new Group();
  private readonly positions: Float32Array;
  private readonly velocities: Float32Array;
  private readonly ages: Float32Array;
  private readonly alive: Uint8Array;
  private readonly geometry = new BufferGeometry();
  private readonly material = new PointsMaterial({
    size: GRAIN_SIZE,
    sizeAttenuation: true,
    transparent: true,
    depthWrite: false,
  });
  private live = 0;
  private next = 0;
  private seed = 1;

  /** heightAt: the snow's height under world z (the grains land on it) */
  constructor(
    private readonly heightAt: (z: number) => number,
    private readonly capacity = 1200,
  ) {
    this.object.name = 'snow-spray';
    this.positions = new Float32Array(capacity * 3).fill(HIDDEN_Y);
    this.velocities = new Float32Array(capacity * 3);
    this.ages = new Float32Array(capacity);
    this.alive = new Uint8Array(capacity);
    this.geometry.setAttribute('position', new BufferAttribute(this.positions, 3));
    const points = new Points(this.geometry, this.material);
    points.frustumCulled = false;
    points.renderOrder = 2;
    this.object.add(points);
  }

  get active(): boolean {
    return this.live > 0;
  }

  start(x: number, z: number, strength: number): void {
    const s = Math.min(1, Math.max(0, Number.isFinite(strength) ? strength : 0.5));
    const rand = seededRandom(this.seed++);
    const count = Math.round(200 + 800 * s);
    const y = this.heightAt(z);
    for (let n = 0; n < count; n++) {
      const i = this.next;
      this.next = (this.next + 1) % this.capacity;
      if (!this.alive[i]) this.live++;
      this.alive[i] = 1;
      this.ages[i] = 0;
      const p = i * 3;
      // from under each ski, a fan thrown to the sides, forward down the hill and up
      const side = rand() < 0.5 ? -1 : 1;
      this.positions[p] = x + side * (0.1 + 0.2 * rand());
      this.positions[p + 1] = y + 0.05;
      this.positions[p + 2] = z + (rand() - 0.5) * 0.8;
      this.velocities[p] = side * (0.5 + 2.5 * rand()) * (0.5 + s);
      this.velocities[p + 1] = (0.8 + 2.5 * rand()) * (0.4 + s);
      this.velocities[p + 2] = (1 + 5 * rand()) * (0.5 + s);
    }
    this.markDirty();
  }

  update(dt: number): void {
    if (!(dt > 0) || this.live === 0) return;
    for (let i = 0; i < this.capacity; i++) {
      if (!this.alive[i]) continue;
      const p = i * 3;
      this.velocities[p + 1] -= GRAVITY * dt;
      this.positions[p] += this.velocities[p] * dt;
      this.positions[p + 1] += this.velocities[p + 1] * dt;
      this.positions[p + 2] += this.velocities[p + 2] * dt;
      this.ages[i] += dt;
      const landed =
        this.velocities[p + 1] < 0 && this.positions[p + 1] < this.heightAt(this.positions[p + 2]);
      if (landed || this.ages[i] > GRAIN_LIFE) this.hide(i);
    }
    this.material.opacity = 0.9;
    this.markDirty();
  }

  clear(): void {
    for (let i = 0; i < this.capacity; i++) if (this.alive[i]) this.hide(i);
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

  private hide(i: number): void {
    this.alive[i] = 0;
    this.live--;
    this.positions[i * 3 + 1] = HIDDEN_Y;
  }

  private markDirty(): void {
    this.geometry.attributes.position.needsUpdate = true;
  }
}
