/**
 * The numbers of the aerial site, each with where it comes from: [S] stated by the source, [C] a
 * design choice or a computation (../shared/domain/aerials-halfpipe.md and aerials_site.json, whose
 * `proposed_profile` this follows). Lengths in m along the surface, angles in degrees from the
 * horizontal (+ up in the direction of travel).
 */

/** The in-run: 20-25 deg, 60-70 m [S FIS wiki, Aerial Rules and Procedures]; the upper angle, the middle length. */
export const INRUN = { angleDeg: 25, lengthM: 65 } as const;
/** m: in-run to table transition radius [C]: about 1 g of normal acceleration at 17 m/s; FIS's value not found */
export const INRUN_TRANSITION_RADIUS_M = 30;
/** m: flat table from the transition's end to the kicker's toe [C]; FIS's table length not found */
export const RUNUP_M = 6;

/**
 * Thesis Table 5.1. D to G are read as the slopes of successive straight segments of the ridden
 * surface, lengths along the surface, from the lip (D, the last 1 m) down to the table (G): the
 * reading of aerials_site.json `D_to_G_reading_along_profile` (small: 2.39 m high, 6.32 m long;
 * big: 2.60 m, 6.18 m).
 *
 * A, B and C name distances in the thesis's Figure 5.9, which the text extraction lost (nor is the
 * CFSA page it came from to be found). They are kept here and not used to build the surface: no
 * reading of them agrees with D-G for both kickers (aerials_site.json `A_B_C_interpretation`). The
 * likeliest reading, B the kicker's height (3.25 / 3.65 m, inside FIS's 2-4 m, nearest the
 * horizontal-run reading of D-G, 2.98 / 3.44 m), and A and C horizontal lengths (the kicker's base
 * and its distance to the knoll, order unknown), contradicts the along-the-surface heights by
 * 0.9-1.0 m; the lip-to-knoll distance is therefore a design choice below, not C.
 */
export const KICKERS = {
  small: {
    A: 6.7,
    B: 3.25,
    C: 5.95,
    /** [slope deg, length m] from the table up to the lip: G, F, E, D */
    segments: [
      [5, 2],
      [13, 2],
      [30, 2],
      [50, 1],
    ],
  },
  big: {
    A: 8.1,
    B: 3.65,
    C: 6.7,
    segments: [
      [6, 2],
      [14, 2],
      [33, 2],
      [55, 1],
    ],
  },
} as const;
export type KickerSize = keyof typeof KICKERS;
export const KICKER_SIZES = Object.keys(KICKERS) as KickerSize[];

/**
 * m: the straight the ridden kicker keeps at the lip's angle [C].
 *
 * The ridden kicker departs from Table 5.1's segment reading. Read as four straights G-F-E-D
 * joined by tangent arcs, it turns 20 deg in its last metre (arcs of 2.8 / 2.6 m) and keeps 0.5 m
 * straight at D's angle: a rigid 1.5 m ski (the welded shin-boot-ski) cannot follow that. A sled
 * of the skier's mass lifted off 1-6 times and came down on the lip's edge at 40-85 body weights;
 * the skier fell before the lip. What the ski rides instead keeps the two numbers that shape the
 * jump, the take-off angle (D: 50 / 55 deg) and the lip's height above the table (the segments'
 * rise, sum of length x sin(slope): 2.39 / 2.60 m), and is the simplest profile a rigid ski can
 * follow: from the table one arc of constant radius R turning to the lip's angle, then this
 * straight. Its height is R (1 - cos D) + L sin D, so R = (H - L sin D) / (1 - cos D).
 *
 * The straight's length sets the radius, and the radius the load: the load on the arc is about
 * v^2 / R + g cos(slope), 13.5 m/s on the table for the single's start. A ski-long straight
 * (1.5 m) leaves arcs of 3.47 / 3.22 m; on them the skier's skis carried 7-18 body weights (8 ms
 * means) and its hips and waist, at the strength of a human's (skier.ts STRENGTH), folded under
 * it: the chest fell onto the thighs before the lip. A 0.3 m straight leaves 6.05 / 5.53 m; the
 * skier rides them with its trunk stacked over its skis at 4-5 body weights (a few g: what legs
 * held nearly straight carry through the skeleton), and the ski, 1.5 m on a 6 m arc, bridges a
 * 4.6 cm sag under its middle, which its two ends ride.
 */
export const KICKER_LIP_STRAIGHT_M = 0.3;

/** m: horizontal distance from the lip to the kicker's back foot on the table (its back face is not ridden) [C] */
export const KICKER_BACK_M = 1;
/**
 * m: horizontal distance from the lip to the knoll's start [C]. A skier leaving the small kicker
 * at the single's speed (38 km/h, 50 deg) comes down through the table's height some 12 m past the
 * lip, falling at 55-60 deg. With the knoll 4 m out (the first choice, inside yumping's 4-8 m of
 * landing distance [W]) the skier flew past it and met the 37 deg hill 14 m further down, falling
 * at 66 deg: 8.8 m/s into the snow, what a 4 m drop onto flat ground gives, which no legs absorb
 * (the skier sat down or fell every time). At 10 m the single lands 3-4 m past the knoll's start,
 * yumping's "about 4 m" for a small kicker [W], at 3.6-5.2 m/s into the snow; the doubles and
 * triples fly further down the hill and land harder, as they do.
 */
export const LIP_TO_KNOLL_M = 10;
/** m: knoll radius [C]; FIS's value not found */
export const KNOLL_RADIUS_M = 5;
/** landing hill: 37 +/- 1 deg [S FIS wiki], 25-30 m [S Wikipedia] */
export const LANDING = { angleDeg: 37, lengthM: 30 } as const;
/** m: landing hill to out-run transition radius [C] */
export const OUTRUN_TRANSITION_RADIUS_M = 25;
/** m: flat out-run [C]; not found */
export const OUTRUN_M = 40;

/**
 * A start position on the in-run: the speed class it is placed for (the real take-off speeds of
 * aerials_site.json `takeoff_speeds`) and its distance down the in-run from the top, along the
 * surface. The distances were first found with a 95.2 kg test sled (the thesis skier's mass,
 * standing drag area; tests/sports/aerials/takeoffSpeed.test.ts) and then set for the skier
 * itself riding in its in-run crouch (crouch drag area; tests/sports/aerials/skierTakeoff.test.ts):
 * from 39 m down the skier left the small kicker at 42.2 km/h, past the single's range, so the
 * single's start is 43 m down; the double's and the triple's (the top) stayed in their classes.
 */
export interface StartPosition {
  readonly name: 'single' | 'double' | 'triple';
  /** m along the in-run from its top */
  readonly distanceDownM: number;
  /**
   * km/h: the real take-off speeds of that class: single ~24 mph = 38.6 km/h and double ~30 mph =
   * 48.3 km/h (the Independent [S], "approximately": taken +/- 2 mph), triple 57.9 (36 mph, the
   * Independent) to 70 km/h (FIS wiki) [S], the sources' extremes
   */
  readonly speedKmh: readonly [number, number];
}

export const START_POSITIONS: readonly StartPosition[] = [
  { name: 'single', distanceDownM: 43, speedKmh: [35.4, 41.8] },
  { name: 'double', distanceDownM: 27, speedKmh: [45.1, 51.5] },
  { name: 'triple', distanceDownM: 0, speedKmh: [57.9, 70] },
];

/**
 * m down the in-run from its top for the start action's position parameter x in [0, 1] (thesis
 * Table B.2 "start position"): 0 is the single's start, 1 the top (the triple's), linear between,
 * so x = 0.37 is the double's (27 m down).
 */
export function startDistance(x: number): number {
  if (!(x >= 0 && x <= 1)) throw new Error(`a start position of ${x}, not in [0, 1]`);
  const lowest = START_POSITIONS[0].distanceDownM;
  return (1 - x) * lowest;
}
