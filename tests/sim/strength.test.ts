/**
 * The diver's legs push as muscles do: a takeoff drives the hips, knees and ankles with at most
 * their strength (the table's maxTorque), falling off with the speed they turn at (maxSpeed), and
 * a maximal jump from a settled crouch leaves the platform at a trained jumper's speed, all of it
 * from the soles on the platform's top, within what legs can push.
 */
import { describe, expect, it } from 'vitest';
import { DiveSimulation } from '../../src/sports/diving/simulation';
import { DIVER } from '../../src/sports/diving/diver';
import { simulateMotion } from '../../src/analysis/motionRun';
import { motionOfSport, parseMotion } from '../../src/motion/document';

const parseDivingMotion = (input: unknown) => motionOfSport(parseMotion(input), 'diving');

/** A back takeoff at full effort from a crouch that has settled (0.5 s after it began). */
const MAXIMAL_JUMP = [
  { t: 0, action: 'stand-backward', x: 0.3, y: 0.4 },
  { t: 0.6, action: 'crouch-arms-down', x: 0.53, y: 0.05 },
  { t: 1.1, action: 'takeoff-backward', x: 0.46, y: 1 },
  { t: 1.9, action: 'straight-extend', x: 0.3, y: 0.5 },
] as const;

interface Peak {
  /** N m, the largest torque over the takeoff */
  torque: number;
  /** the largest torque pushing the way the joint turns, over what the torque-velocity line allows */
  overLine: number;
}

function takeoffTorques(): Map<string, Peak> {
  const [first, ...rest] = MAXIMAL_JUMP;
  const sim = new DiveSimulation(5, first);
  sim.apply(first.action, first.x, first.y);
  const peaks = new Map<string, Peak>();
  const stepTo = (t: number, measure: boolean) => {
    while (sim.stepCount < Math.round(t / sim.physics.h)) {
      sim.step();
      if (!measure) continue;
      for (const dof of sim.character.dofs) {
        const spec = DIVER.joints.flatMap((j) => j.dofs).find((d) => dof.name.endsWith(`.${d.axis}`));
        if (!spec || !Number.isFinite(dof.maxSpeed)) continue;
        const row = dof.joint.pdRows[dof.index];
        const torque = row.multiplier;
        const speed = row.computeGW();
        const line = dof.maxTorque * Math.max(0, 1 - Math.abs(speed) / dof.maxSpeed);
        const pushing = Math.sign(torque) === Math.sign(speed);
        const peak = peaks.get(dof.name) ?? { torque: 0, overLine: -Infinity };
        peak.torque = Math.max(peak.torque, Math.abs(torque));
        if (pushing) peak.overLine = Math.max(peak.overLine, Math.abs(torque) - line);
        peaks.set(dof.name, peak);
      }
    }
  };
  stepTo(rest[0].t, false);
  sim.apply(rest[0].action, rest[0].x, rest[0].y);
  stepTo(rest[1].t, false);
  sim.apply(rest[1].action, rest[1].x, rest[1].y);
  stepTo(rest[1].t + 0.3, true);
  return peaks;
}

describe('strength', () => {
  const limited = DIVER.joints.flatMap((j) =>
    j.dofs
      .filter((d) => d.maxTorque !== undefined)
      .flatMap((d) =>
        (j.sided ? ['L', 'R'] : ['']).map(
          (s) => [`${j.name}${s}.${d.axis}`, d.maxTorque!, d.maxSpeed] as const,
        ),
      ),
  );

  it('the legs and the trunk have a strength, and the legs a speed', () => {
    expect(limited.map(([name]) => name).sort()).toEqual(
      ['ankleL.x', 'ankleR.x', 'hipL.x', 'hipR.x', 'kneeL.x', 'kneeR.x', 'waist.x'].sort(),
    );
    expect(limited.filter(([, , speed]) => speed !== undefined).map(([name]) => name)).toHaveLength(6);
  });

  it('a maximal takeoff drives each leg joint within its strength and its torque-velocity line', () => {
    const peaks = takeoffTorques();
    expect([...peaks.keys()].sort()).toEqual(
      ['ankleL.x', 'ankleR.x', 'hipL.x', 'hipR.x', 'kneeL.x', 'kneeR.x'].sort(),
    );
    for (const [name, strength] of limited) {
      const peak = peaks.get(name);
      if (!peak) continue;
      expect(peak.torque, name).toBeLessThanOrEqual(strength * (1 + 1e-9));
      // the implicit row meets the line at the solver's end velocity; read after the whole step
      // (the rotation step turns the joint's axis a little), within 2 % of the strength
      expect(peak.overLine, name).toBeLessThan(0.02 * strength);
    }
    // the knees push with most of their strength (229 N m: the activation is still rising as they
    // speed up), so the strength, not a gain, bounds the push
    expect(peaks.get('kneeL.x')!.torque).toBeGreaterThan(0.7 * 300);
  });

  it('a maximal jump from a settled crouch leaves at a jumper’s speed, from the soles, within 5 body weights', () => {
    const doc = parseDivingMotion({
      version: 3,
      sport: 'diving',
      environment: { platform: 5 },
      meta: {},
      events: MAXIMAL_JUMP,
    });
    const takeoff = simulateMotion(doc).report.takeoff!;
    expect(takeoff.verticalSpeed).toBeGreaterThan(2.8);
    expect(takeoff.verticalSpeed).toBeLessThan(3.5);
    expect(takeoff.rise).toBeGreaterThan(0.4);
    expect(takeoff.peakForce).toBeLessThan(5);
    expect(takeoff.soleVerticalShare).toBeCloseTo(1, 3);
    expect(takeoff.hop).toBe(0);
  });
});
