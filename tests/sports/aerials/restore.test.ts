/**
 * The hip strategy keeps its state (the hips' offsets it has integrated) in the pose controller's
 * offsets, which the pose's snapshot holds: a skier restored from a snapshot taken while the hips
 * are still moving the COM goes on bit for bit as the one that was never stopped, as offline
 * resimulation needs.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { centerOfMass } from '../../../src/sim/character/measure';
import { readBodyStates, writeBodyStates } from '../../../src/sim/snapshot';
import { STATE_STRIDE } from '../../../src/sim/recording';
import { SKIER_POSES } from '../../../src/sports/aerials/pose';
import { skierArena, type SkierArena } from './arena';

/** the COM 4.6 cm behind the boots at the start: the hips are still leaning it at 0.4 s */
const BEHIND = { ...SKIER_POSES.standing, hip: 20 };

const run = (arena: SkierArena, steps: number) => {
  for (let i = 0; i < steps; i++) arena.physics.step();
};

function snapshot(arena: SkierArena) {
  const bodies = arena.character.links.map((l) => l.body);
  const states = new Float64Array(STATE_STRIDE * bodies.length);
  writeBodyStates(bodies, states);
  return {
    step: arena.physics.stepCount,
    states,
    pose: arena.pose.snapshot(),
    angles: arena.character.joints.map((j) => Float64Array.from(j.angles)),
    friction: arena.friction.map((f) => ({ normalForce: f.normalForce, touching: f.touching })),
  };
}

function restore(arena: SkierArena, s: ReturnType<typeof snapshot>): void {
  arena.physics.stepCount = s.step;
  readBodyStates(
    arena.character.links.map((l) => l.body),
    s.states,
  );
  arena.character.joints.forEach((j, i) => j.angles.set(s.angles[i]));
  arena.pose.restore(s.pose);
  s.friction.forEach((f, i) => Object.assign(arena.friction[i], f));
}

describe('the hip strategy restored from a snapshot', () => {
  it('goes on exactly as the run that was never stopped', () => {
    const straight = skierArena(BEHIND, 0, false);
    run(straight, 400);
    const taken = snapshot(straight);
    const hip = straight.character.dofByName.get('hipL.x')!;
    // the strategy is mid-way: its offset is neither zero nor at its reach
    const offset = taken.pose.offsets[straight.character.dofs.indexOf(hip)];
    expect(Math.abs(offset)).toBeGreaterThan(0.02);
    expect(Math.abs(offset)).toBeLessThan(0.3);
    run(straight, 600);
    const restored = skierArena(SKIER_POSES.inrun, 0, false);
    restore(restored, taken);
    run(restored, 600);
    const a = centerOfMass(straight.character, new Vec3());
    const b = centerOfMass(restored.character, new Vec3());
    expect([b.x, b.y, b.z]).toEqual([a.x, a.y, a.z]);
    expect(Array.from(restored.pose.offsets)).toEqual(Array.from(straight.pose.offsets));
  });
});
