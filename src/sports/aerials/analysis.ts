/**
 * What an aerial jump's recording says, read as judges and a timing system would: the take-off
 * (the skis leaving the kicker: speed, when), the flight (air time, the centre of mass's peak
 * height above the table, the jump's code from its somersaults and twists, jumpRecognition.ts), the
 * landing (the thesis's landing error from the first contact to the end of the landing area,
 * landing.ts) and whether it was a landing or a crash, named by what touched the snow first. Pure:
 * it reads the recorded frames and moments, no physics engine.
 */
import {
  angleBetween,
  conjugate,
  dot,
  norm,
  normalize,
  rotate,
  sub,
  type Quat,
  type Vec3,
} from '../../analysis/vec3';
import { STATE_STRIDE, type Recording } from '../../sim/recording';
import { jumpDifficulty, jumpName, type DdSource } from './jumpCatalog';
import { jumpCodeText, readJump, type FlightSample, type JumpRead } from './jumpRecognition';
import {
  crashKind,
  landingCost,
  landingError,
  landingVerdict,
  type CrashKind,
  type LandingSample,
  TOUCH_MOMENTS,
  type TouchingPart,
} from './landing';
import { buildSite, type AerialSite } from './site';
import { HIP_RANGE, WAIST_RANGE } from './skier';
import type { KickerSize } from './data/site';

import { NO_LANDING_COST } from '../metricWords';

export { NO_LANDING_COST };

/** The kinds of problem a jump can have, as data (the seam's SportProblem.kind). */
export const JUMP_PROBLEM_KINDS = ['no take-off', 'crash', 'no code', 'folded take-off'] as const;
export type JumpProblemKind = (typeof JUMP_PROBLEM_KINDS)[number];

/** A recording's frames, read by body name. */
class Frames {
  private readonly index: ReadonlyMap<string, number>;
  constructor(readonly recording: Recording) {
    this.index = new Map(recording.bodies.map((b, i) => [b.name, i]));
  }
  private offset(k: number, name: string): number {
    const b = this.index.get(name);
    if (b === undefined) throw new Error(`the recording has no ${name}`);
    return (k * this.recording.bodies.length + b) * STATE_STRIDE;
  }
  position(k: number, name: string): Vec3 {
    const s = this.recording.states;
    const o = this.offset(k, name);
    return [s[o], s[o + 1], s[o + 2]];
  }
  quaternion(k: number, name: string): Quat {
    const s = this.recording.states;
    const o = this.offset(k, name);
    return [s[o + 3], s[o + 4], s[o + 5], s[o + 6]];
  }
  angularVelocity(k: number, name: string): Vec3 {
    const s = this.recording.states;
    const o = this.offset(k, name);
    return [s[o + 10], s[o + 11], s[o + 12]];
  }
  /** m and m/s: the whole body's centre of mass and its velocity */
  com(k: number): { p: Vec3; v: Vec3 } {
    const s = this.recording.states;
    const p = [0, 0, 0];
    const v = [0, 0, 0];
    let mass = 0;
    this.recording.bodies.forEach((b, i) => {
      const o = (k * this.recording.bodies.length + i) * STATE_STRIDE;
      for (let a = 0; a < 3; a++) {
        p[a] += b.mass * s[o + a];
        v[a] += b.mass * s[o + 7 + a];
      }
      mass += b.mass;
    });
    return { p: [p[0] / mass, p[1] / mass, p[2] / mass], v: [v[0] / mass, v[1] / mass, v[2] / mass] };
  }
  /** the middle of the skis' centres */
  skis(k: number): Vec3 {
    const l = this.position(k, 'skiL');
    const r = this.position(k, 'skiR');
    return [(l[0] + r[0]) / 2, (l[1] + r[1]) / 2, (l[2] + r[2]) / 2];
  }
  frameAt(t: number): number {
    return Math.min(this.recording.frameCount - 1, Math.max(0, Math.round(t / this.recording.frameInterval)));
  }
}

/** The skier's long axis: from the middle of the skis (their welded boots) up to the head. */
const longAxis = (f: Frames, k: number): Vec3 => sub(f.position(k, 'head'), f.skis(k));

/** deg: angle at `at` between the directions to a and b */
const angleAt = (at: Vec3, a: Vec3, b: Vec3): number =>
  (angleBetween(sub(a, at), sub(b, at)) * 180) / Math.PI;

/**
 * The flight's samples for the recognizer: the somersault is the long axis's turn in the site's
 * side plane (+ the head going downhill, over the tips), the twist the integral of the pelvis's
 * spin about the long axis, the hip the angle at the pelvis between head and thighs (180
 * straight), the knee the bend at the thighs between pelvis and lower legs (0 straight; the
 * welded lower leg's centre sits near the ankle, so this reads within a few degrees).
 */
function flightSamples(f: Frames, from: number, to: number): FlightSample[] {
  const out: FlightSample[] = [];
  let somersault = 0;
  let twist = 0;
  let previous: number | null = null;
  for (let k = from; k <= to; k++) {
    const axis = longAxis(f, k);
    const angle = Math.atan2(axis[2], axis[1]);
    if (previous !== null) {
      let d = angle - previous;
      if (d > Math.PI) d -= 2 * Math.PI;
      if (d < -Math.PI) d += 2 * Math.PI;
      somersault += d;
      const w = f.angularVelocity(k, 'pelvis');
      twist += dot(w, normalize(axis)) * f.recording.frameInterval;
    }
    previous = angle;
    const pelvis = f.position(k, 'pelvis');
    const thighs = mid(f.position(k, 'thighL'), f.position(k, 'thighR'));
    const shins = f.skis(k);
    out.push({
      t: k * f.recording.frameInterval,
      somersault,
      twist,
      hip: angleAt(pelvis, f.position(k, 'head'), thighs),
      knee: 180 - angleAt(thighs, pelvis, shins),
    });
  }
  return out;
}

const mid = (a: Vec3, b: Vec3): Vec3 => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];

/** The landing's samples, from the first contact to the end of the landing area (or the recording). */
function landingSamples(f: Frames, site: AerialSite, from: number, to: number): LandingSample[] {
  const out: LandingSample[] = [];
  for (let k = from; k <= to; k++) {
    const n = site.normalAt(f.skis(k)[2]);
    out.push({ t: k * f.recording.frameInterval, longAxis: longAxis(f, k), normal: [n.x, n.y, n.z] });
  }
  return out;
}

export interface JumpAnalysis {
  /** the FIS code ("bLTL"); null: no whole somersault, or none landed into */
  readonly code: string | null;
  readonly name: string;
  readonly dd: number | null;
  readonly ddSource: DdSource;
  readonly ddNote: string | null;
  readonly landed: boolean;
  readonly crash: CrashKind | null;
  /** s: when the crash began (the first touch by another part), null when landed or not upright */
  readonly crashAt: number | null;
  readonly problemKind: JumpProblemKind | null;
  readonly problem: string | null;
  /** s: when the skis left the kicker */
  readonly takeoffAt: number | null;
  /** s: from the skis leaving the kicker to the first touch of the snow */
  readonly airTime: number | null;
  /** m: the centre of mass's highest point in flight above the table top */
  readonly heightAboveTable: number | null;
  /** km/h: the centre of mass's speed as the skis left the kicker */
  readonly takeoffSpeedKmh: number | null;
  /** rad^2: the thesis's landing cost, mean E^2 from the first contact to the end of the landing area */
  readonly landingCost: number | null;
  /** deg: its square root, the landing error RMS */
  readonly landingErrorDeg: number | null;
  /**
   * deg: at the first touch of the snow, the long axis's angle from the snow's normal in the
   * site's side plane, + with the head downhill of the feet (the side a forward somersault comes
   * round to): a forward jump with -40 arrived 40 deg short of square to the hill, a back jump
   * with -40 40 deg past it
   */
  readonly touchdownPitchDeg: number | null;
  /** deg: then, the long axis's tilt out of the side plane (+ towards +x, the skier's left) */
  readonly touchdownRollDeg: number | null;
  /** the trunk and hips on the kicker, from its toe to the take-off: see takeoffFold */
  readonly takeoffFold: TakeoffFold | null;
  readonly read: JumpRead | null;
}

/**
 * deg: the most the waist and the hips were bent forward on the kicker, from its toe (where the
 * curve's load begins) until the skis left it, and whether either reached the end of its range.
 * The kicker's load (4-6 body weights) on a trunk leaning forward is more than a back's 300 N m
 * (skier.ts STRENGTH): a takeoff that leans forward folds under it, unasked, to the spine's or the
 * hips' passive limit, and the take-off's forward rotation then comes from the body giving way, not
 * from anything a skier does (forward jumps made that way once folded the waist to its 60 deg
 * limit while asking for 5). A forward set pressed as an aerial position on the kicker (a pike:
 * the hips fold as asked, the waist stays at its 20) leaves with the same rotation honestly.
 */
export interface TakeoffFold {
  readonly waistDeg: number;
  readonly hipDeg: number;
  /**
   * deg: the waist's least bend on the kicker (negative: arched back). A pike snapped on the
   * kicker (its reach time 0.1 s or so) throws the trunk back against the spine's backward limit
   * as the hips fold: the body giving way the other way, counted as a fold too
   */
  readonly archDeg: number;
  /** the waist or a hip reached the end of its forward range, or the waist its backward one (within RANGE_END_DEG) */
  readonly atLimit: boolean;
  /** which reached it (the trunk's waist first), null when neither did */
  readonly part: 'trunk' | 'hips' | null;
  /** the trunk reached the end of its backward range (an arch), not its forward one */
  readonly arched: boolean;
}

/** deg: a joint this near the end of its range is at it (the limit is a soft row: it overshoots a little) */
const RANGE_END_DEG = 3;
const WAIST_FORWARD_LIMIT_DEG = (WAIST_RANGE[1] * 180) / Math.PI;
const WAIST_BACKWARD_LIMIT_DEG = (WAIST_RANGE[0] * 180) / Math.PI;
/** hip.x is minus the flexion (skier.ts HIP_RANGE) */
const HIP_FLEXION_LIMIT_DEG = (-HIP_RANGE[0] * 180) / Math.PI;

/** deg: the bend forward of `child`'s long axis (its +y) from the pelvis's, in the pelvis's side plane */
function bendFromPelvis(f: Frames, k: number, child: string, sign: number): number {
  const u = rotate(conjugate(f.quaternion(k, 'pelvis')), rotate(f.quaternion(k, child), [0, 1, 0]));
  return (sign * Math.atan2(u[2], u[1]) * 180) / Math.PI;
}

function takeoffFold(f: Frames, site: AerialSite, leftAt: number): TakeoffFold {
  let waistDeg = -Infinity;
  let archDeg = Infinity;
  let hipDeg = -Infinity;
  for (let k = f.frameAt(leftAt); k >= 0 && f.skis(k)[2] >= site.kickerToe.z; k--) {
    const waist = bendFromPelvis(f, k, 'chest', 1);
    waistDeg = Math.max(waistDeg, waist);
    archDeg = Math.min(archDeg, waist);
    hipDeg = Math.max(hipDeg, bendFromPelvis(f, k, 'thighL', -1), bendFromPelvis(f, k, 'thighR', -1));
  }
  const folded = waistDeg >= WAIST_FORWARD_LIMIT_DEG - RANGE_END_DEG;
  const hips = hipDeg >= HIP_FLEXION_LIMIT_DEG - RANGE_END_DEG;
  // a fold forward is named first: it is what turned the jump
  const arched = !folded && !hips && archDeg <= WAIST_BACKWARD_LIMIT_DEG + RANGE_END_DEG;
  const part = folded || arched ? 'trunk' : hips ? 'hips' : null;
  return { waistDeg, hipDeg, archDeg, atLimit: part !== null, part, arched };
}

/** What the card says of a take-off that folded, and what to press instead. */
export function foldWords(fold: TakeoffFold): string {
  if (fold.arched)
    return `not a real take-off: the trunk was thrown back to the end of its range (waist ${fold.archDeg.toFixed(0)} deg) on the kicker; a skier's back would give way there. Press the pike on the kicker slower (a longer time to reach it)`;
  const part =
    fold.part === 'trunk'
      ? `the trunk folded to the end of its range (waist ${fold.waistDeg.toFixed(0)} deg)`
      : `the hips folded to the end of their range (${fold.hipDeg.toFixed(0)} deg)`;
  return `not a real take-off: ${part} under the kicker's load; a skier's back would give way there. Take off stacked (no bend) and press a pike on the kicker to set the forward turn`;
}

/**
 * The first part other than the skis that touched the snow, from the recorded moments, up to the
 * end of the landing area: the landing is judged there, and a skier who stood it may still fall
 * in the out-run's transition before the recording ends.
 */
function firstOtherTouch(recording: Recording): { part: Exclude<TouchingPart, 'skis'>; t: number } | null {
  const until = recording.moments.landingAreaEnd ?? Infinity;
  let best: { part: Exclude<TouchingPart, 'skis'>; t: number } | null = null;
  for (const [part, key] of Object.entries(TOUCH_MOMENTS) as [Exclude<TouchingPart, 'skis'>, string][]) {
    const t = recording.moments[key];
    if (t !== null && t !== undefined && t <= until && (best === null || t < best.t)) best = { part, t };
  }
  return best;
}

export function analyzeJump(
  recording: Recording,
  kicker: KickerSize,
  site: AerialSite = buildSite(kicker),
): JumpAnalysis {
  const f = new Frames(recording);
  const m = recording.moments;
  const last = recording.frameCount - 1;
  const up = m.lastSupportContact;
  const down = m.touchdown;
  const other = firstOtherTouch(recording);
  const none = {
    code: null,
    dd: null,
    ddSource: 'none known' as DdSource,
    ddNote: null,
    read: null,
    takeoffAt: null,
    airTime: null,
    heightAboveTable: null,
    landingCost: null,
    landingErrorDeg: null,
    touchdownPitchDeg: null,
    touchdownRollDeg: null,
    takeoffFold: null,
  };
  const takeoffSpeedKmh = up === null ? null : norm(f.com(f.frameAt(up)).v) * 3.6;
  if (up === null || down === null) {
    const crash =
      other === null
        ? null
        : crashKind({
            part: other.part,
            chestFront: chestFront(f, f.frameAt(other.t)),
            normal: normalAt(site, f, f.frameAt(other.t)),
          });
    const words =
      crash === null
        ? 'the skis never left the kicker for the landing hill'
        : `a crash before the take-off: ${crash} at ${other!.t.toFixed(2)} s`;
    return {
      ...none,
      name: 'no jump',
      landed: false,
      crash,
      crashAt: other?.t ?? null,
      problemKind: crash === null ? 'no take-off' : 'crash',
      problem: words,
      takeoffSpeedKmh,
    };
  }
  const k0 = f.frameAt(up);
  const k1 = Math.max(k0, f.frameAt(down));
  const read = readJump(flightSamples(f, k0, k1));
  let peak = -Infinity;
  for (let k = k0; k <= k1; k++) peak = Math.max(peak, f.com(k).p[1]);
  const end =
    m.landingAreaEnd === null || m.landingAreaEnd === undefined ? last : f.frameAt(m.landingAreaEnd);
  const samples = landingSamples(f, site, k1, Math.max(k1 + 1, Math.min(end, last)));
  const cost =
    samples.length >= 2 && samples[samples.length - 1].t > samples[0].t ? landingCost(samples) : null;
  const finalError = landingError(samples[samples.length - 1]);
  const touch =
    other === null
      ? null
      : {
          part: other.part,
          t: other.t,
          chestFront: chestFront(f, f.frameAt(other.t)),
          normal: normalAt(site, f, f.frameAt(other.t)),
        };
  const verdict = landingVerdict(touch, finalError);
  const text = jumpCodeText(read);
  const difficulty = read.code ? jumpDifficulty(read.code) : null;
  const name = read.code
    ? jumpName(read.code)
    : Math.abs(read.somersaultDegrees) < 180
      ? 'straight jump (no somersault)'
      : 'a jump the glossary has no code for';
  const crash = verdict.landed ? null : verdict.crash;
  const fold = takeoffFold(f, site, up);
  const problem = !verdict.landed
    ? verdict.at === null
      ? `${verdict.crash}: at the end ${((finalError * 180) / Math.PI).toFixed(0)} deg from the snow's normal`
      : `${verdict.crash}: the ${touch!.part} touched the snow at ${verdict.at.toFixed(2)} s`
    : fold.atLimit
      ? foldWords(fold)
      : null;
  return {
    code: text,
    name,
    dd: difficulty?.dd ?? null,
    ddSource: difficulty?.source ?? 'none known',
    ddNote: difficulty ? difficulty.note : 'no somersault: not a jump of the FIS list',
    landed: verdict.landed,
    crash,
    crashAt: verdict.landed ? null : verdict.at,
    problemKind: !verdict.landed ? 'crash' : fold.atLimit ? 'folded take-off' : null,
    problem,
    takeoffAt: up,
    airTime: down - up,
    heightAboveTable: peak - site.tableHeight,
    takeoffSpeedKmh,
    landingCost: cost,
    landingErrorDeg: cost === null ? null : (Math.sqrt(cost) * 180) / Math.PI,
    ...touchdownAngles(samples[0]),
    takeoffFold: fold,
    read,
  };
}

/**
 * deg: the long axis against the snow's normal at a landing sample, split into its angle in the
 * side plane (+ head downhill) and its tilt out of it (+ towards +x).
 */
function touchdownAngles(s: LandingSample): { touchdownPitchDeg: number; touchdownRollDeg: number } {
  const [ax, ay, az] = s.longAxis;
  const [, ny, nz] = s.normal;
  const up = ay * ny + az * nz;
  const along = az * ny - ay * nz;
  const length = Math.hypot(ax, ay, az);
  return {
    touchdownPitchDeg: (Math.atan2(along, up) * 180) / Math.PI,
    touchdownRollDeg: length > 0 ? (Math.asin(ax / length) * 180) / Math.PI : 0,
  };
}

/** The chest's front (its table +z) in the world at frame k. */
function chestFront(f: Frames, k: number): Vec3 {
  return rotate(f.quaternion(k, 'chest'), [0, 0, 1]);
}

function normalAt(site: AerialSite, f: Frames, k: number): Vec3 {
  const n = site.normalAt(f.position(k, 'chest')[2]);
  return [n.x, n.y, n.z];
}
