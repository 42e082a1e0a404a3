/**
 * Joint-space control (thesis 4.2.1). Each degree of freedom has a target angle that moves from
 * where it was to a new value over a duration the action sets, easing in and out (half a cosine,
 * not the thesis's straight line: a target that starts moving at full speed, tracked, yanks the
 * legs up faster than the body can fall, and a crouch lifted the feet off the platform).
 *
 * A dof is either tracked or driven:
 * - tracked (the thesis's PD): gains from the character table for the current phase, with
 *   |tau| <= min(factor * kp, the dof's strength); the damping acts on the tracking error's rate
 *   (the target's own rate is the row's targetRate), so a joint following a moving target is not
 *   braked for moving.
 * - driven (a maximal effort such as a jump): the muscles push toward the target as hard as they
 *   can at the speed the joint turns, tau = effort * maxTorque * (1 - w / maxSpeed), the linear
 *   torque-velocity relation that multi-joint leg extensions show (Bobbert 2012, J Appl Physiol
 *   112:1975-1983; Jaric 2015, Int J Sports Med 36:699-704), slowing down over the last
 *   1 / APPROACH rad of the way. As a row: a damper (kp 0, kd = effort * maxTorque / maxSpeed)
 *   toward the rate min(maxSpeed, APPROACH * error), bounded by effort * maxTorque. A PD with
 *   the gains a jump needs either pushes at its strength until it overshoots or, damped to stay
 *   stable, brakes the joint with more torque than it has (issue 9).
 *
 * The controller writes the joints' targets (in joint coordinates: mirrored sides turned round)
 * before every step.
 */
import type { Character, PoseAngles } from '../character/build';
import { cos, sin } from '../detmath';
import type { Phase } from '../character/table';

/** 1/s: a driven dof's speed toward its target is at most this times the angle still to go */
export const APPROACH = 100;
/**
 * A driven dof's activation rises from HOLDING to 1 over RISE s: muscles reach their full torque
 * over about 0.1 s at the fastest (rate of torque development; Aagaard et al. 2002, J Appl
 * Physiol 93:1318-1326), from the part of it they already spend holding the pose. Switched on at
 * once, the ankles flicked the feet and the platform pushed back with 7 body weights for 10 ms.
 */
export const RISE = 0.1;
export const HOLDING = 0.3;

/** Dofs driven with effort (0..1 of their strength) instead of tracked. */
export interface Drive {
  readonly dofs: readonly string[];
  readonly effort: number;
}

export interface PoseControllerState {
  phase: Phase;
  drive: Drive | null;
  driveStart: number;
  from: number[];
  to: number[];
  startTime: number;
  duration: number;
  offsets: number[];
}

export class PoseController {
  phase: Phase = 'stance';
  private drive: Drive | null = null;
  /** s: when the drive was switched on */
  private driveStart = 0;
  /** per dof: driven (the drive's effort) or tracked (0) */
  private readonly effort: Float64Array;
  /** anatomical targets (rad) per dof, at the start and end of the interpolation */
  private from: Float64Array;
  private to: Float64Array;
  private startTime = 0;
  private duration = 0;
  /** additive target offsets (rad) that feedback controllers set each step (balance) */
  readonly offsets: Float64Array;

  constructor(
    private readonly character: Character,
    /** s: the step the rows are built for */
    readonly h: number,
  ) {
    const n = character.dofs.length;
    this.from = new Float64Array(n);
    this.to = new Float64Array(n);
    this.offsets = new Float64Array(n);
    this.effort = new Float64Array(n);
    this.setPhase('stance');
  }

  /**
   * Sets the gains of a phase, and which dofs (with both strength and speed) are driven from
   * `time` on.
   */
  setPhase(phase: Phase, drive: Drive | null = null, time = 0): void {
    this.phase = phase;
    this.drive = drive;
    this.driveStart = time;
    const factor = this.character.table.torqueLimitFactor;
    this.character.dofs.forEach((dof, i) => {
      const driven = drive !== null && drive.dofs.includes(dof.name) && Number.isFinite(dof.maxSpeed);
      this.effort[i] = driven ? drive.effort : 0;
      if (!driven) {
        const { kp, kd } = dof.gains[phase];
        dof.joint.setGains(dof.index, kp, kd, Math.min(factor * kp, dof.maxTorque), this.h);
      }
    });
  }

  /** How far (0..1) the targets are on their way at `time`. */
  private progress(time: number): number {
    return this.duration > 0 ? Math.min(1, Math.max(0, (time - this.startTime) / this.duration)) : 1;
  }

  /** Current interpolated anatomical target of dof i (rad). */
  target(i: number, time: number): number {
    const ease = 0.5 - 0.5 * cos(Math.PI * this.progress(time));
    return this.from[i] + (this.to[i] - this.from[i]) * ease;
  }

  /** Rate (rad/s) at which dof i's target moves at `time`: 0 before and after the interpolation. */
  targetRate(i: number, time: number): number {
    const s = this.progress(time);
    if (s <= 0 || s >= 1) return 0;
    return ((this.to[i] - this.from[i]) * 0.5 * Math.PI * sin(Math.PI * s)) / this.duration;
  }

  /**
   * Starts moving toward a new pose from the current targets; dofs the pose leaves out keep their
   * current target.
   */
  moveTo(pose: PoseAngles, time: number, duration: number): void {
    const dofs = this.character.dofs;
    for (let i = 0; i < dofs.length; i++) {
      const current = this.target(i, time);
      this.from[i] = current;
      this.to[i] = pose[dofs[i].name] ?? current;
    }
    this.startTime = time;
    this.duration = Math.max(0, duration);
  }

  /** Sets targets at once (no interpolation), e.g. for the starting pose. */
  jumpTo(pose: PoseAngles, time: number): void {
    this.moveTo(pose, time, 0);
    this.from.set(this.to);
  }

  beforeStep(time: number): void {
    const dofs = this.character.dofs;
    // target(i, time) and targetRate(i, time) of every dof, their cosine and sine taken once a
    // step rather than once a dof (the same numbers: each dof's own arithmetic is unchanged)
    const s = this.progress(time);
    const ease = 0.5 - 0.5 * cos(Math.PI * s);
    const moving = !(s <= 0 || s >= 1);
    const wave = moving ? sin(Math.PI * s) : 0;
    for (let i = 0; i < dofs.length; i++) {
      const dof = dofs[i];
      const target = this.from[i] + (this.to[i] - this.from[i]) * ease + this.offsets[i];
      const row = dof.joint.pdRows[dof.index];
      dof.joint.targets[dof.index] = dof.sign * target;
      if (this.effort[i] > 0) {
        const activation = Math.min(1, HOLDING + ((1 - HOLDING) * (time - this.driveStart)) / RISE);
        const tau = activation * this.effort[i] * dof.maxTorque;
        dof.joint.setGains(dof.index, 0, tau / dof.maxSpeed, tau, this.h);
        // a driven dof heads for the pose's end at once (the effort, not the interpolation, sets
        // its pace), from the angle the joint measured as the last step was solved (kept in
        // snapshots: the simulation's state includes it)
        const toGo = this.to[i] + this.offsets[i] - dof.sign * dof.joint.angles[dof.index];
        const rate = Math.max(-dof.maxSpeed, Math.min(dof.maxSpeed, APPROACH * toGo));
        row.targetRate = dof.sign * rate;
      } else {
        const rate = moving ? ((this.to[i] - this.from[i]) * 0.5 * Math.PI * wave) / this.duration : 0;
        row.targetRate = dof.sign * rate;
      }
    }
  }

  snapshot(): PoseControllerState {
    return {
      phase: this.phase,
      drive: this.drive,
      driveStart: this.driveStart,
      from: Array.from(this.from),
      to: Array.from(this.to),
      startTime: this.startTime,
      duration: this.duration,
      offsets: Array.from(this.offsets),
    };
  }

  restore(s: PoseControllerState): void {
    this.setPhase(s.phase, s.drive, s.driveStart);
    this.from.set(s.from);
    this.to.set(s.to);
    this.startTime = s.startTime;
    this.duration = s.duration;
    this.offsets.set(s.offsets);
  }
}
