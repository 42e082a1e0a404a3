/**
 * The takeoff as a coach or a biomechanist would measure it with a force plate and cameras: where
 * the contact impulse came from (by part of the body and by surface of the support), how fast the
 * centre of mass left (m/s) and how high it rose (m), the peak contact force (body weights), and
 * whether the body left the support and landed again before the last push (a hop). From these, one
 * rule: a dive is a real takeoff only if it leaves from the feet.
 *
 * The rule (issue 9): at least FROM_FEET_SHARE of the push's vertical impulse and of its angular
 * impulse about the somersault axis come from the soles on the top of the support, no hop, and a
 * peak force no higher than a jump can make (MAX_FORCE_BW).
 *
 * The push is the last PUSH_WINDOW s of the final stance: a platform takeoff's upward acceleration
 * ("final weighting", Miller et al. 1989 and 1990, Int J Sport Biomech 5:60 and J Appl Biomech
 * 6:283) lasts a few tenths of a second, and the window also holds the lean that starts the
 * rotation. Shares are each part's impulse over the sum of all parts' magnitudes, so a shin that
 * brakes counts against the feet as much as one that pushes.
 */
import { CONTACT_FRAME_HEADER, CONTACT_SLOT, type ContactFrames } from '../../../sim/contactLog';
import type { Recording } from '../../../sim/recording';
import { GRAVITY } from '../../../sim/world';
import { centerOfMass, centerOfMassVelocity, frameStates, statesAt } from '../../../analysis/bodyKinematics';
import type { Vec3 } from '../../../analysis/vec3';

/** s: the end of the final stance examined as the push */
export const PUSH_WINDOW = 0.6;
/** fraction of the push's vertical and angular impulse the soles on the top must give */
export const FROM_FEET_SHARE = 0.9;
/**
 * body weights: the most a jump can push with. A maximal standing countermovement jump peaks near
 * 2.5 body weights, drop jumps from 20 to 60 cm near 4 to 6 (Bobbert, Huijing and van Ingen
 * Schenau 1987, Med Sci Sports Exerc 19:332-338 and 339-346); a standing platform takeoff has no
 * drop, so more than 5 comes from something other than legs (a shin landing on an edge).
 */
export const MAX_FORCE_BW = 5;
/** s: the whole body off the support at least this long and then back on it is a hop */
export const HOP_TIME = 0.016;
/** m: a contact that starts with the centre of mass this far below its standing height is a strike */
export const STRIKE_DROP = 0.5;
/** m/s: a vertical speed at last contact below this is a fall, not a jump */
export const JUMP_SPEED = 0.5;

/** The impulse one part of the body, or one surface, received: N s and N m s about the COM. */
export interface Impulse {
  readonly linear: Vec3;
  readonly angular: Vec3;
}

export interface TakeoffAnalysis {
  /** whether the dive left from the feet (the rule above); problem says why not */
  readonly fromFeet: boolean;
  /** e.g. "the shins struck the platform's edge", null for a real takeoff */
  readonly problem: string | null;
  /** what to try instead, for a novice */
  readonly hint: string | null;
  /** s: the push examined, ending at the last contact */
  readonly push: { readonly from: number; readonly to: number };
  /** the push's impulse by part of the body ("soles", "shins", "others") */
  readonly byPart: Readonly<Record<string, Impulse>>;
  /** the push's impulse by surface of the support ("top", "edge", "front face") */
  readonly bySurface: Readonly<Record<string, Impulse>>;
  /** fraction of the push's vertical impulse from the soles on the top */
  readonly soleVerticalShare: number;
  /** fraction of the push's angular impulse (somersault axis) from the soles on the top */
  readonly soleAngularShare: number;
  /** m/s: centre of mass at the last contact, up (+) and horizontal (towards the water +) */
  readonly verticalSpeed: number;
  readonly horizontalSpeed: number;
  /** m: how far the centre of mass rose above its height at the last contact */
  readonly rise: number;
  /** m: the peak centre-of-mass height above the standing one at the start */
  readonly peakAboveStanding: number;
  /**
   * body weights: the largest total contact force before the last contact, averaged over a
   * recorded frame (8 ms), as a force plate filtered near 60 Hz would show it: single 1 ms solver
   * spikes of a stiff contact carry no impulse worth the name
   */
  readonly peakForce: number;
  /** s: the longest time the whole body was off the support before the final stance (0: no hop) */
  readonly hop: number;
  /** s: the last frame in which the soles pushed on the top of the support */
  readonly takeoffTime: number;
  /** s: how long some part of the body touched the support after the takeoff (0: never) */
  readonly struck: number;
}

const ZERO: Vec3 = [0, 0, 0];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

/** The frames' contacts summed over [k0, k1] by slot (group * surfaces + surface). */
function sumSlots(c: ContactFrames, k0: number, k1: number): Impulse[] {
  const n = c.groups.length * c.surfaces.length;
  return Array.from({ length: n }, (_, slot) => {
    const linear = [0, 0, 0];
    const angular = [0, 0, 0];
    for (let k = k0; k <= k1; k++) {
      const o = k * c.stride + CONTACT_FRAME_HEADER + slot * CONTACT_SLOT;
      for (let i = 0; i < 3; i++) {
        linear[i] += c.data[o + i];
        angular[i] += c.data[o + 3 + i];
      }
    }
    return { linear: linear as unknown as Vec3, angular: angular as unknown as Vec3 };
  });
}

const touched = (c: ContactFrames, k: number): boolean => c.data[k * c.stride] > 0;

/**
 * Analyses the takeoff of a recording with a contact log, up to the first water contact or the end
 * (`flightEnd`, s). Axes: y up, the somersault axis x, horizontal speed along z.
 */
export function analyzeTakeoff(recording: Recording, flightEnd: number): TakeoffAnalysis {
  const c = recording.contacts;
  if (!c) throw new Error('the recording has no contact log');
  const dt = recording.frameInterval;
  const totalMass = recording.bodies.reduce((s, b) => s + b.mass, 0);
  const end = Math.min(c.frameCount - 1, Math.floor(flightEnd / dt));
  const standing = centerOfMass(recording.bodies, frameStates(recording, 0))[1];
  const comHeight = (k: number): number => centerOfMass(recording.bodies, frameStates(recording, k))[1];

  // runs of frames with contact; one that starts with the centre of mass far below standing height
  // is the body hitting the platform on its way down, not a stance
  const runs: { from: number; to: number; strike: boolean }[] = [];
  for (let k = 1; k <= end; k++) {
    if (!touched(c, k)) continue;
    const last = runs[runs.length - 1];
    if (last && last.to === k - 1) last.to = k;
    else runs.push({ from: k, to: k, strike: runs.length > 0 && comHeight(k) < standing - STRIKE_DROP });
  }
  const stances = runs.filter((r) => !r.strike);
  const stance = stances[stances.length - 1] ?? { from: 1, to: 1 };
  const stanceStart = stance.from;
  const lastFrame = stance.to;
  const takeoffTime = lastFrame * dt;
  const struck = runs.filter((r) => r.strike).reduce((s, r) => s + (r.to - r.from + 1) * dt, 0);
  // hops: the whole body off the platform between two stances
  const longestHop = stances.slice(1).reduce((h, r, i) => Math.max(h, (r.from - stances[i].to - 1) * dt), 0);
  const hop = longestHop >= HOP_TIME ? longestHop : 0;

  const pushFrom = Math.max(stanceStart, lastFrame - Math.round(PUSH_WINDOW / dt) + 1);
  const slots = sumSlots(c, pushFrom, lastFrame);
  const surfaces = c.surfaces.length;
  const sum = (pick: (g: number, s: number) => boolean): Impulse =>
    slots.reduce<Impulse>(
      (acc, imp, slot) =>
        pick(Math.floor(slot / surfaces), slot % surfaces)
          ? { linear: add(acc.linear, imp.linear), angular: add(acc.angular, imp.angular) }
          : acc,
      { linear: ZERO, angular: ZERO },
    );
  const byPart = Object.fromEntries(c.groups.map((name, g) => [name, sum((gg) => gg === g)]));
  const bySurface = Object.fromEntries(c.surfaces.map((name, s) => [name, sum((_, ss) => ss === s)]));
  const slotOf = (group: string, surface: string) =>
    c.groups.indexOf(group) * surfaces + c.surfaces.indexOf(surface);
  const soles = slots[slotOf('soles', 'top')];
  // the sign of the whole push's impulse is the direction that counts (inward and back dives
  // turn backward, about -x)
  const share = (pick: (imp: Impulse) => number): number => {
    const magnitude = slots.reduce((s, imp) => s + Math.abs(pick(imp)), 0);
    const net = slots.reduce((s, imp) => s + pick(imp), 0);
    return magnitude > 0 ? (Math.sign(net) * pick(soles)) / magnitude : 1;
  };
  const soleVerticalShare = share((imp) => imp.linear[1]);
  const soleAngularShare = share((imp) => imp.angular[0]);

  // the push's force: landings from hops are impacts of their own, not the takeoff
  let peak = 0;
  for (let k = stanceStart; k <= lastFrame; k++) {
    const all = sumSlots(c, k, k).reduce((acc, imp) => add(acc, imp.linear), ZERO);
    peak = Math.max(peak, Math.hypot(...all) / dt);
  }
  const peakForce = peak / (totalMass * GRAVITY);

  const atTakeoff = statesAt(recording, takeoffTime);
  const v = centerOfMassVelocity(recording.bodies, atTakeoff);
  const takeoffHeight = centerOfMass(recording.bodies, atTakeoff)[1];
  let peakHeight = takeoffHeight;
  for (let k = lastFrame; k < recording.frameCount && k * dt <= flightEnd; k++)
    peakHeight = Math.max(peakHeight, comHeight(k));

  const verdict = judge({
    solesOnEdge: slots[slotOf('soles', 'edge')],
    shins: byPart.shins,
    edge: bySurface.edge,
    front: bySurface['front face'],
    soleVerticalShare,
    soleAngularShare,
    verticalSpeed: v[1],
    hop,
    peakForce,
    struck,
    peakAboveStanding: peakHeight - standing,
  });
  return {
    fromFeet: verdict === null,
    problem: verdict?.problem ?? null,
    hint: verdict?.hint ?? null,
    push: { from: (pushFrom - 1) * dt, to: takeoffTime },
    byPart,
    bySurface,
    soleVerticalShare,
    soleAngularShare,
    verticalSpeed: v[1],
    horizontalSpeed: v[2],
    takeoffTime,
    struck,
    rise: peakHeight - takeoffHeight,
    peakAboveStanding: peakHeight - standing,
    peakForce,
    hop,
  };
}

interface Evidence {
  readonly solesOnEdge: Impulse | undefined;
  readonly shins: Impulse | undefined;
  readonly edge: Impulse | undefined;
  readonly front: Impulse | undefined;
  readonly soleVerticalShare: number;
  readonly soleAngularShare: number;
  readonly verticalSpeed: number;
  readonly hop: number;
  readonly peakForce: number;
  readonly struck: number;
  readonly peakAboveStanding: number;
}

const size = (imp: Impulse | undefined): number =>
  imp ? Math.hypot(...imp.linear) + Math.hypot(...imp.angular) : 0;

/**
 * What went wrong, first match wins, each with a hint a novice can act on (null: a real takeoff).
 * The shares name the cause when the feet did not do the work: the part or the surface that did.
 */
function judge(e: Evidence): { problem: string; hint: string } | null {
  const fromFeet = e.soleVerticalShare >= FROM_FEET_SHARE && e.soleAngularShare >= FROM_FEET_SHARE;
  if (!fromFeet && size(e.shins) > 0)
    return {
      problem: 'not a real takeoff: the shins struck the platform’s edge and pushed',
      hint: 'lean less before the takeoff, and take off sooner after the crouch, while the feet are still under the body',
    };
  // no jump at all: whatever touched the edge on the way over, the diver fell in
  if (e.verticalSpeed < JUMP_SPEED || e.peakAboveStanding < 0)
    return {
      problem: 'not a real takeoff: the diver fell off the platform without jumping',
      hint: 'press takeoff at the bottom of the crouch, with more jump strength, before leaning far out',
    };
  if (!fromFeet && size(e.front) > size(e.edge))
    return {
      problem: 'not a real takeoff: the feet slid off and kicked the platform’s front face',
      hint: 'take off before the feet slide over the edge: press takeoff earlier, or lean less',
    };
  if (!fromFeet && size(e.solesOnEdge) > 0)
    return {
      problem: 'not a real takeoff: the feet rolled over the platform’s edge and pushed off its corner',
      hint: 'take off before the toes roll over the edge: press takeoff earlier, or lean less',
    };
  if (!fromFeet)
    return {
      problem: 'not a real takeoff: the push came from the platform’s edge, not the feet',
      hint: 'stand back from the edge: lean less, and take off from a deeper crouch',
    };
  if (e.hop > 0)
    return {
      problem: `not a real takeoff: the diver hopped (off the platform ${(e.hop * 1000).toFixed(0)} ms) and pushed again`,
      hint: 'a dive leaves in one push: a weaker crouch, or the takeoff pressed right at the bottom of it',
    };
  if (e.peakForce > MAX_FORCE_BW)
    return {
      problem: `not a real takeoff: a push of ${e.peakForce.toFixed(1)} body weights, more than legs can make`,
      hint: 'a softer takeoff (lower jump strength) or a shallower crouch',
    };
  if (e.struck > 0)
    return {
      problem: 'not a real takeoff: the diver hit the platform after leaving it',
      hint: 'jump further out: more lean into the dive at the takeoff, or a stronger jump',
    };
  return null;
}
