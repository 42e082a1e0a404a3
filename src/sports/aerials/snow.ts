/**
 * Snow and air for the aerial site: the surface materials of the site's chain (Coulomb friction of
 * a ski along and across itself, and of any other part of the body on the snow) and the skier's air
 * drag. Every value is chosen from the measured values in ../shared/domain/aerials_site.json
 * (`snow_and_air`), so that the take-off speeds fall in the real ranges (tests/sports/aerials);
 * the thesis's own pair (0.001 along, 0.1 across, no drag) is kept for comparison: from the top of
 * this in-run it gives 84 km/h at the lip, where real aerialists take off at 39-70 km/h.
 */

/** A surface's friction coefficients (dimensionless). */
export interface SnowMaterial {
  readonly name: string;
  /** a ski sliding along itself */
  readonly along: number;
  /** a ski sliding across itself */
  readonly across: number;
  /** any other part of the body (clothing on snow), in every direction */
  readonly other: number;
}

/**
 * Along: 0.03, the low end of the 0.023-0.139 Wolfsperger et al. 2021 measured on freestyle skis
 * in >200 straight glides [S], equal to skijumpdesign's default and Soul Ride's hardpack [S]: a
 * competition in-run is prepared, hard snow.
 * Across: 1.0. No measured sideways value was found; the thesis's 0.1 is a skidding value, while an
 * edged ski holds a lateral force up to tan(edge angle) times the normal force, 2.2 at the 65.7
 * deg of slalom skiing (Reid 2020 [S], the ratio [C]). A flat base with no edge model stands in for
 * a skier holding the edges: 1.0, the lower bound the reference gives for an edged ski, so a ski
 * tracks where it points and skids only when pushed sideways with more than its load.
 * Other: 0.3, the middle of fabric on snow, 0.19-0.48 (Lubricants 2016 [S]): a fallen body slides
 * and stops, neither as on ice nor glued.
 */
export const GROOMED: SnowMaterial = { name: 'groomed snow', along: 0.03, across: 1.0, other: 0.3 };

/**
 * The landing hill's chopped snow (FIS: "chopped snow, maintained after each jump" [S]): softer,
 * so more glide friction, 0.05 (Soul Ride's powder, inside Wolfsperger's range [S]); edges and
 * clothing as on groomed snow.
 */
export const CHOPPED: SnowMaterial = { name: 'chopped snow', along: 0.05, across: 1.0, other: 0.3 };

/** The thesis's snow (section 5.4: Cf 0.001, Cs 0.1), for comparison only. */
export const THESIS_SNOW: SnowMaterial = { name: 'thesis snow', along: 0.001, across: 0.1, other: 0.3 };

/** kg/m^3: the ISA atmosphere at 1800-2000 m, where aerial sites are (1.0-1.05) [C] */
export const AIR_DENSITY = 1.0;

/**
 * Drag coefficient 0.8 (Soul Ride's skier [S code], inside its "0.2 tight tuck to 1.2 straight
 * up" range) times frontal area: 0.7 m^2 standing, 0.47 m^2 in a crouch (Soul Ride [S]), giving
 * drag areas CdA of 0.56 and 0.376 m^2, inside the 0.3-0.95 m^2 measured on freestyle skiers in a
 * wind tunnel (Wolfsperger [S]) and between Spring 1988's semi-squat 0.27 and upright 0.65 m^2 [S].
 * An aerialist rides the in-run standing with the arms out (the thesis's start action), so the
 * in-run's drag area is the standing one.
 */
export const DRAG_COEFFICIENT = 0.8;
/** m^2: frontal area by posture */
export const FRONTAL_AREA = { standing: 0.7, crouch: 0.47 } as const;
export type Posture = keyof typeof FRONTAL_AREA;
/** m^2: Cd * A of a posture */
export const dragArea = (posture: Posture): number => DRAG_COEFFICIENT * FRONTAL_AREA[posture];
