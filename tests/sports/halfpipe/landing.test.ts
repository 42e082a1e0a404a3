/**
 * The straight air's landing (issue 11 item 1), on the engine's own run (crouch left y 0: the COM
 * held 0.15 m towards the tail; takeoff at 0.78 s, x 0.5, y 0.2): how the rider leaves the lip and
 * how the landing sets the board for the wall in the air.
 * - The takeoff holds no toe-heel lean (actions.ts TAKEOFF_BALANCE): leaning for the wall's load up
 *   to the lip turned the rider over its toes in the air (the board's toe axis 46 deg into the wall
 *   as it came back to the lip); without the lean it comes back square.
 * - The landing's attitude in the air (balance.ts attitude): the board flat to the snow ahead and
 *   heading along the rider's motion at the touchdown; then only the board touches the snow for
 *   the second after it. Not yet a landing: the rider leans up to 82 deg from the board's normal
 *   (towards the tail) as it rides down the wall, past analysis.ts's UPRIGHT_LIMIT.
 */
import { describe, expect, it } from 'vitest';
import { Vec3 } from 'cannon-es';
import { centerOfMass } from '../../../src/sim/character/measure';
import { HALFPIPE_ENGINE, type HalfpipeReport } from '../../../src/sports/halfpipe/engine';
import { pipeFrame } from '../../../src/sports/halfpipe/pipe';
import { HalfpipeSimulation } from '../../../src/sports/halfpipe/simulation';

const DEG = 180 / Math.PI;

/** the snow's normal across the section under a point, the section read within the lips */
function snowNormal(s: HalfpipeSimulation, at: Vec3): Vec3 {
  const pipe = s.ride.pipe;
  const local = pipeFrame(pipe.spec).conjugate().vmult(at);
  const [ns, ny] = pipe.chain.normalAt(Math.max(-pipe.lip, Math.min(pipe.lip, local.z)));
  return pipeFrame(pipe.spec).vmult(new Vec3(0, ny, ns));
}

function straightAir(): HalfpipeSimulation {
  const s = new HalfpipeSimulation('thesis', { t: 0, action: 'crouch-left', x: 0, y: 0 });
  return s;
}

/** deg: the board's toe axis out of the wall's plane as the board comes back down past the lip */
function tiltBackAtTheLip(leanInTakeoff: boolean): number {
  const s = straightAir();
  let top = 0;
  while (s.time < 3) {
    if (s.stepCount === 780) {
      s.apply('takeoff', 0.5, 0.2);
      // the takeoff's balance as it was: leaning where the rider balances on the wall
      if (leanInTakeoff) s.ride.balance.settings = { lean: 0, noseTail: 0 };
    }
    s.step();
    const height = s.ride.boardInPipe().y;
    top = Math.max(top, height);
    if (top > s.ride.pipe.lipHeight + 0.1 && height < s.ride.pipe.lipHeight) {
      const toe = s.ride.board.quaternion.vmult(new Vec3(0, 0, 1));
      return Math.asin(toe.dot(snowNormal(s, s.ride.board.position))) * DEG;
    }
  }
  throw new Error('the rider did not come back to the lip');
}

describe('the straight air', () => {
  it('leaves the lip square to the wall when the takeoff holds no lean', () => {
    // measured (scratch, the same run): 0 deg without the lean, -46 with it
    expect(Math.abs(tiltBackAtTheLip(false))).toBeLessThan(12);
    expect(Math.abs(tiltBackAtTheLip(true))).toBeGreaterThan(30);
  });

  it('meets the wall with the board set for it in the air, and only the board touches the snow', () => {
    const run = (air: boolean) => {
      const s = straightAir();
      let touchdown: { board: number; heading: number } | null = null;
      while (!s.finished && s.time < 5) {
        if (s.stepCount === 780) s.apply('takeoff', 0.5, 0.2);
        if (s.stepCount === 1400) {
          s.apply('landing', 0.3, 0.5);
          if (!air) s.ride.balance.settings.air = false;
        }
        s.step();
        if (touchdown === null && s.moments.touchdown !== null) {
          const b = s.ride.board;
          const up = b.quaternion.vmult(new Vec3(0, 1, 0));
          const v = new Vec3();
          centerOfMass(s.character, new Vec3(), v);
          const across = b.quaternion.vmult(new Vec3(0, 0, 1)).dot(v);
          const along = b.quaternion.vmult(new Vec3(1, 0, 0)).dot(v);
          touchdown = {
            board: Math.acos(up.dot(snowNormal(s, b.position))) * DEG,
            heading: Math.atan2(Math.abs(across), Math.abs(along)) * DEG,
          };
        }
      }
      const report = HALFPIPE_ENGINE.report(s.recording, { pipe: 'thesis' }, 1, 0) as HalfpipeReport;
      return { touchdown: touchdown!, report };
    };
    const set = run(true);
    const unset = run(false);
    // measured: the board 13.4 deg from the snow and heading 3.6 deg from the motion, against 32.5
    // and 11.6 with the balance off in the air (which sat down 0.35 s after the touchdown)
    expect(set.touchdown.board).toBeLessThan(20);
    expect(set.touchdown.heading).toBeLessThan(8);
    expect(unset.touchdown.board).toBeGreaterThan(25);
    expect(set.report.code).toBe('straight-air');
    expect(set.report.crashPart).toBeNull();
    expect(set.report.problemKind).toBe('off-the-board');
    expect(unset.report.problemKind).toBe('crash');
  });
});
