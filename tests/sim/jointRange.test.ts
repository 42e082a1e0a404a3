/**
 * A dof's range on any kind of joint (src/sim/joints/joint.ts JointLimit): a rotor driven by its PD
 * row far past the end of a ranged dof stops near the end, and only there. The skier's hips and
 * waist (ball joints) need it as its knees (hinges) do: under a kicker's load a hip with no range
 * folded 178 deg.
 */
import { describe, expect, it } from 'vitest';
import { Body, Sphere, Vec3 } from 'cannon-es';
import { PhysicsWorld } from '../../src/sim/world';
import { Joint, LIMIT_STIFFNESS } from '../../src/sim/joints/joint';
import { updateBallRows } from '../../src/sim/joints/ball';
import { updateUniversalRows } from '../../src/sim/joints/universal';
import { updateHingeRows } from '../../src/sim/joints/hinge';
import type { Axis } from '../../src/sim/rotation';

const DEG = Math.PI / 180;
/** N m: what the PD row may push with, and the kp asking for it far past the stop */
const TORQUE = 100;

function rotor(kind: 'ball' | 'universal' | 'hinge', ranged: number, range: [number, number] | null) {
  const physics = new PhysicsWorld();
  physics.world.gravity.set(0, 0, 0);
  const anchor = new Body({ mass: 0, type: Body.STATIC });
  const body = new Body({ mass: 1, linearDamping: 0, angularDamping: 0 });
  body.addShape(new Sphere(0.1));
  body.inertia.set(0.05, 0.05, 0.05);
  body.invInertia.set(20, 20, 20);
  body.updateInertiaWorld(true);
  physics.addBody(anchor);
  physics.addBody(body);
  const axes: Record<typeof kind, Axis[]> = { ball: ['x', 'z', 'y'], universal: ['x', 'y'], hinge: ['x'] };
  const updater = { ball: updateBallRows, universal: updateUniversalRows, hinge: updateHingeRows }[kind];
  const dofs = axes[kind];
  const ranges = dofs.map((_, i) => (i === ranged ? range : null));
  const joint = new Joint(
    kind,
    anchor,
    body,
    new Vec3(),
    new Vec3(),
    dofs,
    updater,
    physics.h,
    null,
    null,
    ranges,
  );
  physics.world.addConstraint(joint);
  for (let i = 0; i < dofs.length; i++) joint.setGains(i, 1000, 5, TORQUE, physics.h);
  return { physics, joint };
}

describe.each([
  ['ball', 0],
  ['ball', 2],
  ['universal', 1],
  ['hinge', 0],
] as const)('a %s joint with a range on its dof %i', (kind, dof) => {
  it('stops a dof driven past the end of its range near the end, on either side', () => {
    for (const [target, end] of [
      [90 * DEG, 30 * DEG],
      [-90 * DEG, -20 * DEG],
    ]) {
      const { physics, joint } = rotor(kind, dof, [-20 * DEG, 30 * DEG]);
      joint.targets[dof] = target;
      let worst = 0;
      for (let i = 0; i < 1000; i++) {
        physics.step();
        worst = Math.max(worst, Math.abs(joint.angles[dof]) - Math.abs(end));
      }
      // at rest the stop carries the row's full torque: TORQUE / LIMIT_STIFFNESS rad past the end
      expect(Math.abs(joint.angles[dof] - end)).toBeLessThan((1.5 * TORQUE) / LIMIT_STIFFNESS);
      // measured: 2.1 deg past the end at the worst, the rotor meeting the stop at some 60 rad/s
      expect(worst).toBeLessThan(3 * DEG);
    }
  });

  it('leaves the dof alone inside its range, and leaves unranged dofs alone', () => {
    const { physics, joint } = rotor(kind, dof, [-20 * DEG, 30 * DEG]);
    joint.targets[dof] = 25 * DEG;
    const other = (dof + 1) % joint.dofAxes.length;
    if (other !== dof) joint.targets[other] = 60 * DEG;
    for (let i = 0; i < 1000; i++) physics.step();
    expect(joint.angles[dof]).toBeCloseTo(25 * DEG, 3);
    if (other !== dof) expect(joint.angles[other]).toBeCloseTo(60 * DEG, 2);
  });
});
