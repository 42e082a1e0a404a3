/**
 * An online session, independent of the worker's messaging so it runs the same in tests: a dive
 * simulation the user drives by applying actions at the current simulated time, with its event
 * list, live rotation and the frames not yet sent.
 */
import { Quaternion, Vec3 } from 'cannon-es';
import { DiveSimulation } from '../sports/diving/simulation';
import { DIVING_ACTION_BY_ID, paramValue } from '../sports/diving/actions';
import { divingPose } from '../sports/diving/pose';
import { buildCharacter, placeCharacter, type Character } from '../sim/character/build';
import { characterGeometry } from '../sim/character/geometry';
import { DIVER } from '../sports/diving/diver';
import { MAX_MOTION_SECONDS } from '../motion/document';
import { LiveRotation } from '../analysis/live';
import { reportFor, type MotionReport } from '../analysis/report';
import type { DivingActionId } from '../sports/diving/actionIds';
import { FRAME_BODY_STRIDE, type LiveStats, type MotionEventData } from './protocol';
import { recordingFrames, type FrameChunk } from './frames';

export class OnlineSession {
  readonly simulation: DiveSimulation;
  readonly events: MotionEventData[] = [];
  private readonly rotation: LiveRotation;
  /** frames of the recording already handed out */
  private sentFrames = 0;
  private finishedReport: MotionReport | null = null;

  constructor(
    readonly platform: 5 | 10,
    first: MotionEventData,
  ) {
    this.simulation = new DiveSimulation(platform, first);
    this.simulation.apply(first.action, first.x, first.y);
    this.events.push({ ...first, t: 0 });
    this.rotation = new LiveRotation(this.simulation.facing === 'forward' ? 1 : -1);
  }

  get geometry() {
    return characterGeometry(this.simulation.character);
  }

  get time(): number {
    return this.simulation.time;
  }

  /** The session is over: the dive ended in the water, or the time cap of a motion was reached. */
  get over(): boolean {
    return this.simulation.finished || this.simulation.time >= MAX_MOTION_SECONDS;
  }

  /** Applies an action now; returns the event, or throws with the reason it cannot follow. */
  apply(action: DivingActionId, x: number, y: number): MotionEventData {
    if (this.over) throw new Error('the dive is over');
    this.simulation.apply(action, x, y);
    const event = { t: this.simulation.time, action, x, y };
    this.events.push(event);
    return event;
  }

  problemWith(action: DivingActionId): string | null {
    return this.over ? 'the dive is over' : this.simulation.problemWith(action);
  }

  step(): void {
    const sim = this.simulation;
    sim.step();
    if (sim.stepCount % 8 === 0) this.track();
  }

  private track(): void {
    const sim = this.simulation;
    const pelvis = sim.character.linkByName.get('pelvis')!.body;
    const head = sim.character.linkByName.get('head')!.body;
    const up = pelvis.quaternion.vmult(new Vec3(0, 1, 0));
    const m = sim.pool.moments;
    const airborne = sim.physics.world.contacts.length === 0 && m.firstWaterContact === null;
    const p = pelvis.position;
    const h = head.position;
    const w = pelvis.angularVelocity;
    this.rotation.update(
      [p.x, p.y, p.z],
      [h.x, h.y, h.z],
      [up.x, up.y, up.z],
      [w.x, w.y, w.z],
      0.008,
      airborne,
    );
  }

  stats(): LiveStats {
    const sim = this.simulation;
    let y = 0;
    for (const l of sim.character.links) y += l.mass * l.body.position.y;
    const m = sim.pool.moments;
    return {
      time: sim.time,
      comHeight: y / sim.character.totalMass,
      somersaultDegrees: this.rotation.somersaultDegrees,
      twistDegrees: this.rotation.twistDegrees,
      action: sim.current?.id ?? null,
      phase:
        m.firstWaterContact !== null
          ? 'water'
          : // before the first step no contact has been computed yet: the diver stands ready
            sim.stepCount === 0 || sim.physics.world.contacts.length > 0
            ? 'platform'
            : 'flight',
    };
  }

  /** Frames recorded since the last call, as positions and orientations (Float32, transferable). */
  takeFrames(): FrameChunk | null {
    const rec = this.simulation.recording;
    if (rec.frameCount <= this.sentFrames) return null;
    const chunk = recordingFrames(rec, this.sentFrames);
    this.sentFrames = rec.frameCount;
    return chunk;
  }

  /** The analysis of the dive, once it is over. */
  report(): MotionReport {
    this.finishedReport ??= reportFor(this.simulation.recording, this.platform, 0);
    return this.finishedReport;
  }
}

/** The target pose of an action at (x, y), standing upright at the origin: for the inset. */
export class PosePreview {
  private readonly character: Character = buildCharacter(DIVER, 0.001);

  pose(action: DivingActionId, x: number, y: number): Float32Array {
    const a = DIVING_ACTION_BY_ID.get(action);
    if (!a) throw new Error(`unknown action "${action}"`);
    const command = a.command(paramValue(a.x, x), paramValue(a.y, y));
    placeCharacter(this.character, new Vec3(0, 0, 0), new Quaternion(), divingPose(command.pose));
    const out = new Float32Array(this.character.links.length * FRAME_BODY_STRIDE);
    this.character.links.forEach((l, i) => {
      const p = l.body.position;
      const q = l.body.quaternion;
      out.set([p.x, p.y, p.z, q.x, q.y, q.z, q.w], i * FRAME_BODY_STRIDE);
    });
    return out;
  }
}
