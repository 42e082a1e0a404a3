/**
 * Physical honesty in flight: with joints moving, angular momentum about the centre of mass stays
 * constant, the centre of mass follows a parabola and the joints stay together; a passive linkage
 * also keeps its kinetic energy about the centre of mass.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import {
  angularMomentum,
  centerOfMass,
  kineticEnergyAboutCom,
  maxJointSeparation,
} from '../../src/sim/character/measure';
import { GRAVITY } from '../../src/sim/world';
import { divingPose } from '../../src/sports/diving/pose';
import { fitParabola, flyingDiver } from './helpers';

const tuck = divingPose({ hip: 130, knee: 140, waist: 20, arms: { plane: -90, elevation: -20, elbow: 90 } });
const straight = divingPose({ hip: 0, knee: 0, waist: 0, arms: { plane: -90, elevation: 90, elbow: 0 } });

function fly(seconds: number, setup: ReturnType<typeof flyingDiver>) {
  const { physics, character } = setup;
  const L0 = angularMomentum(character, new Vec3()).clone();
  const E0 = kineticEnergyAboutCom(character);
  const ts: number[] = [];
  const com: Vec3[] = [];
  let worstL = 0;
  let worstE = 0;
  let worstSeparation = 0;
  const L = new Vec3();
  while (physics.time < seconds - 1e-9) {
    physics.step();
    worstL = Math.max(worstL, angularMomentum(character, L).vsub(L0).length() / L0.length());
    worstE = Math.max(worstE, Math.abs(kineticEnergyAboutCom(character) - E0) / E0);
    worstSeparation = Math.max(worstSeparation, maxJointSeparation(character));
    ts.push(physics.time);
    com.push(centerOfMass(character, new Vec3()));
  }
  return { worstL, worstE, worstSeparation, ts, com };
}

describe('free flight', () => {
  it('tuck to straight: L about the COM within 0.1 %, COM on a parabola within 1 mm, joints < 0.5 mm', () => {
    const diver = flyingDiver(tuck, new Vec3(7, 0.8, 0.3), new Vec3(0, 4, 1));
    diver.pose.moveTo(straight, 0.4, 0.6);
    const r = fly(2, diver);
    expect(r.worstL).toBeLessThan(0.001);
    expect(r.worstSeparation).toBeLessThan(0.0005);
    for (const axis of ['x', 'y', 'z'] as const) {
      const fit = fitParabola(
        r.ts,
        r.com.map((c) => c[axis]),
      );
      expect(fit.worst).toBeLessThan(0.001);
      expect(2 * fit.c).toBeCloseTo(axis === 'y' ? -GRAVITY : 0, 6);
    }
    // the pose really changed: the diver opened out
    const knee = diver.character.dofByName.get('kneeL.x')!;
    expect(Math.abs(knee.joint.angles[knee.index])).toBeLessThan(0.1);
  });

  it('a passive linkage (all gains 0) keeps L and kinetic energy about the COM within 0.5 %', () => {
    const diver = flyingDiver(
      divingPose({ hip: 40, knee: 60, arms: { elevation: -30 } }),
      new Vec3(5, 2, 1),
      new Vec3(0, 3, 0),
    );
    for (const d of diver.character.dofs) d.joint.setGains(d.index, 0, 0, 0, diver.physics.h);
    const r = fly(2, diver);
    expect(r.worstL).toBeLessThan(0.005);
    expect(r.worstE).toBeLessThan(0.005);
    expect(r.worstSeparation).toBeLessThan(0.0005);
  });
});
