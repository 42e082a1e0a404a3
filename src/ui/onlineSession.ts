/**
 * The online session's driver: connects the worker's client to the store and keeps the frames.
 * It turns the user's commands (press a pad, start, pause, step, restart, speed, sport and
 * environment) into worker commands and the worker's answers into store updates; streamed frames
 * go into a FrameBuffer (and the impact watch) that the render loop samples, never into the store.
 */
import { actionOf, SPORTS, sportOf, type SportId, type SportSetting } from '../sports';
import type { LinkGeometry } from '../sim/character/geometry';
import type { SimulationClient } from '../worker/client';
import type { LiveStats, MotionEventData, PushData } from '../worker/protocol';
import { FrameBuffer } from '../view';
import type { PadPoint, SessionStore, Speed } from '../state/sessionStore';
import {
  clockPaused,
  clockReported,
  clockStarted,
  motionFinished,
  eventApplied,
  failed,
  padPressed,
  pushGiven,
  restarting,
  speedChosen,
  standingReady,
} from '../state/sessionUpdates';
import { ImpactWatch } from './impactWatch';
import { venueOf } from '../view';

/** ms one Step advances: two frames, about one display frame at 1x */
export const STEP_MS = 16;
/** s of frames kept for the view (a dive is shorter; the ring bounds memory either way) */
const FRAME_SECONDS = 65;

/** The impact watch of a setting: its sport's landmarks on its venue's surface. */
export const impactWatchFor = (geometry: readonly LinkGeometry[], setting: SportSetting): ImpactWatch =>
  new ImpactWatch(
    geometry,
    sportOf(setting.sport).landmarks,
    venueOf(setting.sport).impactSurface(setting.environment),
  );

export class OnlineSessionDriver {
  /** the current dive's frames, for the render loop; replaced when the diver changes */
  frames: FrameBuffer | null = null;
  geometry: readonly LinkGeometry[] | null = null;
  impactWatch: ImpactWatch | null = null;
  /** bumped on every new session, so the view knows to set the diver again */
  generation = 0;
  /** the mounted 3D view's loop (for the test hook: the simulated time on screen) */
  view: { readonly time: number } | null = null;
  private readonly offs: (() => void)[] = [];
  /** a session being started: later commands wait for it */
  private starting: Promise<void> = Promise.resolve();
  private previewInFlight = false;
  private waitingPreview: {
    action: string;
    point: PadPoint;
    before: readonly string[];
    resolve: (states: Float32Array | null) => void;
  } | null = null;

  constructor(
    readonly client: SimulationClient,
    readonly store: SessionStore,
  ) {
    const set = store.setState;
    this.offs.push(
      client.on('ready', (m) => this.adopt(m.geometry)),
      client.on('frames', (m) => {
        this.frames?.push(m.t0, m.interval, m.count, m.states);
        this.impactWatch?.push(m.t0, m.interval, m.count, m.states);
      }),
      client.on('clock', (m) => set(clockReported(m, performance.now()))),
      client.on('finished', (m) => set(motionFinished(m.report, m.events, m.pushes))),
      client.on('error', (m) => set(failed(`simulation error: ${m.message}`))),
    );
  }

  /** A new athlete (a new session or an opened motion): empty frames, a new impact watch. */
  adopt(geometry: readonly LinkGeometry[]): void {
    this.geometry = geometry;
    this.frames = new FrameBuffer(geometry.length, FRAME_SECONDS);
    this.impactWatch = impactWatchFor(geometry, this.state.setting);
    this.generation++;
  }

  private get state() {
    return this.store.getState();
  }

  /** A new motion in `setting` with the athlete standing after `first`; the clock waits. */
  restart(setting: SportSetting = this.state.setting, first?: MotionEventData): Promise<void> {
    const now = this.state.events[0];
    // the motion's own start again, if the new setting allows it (another kicker has another start)
    const again = now && sportOf(setting.sport).sequenceProblem([now.action], setting.environment) === null;
    const stand =
      first ?? (setting.sport === this.state.setting.sport && again ? now : this.firstStand(setting));
    this.store.setState(restarting(setting));
    this.starting = this.client.start(setting, { ...stand, t: 0 }).then(() => {
      this.client.setSpeed(this.state.speed);
      this.store.setState(standingReady({ ...stand, t: 0 }));
    });
    return this.starting;
  }

  /**
   * The setting's first start action the environment allows (a diver's stand forward, the start
   * for the kicker), at its last pressed point, else at the sport's default point.
   */
  private firstStand(setting: SportSetting): MotionEventData {
    const sport = sportOf(setting.sport);
    const action =
      sport.startActions.find((id) => sport.sequenceProblem([id], setting.environment) === null) ??
      sport.startActions[0];
    const p = this.state.lastPressed[action] ?? sport.startPoint;
    return { t: 0, action, x: p.x, y: p.y };
  }

  /** A new motion in another environment of the same sport (one of its definition's choices). */
  setEnvironment(environment: SportSetting['environment']): Promise<void> {
    return this.restart({ sport: this.state.setting.sport, environment } as SportSetting);
  }

  /** A new motion of another sport, in its initial environment. */
  setSport(sport: SportId): Promise<void> {
    if (sport === this.state.setting.sport) return this.starting;
    return this.restart({ sport, environment: SPORTS[sport].environment.initial } as SportSetting);
  }

  /** Start the clock of a diver standing ready, or resume a paused dive. */
  run(): void {
    const { status } = this.state;
    if (status !== 'ready' && status !== 'paused') return;
    this.client.resume();
    this.store.setState(clockStarted);
  }

  pause(): void {
    if (this.state.status !== 'running') return;
    this.client.pause();
    this.store.setState(clockPaused);
  }

  /** Play/pause (Alt+K): starts, pauses or resumes. */
  togglePlay(): void {
    if (this.state.status === 'running') this.pause();
    else this.run();
  }

  /** Advances a paused (or not yet started) dive by `ms`; resolves with the stats after it. */
  step(ms: number = STEP_MS): Promise<LiveStats | null> {
    const { status, stats } = this.state;
    if (status !== 'ready' && status !== 'paused') return Promise.resolve(null);
    const target = (stats?.time ?? 0) + Math.round(ms) / 1000;
    this.store.setState(clockPaused);
    const reached = new Promise<LiveStats>((resolve) => {
      const off = this.client.on('clock', (m) => {
        // or the motion ended before the target (the worker steps no further)
        if (m.stats.time >= target - 1e-6 || m.stats.phase === this.endPhase) {
          off();
          resolve(m.stats);
        }
      });
    });
    this.client.step(ms);
    return reached;
  }

  /** the sport's last live phase ("water", "landed"): the motion is over there */
  private get endPhase(): string {
    const phases = Object.keys(sportOf(this.state.setting.sport).words.phases);
    return phases[phases.length - 1];
  }

  setSpeed(speed: Speed): void {
    this.client.setSpeed(speed);
    this.store.setState(speedChosen(speed));
  }

  /**
   * A press on a pad at `point`: a stand on a diver standing ready begins the dive with that stand
   * and starts the clock; otherwise the action is applied at the current simulated time.
   */
  async press(action: string, point: PadPoint): Promise<void> {
    await this.starting;
    const { status } = this.state;
    const set = this.store.setState;
    set(padPressed(action, point));
    if (status === 'loading' || status === 'finished') return;
    if (status === 'ready') {
      // only a start action (a stand) begins a new motion from standing ready
      if (!sportOf(this.state.setting.sport).startActions.includes(action)) return;
      await this.restart(this.state.setting, { t: 0, action, ...point });
      this.run();
      return;
    }
    const answer = await this.client.apply(action, point.x, point.y);
    if ('event' in answer) set(eventApplied(answer.event));
    else {
      const label = actionOf(this.state.setting.sport, action)?.label ?? action;
      set(failed(`"${label}" was refused: ${answer.reason}`));
    }
  }

  /**
   * A push by hand now (a drag on the live view): given at the next step of the live simulation,
   * and kept as a push of the motion; a refusal is shown as a press's is. Resolves with the push.
   */
  async push(link: string, point: PushData['point'], impulse: PushData['impulse']): Promise<PushData | null> {
    await this.starting;
    const { status } = this.state;
    if (status === 'loading' || status === 'finished') return null;
    const answer = await this.client.push(link, point, impulse);
    if ('push' in answer) {
      this.store.setState(pushGiven(answer.push));
      return answer.push;
    }
    this.store.setState(failed(`the push was refused: ${answer.reason}`));
    return null;
  }

  /**
   * The target pose of `action` at `point` for the inset: previews are coalesced (one in flight;
   * a newer request replaces a waiting one, whose promise resolves with null).
   */
  previewPose(action: string, point: PadPoint, before: readonly string[]): Promise<Float32Array | null> {
    return new Promise((resolve) => {
      this.waitingPreview?.resolve(null);
      this.waitingPreview = { action, point, before, resolve };
      if (!this.previewInFlight) this.sendPreview();
    });
  }

  private sendPreview(): void {
    const request = this.waitingPreview;
    this.waitingPreview = null;
    if (!request) return;
    this.previewInFlight = true;
    const sport = this.state.setting.sport;
    void this.client
      .preview(sport, request.action, request.point.x, request.point.y, request.before)
      .then((states) => {
        this.previewInFlight = false;
        request.resolve(states.length > 0 ? states : null);
        this.sendPreview();
      });
  }

  dispose(): void {
    for (const off of this.offs) off();
    this.client.terminate();
  }
}
