/**
 * Somersault and twist of any character, frame by frame, from the recording alone. The somersault
 * is the unwrapped angle of the line from the root link to the topmost link of the rest pose (for
 * the diver, pelvis to head: the measure of the HUD and of the dive analysis) in the vertical plane
 * the character faced in the first frame (the table's +z), positive when the top goes the way the
 * character faced; the twist is the root's spin about its own long axis (the table's +y), integrated
 * (trapezoid rule) while the character is off its support and not yet in the water or on the ground.
 */
import { frameStates } from '../analysis/bodyKinematics';
import { cross, dot, normalize, rotate, sub, type Vec3 } from '../analysis/vec3';
import type { Recording } from '../sim/recording';
import type { Skeleton } from './recording';

export interface RotationSeries {
  /** deg, one per frame */
  readonly somersault: Float64Array;
  readonly twist: Float64Array;
  /** the somersault's axis (unit, world): horizontal, across the way the character faced at the start */
  readonly axis: Vec3;
  /** the links the somersault line joins */
  readonly from: string;
  readonly to: string;
}

const UP: Vec3 = [0, 1, 0];
const DEG = 180 / Math.PI;

/** The link whose centre is highest in the rest pose (the head, for a standing character). */
export function topLink(skeleton: Skeleton): string {
  let best = skeleton.root;
  for (const [name, c] of Object.entries(skeleton.linkCentres))
    if (c[1] > skeleton.linkCentres[best][1]) best = name;
  return best;
}

export function rotationSeries(recording: Recording, skeleton: Skeleton): RotationSeries {
  const names = recording.bodies.map((b) => b.name);
  const root = names.indexOf(skeleton.root);
  const to = topLink(skeleton);
  const top = names.indexOf(to);
  if (root < 0 || top < 0) throw new Error(`the recording has no body "${root < 0 ? skeleton.root : to}"`);
  const n = recording.frameCount;
  const somersault = new Float64Array(n);
  const twist = new Float64Array(n);
  if (n === 0) return { somersault, twist, axis: [1, 0, 0], from: skeleton.root, to };
  const first = frameStates(recording, 0)[root];
  const forward = rotate(first.orientation, [0, 0, 1]);
  // the facing direction on the ground; a root lying flat at the start faces nowhere: then +z
  const level: Vec3 = [forward[0], 0, forward[2]];
  const facing = Math.hypot(level[0], level[2]) > 1e-9 ? normalize(level) : ([0, 0, 1] as Vec3);
  const { lastSupportContact: off, touchdown: landed } = recording.moments;
  const airborne = (t: number) => off !== null && t > off && (landed === null || t < landed);
  let previous = 0;
  let unwrapped = 0;
  let previousSpin = 0;
  for (let k = 0; k < n; k++) {
    const states = frameStates(recording, k);
    const d = sub(states[top].position, states[root].position);
    const angle = Math.atan2(dot(d, facing), dot(d, UP));
    if (k === 0) unwrapped = angle;
    else {
      let step = angle - previous;
      if (step > Math.PI) step -= 2 * Math.PI;
      if (step < -Math.PI) step += 2 * Math.PI;
      unwrapped += step;
    }
    previous = angle;
    somersault[k] = unwrapped * DEG;
    const r = states[root];
    const spin = dot(r.angularVelocity, rotate(r.orientation, UP));
    const t = k * recording.frameInterval;
    const dt = recording.frameInterval;
    twist[k] =
      k === 0
        ? 0
        : twist[k - 1] + (airborne(t) && airborne(t - dt) ? ((spin + previousSpin) / 2) * dt * DEG : 0);
    previousSpin = spin;
  }
  // a forward somersault turns the top towards the facing direction: about up x facing
  return { somersault, twist, axis: cross(UP, facing), from: skeleton.root, to };
}
