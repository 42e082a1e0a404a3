/**
 * What the project owns on top of cannon-es, each against its exact answer: the implicit PD row
 * is backward-Euler PD (a damped oscillator), the gyroscopic step makes a free body tumble as a
 * rigid body must (the tennis-racket flip, angular momentum kept), Coulomb friction slides a block
 * down a slope at g (sin a - mu cos a), and the world steps exactly 1 ms.
 */
import { describe, expect, it } from 'vitest';
import { Body, Box, Sphere, Vec3 } from 'cannon-es';
import { PhysicsWorld, GRAVITY, STEP } from '../../src/sim/world';
import { Joint } from '../../src/sim/joints/joint';
import { updateHingeRows } from '../../src/sim/joints/hinge';
import { CoulombFriction } from '../../src/sim/friction';

function freeBody(inertia: [number, number, number]): Body {
  const body = new Body({ mass: 1, linearDamping: 0, angularDamping: 0 });
  body.addShape(new Sphere(0.1));
  body.inertia.set(...inertia);
  body.invInertia.set(1 / inertia[0], 1 / inertia[1], 1 / inertia[2]);
  body.updateInertiaWorld(true);
  return body;
}

describe('the engine as this project runs it', () => {
  it('steps exactly 1 ms per step, with no wall-clock dependence', () => {
    const physics = new PhysicsWorld();
    for (let i = 0; i < 2500; i++) physics.step();
    expect(physics.time).toBe(2500 * STEP);
    expect(physics.world.time).toBeCloseTo(2.5, 9);
  });

  it('an implicit PD row on a hinge behaves as the exact damped oscillator', () => {
    const physics = new PhysicsWorld();
    physics.world.gravity.set(0, 0, 0);
    const anchor = new Body({ mass: 0, type: Body.STATIC });
    const I = 0.05; // kg m^2 about the hinge axis, through the body's centre
    const rotor = freeBody([I, I, I]);
    physics.addBody(anchor);
    physics.addBody(rotor);
    const joint = new Joint(
      'hinge',
      anchor,
      rotor,
      new Vec3(),
      new Vec3(),
      ['x'],
      updateHingeRows,
      physics.h,
    );
    physics.world.addConstraint(joint);
    const kp = 20;
    const kd = 0.4;
    joint.setGains(0, kp, kd, 1e6, physics.h);
    const theta0 = 0.3;
    joint.targets[0] = 0;
    rotor.quaternion.setFromAxisAngle(new Vec3(1, 0, 0), theta0);
    // exact: I th'' + kd th' + kp th = 0, th(0) = theta0, th'(0) = 0
    const w0 = Math.sqrt(kp / I);
    const zeta = kd / (2 * Math.sqrt(kp * I));
    const wd = w0 * Math.sqrt(1 - zeta * zeta);
    const exact = (t: number) =>
      theta0 * Math.exp(-zeta * w0 * t) * (Math.cos(wd * t) + ((zeta * w0) / wd) * Math.sin(wd * t));
    let worst = 0;
    while (physics.time < 1 - 1e-9) {
      physics.step();
      joint.measure();
      worst = Math.max(worst, Math.abs(joint.angles[0] - exact(physics.time)));
    }
    expect(worst).toBeLessThan(0.01 * theta0);
  });

  it('a free body spun about its intermediate axis flips (tennis racket) and keeps L within 0.5 % over 20 s', () => {
    const physics = new PhysicsWorld();
    physics.world.gravity.set(0, 0, 0);
    const body = freeBody([0.96, 15.8, 16.4]); // the diver's layout inertia (physics notes 11)
    body.angularVelocity.set(0.01, 6, 0.01); // about the intermediate axis (y), slightly off
    physics.addBody(body);
    const L = () => {
      const wl = body.quaternion.conjugate().vmult(body.angularVelocity);
      return body.quaternion.vmult(new Vec3(wl.x * 0.96, wl.y * 15.8, wl.z * 16.4));
    };
    const L0 = L();
    let flipped = false;
    let worst = 0;
    const yAxis = new Vec3();
    while (physics.time < 20 - 1e-9) {
      physics.step();
      worst = Math.max(worst, L().vsub(L0).length() / L0.length());
      body.quaternion.vmult(new Vec3(0, 1, 0), yAxis);
      if (yAxis.dot(L0) / L0.length() < -0.9) flipped = true;
    }
    expect(flipped).toBe(true);
    // cannon alone (no gyroscopic term) drifts 65 % in 5 s and never flips (physics notes 3)
    expect(worst).toBeLessThan(0.005);
  });

  it('Coulomb friction slides a block down a 20 degree slope at g (sin a - mu cos a)', () => {
    const physics = new PhysicsWorld();
    const slope = (20 * Math.PI) / 180;
    const mu = 0.2;
    const ground = new Body({ mass: 0, type: Body.STATIC });
    ground.addShape(new Box(new Vec3(50, 0.5, 50)));
    ground.quaternion.setFromAxisAngle(new Vec3(1, 0, 0), slope);
    const block = new Body({ mass: 70, linearDamping: 0, angularDamping: 0 });
    block.addShape(new Box(new Vec3(0.2, 0.1, 0.5)));
    const up = ground.quaternion.vmult(new Vec3(0, 1, 0));
    block.position.copy(up.scale(0.6 - 0.0005));
    block.quaternion.copy(ground.quaternion);
    physics.addBody(ground);
    physics.addBody(block);
    const friction = new CoulombFriction(physics, block, ground, mu, mu);
    physics.world.addConstraint(friction);
    physics.addHook(friction);
    for (let i = 0; i < 300; i++) physics.step();
    const downhill = ground.quaternion.vmult(new Vec3(0, 0, 1)); // +z turned about x goes down the slope
    const v1 = block.velocity.dot(downhill);
    for (let i = 0; i < 500; i++) physics.step();
    const v2 = block.velocity.dot(downhill);
    const a = (v2 - v1) / (500 * STEP);
    expect(a).toBeCloseTo(GRAVITY * (Math.sin(slope) - mu * Math.cos(slope)), 1);
    expect(a).toBeGreaterThan(0.5);
  });
});
