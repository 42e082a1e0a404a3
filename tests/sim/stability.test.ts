/**
 * Stability: every gain set (phase) and every action at the corners of its button runs 3 s with no
 * NaN and no joint pulled apart by more than 5 mm.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { PHASES } from '../../src/sim/character/table';
import { maxJointSeparation } from '../../src/sim/character/measure';
import { DIVING_ACTIONS, type DivingAction } from '../../src/sports/diving/actions';
import { simulateDive } from '../../src/sports/diving/simulateDive';
import type { DiveEvent } from '../../src/sports/diving/simulation';
import { divingPose } from '../../src/sports/diving/pose';
import { flyingDiver } from './helpers';

const CORNERS = [
  [0, 0],
  [0, 1],
  [1, 0],
  [1, 1],
] as const;

/** A legal way to reach `action`, pressed at (x, y) at 0.9 s (stands at 0). */
function pathTo(action: DivingAction, x: number, y: number): DiveEvent[] {
  const facing = action.id === 'stand-backward' ? 'stand-backward' : 'stand-forward';
  const start: DiveEvent = { t: 0, action: facing, x: 0.5, y: 0.5 };
  const press = (t: number): DiveEvent => ({ t, action: action.id, x, y });
  switch (action.stage) {
    case 'stand':
      return [{ ...start, x, y }];
    case 'crouch':
      return [start, press(0.3)];
    case 'takeoff':
      return [start, { t: 0.3, action: 'crouch-arms-up', x: 0.7, y: 0.2 }, press(0.7)];
    default:
      return [
        start,
        { t: 0.3, action: 'crouch-arms-up', x: 0.7, y: 0.2 },
        { t: 0.7, action: 'takeoff-forward', x: 0.5, y: 0.8 },
        press(0.9),
      ];
  }
}

function finiteState(values: ArrayLike<number>, count: number): boolean {
  for (let i = 0; i < count; i++) if (!Number.isFinite(values[i])) return false;
  return true;
}

describe('stability', () => {
  for (const phase of PHASES) {
    it(`the ${phase} gains hold a moving pose in flight for 3 s`, () => {
      const diver = flyingDiver(divingPose({ hip: 90, knee: 90 }), new Vec3(4, 1, 0.5), new Vec3(0, 5, 0));
      diver.pose.setPhase(phase);
      diver.pose.moveTo(
        divingPose({ hip: -20, knee: 0, waist: -30, arms: { plane: 0, elevation: 90 } }),
        0.5,
        0.3,
      );
      let worst = 0;
      while (diver.physics.time < 3 - 1e-9) {
        diver.physics.step();
        worst = Math.max(worst, maxJointSeparation(diver.character));
      }
      expect(worst).toBeLessThan(0.005);
      expect(diver.character.links.every((l) => Number.isFinite(l.body.position.y))).toBe(true);
    });
  }

  for (const action of DIVING_ACTIONS) {
    it(`"${action.label}" at the four corners of its button: 3 s, no NaN, joints < 5 mm`, () => {
      for (const [x, y] of CORNERS) {
        const run = simulateDive({ platform: 10, events: pathTo(action, x, y) }, { until: 3 });
        const sim = run.simulation;
        const rec = sim.recording;
        expect(rec.duration).toBeCloseTo(3, 6);
        expect(finiteState(rec.states, rec.frameCount * rec.bodies.length * 13)).toBe(true);
        // the largest separation over the run, sampled at every recorded frame
        expect(maxSeparationOverRecording(run)).toBeLessThan(0.005);
      }
    });
  }
});

function maxSeparationOverRecording(run: ReturnType<typeof simulateDive>): number {
  // replay the recorded states into the bodies and measure each joint
  const sim = run.simulation;
  const rec = sim.recording;
  const bodies = sim.character.links.map((l) => l.body);
  let worst = 0;
  for (let f = 0; f < rec.frameCount; f++) {
    bodies.forEach((b, i) => {
      const o = (f * bodies.length + i) * 13;
      b.position.set(rec.states[o], rec.states[o + 1], rec.states[o + 2]);
      b.quaternion.set(rec.states[o + 3], rec.states[o + 4], rec.states[o + 5], rec.states[o + 6]);
    });
    worst = Math.max(worst, maxJointSeparation(sim.character));
  }
  return worst;
}
