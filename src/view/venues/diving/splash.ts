/**
 * Draws the splash of an entry: a burst of droplets thrown up and out from where the diver went
 * in (they fly on simple ballistic arcs and vanish when they fall back below the surface), two
 * rings spreading on the water and a patch of white water that fades. A purely visual effect
 * driven by the render loop's time step; strength in [0, 1] (0: a clean "rip" entry, 1: a big
 * splash). Metres and seconds.
 */
import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  DataTexture,
  DoubleSide,
  Group,
  LinearFilter,
  Mesh,
  MeshBasicMaterial,
  Points,
  PointsMaterial,
  RGBAFormat,
  RingGeometry,
  type Material,
} from 'three';
import type { Palette } from '../../colors';
import { seededRandom } from '../../../sim/seededRandom';
import { BallisticGrains } from '../../grains';

/** m/s^2, only for the droplets' arcs */
const DROPLET_GRAVITY = 9.81;
/** s */
const RING_LIFE = 1.8;
const FOAM_LIFE = 3;
const MAX_DECALS = 12;
/** m: drawn size of a droplet */
const DROPLET_SIZE = 0.18;

interface Decal {
  readonly mesh: Mesh;
  readonly material: MeshBasicMaterial;
  age: number;
  life: number;
  /** m: radius at birth and growth over the life */
  r0: number;
  r1: number;
  opacity: number;
  active: boolean;
}

/** A soft round dot (white, alpha falling off to the edge) for the droplets. */
function dotTexture(size = 32): DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const r = Math.hypot(i + 0.5 - size / 2, j + 0.5 - size / 2) / (size / 2);
      const o = (j * size + i) * 4;
      data[o] = data[o + 1] = data[o + 2] = 255;
      data[o + 3] = Math.round(255 * Math.max(0, Math.min(1, (1 - r) * 2.5)));
    }
  const t = new DataTexture(data, size, size, RGBAFormat);
  t.magFilter = LinearFilter;
  t.minFilter = LinearFilter;
  t.needsUpdate = true;
  return t;
}

export class Splash {
  readonly object = new Group();
  private readonly droplets: BallisticGrains;
  /** per droplet r, g, b, alpha (alpha 0: not showing) */
  private readonly colors: Float32Array;
  private readonly geometry = new BufferGeometry();
  private readonly pointsMaterial: PointsMaterial;
  private readonly dot = dotTexture();
  private readonly ringGeometry = new RingGeometry(0.92, 1, 64);
  private readonly foamGeometry = new CircleGeometry(1, 48);
  private readonly decals: Decal[] = [];
  private seed = 1;
  private splashColor = 0xffffff;

  constructor(capacity = 2000) {
    this.object.name = 'splash';
    this.droplets = new BallisticGrains(capacity);
    this.colors = new Float32Array(capacity * 4).fill(1);
    for (let i = 0; i < capacity; i++) this.colors[i * 4 + 3] = 0;
    this.geometry.setAttribute('position', new BufferAttribute(this.droplets.positions, 3));
    this.geometry.setAttribute('color', new BufferAttribute(this.colors, 4));
    this.pointsMaterial = new PointsMaterial({
      size: DROPLET_SIZE,
      sizeAttenuation: true,
      vertexColors: true,
      transparent: true,
      depthWrite: false,
      map: this.dot,
    });
    const points = new Points(this.geometry, this.pointsMaterial);
    points.frustumCulled = false;
    points.renderOrder = 2;
    this.object.add(points);
  }

  /** Whether anything is still showing. */
  get active(): boolean {
    return this.droplets.active || this.decals.some((d) => d.active);
  }

  /** Starts a splash at (x, z) on the surface. */
  start(x: number, z: number, strength: number): void {
    const s = Math.min(1, Math.max(0, Number.isFinite(strength) ? strength : 0.5));
    const rand = seededRandom(this.seed++);
    const count = Math.round(150 + 900 * s);
    const spread = 0.12 + 0.25 * s;
    const { positions, velocities } = this.droplets;
    for (let n = 0; n < count; n++) {
      const i = this.droplets.throwOne();
      const angle = 2 * Math.PI * rand();
      const r = spread * Math.sqrt(rand());
      const column = rand() < 0.3;
      // a crown (thrown outwards) and a column (straight up, higher)
      const out = column ? 0.2 + 0.5 * rand() : (0.8 + 1.8 * rand()) * (0.5 + s);
      const up = column ? (3 + 4 * rand()) * (0.4 + s) : (1.5 + 3 * rand()) * (0.4 + 0.8 * s);
      const p = i * 3;
      positions[p] = x + r * Math.cos(angle);
      positions[p + 1] = 0.02;
      positions[p + 2] = z + r * Math.sin(angle);
      velocities[p] = out * Math.cos(angle);
      velocities[p + 1] = up;
      velocities[p + 2] = out * Math.sin(angle);
      this.colors[i * 4 + 3] = 0.9;
    }
    this.addDecal(this.ringGeometry, x, z, 0.3, 1.6 + 2.4 * s, 0.85, RING_LIFE, 0);
    this.addDecal(this.ringGeometry, x, z, 0.15, 1.0 + 1.6 * s, 0.7, RING_LIFE, 0.3);
    this.addDecal(this.foamGeometry, x, z, 0.25 + 0.3 * s, 0.6 + 0.8 * s, 0.75, FOAM_LIFE, 0);
    this.markDirty();
  }

  /** Advances everything by dt seconds. */
  update(dt: number): void {
    if (!(dt > 0)) return;
    if (this.droplets.active) {
      const { positions, velocities, ages } = this.droplets;
      // a droplet falls back into the water (y 0), fading as it flies
      this.droplets.fly(dt, DROPLET_GRAVITY, (i) => {
        const p = i * 3;
        const back = positions[p + 1] < 0 && velocities[p + 1] < 0;
        this.colors[i * 4 + 3] = back ? 0 : Math.max(0.25, 0.9 - 0.25 * ages[i]);
        return back;
      });
      this.markDirty();
    }
    for (const d of this.decals) {
      if (!d.active) continue;
      d.age += dt;
      if (d.age >= d.life) {
        d.active = false;
        d.mesh.visible = false;
        continue;
      }
      if (d.age < 0) continue;
      const f = d.age / d.life;
      d.mesh.visible = true;
      d.mesh.scale.setScalar(d.r0 + (d.r1 - d.r0) * Math.sqrt(f));
      d.material.opacity = d.opacity * (1 - f) * (1 - f);
    }
  }

  /** Removes every droplet and ring at once. */
  clear(): void {
    this.droplets.clear();
    for (let i = 0; i < this.droplets.capacity; i++) this.colors[i * 4 + 3] = 0;
    for (const d of this.decals) {
      d.active = false;
      d.mesh.visible = false;
    }
    this.markDirty();
  }

  setPalette(p: Palette): void {
    this.pointsMaterial.color.setHex(p.splash);
    for (const d of this.decals) d.material.color.setHex(p.splash);
    this.splashColor = p.splash;
  }

  dispose(): void {
    this.geometry.dispose();
    this.ringGeometry.dispose();
    this.foamGeometry.dispose();
    this.dot.dispose();
    const materials: Material[] = [this.pointsMaterial, ...this.decals.map((d) => d.material)];
    for (const m of materials) m.dispose();
    this.object.removeFromParent();
  }

  /** A ring or patch on the water, starting after `delay` s. */
  private addDecal(
    geometry: BufferGeometry,
    x: number,
    z: number,
    r0: number,
    r1: number,
    opacity: number,
    life: number,
    delay: number,
  ): void {
    let d = this.decals.find((e) => !e.active);
    if (!d) {
      if (this.decals.length >= MAX_DECALS)
        d = this.decals.reduce((a, b) => (a.age / a.life > b.age / b.life ? a : b));
      else {
        const material = new MeshBasicMaterial({
          color: this.splashColor,
          transparent: true,
          depthWrite: false,
          side: DoubleSide,
        });
        const mesh = new Mesh(geometry, material);
        mesh.rotation.x = -Math.PI / 2;
        mesh.renderOrder = 1;
        this.object.add(mesh);
        d = { mesh, material, age: 0, life, r0, r1, opacity, active: true };
        this.decals.push(d);
      }
    }
    d.mesh.geometry = geometry;
    d.mesh.position.set(x, 0.01, z);
    d.mesh.scale.setScalar(r0);
    d.mesh.visible = false;
    d.material.opacity = 0;
    d.age = -delay;
    d.life = life;
    d.r0 = r0;
    d.r1 = r1;
    d.opacity = opacity;
    d.active = true;
  }

  private markDirty(): void {
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.color.needsUpdate = true;
  }
}
