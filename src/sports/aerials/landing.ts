/**
 * How an aerial jump lands: the landing error, its cost for the optimizer, and whether it was a
 * landing or a crash, named as judges and coaches name them.
 *
 * The landing error E(t) is the angle between the skier's long axis (between the boots, up to the
 * head) and the normal of the snow under the skis. On a slope a skier sliding with little friction
 * has no force along it to lean against, so the balanced stance is along the normal, not the
 * vertical (a landing "square to the hill"). The thesis's metric (4.3.2) integrates the error from
 * the first contact with the snow to the end of the landing area; as diving's C it is divided by
 * the time, so the cost is a mean square angle (rad^2) and its root a plain RMS angle.
 *
 * A landing: from the first touch of the snow to the end of the landing area only the skis touch
 * it, and the skier ends within UPRIGHT_LIMIT of the normal. Anything else is a crash, named by
 * the first other part that touched: the hands (a hand drag), the back of the trunk (a back-slap),
 * the front of the trunk or the head (fell forward), a side (fell on the side), the seat or thighs
 * (sat down).
 */
import { angleBetween, dot, type Vec3 } from '../../analysis/vec3';

/** rad (30 deg): a skier further than this from the snow's normal at the end has not stood the landing */
export const UPRIGHT_LIMIT = (30 * Math.PI) / 180;

/** What touched the snow, as the arena's contact groups say it. */
export type TouchingPart = 'skis' | 'hands' | 'trunk' | 'head' | 'seat';

/** the parts other than the skis, each with the moment (RecordedMoments key) the arena records its first touch in */
export const TOUCH_MOMENTS: Readonly<Record<Exclude<TouchingPart, 'skis'>, string>> = {
  hands: 'handsTouch',
  trunk: 'trunkTouch',
  head: 'headTouch',
  seat: 'seatTouch',
};

export type CrashKind =
  'hand drag' | 'back-slap' | 'fell forward' | 'fell on the side' | 'sat down' | 'not upright';

/** One instant from the first contact on: the long axis (feet to head) and the snow's normal. */
export interface LandingSample {
  /** s */
  readonly t: number;
  readonly longAxis: Vec3;
  /** the snow's upward unit normal under the skis */
  readonly normal: Vec3;
}

/** The landing error (rad). */
export const landingError = (s: LandingSample): number => angleBetween(s.longAxis, s.normal);

/** The thesis's landing cost: mean of E^2 over the samples' time (rad^2), trapezoidal. */
export function landingCost(samples: readonly LandingSample[]): number {
  if (samples.length < 2) throw new Error('a landing cost needs two samples or more');
  const e2 = samples.map((s) => landingError(s) ** 2);
  let sum = 0;
  for (let i = 1; i < samples.length; i++)
    sum += ((e2[i - 1] + e2[i]) / 2) * (samples[i].t - samples[i - 1].t);
  return sum / (samples[samples.length - 1].t - samples[0].t);
}

/**
 * The first part other than the skis that touched, with the trunk's front axis then (a unit vector
 * out of the chest) and the snow's normal there.
 */
export interface FirstOtherTouch {
  readonly part: Exclude<TouchingPart, 'skis'>;
  readonly chestFront: Vec3;
  readonly normal: Vec3;
}

/** cos 45 deg: the trunk faces the snow (or away from it) within this */
const FACING = Math.SQRT1_2;

/** A crash's name from what touched first. */
export function crashKind(touch: FirstOtherTouch): CrashKind {
  if (touch.part === 'hands') return 'hand drag';
  if (touch.part === 'seat') return 'sat down';
  const facing = dot(touch.chestFront, touch.normal);
  if (facing > FACING) return 'back-slap'; // the chest faces away from the snow: the back is on it
  if (facing < -FACING || touch.part === 'head') return 'fell forward';
  return 'fell on the side';
}

export type LandingVerdict =
  | { readonly landed: true }
  | { readonly landed: false; readonly crash: CrashKind; readonly at: number | null };

/**
 * `firstOther`: the first touch by another part between the first contact and the end of the
 * landing area, with its time (s), or null; `finalError`: the landing error at the end (rad).
 */
export function landingVerdict(
  firstOther: (FirstOtherTouch & { readonly t: number }) | null,
  finalError: number,
): LandingVerdict {
  if (firstOther) return { landed: false, crash: crashKind(firstOther), at: firstOther.t };
  if (finalError > UPRIGHT_LIMIT) return { landed: false, crash: 'not upright', at: null };
  return { landed: true };
}
