/** The diver built from tables A.1/A.2: mass, centre of mass and inertia equal the tables' sums. */
import { describe, expect, it } from 'vitest';
import { Quaternion, Vec3 } from 'cannon-es';
import { buildCharacter, placeCharacter } from '../../src/sim/character/build';
import { centerOfMass } from '../../src/sim/character/measure';
import { DIVER } from '../../src/sports/diving/diver';

/** Every part of table A.1, both sides, as written (no welding). */
function tableParts() {
  return DIVER.links.flatMap((l) =>
    l.parts.flatMap((p) => (l.sided ? [p, { ...p, com: [-p.com[0], p.com[1], p.com[2]] as const }] : [p])),
  );
}

describe('the diver model', () => {
  const character = buildCharacter(DIVER, 0.001);
  placeCharacter(character, new Vec3(0, 0, 0), new Quaternion(), {});

  it('has 13 links, 12 joints and 26 internal degrees of freedom', () => {
    expect(character.links).toHaveLength(13);
    expect(character.joints).toHaveLength(12);
    expect(character.dofs).toHaveLength(26);
  });

  it('weighs 89.57 kg, as table A.1 is written', () => {
    expect(character.totalMass).toBeCloseTo(89.57, 10);
  });

  it('has its centre of mass where the table parts put it', () => {
    const parts = tableParts();
    const m = parts.reduce((s, p) => s + p.mass, 0);
    const expected = [0, 1, 2].map((k) => parts.reduce((s, p) => s + p.mass * p.com[k], 0) / m);
    const c = centerOfMass(character, new Vec3());
    expect(c.x).toBeCloseTo(expected[0], 12);
    expect(c.y).toBeCloseTo(expected[1], 12);
    expect(c.z).toBeCloseTo(expected[2], 12);
  });

  it('has the inertia about the centre of mass of the table parts (parallel-axis sums)', () => {
    const parts = tableParts();
    const m = parts.reduce((s, p) => s + p.mass, 0);
    const c = [0, 1, 2].map((k) => parts.reduce((s, p) => s + p.mass * p.com[k], 0) / m);
    const expected = [0, 1, 2].map((k) =>
      parts.reduce((s, p) => {
        const d = p.com.map((v, i) => v - c[i]);
        return s + p.inertia[k] + p.mass * (d[0] ** 2 + d[1] ** 2 + d[2] ** 2 - d[k] ** 2);
      }, 0),
    );
    const cc = centerOfMass(character, new Vec3());
    const actual = [0, 1, 2].map((k) =>
      character.links.reduce((s, l) => {
        const p = l.body.position;
        const d = [p.x - cc.x, p.y - cc.y, p.z - cc.z];
        return s + l.inertia[k] + l.mass * (d[0] ** 2 + d[1] ** 2 + d[2] ** 2 - d[k] ** 2);
      }, 0),
    );
    for (let k = 0; k < 3; k++) expect(actual[k]).toBeCloseTo(expected[k], 10);
    // and each body carries the table's inertia, not cannon's bounding-box estimate
    const chest = character.linkByName.get('chest')!.body;
    expect([chest.inertia.x, chest.inertia.y, chest.inertia.z]).toEqual([0.5282, 0.1645, 0.5829]);
  });

  it('mirrors the right side: the torque limit is kp and gains come from the table per phase', () => {
    const ankle = character.dofByName.get('ankleR.x')!;
    expect(ankle.gains.stance).toEqual({ kp: 1275, kd: 60 });
    expect(ankle.gains.flight).toEqual({ kp: 120, kd: 12 });
    const hipL = character.linkByName.get('thighL')!.body.position;
    const hipR = character.linkByName.get('thighR')!.body.position;
    expect(hipR.x).toBeCloseTo(-hipL.x, 12);
  });
});
