/**
 * Crossing the joints of the chain: a ski sliding from the in-run onto the transition and from the
 * transition onto the table meets no bump. The pieces meet tangentially, so the force of the snow
 * changes where an end of the ski reaches the arc (a rigid ski's load steps with the curvature
 * under it) but never spikes. The measure of a bump is the spurious impulse: the normal force's
 * departure from its own running median over 11 steps (a step in force passes a median filter, a
 * spike of up to 5 ms does not), summed over the crossing, in N s. The same ski over a chain with a
 * corner where the curve was (in-run straight onto the table) shows what a bump measures.
 */
import { describe, expect, it } from 'vitest';
import { ContactEquation } from 'cannon-es';
import { ChainBuilder, type TerrainChain } from '../../../src/sim/chain';
import { boxCorners } from '../../../src/sim/contact';
import { buildSite, SITE_MATERIALS } from '../../../src/sports/aerials/site';
import { GRAVITY } from '../../../src/sim/world';
import { BOOT_MASS, placeOnSurface, SKI_MASS, SKI_SIZE, slider } from './bodies';
import { INRUN, INRUN_TRANSITION_RADIUS_M } from '../../../src/sports/aerials/data/site';

const MASS = SKI_MASS + BOOT_MASS;
const site = buildSite('small');
/** m/s: the ski's speed where it is set down, 7 m above the in-run's end */
const SPEED = 15;

interface Crossing {
  /** N s: the summed departure of the normal force from its 11-step running median */
  spurious: number;
  /** N: the largest normal force */
  peak: number;
  /** m/s: the largest speed */
  speed: number;
  /** steps without any contact */
  airborne: number;
}

/** Slides the ski from `start` until its centre is 2 m beyond `endZ` (m, world z). */
function cross(
  chain: TerrainChain,
  start: { z: number; y: number; angleDeg: number },
  endZ: number,
): Crossing {
  const s = slider(chain, SKI_SIZE, MASS, 0);
  placeOnSurface(s, start, SKI_SIZE[1] / 2, SPEED);
  // settle the 0.2 mm it was set above the snow
  for (let i = 0; i < 50; i++) s.physics.step();
  const force: number[] = [];
  let airborne = 0;
  let speed = 0;
  while (s.body.position.z < endZ + 2) {
    s.physics.step();
    force.push(s.normalForce());
    if (s.physics.world.contacts.length === 0) airborne++;
    speed = Math.max(speed, s.body.velocity.length());
  }
  let spurious = 0;
  for (let i = 5; i + 5 < force.length; i++) {
    const around = force.slice(i - 5, i + 6).sort((a, b) => a - b);
    spurious += Math.abs(force[i] - around[5]) * s.physics.h;
  }
  return { spurious, peak: Math.max(...force), speed, airborne };
}

describe('a ski crossing the joints in-run -> transition -> table', () => {
  const start = site.startPoint(INRUN.lengthM - 7 / Math.sin((INRUN.angleDeg * Math.PI) / 180) / 2);
  const tableStart = site.chain.pieces[site.chain.indexOf('table')].start[0];

  // measured: 0.025 N s over the crossing (the contacts' settling where the load steps), peak
  // 86.10 N = m (g + v^2 / R) at 18.15 m/s; the corner below: 35 N s, 17.7 kN, 77 steps in the air
  it('stays on the snow with no spurious vertical impulse (under 0.05 N s, 0.1 % of its momentum)', () => {
    const c = cross(site.chain, start, tableStart);
    expect(c.airborne).toBe(0);
    expect(c.spurious).toBeLessThan(0.05);
    expect(c.spurious).toBeLessThan(1e-3 * MASS * c.speed);
    // the load on the arc is the curve's, m (g cos + v^2 / R), with nothing on top
    expect(c.peak).toBeLessThan(1.02 * MASS * (GRAVITY + (c.speed * c.speed) / INRUN_TRANSITION_RADIUS_M));
  });

  it('a corner in the chain instead (in-run straight onto the table) measures as a bump', () => {
    const b = new ChainBuilder([0, 0], (-INRUN.angleDeg * Math.PI) / 180);
    b.line('in-run', 0, INRUN.lengthM).turn(0).line('table', 0, 20);
    const kinked = b.build(SITE_MATERIALS);
    const end = kinked.pieces[1].start;
    const from = kinked.pointAt(INRUN.lengthM - 8);
    const c = cross(kinked, { z: from[0], y: from[1], angleDeg: -INRUN.angleDeg }, end[0]);
    expect(c.spurious).toBeGreaterThan(1);
  });
});

describe('the terrain contact', () => {
  it("tells each contact's entry: a body tracked as a runner and by its box's corners", () => {
    const s = slider(site.chain, SKI_SIZE, MASS, 0);
    const [x, y, z] = SKI_SIZE;
    const corners = s.terrain.contact.addBody(s.body, boxCorners(x / 2, y / 2, z / 2));
    expect(corners).toBe(1);
    placeOnSurface(s, site.startPoint(20), SKI_SIZE[1] / 2, 5);
    for (let i = 0; i < 20; i++) s.physics.step();
    const entries = s.physics.world.contacts.map((c) => s.terrain.contact.entryOf(c));
    expect(new Set(entries)).toEqual(new Set([0, 1]));
    expect(s.terrain.contact.entryOf(new ContactEquation(s.body, s.body))).toBe(-1);
  });

  it('replays bit for bit: the same start gives the same state after the crossing', () => {
    const run = () => {
      const s = slider(site.chain, SKI_SIZE, MASS, 0.02);
      placeOnSurface(s, site.startPoint(55), SKI_SIZE[1] / 2, SPEED, 3, 2);
      for (let i = 0; i < 1500; i++) s.physics.step();
      const { position: p, velocity: v, quaternion: q } = s.body;
      return [p.x, p.y, p.z, v.x, v.y, v.z, q.x, q.y, q.z, q.w, s.normalForce()];
    };
    const a = run();
    expect(run()).toEqual(a);
    // and it moved through the joints meanwhile
    expect(a[2]).toBeGreaterThan(site.chain.pieces[site.chain.indexOf('transition')].start[0]);
  });
});
