/**
 * The rider's air off the lip, with the air drag off: ridden straight at the thesis pipe's right
 * wall at 10 m/s, the takeoff pressed 2 m up it, the back grab in the air. Gravity exerts no
 * torque about the centre of mass and the joints' torques are internal, so in the air the angular
 * momentum about the COM stays what it was as the board left the snow, and the COM flies a
 * parabola, whatever the grab does to the body (physics notes 11; the skier's skierFlight.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { angularMomentum, centerOfMass } from '../../../src/sim/character/measure';
import { GRAVITY } from '../../../src/sim/world';
import { Ride } from '../../../src/sports/halfpipe/ride';
import { SNOWBOARDER_POSES, snowboarderPose } from '../../../src/sports/halfpipe/pose';

/** whether any part of the rider touched the snow in the last step */
const touching = (r: Ride) => r.physics.world.contacts.some((c) => r.terrain.contact.entryOf(c) >= 0);

describe('the air off the lip, without drag', () => {
  it('leaves the lip, keeps its angular momentum about the COM and flies a parabola through a grab', () => {
    const r = new Ride(
      'thesis',
      { along: 5, across: 0, headingDeg: -88, speed: 10 },
      snowboarderPose(SNOWBOARDER_POSES.riding),
    );
    r.drag.dragArea = 0;
    r.apply('crouch-left', 0, 0.5);
    const at = new Vec3();
    let tookOff = false;
    let airSteps = 0;
    while (r.physics.time < 3 && airSteps < 20) {
      r.step();
      r.boardInPipe(at);
      if (!tookOff && at.y > 2) {
        // waist straight (x 0.25 of -20..60 deg), the pose reached in 0.18 s (pressed 2.5 m up, as
        // before the takeoff held the lean the rider has, the board came back onto the lip 0.05 s
        // after leaving it)
        r.apply('takeoff', 0.25, 0.2);
        tookOff = true;
      }
      // in the air above the lip (the board may lose the snow for a few steps lower on the wall)
      airSteps = at.y > r.pipe.lipHeight && !touching(r) ? airSteps + 1 : 0;
    }
    expect(r.fall).toBeNull();
    expect(airSteps).toBe(20);
    r.apply('grab-back', 0, 0.5);
    const L0 = angularMomentum(r.character, new Vec3());
    const c0 = centerOfMass(r.character, new Vec3(), new Vec3());
    const v0 = new Vec3();
    centerOfMass(r.character, new Vec3(), v0);
    const t0 = r.physics.time;
    const lipHeight = r.pipe.lipHeight;
    let amplitude = -Infinity;
    let worstL = 0;
    let worstV = 0;
    const v = new Vec3();
    for (;;) {
      r.step();
      if (touching(r) || r.physics.time > t0 + 3) break;
      const L = angularMomentum(r.character, new Vec3());
      worstL = Math.max(worstL, L.vsub(L0).length());
      centerOfMass(r.character, new Vec3(), v);
      const dt = r.physics.time - t0;
      worstV = Math.max(worstV, v.vsub(new Vec3(v0.x, v0.y - GRAVITY * dt, v0.z)).length());
      r.boardInPipe(at);
      amplitude = Math.max(amplitude, at.y - lipHeight);
    }
    // measured: 1.07 s in the air, the board's centre 0.88 m above the lip at the top; L0 31.3
    // N m s; its drift 5.6e-13 N m s, the COM's velocity within 8.5e-14 m/s of the parabola's
    expect(r.physics.time - t0).toBeGreaterThan(1);
    expect(amplitude).toBeGreaterThan(0.5);
    expect(c0.y).toBeGreaterThan(0);
    expect(worstL / L0.length()).toBeLessThan(1e-9);
    expect(worstV).toBeLessThan(1e-9);
  });
});
