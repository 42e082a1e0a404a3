import { describe, expect, it } from 'vitest';
import { jumpCodeText, readJump, type FlightSample } from '../../../src/sports/aerials/jumpRecognition';

/** A flight of `duration` s in 1 ms samples: somersault and twist as functions of the fraction u in [0,1]. */
function flight(
  duration: number,
  somersault: (u: number) => number,
  twist: (u: number) => number,
  pose: (u: number) => { hip: number; knee: number } = () => ({ hip: 180, knee: 0 }),
): FlightSample[] {
  const n = Math.round(duration * 1000);
  return Array.from({ length: n + 1 }, (_, i) => {
    const u = i / n;
    return { t: u * duration, somersault: somersault(u), twist: twist(u), ...pose(u) };
  });
}
const TURN = 2 * Math.PI;
const tuckIn = (a: number, b: number) => (u: number) =>
  u > a && u < b ? { hip: 60, knee: 120 } : { hip: 180, knee: 0 };

describe('reading an aerial jump', () => {
  it('reads a back lay-tuck-lay: the tuck held in the second somersault', () => {
    const read = readJump(
      flight(
        3,
        (u) => -3 * TURN * u,
        () => 0,
        tuckIn(0.4, 0.6),
      ),
    );
    expect(jumpCodeText(read)).toBe('bLTL');
    expect(read.somersaultDegrees).toBeCloseTo(-1080, 6);
  });

  it('reads a back full-full, one twist in each somersault', () => {
    const read = readJump(
      flight(
        2,
        (u) => -2 * TURN * u,
        (u) => 2 * TURN * u,
      ),
    );
    expect(jumpCodeText(read)).toBe('bFF');
    expect(read.somersaults.map((s) => s.halfTwists)).toEqual([2, 2]);
  });

  it('gives a twist that straddles a boundary to the somersault it mostly lies in, the sum kept', () => {
    // a full twist from 0.4 to 0.65 of a double: 0.6 of it in the second somersault
    const twist = (u: number) => TURN * Math.min(1, Math.max(0, (u - 0.4) / 0.25));
    const read = readJump(flight(2, (u) => -2 * TURN * u, twist));
    expect(jumpCodeText(read)).toBe('bLF');
  });

  it('reads a front triple tuck and a front pike double', () => {
    expect(
      jumpCodeText(
        readJump(
          flight(
            3,
            (u) => 3 * TURN * u,
            () => 0,
            tuckIn(0.05, 0.95),
          ),
        ),
      ),
    ).toBe('fTTT');
    const pike = (u: number) => (u > 0.1 && u < 0.9 ? { hip: 80, knee: 5 } : { hip: 180, knee: 0 });
    expect(
      jumpCodeText(
        readJump(
          flight(
            2,
            (u) => 2 * TURN * u,
            () => 0,
            pike,
          ),
        ),
      ),
    ).toBe('fPP');
  });

  it('does not count a position held under 0.15 s', () => {
    // the tuck lasts 0.1 s of a 1 s single
    expect(
      jumpCodeText(
        readJump(
          flight(
            1,
            (u) => -TURN * u,
            () => 0,
            tuckIn(0.45, 0.55),
          ),
        ),
      ),
    ).toBe('bL');
  });

  it('rounds the somersaults to whole turns, and an upright jump has no code', () => {
    expect(
      jumpCodeText(
        readJump(
          flight(
            2,
            (u) => -TURN * 1.8 * u,
            () => 0,
          ),
        ),
      ),
    ).toBe('bLL');
    const upright = readJump(
      flight(
        1.5,
        (u) => 0.3 * u,
        () => 0,
      ),
    );
    expect(upright.code).toBeNull();
    expect(upright.somersaults).toEqual([]);
  });
});
