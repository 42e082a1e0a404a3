/**
 * Balance while standing and crouching (thesis 4.2.2). Sagittal: the ankles act as an inverted
 * pendulum toward a target lean of the centre of mass over the ankles; the ankle target is set so
 * the PD row's error is the lean error itself. Lateral: a spring-damper on the centre of mass's
 * offset from midway between the feet, acting through the hips' roll.
 *
 * A character whose ankles are fixed (feet bound to long supports, such as skis) leans with its
 * hips instead (see BalanceDofs.hipsPitch and hipLean below), measured perpendicular to its
 * supports rather than to gravity.
 */
import { Quaternion, Vec3 } from 'cannon-es';
import { tableOrientation, type Character, type Dof, type Link } from '../character/build';
import type { Vec3Tuple } from '../rotation';
import { centerOfMass } from '../character/measure';
import { atan2 } from '../detmath';
import { GRAVITY } from '../world';
import type { PoseController } from './pose';

/**
 * The thesis balances crouches laterally with the knees (extend one, flex the other). Measured on
 * this model it does move the COM the right way, but as a drift rather than a spring, and every
 * gain tried (0.3-3 rad/m, either sense) tipped a pushed crouch over within 2 s that the hip strategy
 * (or no control at all) recovered; so both stances use the hip strategy.
 */
export type LateralStrategy = 'hip';

export interface BalanceSettings {
  /** target lean of the COM over the ankles, forward positive (rad); null: no sagittal control */
  lean: number | null;
  lateral: LateralStrategy | null;
  /**
   * keep the feet flat: the ankles' torque stays within what the soles can take (SUPPORT_SHARE).
   * A quiet stance wants it; a crouch winding up for a takeoff rolls onto its toes on purpose
   * (with the cap the 5 m 101B crouch at x = 0.907 could not stop its forward lean and fell).
   */
  flatFeet?: boolean;
}

/** rad of joint target per m of COM offset, and per m/s of COM speed */
export const LATERAL_STIFFNESS = 3;
/**
 * s: lean-rate feedback added to the lean error. The ankle's own damping acts on the ankle angle,
 * which the bending knees and hips decouple from the lean; without this the sway grows.
 */
export const LEAN_DAMPING = 0.2;
export const LATERAL_DAMPING = 0.6;
/**
 * Share of the sole (from the ankle to the toes' or heel's contact points) the ankles' torque may
 * put the centre of pressure over. The ankle strategy only works on flat feet: an ankle torque
 * beyond m g d_toe lifts the heels, and on its toes the diver has no sagittal equilibrium to come
 * back to (the lean's feedback holds the COM over the toes at any heel height) and no lateral
 * support but two points: "stand forward" at x = 0.6 (lean 5.5 deg, toes at the edge) overshot to
 * 6.8 deg at 0.8 s, asked 131 N m of the ankles against the 110 N m the toes could take, rose on
 * its toes to a foot pitch of 40 deg and fell sideways at 4.5 s; with the older, softer joint rows
 * it rose the same way and happened to drop back on its heels at 3.5 s.
 */
export const SUPPORT_SHARE = 0.8;

/**
 * Names of the dofs balance drives, for one character. A character may have no ankle dofs (its
 * ankles fixed, feet bound to long supports): then the lean is measured over `supportPoint` (or the
 * centres of `feet`, which name whatever carries it: feet, skis) and made by the hips (`hipsPitch`,
 * see hipLean); asking a character with neither for a sagittal lean is an error, not a silent no-op.
 */
export interface BalanceDofs {
  anklesPitch: readonly [string, string] | null;
  hipsRoll: readonly [string, string];
  /** the links the character stands on, left first */
  feet: readonly [string, string];
  /**
   * Without ankles: the hips' flexion dofs (left, right) that lean the upper body to put the centre
   * of mass at the target lean over `supportPoint` (hipLean). Absent: no sagittal strategy.
   */
  hipsPitch?: readonly [string, string];
  /**
   * m: the point of the left support, in its link's table frame, the lean is measured over (the
   * right's is its mirror, x -> -x); absent: the ankles' pivots, or the supports' centres of mass
   */
  supportPoint?: Vec3Tuple;
  /**
   * What the lean is measured from: 'gravity' (world vertical, the diver on a platform) or
   * 'supports' (the supports' own up axis, and speeds relative to theirs: a body sliding on an
   * incline, whose frame accelerates down it, stands in equilibrium perpendicular to its supports,
   * "perpendicular to the slope", not plumb). 'gravity' if absent.
   */
  upright?: 'gravity' | 'supports';
}

/**
 * s: the time the hip strategy takes to bring the COM onto its target (a first-order approach:
 * the hips' target moves at the rate that would cancel the error in this time), about the time of
 * a person's postural corrections. The first design set the target to the hips' angle plus the
 * whole correction each step, as the ankles do: a stiff spring on the COM, whose torque pitched
 * the supports on their ends, which tilted the frame the lean is measured in, and the loop rang
 * between its limits at 8 Hz with the supports hopping off the ground. As an integral action,
 * measured on the aerials skier (in tests/sports/aerials/arena.ts), before HIP_LEAN_DAMPING: 0.25 s
 * settled on flat ground but rang at 1.4 Hz, 2-3 cm either way, held at the feet on a 22 deg
 * incline; 0.5 s rang there more slowly, halving each swing; 1 s settled on both. With the damping
 * 0.5 s rang everywhere (1-2 cm on flat ground, the supports nearly unloaded at 25 deg) and 1 s
 * settles on every arena and with every phase's gains.
 */
export const HIP_LEAN_TIME = 1;
/**
 * s: lean-rate feedback of the hip strategy, added to the lean error it integrates. With the soft
 * landing gains (hips and knees 400 N m/rad) the integral alone rang: the hips' push bends the
 * knees, which carries the hips back, so the COM answers the hips late, and standing under those
 * gains swung 2-3 cm either way with a 2 s period and hardly decayed over 8 s; with 0.3-0.6 s of
 * this it settles within 2-3 s, and the stance gains settle with less sway (measured on the
 * aerials skier, tests/sports/aerials).
 */
export const HIP_LEAN_DAMPING = 0.5;
/** rad/s: the fastest the hip strategy moves the hips' target */
export const HIP_LEAN_RATE = 2;
/**
 * rad: the hip strategy moves the hips at most this far from the pose's target. A lean the hips
 * cannot reach within it (the COM of a deep crouch with the shins square to fixed ankles sits
 * behind the feet at any trunk angle) is approached as near as it goes, keeping the pose, instead
 * of folding the trunk down in pursuit of it.
 */
export const HIP_REACH = 0.35;
/** m: below this lever of the upper body about the hips along the supports, the hips stop leaning it */
const MIN_HIP_LEVER = 0.01;

/** The lean of the COM over the supports (rad, forward positive) and its rate (rad/s), its offsets along and up from them and sideways (m), and its sideways speed (m/s). */
export interface BalanceState {
  lean: number;
  leanRate: number;
  along: number;
  up: number;
  lateral: number;
  lateralSpeed: number;
}

export class BalanceController {
  settings: BalanceSettings = { lean: null, lateral: null };
  private readonly ankles: Dof[];
  private readonly hips: Dof[];
  private readonly feet: Character['links'][number][];
  /** each dof's index in the pose controller's arrays, looked up once, not every step */
  private readonly dofIndex: ReadonlyMap<Dof, number>;
  private readonly com = new Vec3();
  private readonly comVel = new Vec3();
  private readonly forward = new Vec3();
  private readonly left = new Vec3();
  private readonly mid = new Vec3();
  private readonly tmp = new Vec3();
  /** m: the sole's contact points furthest ahead of and behind the ankles (both feet's least) */
  private readonly toe: number;
  private readonly heel: number;
  private readonly hipPitch: Dof[];
  /** the bodies a turn of both hips moves while the legs stay put (pelvis and all above it) */
  private readonly upperBody: Link[];
  /** the lean's point on each support, in the support body's own frame; null: ankles or centres */
  private readonly supportOffsets: Vec3[] | null;
  private readonly upright: 'gravity' | 'supports';
  private readonly up = new Vec3();
  private readonly supportVel = new Vec3();
  private readonly q = new Quaternion();
  private readonly axis = new Vec3();
  private readonly pivot = new Vec3();

  constructor(
    private readonly character: Character,
    private readonly pose: PoseController,
    names: BalanceDofs,
  ) {
    const dof = (n: string) => character.dofByName.get(n) ?? fail(n);
    this.ankles = names.anklesPitch?.map(dof) ?? [];
    this.hips = names.hipsRoll.map(dof);
    this.dofIndex = new Map(character.dofs.map((d, i) => [d, i]));
    this.feet = names.feet.map((n) => character.linkByName.get(n) ?? fail(n));
    // the sole's reach along the foot's forward axis (its frame's z), from the ankle's pivot
    let toe = Infinity;
    let heel = Infinity;
    this.ankles.forEach((ankle, i) => {
      const body = this.feet[i].body;
      const pivot = ankle.joint.child === body ? ankle.joint.pivotB : ankle.joint.pivotA;
      let ahead = -Infinity;
      let behind = -Infinity;
      for (const offset of body.shapeOffsets) {
        ahead = Math.max(ahead, offset.z - pivot.z);
        behind = Math.max(behind, pivot.z - offset.z);
      }
      toe = Math.min(toe, ahead);
      heel = Math.min(heel, behind);
    });
    this.toe = Math.max(0, toe);
    this.heel = Math.max(0, heel);
    this.hipPitch = names.hipsPitch?.map(dof) ?? [];
    this.upright = names.upright ?? 'gravity';
    const point = names.supportPoint;
    this.supportOffsets = point
      ? this.feet.map((foot, i) => {
          const p = i === 0 ? point : ([-point[0], point[1], point[2]] as const);
          const v = new Vec3(p[0] - foot.com[0], p[1] - foot.com[1], p[2] - foot.com[2]);
          return foot.frame ? foot.frame.conjugate().vmult(v, v) : v;
        })
      : null;
    // the legs: every body hanging from the hips' children
    const legs = new Set(this.hipPitch.map((d) => d.joint.child));
    for (const j of character.joints) if (legs.has(j.parent)) legs.add(j.child);
    this.upperBody = this.hipPitch.length > 0 ? character.links.filter((l) => !legs.has(l.body)) : [];
  }

  /** Lean of the COM over the ankles, forward positive (rad), and the lateral offset (m) and speed. */
  measure(): BalanceState {
    if (this.upright === 'supports') return this.measureOnSupports();
    centerOfMass(this.character, this.com, this.comVel);
    const f = this.forward.set(0, 0, 0);
    const m = this.mid.set(0, 0, 0);
    for (const foot of this.feet) {
      foot.body.quaternion.vmult(Z, this.tmp);
      f.vadd(this.tmp, f);
    }
    for (const ankle of this.ankles) {
      ankle.joint.parent.pointToWorldFrame(ankle.joint.pivotA, this.tmp);
      m.vadd(this.tmp, m);
    }
    // no ankles: the supports' own centres stand in for the pivots
    if (this.ankles.length === 0) for (const foot of this.feet) m.vadd(foot.body.position, m);
    m.scale(0.5, m);
    f.y = 0;
    f.normalize();
    Y.cross(f, this.left);
    this.com.vsub(m, this.tmp);
    const along = this.tmp.dot(f);
    const up = this.tmp.y;
    const lean = atan2(along, up);
    const leanRate = (this.comVel.dot(f) * up - this.comVel.y * along) / (along * along + up * up);
    return {
      lean,
      leanRate,
      along,
      up,
      lateral: this.tmp.dot(this.left),
      lateralSpeed: this.comVel.dot(this.left),
    };
  }

  /**
   * The same measures perpendicular to the supports: up is their mean up axis, forward their mean
   * forward axis on the plane it is normal to, the pivot their support points (or centres), and the
   * COM's speeds are relative to the supports' (a body sliding at 20 m/s is not leaning for it).
   */
  private measureOnSupports(): BalanceState {
    centerOfMass(this.character, this.com, this.comVel);
    const f = this.forward.set(0, 0, 0);
    const n = this.up.set(0, 0, 0);
    const m = this.mid.set(0, 0, 0);
    const vs = this.supportVel.set(0, 0, 0);
    this.feet.forEach((foot, i) => {
      const q = tableOrientation(foot, this.q);
      q.vmult(Z, this.tmp);
      f.vadd(this.tmp, f);
      q.vmult(Y, this.tmp);
      n.vadd(this.tmp, n);
      const body = foot.body;
      if (this.supportOffsets) body.pointToWorldFrame(this.supportOffsets[i], this.pivot);
      else this.pivot.copy(body.position);
      m.vadd(this.pivot, m);
      // the point's velocity: v + w x r
      this.pivot.vsub(body.position, this.tmp);
      body.angularVelocity.cross(this.tmp, this.tmp);
      vs.vadd(body.velocity, vs);
      vs.vadd(this.tmp, vs);
    });
    m.scale(0.5, m);
    vs.scale(0.5, vs);
    n.normalize();
    f.addScaledVector(-f.dot(n), n, f);
    f.normalize();
    n.cross(f, this.left);
    this.com.vsub(m, this.tmp);
    this.comVel.vsub(vs, this.comVel);
    const along = this.tmp.dot(f);
    const up = this.tmp.dot(n);
    const lean = atan2(along, up);
    const rateAlong = this.comVel.dot(f);
    const rateUp = this.comVel.dot(n);
    const leanRate = (rateAlong * up - rateUp * along) / (along * along + up * up);
    return {
      lean,
      leanRate,
      along,
      up,
      lateral: this.tmp.dot(this.left),
      lateralSpeed: this.comVel.dot(this.left),
    };
  }

  /**
   * The hip strategy, for a character without ankles whose shins are fixed square to long
   * supports (the aerials skier on 1.5 m skis). With the ankles fixed there is no inverted pendulum
   * to balance fore and aft: the supports' length is the base, and the COM is statically stable
   * anywhere over it. What the lean needs is to place the COM where the action wants it (by default
   * over `supportPoint`, perpendicular to the supports: the middle of the feet, with the body square
   * to the surface it slides on), against the knees bending (which carries the hips back) and the
   * arms moving. The hips do it: both turn the pelvis and all above it (about 60 % of the mass)
   * about their common axis, which moves the COM along the supports by `lever` (m/rad, from the
   * bodies' places each step) per radian. The hips' target is offset from the pose's, the offset
   * moving at the rate that would cancel the lean error (with HIP_LEAN_DAMPING's lean-rate term) in
   * HIP_LEAN_TIME (an integral action, so it settles on the target whatever gravity's torque about
   * the hips), within HIP_REACH of the pose.
   * The knees and the waist keep the pose's angles: a crouch's knee bend is the action's.
   */
  private hipLean(state: BalanceState, targetLean: number, previous: readonly number[]): void {
    const offsets = this.pose.offsets;
    const [hipL, hipR] = this.hipPitch;
    const lever = this.hipLever(hipL, hipR);
    if (Math.abs(lever) < MIN_HIP_LEVER) {
      this.hipPitch.forEach((hip, k) => (offsets[this.dofIndex.get(hip)!] = previous[k]));
      return;
    }
    const distance = Math.sqrt(state.along * state.along + state.up * state.up);
    const error = (state.lean - targetLean + HIP_LEAN_DAMPING * state.leanRate) * distance;
    // rad/s of the hips' joint coordinate that would move the COM back along by `error` in the time
    const rate = Math.min(HIP_LEAN_RATE, Math.max(-HIP_LEAN_RATE, -error / (lever * HIP_LEAN_TIME)));
    this.hipPitch.forEach((hip, k) => {
      const step = hip.sign * rate * this.pose.h;
      offsets[this.dofIndex.get(hip)!] = Math.min(HIP_REACH, Math.max(-HIP_REACH, previous[k] + step));
    });
  }

  /**
   * m/rad: how far along the supports the COM moves per radian of both hips' joint coordinate
   * (the child turning about the parent's axis: the pelvis and all above it turn by minus that
   * about the hips' axis while the legs stay put).
   */
  private hipLever(hipL: Dof, hipR: Dof): number {
    const a = hipL.joint.parent.quaternion.vmult(UNIT_AXIS[hipL.axis], this.axis);
    const p = this.pivot;
    hipL.joint.parent.pointToWorldFrame(hipL.joint.pivotA, p);
    hipR.joint.parent.pointToWorldFrame(hipR.joint.pivotA, this.tmp);
    p.vadd(this.tmp, p);
    p.scale(0.5, p);
    let sum = 0;
    for (const link of this.upperBody) {
      link.body.position.vsub(p, this.tmp);
      a.cross(this.tmp, this.tmp);
      sum += link.mass * this.tmp.dot(this.forward);
    }
    return -sum / this.character.totalMass;
  }

  beforeStep(time: number): void {
    const offsets = this.pose.offsets;
    // the hip strategy's offsets are its state (kept in the pose controller's snapshot)
    const previous = this.hipPitch.map((hip) => offsets[this.dofIndex.get(hip)!]);
    offsets.fill(0);
    const { lean: targetLean, lateral: strategy } = this.settings;
    if (targetLean === null && strategy === null) return;
    const state = this.measure();
    if (targetLean !== null && this.ankles.length === 0) {
      if (this.hipPitch.length === 0) throw new Error('balance: a sagittal lean needs ankle or hip dofs');
      this.hipLean(state, targetLean, previous);
    } else if (targetLean !== null) {
      // gravity's torque about the ankles, shared by both, is fed forward so the lean settles on target
      const kp = this.ankles.reduce((sum, a) => sum + a.gains[this.pose.phase].kp, 0);
      const gravity = (this.character.totalMass * GRAVITY * state.along) / kp;
      let error = state.lean - targetLean + LEAN_DAMPING * state.leanRate + gravity;
      if (this.settings.flatFeet === true) {
        // kp * error is the torque the ankles are asked for: keep it within what flat feet can take
        const weight = this.character.totalMass * GRAVITY * SUPPORT_SHARE;
        error = Math.min((weight * this.toe) / kp, Math.max(-(weight * this.heel) / kp, error));
      }
      for (const ankle of this.ankles) {
        const i = this.dofIndex.get(ankle)!;
        ankle.joint.measure();
        const current = ankle.sign * ankle.joint.angles[ankle.index];
        offsets[i] = current + error - this.pose.target(i, time);
      }
    }
    if (strategy !== null) {
      const push = LATERAL_STIFFNESS * state.lateral + LATERAL_DAMPING * state.lateralSpeed;
      const [l, r] = this.hips;
      offsets[this.dofIndex.get(l)!] += push;
      offsets[this.dofIndex.get(r)!] -= push;
    }
  }
}

const Z = new Vec3(0, 0, 1);
const Y = new Vec3(0, 1, 0);
const UNIT_AXIS = { x: new Vec3(1, 0, 0), y: Y, z: Z } as const;

function fail(name: string): never {
  throw new Error(`balance: no ${name} in the character`);
}
