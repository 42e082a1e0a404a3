/**
 * The skier of tables A.3 and A.4: the welded lower leg, boot and ski carry the sum of the table's
 * parts (mass, centre of mass, full inertia tensor, checked against a sum written out here entry by
 * entry, not the builder's own function), the character has the thesis's 13 segments in 11 bodies
 * and 22 internal dofs, and every dof's gains in every phase are A.4's.
 */
import { describe, expect, it } from 'vitest';
import { Box, Quaternion, Sphere, Vec3 } from 'cannon-es';
import { buildCharacter, placeCharacter, tableOrientation } from '../../../src/sim/character/build';
import { maxJointSeparation } from '../../../src/sim/character/measure';
import { PHASES } from '../../../src/sim/character/table';
import { DIVER } from '../../../src/sports/diving/diver';
import {
  SKI_BASE,
  SKI_BASE_SHAPES,
  SKI_CENTER,
  SKI_HALF,
  SKIER,
  SKIER_GAINS,
  SKIER_SEGMENTS,
} from '../../../src/sports/aerials/skier';
import { SKIER_BALANCE, SKIER_LANDMARKS } from '../../../src/sports/aerials/landmarks';
import { SKIER_POSES, skierPose } from '../../../src/sports/aerials/pose';

/** Table A.3, left leg, typed in again: [mass kg, com m, principal inertia kg m^2], the shin square to the ski */
const A3: readonly (readonly [number, readonly number[], readonly number[]])[] = [
  [4.16, [0.086, -0.663, 0.025], [0.0522, 0.0069, 0.0522]], // shin (A.1, "as the diver")
  [2.34, [0.086, -0.891, 0.083], [0.0141, 0.0147, 0.0044]], // foot with boot
  [1.8, [0.086, -0.952, 0.094], [0.3376, 0.3394, 0.002]], // ski
];
/** the boot's forward lean (15 deg), the knee (y -0.475) and the ankle (y -0.85) it turns the shin about */
const LEAN = (15 * Math.PI) / 180;
const KNEE_Y = -0.475;
const SHIN_LENGTH = 0.375;

/**
 * The sum by hand, the shin leaned: its centre turned forward about the knee, its tensor R I R^T
 * (a y-z entry of its own), the boot and ski moved with the ankle (back L sin, up L (1 - cos));
 * then m = 8.3 kg, the COM, and I = sum(I_p + m (|d|^2 E - d d^T)) with every part's x offset
 * from the COM zero (all at x = 0.086), so only the y-z product survives.
 */
function byHand() {
  const [c, s] = [Math.cos(LEAN), Math.sin(LEAN)];
  const parts = A3.map(([mi, com, I], k) => {
    if (k === 0) {
      const dy = com[1] - KNEE_Y;
      const dz = com[2] - 0.025;
      const leaned = [com[0], KNEE_Y + dy * c - dz * s, 0.025 + dy * s + dz * c];
      return {
        mi,
        com: leaned,
        I: [I[0], c * c * I[1] + s * s * I[2], s * s * I[1] + c * c * I[2]],
        yz: s * c * (I[1] - I[2]),
      };
    }
    const moved = [com[0], com[1] + SHIN_LENGTH * (1 - c), com[2] - SHIN_LENGTH * s];
    return { mi, com: moved, I: [...I], yz: 0 };
  });
  const m = parts.reduce((sum, p) => sum + p.mi, 0);
  const y = parts.reduce((sum, p) => sum + p.mi * p.com[1], 0) / m;
  const z = parts.reduce((sum, p) => sum + p.mi * p.com[2], 0) / m;
  let xx = 0;
  let yy = 0;
  let zz = 0;
  let yz = 0;
  for (const p of parts) {
    const dy = p.com[1] - y;
    const dz = p.com[2] - z;
    xx += p.I[0] + p.mi * (dy * dy + dz * dz);
    yy += p.I[1] + p.mi * dz * dz;
    zz += p.I[2] + p.mi * dy * dy;
    yz += p.yz - p.mi * dy * dz;
  }
  return { m, com: [0.086, y, z], I: [xx, yy, zz, 0, 0, yz] };
}

/** The tensor of a body in the table's axes: R diag(inertia) R^T with R the body's frame (table from body). */
function tableTensor(q: Quaternion, moments: Vec3): number[] {
  const axes = [new Vec3(1, 0, 0), new Vec3(0, 1, 0), new Vec3(0, 0, 1)].map((a) => q.vmult(a));
  const m = [moments.x, moments.y, moments.z];
  const at = (r: 'x' | 'y' | 'z', c: 'x' | 'y' | 'z') => axes.reduce((s, a, j) => s + m[j] * a[r] * a[c], 0);
  return [at('x', 'x'), at('y', 'y'), at('z', 'z'), at('x', 'y'), at('x', 'z'), at('y', 'z')];
}

describe('the skier (tables A.3, A.4)', () => {
  const skier = buildCharacter(SKIER, 0.001);

  it('welds each lower leg, boot and ski into one body with the sum of their mass, centre of mass and tensor', () => {
    const expected = byHand();
    // the numbers themselves, so a change of table shows here: 8.3 kg, y -0.78037 m, z -0.01648 m,
    // and the tensor's y-z entry -0.0032 kg m^2 (with the shin square to the ski it was +0.0338:
    // the ski and boot lay below and ahead of the welded COM, the shin above and behind it; the
    // leaned shin is ahead of it above, and its own tensor's entry, -0.0113, adds the other way)
    expect(expected.m).toBeCloseTo(8.3, 12);
    expect(expected.com[1]).toBeCloseTo(-0.78037, 5);
    expect(expected.com[2]).toBeCloseTo(-0.016484, 5);
    expect(expected.I[5]).toBeCloseTo(-0.00324, 5);
    for (const side of ['L', 'R'] as const) {
      const link = skier.linkByName.get(`ski${side}`)!;
      const mirror = side === 'L' ? 1 : -1;
      expect(link.mass).toBeCloseTo(expected.m, 12);
      expect(link.body.mass).toBeCloseTo(expected.m, 12);
      expect(link.com[0]).toBeCloseTo(mirror * expected.com[0], 12);
      expect(link.com[1]).toBeCloseTo(expected.com[1], 12);
      expect(link.com[2]).toBeCloseTo(expected.com[2], 12);
      // the body is simulated in a rotated principal frame: its diagonal inertia, turned back into
      // the table's axes, is the full tensor (mirroring leaves the y-z product as it is)
      expect(link.frame).not.toBeNull();
      const got = tableTensor(link.frame!, link.body.inertia);
      for (let k = 0; k < 6; k++) expect(got[k]).toBeCloseTo(expected.I[k], 10);
      // cannon holds only a diagonal inertia: the body's must be the principal moments
      expect(link.body.invInertia.x).toBeCloseTo(1 / link.body.inertia.x, 10);
    }
  });

  it('is the thesis 13 segments in 11 bodies, with 22 internal degrees of freedom', () => {
    expect(Object.keys(SKIER_SEGMENTS)).toHaveLength(13);
    // the diver's 13 links are the segments, and each segment lives in one of the skier's bodies
    expect(Object.keys(SKIER_SEGMENTS).sort()).toEqual(
      buildCharacter(DIVER, 0.001)
        .links.map((l) => l.name)
        .sort(),
    );
    for (const body of Object.values(SKIER_SEGMENTS)) expect(skier.linkByName.has(body)).toBe(true);
    expect(skier.links).toHaveLength(11);
    expect(skier.dofs).toHaveLength(22);
    expect(skier.dofs.filter((d) => d.name.startsWith('ankle'))).toHaveLength(0);
    expect(skier.dofs.filter((d) => d.name.startsWith('knee')).map((d) => d.name)).toEqual([
      'kneeL.x',
      'kneeR.x',
    ]);
    // total mass: the diver's 89.57 kg, each foot 1 kg heavier in its boot (2.34 kg) and a 1.8 kg
    // ski under it: 95.17 kg
    expect(skier.totalMass).toBeCloseTo(95.17, 10);
  });

  it('has the gains of table A.4 in every phase, as data', () => {
    for (const dof of skier.dofs) {
      const key = dof.name.replace(/[LR]?\./, '.');
      const row = SKIER_GAINS[key];
      expect(row, dof.name).toBeDefined();
      for (const phase of PHASES) {
        expect(dof.gains[phase].kp).toBe(row[phase][0]);
        expect(dof.gains[phase].kd).toBe(row[phase][1]);
      }
    }
    // a few entries read off the table itself
    const g = (name: string) => skier.dofByName.get(name)!.gains;
    expect(g('hipL.x').stance).toEqual({ kp: 4000, kd: 60 });
    expect(g('hipR.x').takeoff).toEqual({ kp: 1275, kd: 60 });
    expect(g('kneeL.x').landing).toEqual({ kp: 400, kd: 60 });
    expect(g('hipL.z').flight).toEqual({ kp: 900, kd: 30 });
    expect(g('waist.y').takeoff).toEqual({ kp: 3000, kd: 100 });
    expect(g('waist.y').stance).toEqual({ kp: 2000, kd: 100 });
    expect(g('neck.x').stance).toEqual({ kp: 200, kd: 20 });
    expect(g('elbowR.x').landing).toEqual({ kp: 20, kd: 1 });
  });

  it('names its landmarks and balance dofs among its links and dofs', () => {
    for (const name of [SKIER_LANDMARKS.root, SKIER_LANDMARKS.head, ...SKIER_LANDMARKS.supports])
      expect(skier.linkByName.has(name), name).toBe(true);
    for (const name of [...SKIER_BALANCE.hipsPitch!, ...SKIER_BALANCE.hipsRoll])
      expect(skier.dofByName.has(name), name).toBe(true);
    expect(SKIER_BALANCE.anklesPitch).toBeNull();
  });

  it('places its poses with the skis under the boots, square to the shins', () => {
    for (const pose of Object.values(SKIER_POSES)) {
      placeCharacter(skier, new Vec3(0, 1, 0), new Quaternion(), skierPose(pose));
      expect(maxJointSeparation(skier)).toBeLessThan(1e-9);
      // the ski's table axes turn with the knee and hip only: it points where the shin's are square to
      const ski = skier.linkByName.get('skiL')!;
      const q = tableOrientation(ski, new Quaternion());
      const along = q.vmult(new Vec3(0, 0, 1));
      const rad = Math.PI / 180;
      const pitch = Math.atan2(-along.y, along.z);
      expect(pitch).toBeCloseTo((pose.knee - pose.hip) * rad, 9);
    }
  });

  it('rests each ski on spheres along its base, its box drawn but never colliding', () => {
    placeCharacter(skier, new Vec3(0, 0, 0), new Quaternion(), {});
    for (const side of ['L', 'R']) {
      const body = skier.linkByName.get(`ski${side}`)!.body;
      const boxes = body.shapes.filter((s): s is Box => s instanceof Box);
      const ski = boxes.filter((b) => Math.abs(b.halfExtents.z - SKI_HALF[2]) < 1e-12);
      expect(ski).toHaveLength(1);
      expect(ski[0].collisionFilterMask).toBe(0);
      // the shin and the boot collide
      for (const b of boxes) if (b !== ski[0]) expect(b.collisionFilterMask).not.toBe(0);
      const spheres = body.shapes
        .map((shape, i) => ({ shape, i }))
        .filter((x): x is { shape: Sphere; i: number } => x.shape instanceof Sphere);
      expect(spheres).toHaveLength(10);
      // the spheres are the shapes the analysis reads as the ski on the snow
      expect(spheres.map((x) => x.i)).toEqual(SKI_BASE_SHAPES);
      const z: number[] = [];
      for (const { shape, i } of spheres) {
        // the pelvis's centre of mass at the origin, unturned: the world frame is the table's
        const centre = body.pointToWorldFrame(body.shapeOffsets[i]);
        expect(centre.y - shape.radius).toBeCloseTo(SKI_BASE, 12);
        z.push(centre.z);
      }
      // from the tail to the tip, within the ski's length
      expect(Math.min(...z)).toBeGreaterThan(SKI_CENTER[2] - SKI_HALF[2]);
      expect(Math.max(...z)).toBeLessThan(SKI_CENTER[2] + SKI_HALF[2]);
      expect(Math.max(...z) - Math.min(...z)).toBeGreaterThan(1.4);
    }
  });
});
