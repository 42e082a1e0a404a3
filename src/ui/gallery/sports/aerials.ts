/**
 * Aerials' gallery rows in a judge's and a coach's words: the jump's FIS code, name and DD (marked
 * when the DD comes from the rule fitted to the FIS list, or when none is known), the kicker,
 * landed or the crash by name (and a landing from a take-off that folded on the kicker), the air time, the height above the table, the landing error and
 * the take-off speed (the engine's report, src/sports/aerials/engine.ts).
 */
import { jumpName, parseJumpCode, type DdSource } from '../../../sports/aerials/jumpCatalog';
import { nullableNumber, nullableString, type GalleryEntryBase } from '../galleryManifest';
import { ddText, type GalleryView } from './view';

export interface AerialsGalleryEntry extends GalleryEntryBase {
  /** the DD of the code the file is meant to be; null when none is known */
  readonly dd: number | null;
  readonly ddSource: DdSource;
  readonly kicker: 'small' | 'big';
  /** only the skis touched the snow through the landing area and the skier ended upright */
  readonly landed: boolean;
  /** the crash by what touched first ("back-slap"), null when landed */
  readonly crash: string | null;
  /** no waist or hip folded to the end of its range on the kicker (the report's takeoffFold) */
  readonly realTakeoff: boolean;
  /** s from the skis leaving the kicker to the first touch of the snow, to the ms */
  readonly airTime: number | null;
  /** m, the centre of mass's highest point above the table top, to the cm */
  readonly heightAboveTable: number | null;
  /** deg RMS, the thesis's landing error through the landing area, to 0.1 */
  readonly landingError: number | null;
  /** km/h, the centre of mass's speed as the skis left the kicker, to 0.1 */
  readonly takeoffSpeed: number | null;
}

const DD_SOURCES: readonly DdSource[] = ['listed', 'fitted rule', 'none known'];

/** the FIS list's DDs have up to three decimals (3.525); a fitted one is marked as such */
const ddWords = (e: AerialsGalleryEntry) =>
  e.ddSource === 'none known'
    ? 'DD none known'
    : ddText(e.dd, String) + (e.ddSource === 'fitted rule' ? ' (fitted rule)' : '');
/** "landed", "landed from a folded take-off", "crash: hand drag" */
export const outcomeWords = (e: Pick<AerialsGalleryEntry, 'landed' | 'crash' | 'realTakeoff'>): string =>
  e.landed
    ? e.realTakeoff
      ? 'landed'
      : 'landed from a folded take-off'
    : `crash: ${e.crash ?? 'not upright'}`;
const or = (v: number | null, text: (v: number) => string, none: string) => (v === null ? none : text(v));

export const AERIALS_GALLERY_VIEW: GalleryView<AerialsGalleryEntry> = {
  title: "the thesis's aerial jumps",
  check: (e) => {
    if (!DD_SOURCES.includes(e.ddSource as DdSource)) return 'bad ddSource';
    if (e.kicker !== 'small' && e.kicker !== 'big') return 'no kicker';
    if (typeof e.landed !== 'boolean') return 'no landed flag';
    if (typeof e.realTakeoff !== 'boolean') return 'no realTakeoff flag';
    if (!nullableString(e.crash)) return 'bad crash';
    const numbers = ['dd', 'airTime', 'heightAboveTable', 'landingError', 'takeoffSpeed'] as const;
    if (!numbers.every((key) => nullableNumber(e[key])))
      return `${numbers.join(', ')} must be numbers or null`;
    return null;
  },
  dd: ddWords,
  facts: (e) => [
    `${e.kicker} kicker`,
    outcomeWords(e),
    or(e.airTime, (s) => `air ${s.toFixed(2)} s`, 'no flight'),
    or(e.heightAboveTable, (m) => `${m.toFixed(1)} m above the table`, 'no height'),
    or(e.landingError, (deg) => `landing error ${deg.toFixed(1)}° RMS`, 'no landing measured'),
    or(e.takeoffSpeed, (v) => `take-off ${Math.round(v)} km/h`, 'no take-off'),
  ],
  badge: (e) => (e.bad ? `bad ${e.bad}` : null),
  notes: (e) =>
    e.recognized !== e.code
      ? [
          {
            className: 'gallery-not-yet',
            text: `this motion now simulates as ${e.recognized ?? 'no jump'}: it is being re-authored`,
          },
        ]
      : [],
  nameOf: (code) => {
    const parsed = parseJumpCode(code);
    return parsed === null ? code : jumpName(parsed);
  },
};
