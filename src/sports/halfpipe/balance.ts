/**
 * The snowboarder's balance on the board (thesis 5.5: the hard part). The rider stands sideways on
 * one board, so it balances two ways: over the board's width (toe-heel: the rider's fore-aft) and
 * along its length (nose-tail: the rider's sideways). Both are measured against the snow under the
 * board, not against the board: the board is the rider's foot, and a foot that rolls onto its edge
 * rolls the frame a balance measured in its own axes would read; so the toe-heel lean is the
 * centre of mass's angle from the snow's normal through the middle of the board's base, in the
 * plane across the board, and the nose-tail offset its distance from that normal along the board.
 * Speeds are the COM's relative to that point of the board (a rider sliding at 15 m/s is not leaning
 * for it). Perpendicular to the snow, not plumb: a body sliding on an incline, or round a
 * transition's curve, accelerates with the snow's frame, and its equilibrium is on the snow's normal
 * (balance.ts's 'supports' reasoning).
 *
 * Why not src/sim/control/balance.ts as it is: measured on the rider riding down the pipe's floor,
 * that controller's 'supports' mode (the board's own up axis) held the lean at -5 deg from the
 * board while the board itself rolled onto its heel edge, 6 deg at 0.1 s, 15 at 1.4 s, and the
 * rider sat down at 2.26 s: in the board's frame a rider toppling over the heel edge with its board
 * is not leaning at all.
 *
 * - toe-heel: the ankles' x (A.6: 170/17 each, the board is the foot of both), the diver's ankle
 *   strategy (thesis 4.2.2): each ankle's target is set so its PD row's error is the lean error
 *   (plus LEAN_DAMPING of its rate), and the load's torque about the board's centre line (the snow's
 *   normal force of the last step times the COM's offset across the board) is fed forward, so the
 *   lean settles on its target instead of sagging by that torque over the ankles' stiffness.
 * - nose-tail: the hips' abduction (A.6 hip z: 4000/60 in stance) in parallel, which moves the pelvis
 *   and all above it along the board, the two legs a parallelogram (the diver's lateral hip
 *   strategy): a spring-damper on the offset.
 * Off the snow (no normal force) it holds nothing: the board's own attitude is the rider's in the
 * air, and the actions' poses take over.
 *
 * Measured (tests/sports/halfpipe/ride.test.ts, no action pressed after the start):
 * - down the FIS pipe's floor for 10 s (135 m, 23 m/s at the end): within 0.17 deg of where it
 *   balances, the board on the snow every step, the loop within 0.03 mm;
 * - across the thesis floor 70 deg from the fall line: held at 14 deg from the snow's normal, plumb;
 * - a 6 deg step of the lean target: reached in 0.7 s with little overshoot (ANKLE_LEAN_GAIN);
 * - up a wall and back, the board pointing at it (88 deg from the fall line): up the right wall
 *   (the rider facing up the pipe) 2.10 m at 6 m/s from the floor's centre, and it falls at 6.5
 *   (2.48 m); up the left (facing down the pipe) 2.64 m at 6.5 m/s. Before ANTICIPATION and the
 *   taller riding stance (pose.ts) these were 0.88 m and 1.48 m.
 *
 * Why a rider turning round high on a wall falls, measured and worked out. With the board pointing
 * up the wall the pipe's fall line lies across the board: gravity's g sin 15 deg = 2.54 m/s^2
 * pulls along the pipe, across the board, and only the edge holds it. Where the rider balances
 * (loadAngle) leans into the fall line by atan(g sin 15 / (g cos 15 cos(theta) + v^2 / R)), theta
 * the wall's steepness; at the turn-around v = 0, and on the thesis's 4.3 m transition h up it
 * asks 19 deg at 0.9 m, 22 at 1.5, 39 at 2.9 and 90 at the top of the transition: the normal load
 * that the lean balances against vanishes as the wall turns vertical. Measured at 2.83 m (7 m/s,
 * right wall): loadAngle 35 deg, the ankles at their 45 deg of dorsiflexion, the hips folded to
 * their reach, the lean at 0 deg, and the rider fell onto its heels, down the pipe. Past 3.15 m
 * (tan of that lean > 1.0, PIPE_SNOW's across) not even the edge can hold the board at rest, lean
 * or no lean: it slides down the pipe. So no balance stops a rider on the upper wall with the
 * board pointing up it; a rider reaching the lip comes back through the air (the takeoff action),
 * and the turn-arounds on the snow are those up to about 2 m. (A board turned to the wall's own
 * fall line, or flattened to side-slip down the pipe, would turn round higher; this model's board
 * neither pivots nor side-slips: its across friction is the edged board's.)
 *
 * Measured and not yet solved, for whoever takes the turn-around further:
 * - The line. Pointed 15 deg up the pipe from straight at the wall (heading 105), the board's nose
 *   is plumb at the lip and the fall line's pull across it, g sin 15 (cos 15 - cos 15 sin(theta)),
 *   falls to nothing as the wall steepens: at 9 m/s the rider turned round 3.78 m up the right wall
 *   leaning within 2 deg of where it balanced. It fell riding back down: at the turn-around the load
 *   is 2-3 m/s^2, the lean drifts, and the ankles' push rolls the board onto an edge instead of
 *   moving the body (the board 0 deg to 54 deg onto its toe edge in 0.5 s at 8 m/s while the lean
 *   moved 7 deg), after which they have no purchase. Holding the board flat (the ankles' target
 *   less 3 x that roll) made that line turn round 2.9-4.22 m up the right wall and ride back at
 *   8-9.5 m/s, but the left wall only at 8 m/s (2.92 m), and it cost the 88 deg line its
 *   turn-arounds (whose lean needs the board rolled 16 deg); a dead zone of 10-18 deg was no more
 *   robust. Not adopted; nor were capping the ankles' push at what the snow can hold flat (normal
 *   force x the board's half width) or holding the ankles' targets while the load is under 3-5
 *   m/s^2: each turned some of these rides round and lost others. The falls there come after the
 *   board leaves the snow for 0.1 s on the way down and lands yawed 20 deg at 8-9 m/s.
 * - The air (tests/sports/halfpipe/air.test.ts: leaving the lip at 10 m/s, 1.18 s up, 0.74 m above
 *   it, the flight's invariants hold). The landing does not: the rider leaves with 9-23 N m s about
 *   its COM. The vertical's 0.2 m stops most of the transition's roll about the pipe's length (50 N
 *   m s at 3.7 m up, 8 at the lip on the 105 deg line), but about 6 N m s about the rider's long
 *   axis turns the board 75-90 deg by touchdown (nose along the pipe, across the wall's fall line),
 *   and on the 88 deg line the lean's own turning carries the head down: it landed on its head or
 *   hands in every variant tried (takeoff 2.5-4.2 m up, waist 0-20 deg, a grab, the crouch's twist).
 * - Where that turning comes from, measured on the sport's own run (the engine's start: the 88 deg
 *   line at 10 m/s, crouch left, takeoff at 0.78 s; tests/sports/halfpipe/lipRotation.test.ts): not
 *   mostly the long axis. With the nose-tail balance holding the COM over the board's middle the
 *   rider leaves with 19.9 N m s, 19.8 of it about the board's toe axis (at the lip, along the
 *   pipe's length): the transition's own turning, v/R as the rider rides up its curve, carried off
 *   the 0.2 m vertical; about the long axis 4.1. The contacts' torques about the COM from 0.9 s to
 *   the take-off, about the toe axis: heel edge +14.1, toe edge -7.4, friction -13.8 N m s. Held
 *   0.15 m towards the tail (the crouch's y = 0: the board's lower end on the wall), the edges'
 *   loads act ahead of the COM and take the turning out (heel -13.7, toe -21.1): it leaves with 0.6
 *   about the toe axis and 3.9 about the long axis, flies 0.6-1.0 s, 0.8-1.0 m above the lip, never
 *   turned more than 83-104 deg from up (the rider is square to the vertical wall at the lip: 90),
 *   and touches down board first on the same wall, 4.2 m up. What is left is the landing: on the
 *   wall at 1.5-2.5 g the landing's soft legs (A.6's 400) fold the rider over the board (up to 135
 *   deg from its normal within 0.5 s) or a hand or the seat touches 0.2-0.9 s after the touchdown,
 *   in every landing time, bend, lean and crouch after it tried; the centred crouch (y 0.5) leaves
 *   turning and lands on its head or hands at once, the nose-held one (y 1) with 31.4 N m s.
 * - Since then (attitude below, actions.ts TAKEOFF_BALANCE, snowboarder.ts LANDING_LEGS): the
 *   takeoff holds no lean, the landing sets the board for the snow in the air and its legs hold,
 *   and the straight air comes down with only the board on the snow for a second; the rider's trunk
 *   then falls 70-95 deg towards the tail (the leading end, riding fakie) under the 2-8 g of the
 *   wall's curve: the hips' abduction (A.6's 900 in landing) against the load's lever is the next
 *   thing to measure (tried: 2000 and 4000 with the same events, one better, one worse).
 * - Why the trunk fell towards the leading end (landing.test.ts): the rider came down with its COM
 *   0.31 m towards that end along the board, past the binding (0.233), and the leading knee then
 *   sat at its 300 N m cap for 0.5 s under the wall's load: with the COM beyond the leading foot
 *   no push of the legs can put the snow's force ahead of it (the friction along the board, at its
 *   0.03 bound, took 34 N s of 1148 N s normal: not the cause). It came down so for every take-off
 *   time tried because the rider left the lip spinning about the vertical (16.8 N m s about the
 *   board's length: the toe-heel lean grew on its own up the wall with the ankles holding the
 *   pose), and the attitude's feet and twist turned the board back under a body still turning.
 *   The takeoff now holds the lean it has (fromSnow, holdLean; actions.ts TAKEOFF_BALANCE): 0.0 N m
 *   s off the lip, the touchdown's COM either side of the board's middle, and the straight air
 *   taken off at 0.80 s lands. Tried and not adopted (each moved the touchdown's COM 0.02-0.05 m,
 *   or tipped the trunk instead): the hips' abduction swinging the board under the COM in the air,
 *   the waist's side bend doing so, and on the snow the knees pressing the foot the trunk leans
 *   over (it threw the rider over the other way at 0.6 rad). What is left: the rider's turn about
 *   its own long axis off the lip (3-7 N m s) heads the board 60-80 deg off the motion by the
 *   touchdown at most take-off times, past the feet's 20 deg and the twist's reach. (The attitude's
 *   heading reads comVel, which measure leaves as the COM's velocity relative to the board's base,
 *   not the rider's motion over the snow. Read from the motion itself, projected on the snow
 *   ahead, the nine take-off times 0.76-0.84 s all crashed, the landed one too: the board still
 *   came down 85 deg off the motion, the reach saturated. Measured again with the gallery's five
 *   files (issue 11; the COM's own velocity, on the snow's plane ahead): all four landed ones
 *   crashed (the back 360 and the back 360 with grab a hand down 0.15 and 0.20 s after the board,
 *   the front grab the seat 0.40 s, the back grab a leg 0.37 s), as did landing.test.ts's straight
 *   air at 0.80 s. Not changed; nor did the hips' rotation
 *   added to the heading's reach, or the hips' rotation stiffened in the takeoff (1000-4000 N
 *   m/rad: still 3.6-6.3 N m s about the long axis off the lip), land any of them.)
 */
import { Vec3, type Body } from 'cannon-es';
import type { Character, Dof, Link } from '../../sim/character/build';
import { centerOfMass } from '../../sim/character/measure';
import type { PoseController } from '../../sim/control/pose';
import type { CoulombFriction } from '../../sim/friction';
import { atan2 } from '../../sim/detmath';
import { GRAVITY, type StepHook } from '../../sim/world';

/**
 * How many radians of the ankles' target per radian of lean error: A.6's ankle (170 N m/rad), its
 * error the lean error itself as the diver's, answered a 6 deg step of the lean target in 1.2 s
 * with a 30 % overshoot, the hips' integral doing most of it; the torque stays within the thesis's
 * limit (|tau| <= kp).
 */
export const ANKLE_LEAN_GAIN = 4;
/** s: lean-rate feedback added to the toe-heel lean error (balance.ts LEAN_DAMPING's role) */
export const BOARD_LEAN_DAMPING = 0.2;
/**
 * s: the time the hips' flexion takes to carry a toe-heel lean error away (an integral action, as
 * balance.ts's hip strategy), and the most it moves the hips from the pose (rad). The ankles alone
 * (A.6's 170 N m/rad, 45 deg of dorsiflexion) could not lean the rider the 14 deg a traverse of the
 * 15 deg floor asks: they reached their range at 0.35 s with the lean still 18 deg short.
 */
export const HIP_LEAN_TIME = 0.25;
export const HIP_REACH = 0.9;
/** rad of both hips' abduction per m of the COM's offset along the board, and per m/s of its speed */
export const NOSE_TAIL_STIFFNESS = 3;
export const NOSE_TAIL_DAMPING = 0.6;
/**
 * s and m: the nose-tail offset's integral action (in metres of offset, within the reach): the
 * spring alone held a 6 cm target at 2.8 cm (the ankles' roll and the knees give under the hips'
 * push), riding down the floor in the crouch.
 */
/**
 * s: how far ahead the rider reads the snow (the terrain anticipation thesis 5.5 says its rider
 * lacked): the balance's target is where the rider will balance on the snow this long from now,
 * its base moved on at its velocity (held at the lip: the rider anticipates the snow, not the air).
 * A person's visuomotor anticipation of a step is of this order (0.2-0.5 s lead of gaze on
 * uneven ground, e.g. Matthis et al. 2018 [C]). Measured riding straight at the right wall at 10.5
 * m/s: the floor's 15 deg lean target falls to 4 deg within 0.05 s as the transition's 3.8 g load
 * comes on, the body cannot follow at that load (the ankles' 2 x 170 N m against 95 kg x 37 m/s^2
 * x the lever), and without anticipation the lean ran away to 61 deg at 0.8 s; with 0.2 s it
 * began straightening before the transition and stayed within 9-12 deg. Riding up a wall and
 * back (tall stance) 0.2 s turned two falls of three into clean turn-arounds (ride.test.ts).
 */
export const ANTICIPATION = 0.2;
export const NOSE_TAIL_TIME = 0.5;
/** rad of the ankles' push per rad of the board's tilt across the snow, in the air */
export const AIR_FLATTEN_GAIN = 1;
/** rad of knee flexion either way per rad of the board's pitch from the snow, in the air, and the most (rad) */
export const AIR_PITCH_GAIN = 2;
export const KNEE_REACH = 0.6;
/**
 * rad of the feet's turn (ankle y, its 20 deg range) and of the waist's twist per rad of the board's
 * heading from the centre of mass's motion, in the air, and the most of each (rad): the twist turns
 * the chest against the heading error, which turns the legs and the board the other way.
 */
export const AIR_YAW_GAIN = 1;
export const YAW_REACH = 0.35;
export const AIR_TWIST_GAIN = -2;
export const TWIST_REACH = 1.0;
/** s: the attitude's offsets are let go over this from the touchdown */
export const AIR_RELEASE = 0.3;
export const NOSE_TAIL_REACH = 0.15;

/**
 * What the balance holds: the toe-heel lean (rad, + towards the toes) and the nose-tail offset (m,
 * + towards the nose); `air`: in the air too, setting the board for the snow it comes down on
 * (attitude below).
 */
export interface BoardBalanceSettings {
  lean: number | null;
  noseTail: number | null;
  air?: boolean;
  /**
   * the lean is held from the snow's normal, not from where the rider balances (loadAngle): the
   * takeoff's, whose rider must stop turning over its toes or heels, not lean for the wall's load
   */
  fromSnow?: boolean;
  /** take the lean the rider has at the next loaded step as the lean held (fromSnow) */
  holdLean?: boolean;
}

/** The balance's reading of the rider: lean (rad) and its rate (rad/s), the nose-tail offset (m) and its speed (m/s). */
export interface BoardBalanceState {
  lean: number;
  leanRate: number;
  /** m: the COM's offset across the board from the snow's normal through its middle (+ towards the toes) */
  across: number;
  /** m: the same from the normal through the ankles' axis (the lever of the load about the ankles) */
  acrossAnkles: number;
  /**
   * rad: the snow's force on a rider in equilibrium from the snow's normal, in the plane across the
   * board (+ towards the toes; apparentLoad): where the rider balances. A board held by its edges
   * across a slope leans the rider plumb (into the hill by the slope's share across the board); on
   * the floor straight down the fall line, square to the snow.
   */
  loadAngle: number;
  /** m/s^2: the snow's force per unit mass on a rider in equilibrium, in the plane across the board */
  load: number;
  noseTail: number;
  noseTailSpeed: number;
  /** whether the board bore any load in the last step */
  loaded: boolean;
}

export class BoardBalance implements StepHook {
  settings: BoardBalanceSettings = { lean: null, noseTail: null };
  /** m: the nose-tail integral's state (a snapshot of the balance keeps it with the settings) */
  noseTailIntegral = 0;
  private readonly ankles: Dof[];
  private readonly hips: Dof[];
  /** the hips' flexion: their offsets are the toe-heel integral's state (kept in the pose's snapshot) */
  private readonly hipsFlexion: Dof[];
  /** the knees' flexion, the nose's leg first: they pitch the board in the air (attitude) */
  private readonly knees: Dof[];
  /** the ankles' turn of the foot about the leg: they turn the board about its normal in the air (attitude) */
  private readonly feet: Dof[];
  /** the waist's twist: the chest turned one way turns the legs and the board the other (attitude) */
  private readonly twist: Dof;
  /** the knees, feet and twist: the air's offsets, let go after the touchdown (releaseAttitude) */
  private readonly attitudeDofs: Dof[];
  /** the attitude's last offsets (rad, attitudeDofs' order) and the touchdown they are let go from (s; null: in the air) */
  airHold: { values: number[]; since: number | null } = { values: [0, 0, 0, 0, 0], since: null };
  private readonly dofIndex: ReadonlyMap<Dof, number>;
  private readonly body: Body;
  private readonly com = new Vec3();
  private readonly comVel = new Vec3();
  private readonly base = new Vec3();
  private readonly baseVel = new Vec3();
  private readonly normal = new Vec3();
  private readonly across = new Vec3();
  private readonly along = new Vec3();
  private readonly d = new Vec3();
  private readonly tmp = new Vec3();
  private readonly pivot = new Vec3();
  private readonly force = new Vec3();
  private readonly aheadForce = new Vec3();
  private readonly aheadAt = new Vec3();
  private readonly aheadNormal = new Vec3();
  /** m/s^2: the board's centripetal acceleration along the snow's normal, as last measured */
  private centripetal = 0;

  constructor(
    private readonly character: Character,
    private readonly pose: PoseController,
    board: Link,
    /** the middle of the board's base, in the board body's frame (m) */
    private readonly baseOffset: Vec3,
    /** the board's friction (its normal force is the load fed forward) */
    private readonly friction: CoulombFriction,
    /**
     * the snow's outward normal under a world point, written into `normal`; returns the
     * centripetal acceleration (m/s^2, along the normal) of a board moving there at `velocity`
     * along the surface's curve
     */
    private readonly snow: (at: Vec3, velocity: Vec3, normal: Vec3, ahead?: boolean) => number,
    names: {
      ankles: readonly [string, string];
      hips: readonly [string, string];
      hipsFlexion: readonly [string, string];
      knees: readonly [string, string];
      feet: readonly [string, string];
      twist: string;
    },
  ) {
    const dof = (n: string) => {
      const d = character.dofByName.get(n);
      if (!d) throw new Error(`board balance: no ${n} in the character`);
      return d;
    };
    this.ankles = names.ankles.map(dof);
    this.hips = names.hips.map(dof);
    this.hipsFlexion = names.hipsFlexion.map(dof);
    this.knees = names.knees.map(dof);
    this.feet = names.feet.map(dof);
    this.twist = dof(names.twist);
    this.attitudeDofs = [...this.knees, ...this.feet, this.twist];
    this.dofIndex = new Map(character.dofs.map((d, i) => [d, i]));
    this.body = board.body;
  }

  measure(): BoardBalanceState {
    const b = this.body;
    centerOfMass(this.character, this.com, this.comVel);
    b.pointToWorldFrame(this.baseOffset, this.base);
    // the base point's velocity: v + w x r
    this.base.vsub(b.position, this.tmp);
    b.angularVelocity.cross(this.tmp, this.tmp);
    b.velocity.vadd(this.tmp, this.baseVel);
    this.centripetal = this.snow(this.base, this.baseVel, this.normal);
    const n = this.normal;
    // the board's length and width on the snow's plane (x: nose, z: toe side)
    const along = b.quaternion.vmult(X, this.along);
    along.addScaledVector(-along.dot(n), n, along);
    along.normalize();
    n.cross(along, this.across);
    // n x along points to the heel side for x nose, y up, z toes (y x x = -z): turn it round
    this.across.negate(this.across);
    // (vsub and vadd with a target return nothing)
    const d = this.d;
    this.com.vsub(this.base, d);
    const v = this.comVel;
    v.vsub(this.baseVel, v);
    const a = d.dot(this.across);
    const u = d.dot(n);
    const rateAcross = v.dot(this.across);
    const rateUp = v.dot(n);
    const load = this.apparentLoad();
    const ahead = this.anticipatedLoad();
    return {
      lean: atan2(a, u),
      leanRate: (rateAcross * u - rateUp * a) / (a * a + u * u),
      across: a,
      loadAngle: atan2(ahead.dot(this.across), ahead.dot(n)),
      load: Math.sqrt(load.dot(this.across) ** 2 + load.dot(n) ** 2),
      acrossAnkles: this.ankleLever(load),
      noseTail: d.dot(along),
      noseTailSpeed: v.dot(along),
      loaded: this.friction.normalForce > 0,
    };
  }

  /**
   * m/s^2 (per unit mass, opposite to the apparent gravity): the snow's force on a rider in
   * equilibrium on the board, in the plane across the board. Not the friction rows' own forces:
   * read back as the target, the side force the rider's push raised leaned it further, and the
   * loop ran away within 0.2 s. Instead the board's motion as the snow guides it: free along
   * itself, held across itself by its edges (no acceleration across, its yaw's aside), and carried
   * round the section's curve (v^2 kappa towards the normal, v its speed in the section's plane).
   */
  private apparentLoad(): Vec3 {
    const f = this.force;
    f.set(0, GRAVITY, 0);
    f.addScaledVector(this.centripetal, this.normal, f);
    return f;
  }

  /**
   * m/s^2: apparentLoad where the board will be ANTICIPATION s from now (its base moved on at its
   * velocity, the section's curve and normal read there), in the world frame.
   */
  private anticipatedLoad(): Vec3 {
    const f = this.aheadForce;
    this.base.addScaledVector(ANTICIPATION, this.baseVel, this.aheadAt);
    const c = this.snow(this.aheadAt, this.baseVel, this.aheadNormal, true);
    f.set(0, GRAVITY, 0);
    f.addScaledVector(c, this.aheadNormal, f);
    return f;
  }

  /**
   * m: the COM's lever about the midpoint of the ankles' pivots, across the board and perpendicular
   * to the snow's force `load` (measure's vectors): what the load's torque about the ankles is.
   */
  private ankleLever(load: Vec3): number {
    const mid = this.tmp.set(0, 0, 0);
    for (const ankle of this.ankles) {
      ankle.joint.parent.pointToWorldFrame(ankle.joint.pivotA, this.pivot);
      mid.vadd(this.pivot, mid);
    }
    mid.scale(1 / this.ankles.length, mid);
    this.com.vsub(mid, mid);
    const fa = load.dot(this.across);
    const fn = load.dot(this.normal);
    const f = Math.sqrt(fa * fa + fn * fn);
    // the offset along the unit across the board perpendicular to the load, in the across plane
    if (f === 0) return mid.dot(this.across);
    return (mid.dot(this.across) * fn - mid.dot(this.normal) * fa) / f;
  }

  /**
   * In the air, for the landing (settings.air): the board is set for the snow it will come down on,
   * read where it will be ANTICIPATION s from now (measure's aheadNormal), and along the rider's
   * motion, by the joints that turn the light board under the body (the body's own attitude is its
   * angular momentum's, which the legs cannot change):
   * - flat across its width (its toe axis in the snow's plane): the ankles' x;
   * - flat along its length (its nose in the snow's plane): the knees, the nose's leg lengthened and
   *   the tail's shortened, or the other way;
   * - its heading along the centre of mass's velocity (nose or tail first): the feet's turn (ankle
   *   y) and the waist's twist against it. In the air the pipe's fall line, along the pipe, gives
   *   the rider 2.5 m/s^2 across a board pointed at the wall (2.9 m/s by the touchdown of a 0.9 s
   *   air), and the rider's slow turn about its long axis (about 2 N m s) turned the board 45 deg
   *   in the wall's plane by the touchdown; landing with that motion across the board, its edge
   *   stopped the board and tripped the rider over it within 0.1 s.
   * Measured on the straight air (crouch left y 0, takeoff at 0.78 s x 0.5 y 0.2, landing at 1.4 s):
   * touchdown 2.9 m up the right wall with the board 12 deg from the snow (30 without), its
   * heading 7 deg from the motion (20-25), and the rider leaning where it balances (-14 deg for
   * -11). Not adopted: the hips' flexion setting the lean in the air (its integral carried a 0.9
   * rad fold onto the snow, and the lean moved 5 deg for it).
   * Tried and taken out (issue 11): reading the snow and the motion where the ballistic path comes
   * down (the COM's parabola from this step) instead of ANTICIPATION s ahead and the COM's velocity
   * relative to the board's base (the heading's known flaw): it crashed the three gallery files
   * authored with the 0.2 s reading, and no gallery trick came to use it (the spin takeoff, the
   * back 360 and the back 360 with grab land without it).
   */
  private attitude(time: number): void {
    const offsets = this.pose.offsets;
    // the snow ANTICIPATION s ahead and the COM's velocity relative to the board's base
    const snowNormal = this.aheadNormal;
    const motion = this.comVel;
    // the toe axis's tilt out of the snow's plane (+ toe edge away from the snow), ahead
    const toe = this.body.quaternion.vmult(Z, this.tmp);
    const sine = Math.max(-1, Math.min(1, toe.dot(snowNormal)));
    const tilt = atan2(sine, Math.sqrt(1 - sine * sine));
    for (const ankle of this.ankles) {
      const i = this.dofIndex.get(ankle)!;
      ankle.joint.measure();
      const current = ankle.sign * ankle.joint.angles[ankle.index];
      const push = Math.min(QUARTER, Math.max(-QUARTER, AIR_FLATTEN_GAIN * tilt));
      offsets[i] = current + push - this.pose.target(i, time);
    }
    // the nose's tilt out of the snow's plane (+ nose away from the snow): the legs lengthen on the
    // side that is off the snow and shorten on the other, the board turning about its toe axis
    const along = this.body.quaternion.vmult(X, this.tmp);
    const nose = Math.max(-1, Math.min(1, along.dot(snowNormal)));
    const pitch = atan2(nose, Math.sqrt(1 - nose * nose));
    const [front, rear] = this.knees;
    const bend = Math.min(KNEE_REACH, Math.max(-KNEE_REACH, AIR_PITCH_GAIN * pitch));
    offsets[this.dofIndex.get(front)!] = -bend;
    offsets[this.dofIndex.get(rear)!] = bend;
    // the board's heading on the snow along the centre of mass's motion (nose or tail first)
    const across = this.body.quaternion.vmult(Z, this.tmp).dot(motion);
    const length = this.body.quaternion.vmult(X, this.tmp).dot(motion);
    const yaw = atan2(across, Math.abs(length)) * (length < 0 ? -1 : 1);
    const turn = Math.min(YAW_REACH, Math.max(-YAW_REACH, AIR_YAW_GAIN * yaw));
    for (const foot of this.feet) offsets[this.dofIndex.get(foot)!] = turn * foot.sign;
    const wind = Math.min(TWIST_REACH, Math.max(-TWIST_REACH, AIR_TWIST_GAIN * yaw));
    offsets[this.dofIndex.get(this.twist)!] = wind;
    const hold = this.airHold;
    this.attitudeDofs.forEach((d, k) => (hold.values[k] = offsets[this.dofIndex.get(d)!]));
    hold.since = null;
  }

  /**
   * The air's pitch, heading and twist offsets (attitude) are let go over AIR_RELEASE s from the
   * touchdown, not at once: dropped in one step, a 26 deg knee difference and a 1 rad twist at
   * 2500 N m/rad jolted the rider off the board as it landed.
   */
  private releaseAttitude(time: number): void {
    const offsets = this.pose.offsets;
    const dofs = this.attitudeDofs;
    const hold = this.airHold;
    if (!this.settings.air) {
      hold.values.fill(0);
      hold.since = null;
    } else if (this.friction.normalForce > 0 && hold.since === null) hold.since = time;
    const left = hold.since === null ? 1 : Math.max(0, 1 - (time - hold.since) / AIR_RELEASE);
    for (let k = 0; k < dofs.length; k++) offsets[this.dofIndex.get(dofs[k])!] = hold.values[k] * left;
  }

  beforeStep(time: number): void {
    const offsets = this.pose.offsets;
    for (const d of this.ankles) offsets[this.dofIndex.get(d)!] = 0;
    for (const d of this.hips) offsets[this.dofIndex.get(d)!] = 0;
    this.releaseAttitude(time);
    let target = this.settings.lean;
    const noseTail = this.settings.noseTail;
    if (target === null) for (const d of this.hipsFlexion) offsets[this.dofIndex.get(d)!] = 0;
    if (noseTail === null) this.noseTailIntegral = 0;
    if (target === null && noseTail === null) return;
    const state = this.measure();
    if (!state.loaded) {
      if (this.settings.air && target !== null) this.attitude(time);
      return;
    }
    if (this.settings.holdLean) {
      this.settings = { ...this.settings, lean: state.lean, fromSnow: true, holdLean: false };
      target = state.lean;
    }
    if (target !== null) {
      // (summed from 0 in the ankles' order, as a reduce would: the same bits)
      let kp = 0;
      for (const a of this.ankles) kp += a.gains[this.pose.phase].kp;
      // the load's torque about the ankles' axis (5 cm behind the board's centre line), over the
      // ankles' stiffness: fed forward about the board's centre line instead, the lean settled 5 deg
      // towards the toes (the ankles' PD then carries the rest)
      const load = (this.character.totalMass * state.load * state.acrossAnkles) / kp;
      const from = this.settings.fromSnow ? 0 : state.loadAngle;
      const leanError = state.lean - target - from + BOARD_LEAN_DAMPING * state.leanRate;
      const error = ANKLE_LEAN_GAIN * leanError + load;
      // the hips fold (hip x is minus the flexion) while the COM is behind its target, within reach
      for (const hip of this.hipsFlexion) {
        const i = this.dofIndex.get(hip)!;
        const next = offsets[i] + (leanError * this.pose.h) / HIP_LEAN_TIME;
        offsets[i] = Math.min(HIP_REACH, Math.max(-HIP_REACH, next));
      }
      for (const ankle of this.ankles) {
        const i = this.dofIndex.get(ankle)!;
        ankle.joint.measure();
        const current = ankle.sign * ankle.joint.angles[ankle.index];
        // within a quarter turn of where the ankle is: past its range the row pushes at its limit
        // anyway, and a target turned half round would wrap (seen: a run that blew up at 2.05 s)
        const push = Math.min(QUARTER, Math.max(-QUARTER, error));
        offsets[i] = current + push - this.pose.target(i, time);
      }
    }
    if (noseTail !== null) {
      const error = state.noseTail - noseTail;
      this.noseTailIntegral += (error * this.pose.h) / NOSE_TAIL_TIME;
      this.noseTailIntegral = Math.min(NOSE_TAIL_REACH, Math.max(-NOSE_TAIL_REACH, this.noseTailIntegral));
      const push =
        NOSE_TAIL_STIFFNESS * (error + this.noseTailIntegral) + NOSE_TAIL_DAMPING * state.noseTailSpeed;
      const [l, r] = this.hips;
      offsets[this.dofIndex.get(l)!] += push;
      offsets[this.dofIndex.get(r)!] -= push;
    }
  }
}

const X = new Vec3(1, 0, 0);
const Z = new Vec3(0, 0, 1);
const QUARTER = Math.PI / 2;
