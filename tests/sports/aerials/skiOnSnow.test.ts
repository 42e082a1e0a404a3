/**
 * A ski on the site's snow: sliding straight down the 25 deg in-run it accelerates as
 * g (sin - mu cos) less the drag, and sliding sideways it decelerates at its side friction, each
 * within 1 %. The ski is a box of table A.3's ski dimensions carrying A.3's boot mass (the skier's
 * welded shin-boot-ski body comes from the skier's own table); its drag area is the whole skier's
 * share by mass, so it slows as the skier would. A ski welded into a body whose frame is not the
 * ski's slides the same, and any other part of the body slides at its clothing's friction.
 */
import { describe, expect, it } from 'vitest';
import { Body, Quaternion, Vec3 } from 'cannon-es';
import { addTerrain, boxCorners } from '../../../src/sim/contact';
import { PhysicsWorld } from '../../../src/sim/world';
import { LANDING } from '../../../src/sports/aerials/data/site';
import { bodyFriction, buildSite, skiFriction } from '../../../src/sports/aerials/site';
import { AIR_DENSITY, CHOPPED, dragArea, GROOMED } from '../../../src/sports/aerials/snow';
import { GRAVITY } from '../../../src/sim/world';
import { BOOT_MASS, placeOnSurface, SKI_MASS, SKI_SIZE, SKIER_MASS, slider } from './bodies';

const site = buildSite('small');
const MASS = SKI_MASS + BOOT_MASS;
const DEG = Math.PI / 180;

/** m/s: the ski's speed along a direction of the profile (heading deg) */
const along = (v: { y: number; z: number }, headingDeg: number) =>
  v.z * Math.cos(headingDeg * DEG) + v.y * Math.sin(headingDeg * DEG);

describe('a ski sliding straight down the in-run (25 deg, groomed snow)', () => {
  const slope = 25 * DEG;
  const gravityPart = GRAVITY * (Math.sin(slope) - GROOMED.along * Math.cos(slope));

  it.each([
    { name: 'without drag', cda: 0 },
    {
      name: 'with the skier-share of the standing drag area',
      cda: (dragArea('standing') * MASS) / SKIER_MASS,
    },
  ])('accelerates as g (sin - mu cos) less drag, $name, within 1 %', ({ cda }) => {
    const s = slider(site.chain, SKI_SIZE, MASS, cda);
    // from 15 m/s, 10 m down: 2.5 s stay on the 65 m straight
    placeOnSurface(s, site.startPoint(10), SKI_SIZE[1] / 2, 15);
    const k = (0.5 * AIR_DENSITY * cda) / MASS;
    const window = 250;
    for (let i = 0; i < 100; i++) s.physics.step();
    let prev = along(s.body.velocity, -25);
    const worst: number[] = [];
    for (let w = 0; w < 8; w++) {
      for (let i = 0; i < window; i++) s.physics.step();
      const v = along(s.body.velocity, -25);
      const measured = (v - prev) / (window * s.physics.h);
      const mid = (v + prev) / 2;
      const expected = gravityPart - k * mid * mid;
      worst.push(Math.abs(measured / expected - 1));
      prev = v;
    }
    expect(Math.max(...worst)).toBeLessThan(0.01);
    // the drag is large enough to matter: the two cases differ by far more than the tolerance
    if (cda > 0) expect((k * prev * prev) / gravityPart).toBeGreaterThan(0.1);
  });
});

describe("each piece's own snow", () => {
  it('down the landing hill (37 deg, chopped snow) the same ski glides at 0.05, not the in-run 0.03', () => {
    const s = slider(site.chain, SKI_SIZE, MASS, 0);
    const hill = site.chain.pieces[site.chain.indexOf('landing hill')];
    const [z, y] = site.chain.pointAt(hill.from + 3);
    placeOnSurface(s, { z, y, angleDeg: -LANDING.angleDeg }, SKI_SIZE[1] / 2, 5);
    for (let i = 0; i < 100; i++) s.physics.step();
    const v0 = along(s.body.velocity, -LANDING.angleDeg);
    for (let i = 0; i < 1000; i++) s.physics.step();
    const a = (along(s.body.velocity, -LANDING.angleDeg) - v0) / (1000 * s.physics.h);
    const slope = LANDING.angleDeg * DEG;
    const on = (mu: number) => GRAVITY * (Math.sin(slope) - mu * Math.cos(slope));
    expect(Math.abs(a / on(CHOPPED.along) - 1)).toBeLessThan(0.01);
    expect(Math.abs(a / on(GROOMED.along) - 1)).toBeGreaterThan(0.02);
  });
});

describe('a ski sliding on the flat', () => {
  it.each([
    ['sideways on the groomed table', 'table', GROOMED.across, 90, 3],
    ['sideways on the chopped out-run', 'out-run', CHOPPED.across, 90, 3],
    ['along itself on the chopped out-run', 'out-run', CHOPPED.along, 0, 5],
  ] as const)('%s decelerates at its friction, within 1 %%', (_, piece, mu, direction, speed) => {
    const s = slider(site.chain, SKI_SIZE, MASS, 0);
    const p = site.chain.pieces[site.chain.indexOf(piece)];
    const z = (p.start[0] + p.end[0]) / 2;
    placeOnSurface(s, { z, y: p.start[1], angleDeg: 0 }, SKI_SIZE[1] / 2, speed, 0, direction);
    for (let i = 0; i < 20; i++) s.physics.step();
    const v0 = s.body.velocity.length();
    const steps = 200;
    for (let i = 0; i < steps; i++) s.physics.step();
    const v1 = s.body.velocity.length();
    expect(v1).toBeGreaterThan(0.2);
    const decel = (v0 - v1) / (steps * s.physics.h);
    expect(Math.abs(decel / (mu * GRAVITY) - 1)).toBeLessThan(0.01);
    // it slides the way it was sent: the other row holds it
    const v = s.body.velocity;
    const sideways = Math.abs(direction === 90 ? v.z : v.x);
    expect(sideways).toBeLessThan(1e-3);
  });
});

describe('bodies whose frame is not the ski', () => {
  it('a ski welded into a body whose frame is turned (a rotated principal frame) slides as the ski', () => {
    // the body's frame is the ski's turned 30 deg about x: the face and forward axis say where the ski is
    const turn = new Quaternion().setFromAxisAngle(new Vec3(1, 0, 0), 30 * DEG);
    const physics = new PhysicsWorld();
    const terrain = addTerrain(physics, site.chain);
    const body = new Body({ mass: MASS, type: Body.DYNAMIC });
    body.linearDamping = body.angularDamping = 0;
    body.inertia.set(0.8, 0.8, 0.05);
    body.invInertia.set(1 / 0.8, 1 / 0.8, 1 / 0.05);
    body.updateInertiaWorld(true);
    physics.addBody(body);
    const inv = turn.conjugate();
    const face = {
      centre: inv.vmult(new Vec3(0, -SKI_SIZE[1] / 2, 0.05)),
      along: inv.vmult(new Vec3(0, 0, 1)),
      up: inv.vmult(new Vec3(0, 1, 0)),
      halfWidth: SKI_SIZE[0] / 2,
      halfLength: SKI_SIZE[2] / 2,
    };
    terrain.contact.addRunner(body, face);
    skiFriction(physics, terrain, body, face.along);
    // the ski's own pose on the in-run, expressed in the body's turned frame
    const at = site.startPoint(10);
    const ski = new Quaternion().setFromAxisAngle(new Vec3(1, 0, 0), 25 * DEG);
    body.quaternion.copy(ski.mult(turn));
    const n = new Vec3(0, Math.cos(25 * DEG), Math.sin(25 * DEG));
    const centre = body.quaternion.vmult(face.centre);
    body.position.set(0, at.y, at.z).addScaledVector(0.0002, n, body.position).vsub(centre, body.position);
    for (let i = 0; i < 100; i++) physics.step();
    const v0 = along(body.velocity, -25);
    for (let i = 0; i < 1000; i++) physics.step();
    const a = (along(body.velocity, -25) - v0) / (1000 * physics.h);
    const slope = 25 * DEG;
    expect(Math.abs(a / (GRAVITY * (Math.sin(slope) - GROOMED.along * Math.cos(slope))) - 1)).toBeLessThan(
      0.01,
    );
  });

  it('a box of clothing on the landing hill slides at its friction, g (sin - mu cos), within 1 %', () => {
    const physics = new PhysicsWorld();
    const terrain = addTerrain(physics, site.chain);
    const body = new Body({ mass: 30, type: Body.DYNAMIC });
    body.linearDamping = body.angularDamping = 0;
    body.inertia.set(0.6, 0.3, 0.6);
    body.invInertia.set(1 / 0.6, 1 / 0.3, 1 / 0.6);
    body.updateInertiaWorld(true);
    physics.addBody(body);
    terrain.contact.addBody(body, boxCorners(0.2, 0.15, 0.3));
    bodyFriction(physics, terrain, body);
    const hill = site.chain.pieces[site.chain.indexOf('landing hill')];
    const [z, y] = site.chain.pointAt(hill.from + 5);
    const slope = LANDING.angleDeg * DEG;
    body.quaternion.setFromAxisAngle(new Vec3(1, 0, 0), slope);
    body.position
      .set(0, y, z)
      .addScaledVector(0.1502, new Vec3(0, Math.cos(slope), Math.sin(slope)), body.position);
    for (let i = 0; i < 100; i++) physics.step();
    const v0 = along(body.velocity, -LANDING.angleDeg);
    for (let i = 0; i < 1000; i++) physics.step();
    const a = (along(body.velocity, -LANDING.angleDeg) - v0) / (1000 * physics.h);
    expect(Math.abs(a / (GRAVITY * (Math.sin(slope) - CHOPPED.other * Math.cos(slope))) - 1)).toBeLessThan(
      0.01,
    );
  });
});

describe('a ski turning about the snow normal (the torsional friction row, src/sim/friction.ts)', () => {
  it('a spin on the flat table stops at the patch torque mu_side N a / 2, within 5 %', () => {
    const s = slider(site.chain, SKI_SIZE, MASS, 0);
    const p = site.chain.pieces[site.chain.indexOf('table')];
    const z = (p.start[0] + p.end[0]) / 2;
    placeOnSurface(s, { z, y: p.start[1], angleDeg: 0 }, SKI_SIZE[1] / 2, 0);
    for (let i = 0; i < 50; i++) s.physics.step();
    s.body.angularVelocity.set(0, 1, 0);
    s.physics.step();
    const w0 = s.body.angularVelocity.y;
    const steps = 20;
    for (let i = 0; i < steps; i++) s.physics.step();
    const measured = (w0 - s.body.angularVelocity.y) / (steps * s.physics.h);
    // the whole base on the snow: a = 0.75 m; N = m g; I about the normal m (w^2 + l^2) / 12
    const [w, , l] = SKI_SIZE;
    const torque = (GROOMED.across * MASS * GRAVITY * (l / 2)) / 2;
    const inertia = (MASS * (w * w + l * l)) / 12;
    expect(s.body.angularVelocity.y).toBeGreaterThan(0);
    expect(Math.abs(measured / (torque / inertia) - 1)).toBeLessThan(0.05);
  });

  it('a ski sliding down the in-run, nudged 2 deg off the fall line, keeps its heading', () => {
    const s = slider(site.chain, SKI_SIZE, MASS, 0);
    placeOnSurface(s, site.startPoint(10), SKI_SIZE[1] / 2, 10, 2);
    for (let i = 0; i < 3000; i++) s.physics.step();
    const f = s.body.quaternion.vmult(new Vec3(0, 0, 1));
    expect(Math.abs((Math.atan2(f.x, f.z) * 180) / Math.PI - 2)).toBeLessThan(0.5);
  });
});
