/**
 * Builds a character from its table: welds the table's parts into links (mass, centre of mass and
 * inertia combined by the parallel-axis theorem), mirrors the left side into the right, gives each
 * body its principal frame at its centre of mass with the inertia of the table (never cannon's
 * bounding-box guess, physics notes 2), and joins the links with our joints.
 */
import { Body, Box, Quaternion, Sphere, Vec3 } from 'cannon-es';
import { Joint } from '../joints/joint';
import { updateBallRows } from '../joints/ball';
import { updateUniversalRows } from '../joints/universal';
import { updateHingeRows } from '../joints/hinge';
import { composeRotation, type Axis, type Vec3Tuple } from '../rotation';
import type { CharacterTable, DofSpec, LinkSpec, MassPart, Phase } from './table';
import { isPrincipal, principalFrame, weldedMass, type InertiaTensor } from './massProperties';

/** Collision groups: the character touches only the environment, never itself (thesis 5.1). */
export const GROUP_ENVIRONMENT = 1;
export const GROUP_CHARACTER = 2;

const UPDATERS = { ball: updateBallRows, universal: updateUniversalRows, hinge: updateHingeRows } as const;

export interface Link {
  readonly name: string;
  readonly body: Body;
  readonly mass: number;
  /** centre of mass in the table frame (m) */
  readonly com: Vec3Tuple;
  /** principal inertia about the centre of mass (kg m^2), about the body's axes */
  readonly inertia: Vec3Tuple;
  /**
   * the rotation from the body's frame (its principal frame) to the link's table frame, or null
   * when they are the same (every link whose table axes are principal). Code that reads a body's
   * axes as the table's (the joints, placeCharacter) composes it: see tableOrientation.
   */
  readonly frame: Quaternion | null;
  /** half extents of the link's shapes' bounding box in its own frame (m) */
  readonly halfExtents: Vec3Tuple;
}

/** One degree of freedom, addressed as "hipL.x". */
export interface Dof {
  readonly name: string;
  readonly joint: Joint;
  readonly index: number;
  readonly axis: Axis;
  /** +1, or -1 where mirroring turns the rotation round (y and z on the right side) */
  readonly sign: number;
  readonly gains: Readonly<Record<Phase, { kp: number; kd: number }>>;
  /** N m, the strength limit of the table (Infinity if it sets none) */
  readonly maxTorque: number;
  /** rad/s, the unloaded speed of the table (Infinity if it sets none) */
  readonly maxSpeed: number;
}

export interface Character {
  readonly table: CharacterTable;
  readonly links: readonly Link[];
  readonly joints: readonly Joint[];
  readonly dofs: readonly Dof[];
  readonly linkByName: ReadonlyMap<string, Link>;
  readonly dofByName: ReadonlyMap<string, Dof>;
  readonly totalMass: number;
}

const mirror = (v: Vec3Tuple, right: boolean): Vec3Tuple => (right ? [-v[0], v[1], v[2]] : v);

/**
 * Mass, centre of mass and inertia of welded parts. When the table's axes are principal (parts
 * offset along one axis only: neck+head along y, forearm+hand along x) the link's frame is the
 * table's and `frame` is null; otherwise (the skier's shin + boot + ski) the inertia is the full
 * tensor's principal moments and `frame` the rotation from the principal frame to the table's axes,
 * the frame the link's body is simulated in.
 */
export function combineParts(parts: readonly MassPart[]): {
  mass: number;
  com: Vec3Tuple;
  inertia: Vec3Tuple;
  tensor: InertiaTensor;
  frame: readonly [number, number, number, number] | null;
} {
  const { mass, com, tensor } = weldedMass(parts);
  if (!isPrincipal(tensor)) {
    const { moments, rotation } = principalFrame(tensor);
    return { mass, com, inertia: moments, tensor, frame: rotation };
  }
  // The principal case keeps the arithmetic it always had, so every existing character is built
  // bit for bit as before (the trajectory hashes of the gallery depend on it).
  const inertia = [0, 1, 2].map((k) =>
    parts.reduce((s, p) => {
      const d = p.com.map((c, i) => c - com[i]);
      const perp = d.reduce((q, di, i) => (i === k ? q : q + di * di), 0);
      return s + p.inertia[k] + p.mass * perp;
    }, 0),
  ) as unknown as Vec3Tuple;
  return { mass, com, inertia, tensor, frame: null };
}

function makeLink(spec: LinkSpec, right: boolean): Link {
  // mirroring x -> -x flips the sign of the xy and xz products
  const parts = spec.parts.map((p) => ({
    ...p,
    com: mirror(p.com, right),
    ...(p.products && right ? { products: [-p.products[0], -p.products[1], p.products[2]] as const } : {}),
  }));
  const { mass, com, inertia, frame } = combineParts(parts);
  const toBody = frame ? new Quaternion(frame[0], frame[1], frame[2], frame[3]).conjugate() : null;
  const body = new Body({ mass, linearDamping: 0, angularDamping: 0 });
  body.collisionFilterGroup = GROUP_CHARACTER;
  body.collisionFilterMask = GROUP_ENVIRONMENT;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const shape of spec.shapes) {
    const c = mirror(shape.center, right);
    const offset = new Vec3(c[0] - com[0], c[1] - com[1], c[2] - com[2]);
    const half = shape.kind === 'box' ? shape.halfExtents : [shape.radius, shape.radius, shape.radius];
    const made =
      shape.kind === 'box' ? new Box(new Vec3(half[0], half[1], half[2])) : new Sphere(shape.radius);
    // a shape-level mask of 0 makes cannon's narrowphase skip the shape in every pair
    if (shape.contact === false) made.collisionFilterMask = 0;
    if (toBody) {
      // the shape keeps its place and axes in the table frame, seen from the rotated principal frame
      toBody.vmult(offset, offset);
      body.addShape(made, offset, toBody.clone());
    } else body.addShape(made, offset);
    const o = [offset.x, offset.y, offset.z];
    const reach = toBody ? rotatedHalfExtents(toBody, half) : half;
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], o[k] - reach[k]);
      hi[k] = Math.max(hi[k], o[k] + reach[k]);
    }
  }
  body.inertia.set(inertia[0], inertia[1], inertia[2]);
  body.invInertia.set(1 / inertia[0], 1 / inertia[1], 1 / inertia[2]);
  body.updateInertiaWorld(true);
  const halfExtents = [0, 1, 2].map((k) =>
    Math.max(Math.abs(lo[k]), Math.abs(hi[k])),
  ) as unknown as Vec3Tuple;
  return {
    name: spec.sided ? spec.name + (right ? 'R' : 'L') : spec.name,
    body,
    mass,
    com,
    inertia,
    frame: frame ? new Quaternion(frame[0], frame[1], frame[2], frame[3]) : null,
    halfExtents,
  };
}

/** Half extents, in the body's axes, of the box around a box of half extents `half` turned by q. */
function rotatedHalfExtents(q: Quaternion, half: readonly number[]): number[] {
  const out = [0, 0, 0];
  const axis = new Vec3();
  for (let j = 0; j < 3; j++) {
    q.vmult(new Vec3(j === 0 ? 1 : 0, j === 1 ? 1 : 0, j === 2 ? 1 : 0), axis);
    out[0] += Math.abs(axis.x) * half[j];
    out[1] += Math.abs(axis.y) * half[j];
    out[2] += Math.abs(axis.z) * half[j];
  }
  return out;
}

/** A vector from the table frame into a link's body frame (the same vector when it has no frame). */
function intoBody(link: Link, v: Vec3): Vec3 {
  if (link.frame) link.frame.conjugate().vmult(v, v);
  return v;
}

/**
 * The orientation of a link's table frame in the world (world from table): the body's own
 * quaternion when the link has no rotated frame, else body * conj(frame), written into out.
 */
export function tableOrientation(link: Link, out: Quaternion): Quaternion {
  if (!link.frame) return out.copy(link.body.quaternion);
  return link.body.quaternion.mult(link.frame.conjugate(), out);
}

export function buildCharacter(table: CharacterTable, h: number): Character {
  const links: Link[] = [];
  for (const spec of table.links) {
    if (spec.sided) links.push(makeLink(spec, false), makeLink(spec, true));
    else links.push(makeLink(spec, false));
  }
  const linkByName = new Map(links.map((l) => [l.name, l]));
  const joints: Joint[] = [];
  const dofs: Dof[] = [];
  for (const spec of table.joints) {
    for (const right of spec.sided ? [false, true] : [false]) {
      const side = spec.sided ? (right ? 'R' : 'L') : '';
      const resolve = (name: string): Link => {
        const link = linkByName.get(name) ?? linkByName.get(name + side);
        if (!link) throw new Error(`joint ${spec.name}: no link ${name}`);
        return link;
      };
      const parent = resolve(spec.parent);
      const child = resolve(spec.child);
      const at = mirror(spec.location, right);
      const pivot = (l: Link) => intoBody(l, new Vec3(at[0] - l.com[0], at[1] - l.com[1], at[2] - l.com[2]));
      const axes = spec.dofs.map((d) => d.axis);
      const kind = axes.length === 3 ? 'ball' : axes.length === 2 ? 'universal' : 'hinge';
      const joint = new Joint(
        spec.name + side,
        parent.body,
        child.body,
        pivot(parent),
        pivot(child),
        axes,
        UPDATERS[kind],
        h,
        parent.frame?.conjugate() ?? null,
        child.frame?.conjugate() ?? null,
        spec.dofs.map((d) => dofRange(d, right)),
      );
      joints.push(joint);
      spec.dofs.forEach((d, index) => {
        const sign = right && d.axis !== 'x' ? -1 : 1;
        dofs.push({
          name: `${joint.name}.${d.axis}`,
          joint,
          index,
          axis: d.axis,
          sign,
          gains: d.gains,
          maxTorque: d.maxTorque ?? Infinity,
          maxSpeed: d.maxSpeed ?? Infinity,
        });
      });
    }
  }
  const totalMass = links.reduce((s, l) => s + l.mass, 0);
  return {
    table,
    links,
    joints,
    dofs,
    linkByName,
    dofByName: new Map(dofs.map((d) => [d.name, d])),
    totalMass,
  };
}

/** Joint coordinates by dof name ("hipL.x"), anatomical: the same number bends both sides alike (rad). */
/** A dof's range in joint coordinates (the dof's sign turns the anatomical range round), or null. */
function dofRange(dof: DofSpec, right: boolean): readonly [number, number] | null {
  if (!dof.range) return null;
  const sign = right && dof.axis !== 'x' ? -1 : 1;
  const [a, b] = [sign * dof.range[0], sign * dof.range[1]];
  return [Math.min(a, b), Math.max(a, b)];
}

export type PoseAngles = Readonly<Record<string, number>>;

const qRel = new Quaternion();
const tmp = new Vec3();

/**
 * Places every body by forward kinematics: the root at `position` with `orientation`, each joint at
 * the given angles (missing ones 0), all velocities zero. The joints are walked in table order, so a
 * table lists each joint after the one that places its parent. A joint whose child is already placed
 * closes a loop (the snowboarder's two ankles on one board): it moves nothing, and its rows hold the
 * loop together from the first step (exactly, when the angles are consistent around the loop).
 */
export function placeCharacter(
  character: Character,
  position: Vec3,
  orientation: Quaternion,
  angles: PoseAngles,
): void {
  const root = character.linkByName.get(character.table.root)!;
  root.body.position.copy(position);
  root.body.quaternion.copy(orientation);
  if (root.frame) orientation.mult(root.frame, root.body.quaternion);
  const placed = new Set<Body>([root.body]);
  const jointAngles = new Float64Array(3);
  for (const joint of character.joints) {
    const parent = joint.parent;
    const child = joint.child;
    if (!placed.has(parent)) throw new Error(`joint ${joint.name}: its parent is placed by a later joint`);
    if (placed.has(child)) continue;
    placed.add(child);
    for (let i = 0; i < joint.dofAxes.length; i++) {
      const dof = character.dofByName.get(`${joint.name}.${joint.dofAxes[i]}`)!;
      jointAngles[i] = dof.sign * (angles[dof.name] ?? 0);
    }
    composeRotation(qRel, joint.dofAxes, jointAngles);
    // the joint turns the links' table frames; a link with a rotated principal frame is turned on
    if (joint.parentFrame || joint.childFrame) {
      joint.parentOrientation().mult(qRel, child.quaternion);
      if (joint.childFrame) child.quaternion.mult(joint.childFrame.conjugate(), child.quaternion);
    } else parent.quaternion.mult(qRel, child.quaternion);
    // the joint's pivot is the same world point seen from either body
    parent.quaternion.vmult(joint.pivotA, tmp);
    parent.position.vadd(tmp, child.position);
    child.quaternion.vmult(joint.pivotB, tmp);
    child.position.vsub(tmp, child.position);
  }
  for (const link of character.links) {
    link.body.velocity.setZero();
    link.body.angularVelocity.setZero();
    link.body.updateInertiaWorld(true);
    link.body.aabbNeedsUpdate = true;
  }
}
