/**
 * A snowboarder riding the half-pipe: the rider of tables A.5/A.6 (./snowboarder.ts) on a pipe
 * (./pipe.ts) with the board running on the snow along its base's two edges (contact.ts addRunner)
 * with its Coulomb friction along and across it and the torsional row (./site.ts boardFriction),
 * the boots and every other link touching the snow at the corners of their shapes with clothing's
 * friction, air drag on the whole body, the pose controller holding a pose and the balance (below)
 * keeping the rider over the board. This is the simulation foundation the sport's engine will
 * drive with the actions of table B.3; it records what the analysis will need: which part first
 * touched the snow other than the board, and when the board was last on the snow.
 *
 * The balance (thesis 5.5: "the principal reason [it was the hardest sport] being the difficulty of
 * maintaining balance at a variety of points in the half-pipe"). The rider stands sideways on the
 * board, so the two directions of balance are the board's width (toe-heel: the rider's fore-aft)
 * and its length (nose-tail: the rider's sideways). Both are measured perpendicular to the board
 * (balance.ts upright 'supports'), relative to the board's own motion: up a transition the board's
 * frame accelerates towards the curve's centre, and a rider in equilibrium there stands square to
 * the board, not plumb, exactly as on an incline (the centripetal load adds to gravity's component
 * along the board's normal, and the rider's COM stays on that normal through the board's middle).
 * - toe-heel: the ankles (A.6's ankle x, 170/17 each; the board is the foot of both) as the diver's
 *   ankle strategy (an inverted pendulum over the board's centre line, its gravity torque fed
 *   forward), the board's 0.35 m width its base of support;
 * - nose-tail: the hips' abduction in parallel (A.6's hip z, 4000/60 in stance), which moves the
 *   pelvis and all above it along the board like a parallelogram of the two legs, as the diver's
 *   hip strategy moves it across the feet.
 * The board's own attitude on the snow is the snow's: the runner's edges and the torsional row.
 */
import { Quaternion, Vec3, type Body } from 'cannon-es';
import {
  buildCharacter,
  placeCharacter,
  type Character,
  type Link,
  type PoseAngles,
} from '../../sim/character/build';
import { boxCorners, shapePoints, type RunningFace } from '../../sim/contact';
import { PoseController } from '../../sim/control/pose';
import { AirDrag } from '../../sim/drag';
import type { CoulombFriction } from '../../sim/friction';
import { atan2 } from '../../sim/detmath';
import { setAxisRotation, type Vec3Tuple } from '../../sim/rotation';
import type { FlatGSSolver } from '../../sim/solver';
import { PhysicsWorld } from '../../sim/world';
import { buildPipe, pipeFrame, PIPES, type HalfPipe, type PipeName } from './pipe';
import { addPipe, boardFriction, bodyFriction, type PipeInWorld } from './site';
import { axisValue } from '../sport';
import { HALFPIPE_ACTION_BY_ID, transitionProblem, type HalfpipeAction } from './actions';
import { BoardBalance } from './balance';
import { snowboarderPose } from './pose';
import { AIR_DENSITY, RIDER_DRAG_AREA } from './snow';
import { A5, BOARD_BASE, BOARD_CENTER, BOARD_HALF, BOOT_HALF, SNOWBOARDER } from './snowboarder';

/** The parts of the rider that may touch the snow, for a crash's words. */
export type RiderPart = 'board' | 'boots' | 'legs' | 'seat' | 'trunk' | 'hands' | 'head';

/** What touches the snow, by link (the board link's boots are a second entry of its body). */
const PART_OF_LINK: Readonly<Record<string, RiderPart>> = {
  pelvis: 'seat',
  thighL: 'seat',
  thighR: 'seat',
  shinL: 'legs',
  shinR: 'legs',
  chest: 'trunk',
  upperArmL: 'trunk',
  upperArmR: 'trunk',
  head: 'head',
  forearmL: 'hands',
  forearmR: 'hands',
};

/** The balance's dofs: toe-heel by the ankles' x and the hips' flexion, nose-tail by the hips' abduction (./balance.ts). */
export const SNOWBOARDER_BALANCE = {
  ankles: ['ankleL.x', 'ankleR.x'],
  hips: ['hipL.z', 'hipR.z'],
  hipsFlexion: ['hipL.x', 'hipR.x'],
  // the left foot is the nose's (regular stance)
  knees: ['kneeL.x', 'kneeR.x'],
  feet: ['ankleL.y', 'ankleR.y'],
  twist: 'waist.y',
} as const;

/**
 * Gauss-Seidel iterations of the rider's world, more than the world's default 6 (world.ts): the loop
 * through the board converges more slowly than a tree of joints. Measured on a 1 m drop onto the
 * floor (tests/sports/halfpipe/ride.test.ts): the right knee, the joint farthest round the loop from
 * the pelvis, came 1.20 mm apart with 6, 0.89 with 8 and 0.63 with 10.
 *
 * Fewer, tried for issue 11's speed row (the drop's worst joint gap, then the back grab from the
 * start in simulated s per CPU s, median of 8 runs alternating in one process, load 6-12): with
 * today's rider the drop opens 0.76 mm at 10, 0.86 at 9, 1.01 at 8, 1.20 at 7 and 1.44 at 6, the
 * gap built over the landing's 0.1 s of compression, not at its first step (10 iterations from the
 * first contact on gave 0.76 whatever came before; 30 gave 0.11). 6 throughout ran 16.7-17.0 where
 * 10 ran 14.3-14.7. Reordering the joints (the loop's in ring order, from either foot, the ankles
 * first, all reversed) opened it 1.65-1.76 mm at 6. Warm-starting the joints' rows from their last
 * impulse (tried in src/sim/solver.ts, not kept) closed the drop to 0.96 mm at 6 but tipped the
 * passive wall rides over (the trunk on the snow), and at 8 passed everything for 3.7 % of speed.
 * 6 iterations while the snow carries under 1000 N (the air and the floor) and 10 otherwise passed
 * every ride, loop and friction test (the drop 0.96 mm) for 9 % (14.7 -> 16.1), but moved every
 * half-pipe trajectory: the back grab re-authored and landed (27th of 80 samples), the crash stayed
 * a back-grab crash, but 180 front-grab samples found no landing, and the straight air of
 * landing.test.ts no longer lands at 0.80 s: not adopted.
 */
export const RIDE_SOLVER_ITERATIONS = 10;

/** m: the board's base is put this far above the snow, so the first step starts touching */
const GAP = 0.0005;

/** Where and how a ride starts. */
export interface RideStart {
  /** m: along the pipe's fall line from its top, across it (the section's s), on the floor or a wall */
  readonly along: number;
  readonly across: number;
  /**
   * deg: the board's nose from the fall line, turned about the snow's normal, + towards the left
   * wall (the section's -s); 0 rides straight down the pipe nose first
   */
  readonly headingDeg: number;
  /** m/s: the start's speed along the board's nose */
  readonly speed: number;
}

/** A point of a link's table frame (m), in its body's frame. */
function tableToBody(link: Link, p: Vec3Tuple): Vec3 {
  const v = new Vec3(p[0] - link.com[0], p[1] - link.com[1], p[2] - link.com[2]);
  if (link.frame) link.frame.conjugate().vmult(v, v);
  return v;
}

export class Ride {
  readonly physics = new PhysicsWorld();
  readonly character: Character;
  readonly pose: PoseController;
  readonly balance: BoardBalance;
  readonly pipe: HalfPipe;
  readonly terrain: PipeInWorld;
  readonly drag: AirDrag;
  /** the board's friction first, then every other link's */
  readonly friction: CoulombFriction[];
  readonly board: Body;
  /** s: each part's first touch of the snow (null: not yet) */
  readonly firstTouch: Record<RiderPart, number | null> = {
    board: null,
    boots: null,
    legs: null,
    seat: null,
    trunk: null,
    hands: null,
    head: null,
  };
  /** s: the last step the board's base touched the snow (null: never) */
  boardOnSnowAt: number | null = null;
  /** the parts touching the snow in the last step */
  readonly touching = new Set<RiderPart>();
  private readonly partOfEntry: RiderPart[] = [];
  /** the pipe's frame from the world's (pipeFrame's inverse), made once: the run's end asks every step */
  private readonly pipeFromWorld: Quaternion;
  /** the last action applied (null: none yet, the start pose held) */
  current: HalfpipeAction | null = null;
  /** deg: the waist twist (x) of the last crouch applied, which a takeoff reads (actions.ts SPIN_TAKEOFF) */
  wound = 0;

  constructor(pipeName: PipeName, start: RideStart, angles: PoseAngles) {
    const physics = this.physics;
    (physics.world.solver as FlatGSSolver).iterations = RIDE_SOLVER_ITERATIONS;
    this.pipe = buildPipe(PIPES[pipeName]);
    this.pipeFromWorld = pipeFrame(this.pipe.spec).conjugate();
    this.terrain = addPipe(physics, this.pipe);
    this.character = buildCharacter(SNOWBOARDER, physics.h);
    const links = this.character.links;
    for (const l of links) physics.addBody(l.body);
    for (const j of this.character.joints) physics.world.addConstraint(j);

    const contact = this.terrain.contact;
    const frictions: CoulombFriction[] = [];
    let board: Body | null = null;
    for (const link of links) {
      const body = link.body;
      if (link.name === 'board') {
        board = body;
        const face: RunningFace = {
          centre: tableToBody(link, [BOARD_CENTER[0], BOARD_BASE, BOARD_CENTER[2]]),
          along: new Vec3(1, 0, 0),
          up: new Vec3(0, 1, 0),
          halfWidth: BOARD_HALF[2],
          halfLength: BOARD_HALF[0],
        };
        this.partOfEntry[contact.addRunner(body, face)] = 'board';
        const boots = [A5.foot.com, [-A5.foot.com[0], A5.foot.com[1], A5.foot.com[2]] as Vec3Tuple].flatMap(
          (c) =>
            boxCorners(BOOT_HALF[0], BOOT_HALF[1], BOOT_HALF[2]).map((p) => p.vadd(tableToBody(link, c))),
        );
        this.partOfEntry[contact.addBody(body, boots)] = 'boots';
        frictions.unshift(boardFriction(physics, this.terrain, body, face.along));
      } else {
        this.partOfEntry[contact.addBody(body, shapePoints(body))] = PART_OF_LINK[link.name];
        frictions.push(bodyFriction(physics, this.terrain, body));
      }
    }
    this.board = board!;
    this.friction = frictions;

    this.pose = new PoseController(this.character, physics.h);
    const boardLink = this.character.linkByName.get('board')!;
    const frame = pipeFrame(this.pipe.spec);
    const inverse = frame.conjugate();
    const local = new Vec3();
    const localVelocity = new Vec3();
    this.balance = new BoardBalance(
      this.character,
      this.pose,
      boardLink,
      tableToBody(boardLink, [0, BOARD_BASE, BOARD_CENTER[2]]),
      frictions[0],
      (at, velocity, out, ahead) => {
        // the section's normal under the point, turned out of the terrain frame
        inverse.vmult(at, local);
        // the rider anticipates the snow, not the air beyond the lip
        if (ahead) local.z = Math.min(this.pipe.lip, Math.max(-this.pipe.lip, local.z));
        const chain = this.pipe.chain;
        const [ns, ny] = chain.normalAt(local.z);
        frame.vmult(out.set(0, ny, ns), out);
        // the speed along the section's curve: the velocity in the section's plane, less its normal part
        inverse.vmult(velocity, localVelocity);
        const vn = localVelocity.z * ns + localVelocity.y * ny;
        const v2 = localVelocity.z * localVelocity.z + localVelocity.y * localVelocity.y - vn * vn;
        return v2 * chain.pieces[chain.pieceAt(local.z)].curvature;
      },
      SNOWBOARDER_BALANCE,
    );
    this.drag = new AirDrag(
      links.map((l) => l.body),
      AIR_DENSITY,
      RIDER_DRAG_AREA,
    );
    // balance sets offsets the pose controller then writes
    physics.addHook(this.balance);
    physics.addHook(this.pose);
    physics.addHook(this.drag);
    physics.addHook({ afterStep: (t) => this.readContacts(t) });

    const poised = this.poise(start, angles);
    this.pose.jumpTo(poised, 0);
    this.balance.settings = { lean: 0, noseTail: 0 };
  }

  /**
   * Places the rider at the start leaning where it balances (BoardBalance's loadAngle: plumb on a
   * traverse of the floor, into the curve on a wall), the pose's ankles turned by the difference:
   * started square to the snow across the 15 deg floor, the rider's COM was 18 deg downhill of
   * plumb, outside the board's width, and no push of the ankles could bring it back. Returns the
   * pose as placed.
   */
  private poise(start: RideStart, angles: PoseAngles): PoseAngles {
    const poised: Record<string, number> = { ...angles };
    for (let k = 0; k < 4; k++) {
      this.place(start, poised);
      const state = this.balance.measure();
      const turn = state.lean - state.loadAngle;
      // the ankles' x turns the body about them; + tips it towards the heels
      for (const ankle of SNOWBOARDER_BALANCE.ankles) poised[ankle] = (poised[ankle] ?? 0) + turn;
    }
    this.place(start, poised);
    return poised;
  }

  /** Puts the rider on the snow at the start, the board flat on it, moving at the start's speed along the board. */
  private place(start: RideStart, angles: PoseAngles): void {
    const spec = this.pipe.spec;
    const chain = this.pipe.chain;
    // the snow's frame at the start: the section's normal there, turned about the fall line (the
    // angles' sines from detmath, as every number the trajectory depends on: the same bits in every engine)
    const [ns, ny] = chain.normalAt(start.across);
    const tilt = atan2(ns, ny);
    const frame = pipeFrame(spec);
    // in the terrain frame (x along, y up, z = s) the normal (0, ny, ns) is y turned about x by -tilt
    const surface = frame
      .mult(setAxisRotation(new Quaternion(), 'x', -tilt))
      .mult(setAxisRotation(new Quaternion(), 'y', (start.headingDeg * Math.PI) / 180));
    const character = this.character;
    placeCharacter(character, new Vec3(), new Quaternion(), angles);
    const board = character.linkByName.get('board')!;
    // the board's table frame relative to the pelvis, the pelvis unturned (the board has no rotated frame)
    const rel = board.body.quaternion.clone();
    placeCharacter(character, new Vec3(), surface.mult(rel.conjugate()), angles);
    const base = board.body.pointToWorldFrame(tableToBody(board, [0, BOARD_BASE, BOARD_CENTER[2]]));
    const point = frame.vmult(new Vec3(start.along, chain.heightAt(start.across), start.across));
    const normal = surface.vmult(new Vec3(0, 1, 0));
    const shift = point.vsub(base).vadd(normal.scale(GAP));
    const velocity = surface.vmult(new Vec3(start.speed, 0, 0));
    for (const link of character.links) {
      link.body.position.vadd(shift, link.body.position);
      link.body.velocity.copy(velocity);
    }
  }

  private readContacts(time: number): void {
    const contacts = this.physics.world.contacts;
    const contact = this.terrain.contact;
    this.touching.clear();
    for (let i = 0; i < contacts.length; i++) {
      const entry = contact.entryOf(contacts[i]);
      if (entry < 0) continue;
      const part = this.partOfEntry[entry];
      this.touching.add(part);
      if (part === 'board') this.boardOnSnowAt = time;
      if (this.firstTouch[part] === null) this.firstTouch[part] = time;
    }
  }

  /** s: the first touch of the snow by a part other than the board (null: none), and the part. */
  get fall(): { part: RiderPart; at: number } | null {
    let first: { part: RiderPart; at: number } | null = null;
    for (const part of Object.keys(this.firstTouch) as RiderPart[]) {
      const at = this.firstTouch[part];
      if (part !== 'board' && at !== null && (first === null || at < first.at)) first = { part, at };
    }
    return first;
  }

  /** The board's centre in the pipe's terms: m along the fall line, across (s), up from the floor's plane. */
  boardInPipe(out = new Vec3()): Vec3 {
    return this.pipeFromWorld.vmult(this.board.position, out);
  }

  /**
   * Applies a half-pipe action (./actions.ts) pressed at (u, v) in [0,1]^2 now: its pose, phase and
   * balance; refused, in words, when it cannot follow the current action.
   */
  apply(id: string, u: number, v: number): void {
    const action = HALFPIPE_ACTION_BY_ID.get(id);
    if (!action) throw new Error(`"${id}" is not a half-pipe action`);
    const problem = transitionProblem(this.current, action);
    if (problem) throw new Error(problem);
    const x = axisValue(action.x, u);
    const command = action.command(x, axisValue(action.y, v), this.wound);
    if (action.stage === 'ride') this.wound = x;
    const t = this.physics.time;
    this.pose.setPhase(command.phase ?? action.phase, null, t);
    this.pose.moveTo(snowboarderPose(command.pose), t, command.duration);
    // the nose-tail offset is kept unless the command sets it
    const { noseTail } = this.balance.settings;
    this.balance.settings = { noseTail, ...command.balance };
    this.current = action;
  }

  step(): void {
    this.physics.step();
  }
}
