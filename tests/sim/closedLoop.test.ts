/**
 * The builder is ready for the snowboarder (tables A.5/A.6): both feet fixed to one board make a
 * closed loop, pelvis - left leg - board - right leg - pelvis. Built from the diver's table with
 * the snowboarder's legs, the loop is placed without strain, stays closed while the character
 * spins through the air with its joints moving, and keeps its angular momentum.
 */
import { describe, expect, it } from 'vitest';
import { Quaternion, Vec3 } from 'cannon-es';
import { buildCharacter, placeCharacter } from '../../src/sim/character/build';
import { always, type CharacterTable, type LinkSpec } from '../../src/sim/character/table';
import { angularMomentum, centerOfMass, maxJointSeparation } from '../../src/sim/character/measure';
import { PoseController } from '../../src/sim/control/pose';
import { PhysicsWorld } from '../../src/sim/world';
import { DIVER } from '../../src/sports/diving/diver';

/** Table A.5's splayed legs and board (kg, m, kg m^2); A.6's 1-DOF knee and 3-DOF ankle. */
const legs: Record<string, LinkSpec> = {
  thigh: {
    name: 'thigh',
    sided: true,
    parts: [{ name: 'thigh', mass: 8.35, com: [0.127, -0.234, 0.025], inertia: [0.1654, 0.0176, 0.1662] }],
    shapes: [{ kind: 'box', center: [0.127, -0.234, 0.025], halfExtents: [0.07, 0.2, 0.07] }],
  },
  shin: {
    name: 'shin',
    sided: true,
    parts: [{ name: 'shin', mass: 4.16, com: [0.201, -0.652, 0.025], inertia: [0.0522, 0.0069, 0.0522] }],
    shapes: [{ kind: 'box', center: [0.201, -0.652, 0.025], halfExtents: [0.05, 0.18, 0.05] }],
  },
};
const board: LinkSpec = {
  name: 'board',
  sided: false,
  parts: [
    { name: 'left foot', mass: 2.34, com: [0.233, -0.887, 0.075], inertia: [0.0141, 0.0147, 0.0044] },
    { name: 'right foot', mass: 2.34, com: [-0.233, -0.887, 0.075], inertia: [0.0141, 0.0147, 0.0044] },
    { name: 'snowboard', mass: 3.8, com: [0, -0.95, 0.075], inertia: [0.039, 0.6595, 0.6209] },
  ],
  shapes: [{ kind: 'box', center: [0, -0.95, 0.075], halfExtents: [0.75, 0.01, 0.13] }],
};
const SNOWBOARDER_LIKE: CharacterTable = {
  ...DIVER,
  name: 'snowboarder-like',
  links: [...DIVER.links.filter((l) => l.name !== 'foot').map((l) => legs[l.name] ?? l), board],
  joints: DIVER.joints.map((j) =>
    j.name === 'knee'
      ? { ...j, location: [0.168, -0.468, 0.025], dofs: [{ axis: 'x', gains: always(1275, 60) }] }
      : j.name === 'ankle'
        ? {
            ...j,
            child: 'board',
            location: [0.233, -0.837, 0.025],
            dofs: [
              { axis: 'x', gains: always(170, 17) },
              { axis: 'y', gains: always(50, 5) },
              { axis: 'z', gains: always(80, 8) },
            ],
          }
        : j,
  ),
};

describe('a closed loop (two ankles on one board)', () => {
  it('is placed without strain, stays closed and keeps L while spinning with its knees bending', () => {
    const physics = new PhysicsWorld();
    const character = buildCharacter(SNOWBOARDER_LIKE, physics.h);
    for (const l of character.links) physics.addBody(l.body);
    for (const j of character.joints) physics.world.addConstraint(j);
    expect(character.dofs).toHaveLength(28); // the thesis's count with a 3-DOF hip
    placeCharacter(character, new Vec3(0, 20, 0), new Quaternion(), {});
    expect(maxJointSeparation(character)).toBeLessThan(1e-12);

    const pose = new PoseController(character, physics.h);
    pose.jumpTo({}, 0);
    pose.setPhase('flight');
    physics.addHook(pose);
    // a symmetric knee bend keeps the loop consistent: the board stays level under the pelvis
    const crouch = {
      'hipL.x': 0.6,
      'hipR.x': 0.6,
      'kneeL.x': -1.2,
      'kneeR.x': -1.2,
      'ankleL.x': 0.6,
      'ankleR.x': 0.6,
    };
    pose.moveTo(crouch, 0.3, 0.5);
    const spin = new Vec3(0.5, 2, 0);
    const c = centerOfMass(character, new Vec3());
    for (const l of character.links) {
      l.body.angularVelocity.copy(spin);
      l.body.velocity.copy(spin.cross(l.body.position.vsub(c)));
    }
    const L0 = angularMomentum(character, new Vec3()).clone();
    let worstSeparation = 0;
    let worstL = 0;
    const L = new Vec3();
    while (physics.time < 1.5 - 1e-9) {
      physics.step();
      worstSeparation = Math.max(worstSeparation, maxJointSeparation(character));
      worstL = Math.max(worstL, angularMomentum(character, L).vsub(L0).length() / L0.length());
    }
    expect(worstSeparation).toBeLessThan(0.001);
    expect(worstL).toBeLessThan(0.002);
    // the knees really bent
    const knee = character.dofByName.get('kneeL.x')!;
    expect(knee.joint.angles[knee.index]).toBeCloseTo(-1.2, 1);
  });

  it('refuses a table whose joint comes before the joint that places its parent', () => {
    const physics = new PhysicsWorld();
    const reversed = { ...DIVER, joints: [...DIVER.joints].reverse() };
    const character = buildCharacter(reversed, physics.h);
    expect(() => placeCharacter(character, new Vec3(), new Quaternion(), {})).toThrow(
      /placed by a later joint/,
    );
  });
});
