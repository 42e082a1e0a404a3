/**
 * Diving's gallery rows: the dive number's name and DD for its platform, the platform, the rise
 * off the board and the entry angle; the bad entry (thesis figure 5.6) with its verdict; a dive
 * whose motion no longer makes its number with takeoffs from the feet says so (issue 9).
 */
import { diveName, parseDiveCode } from '../../../sports/diving/analysis/diveCatalog';

import { nullableNumber, nullableString, type GalleryEntryBase } from '../galleryManifest';
import { ddText, type GalleryView } from './view';

export interface DivingGalleryEntry extends GalleryEntryBase {
  /** degree of difficulty of that number from the file's platform; null if not listed */
  readonly dd: number | null;
  /** m, as the file says */
  readonly platform: number;
  readonly valid: boolean;
  /** deg from vertical at the first water contact, to 0.1 */
  readonly entryAngle: number | null;
  /** deg RMS from vertical through the water (the square root of the thesis's C), to 0.1 */
  readonly entryRms: number | null;
  /** m the centre of mass rose after the last push, to the cm; null without a takeoff analysis */
  readonly rise: number | null;
  /** s, takeoff to first water contact, to the ms */
  readonly flightTime: number | null;
  /** the entry (thesis figure 5.6) or the takeoff */
  readonly bad: 'entry' | 'takeoff' | null;
  /** for the bad entry: what went wrong, in words; null for the others */
  readonly verdict: string | null;
  /** why the takeoff was not a real one (it did not leave from the feet), null if it was */
  readonly takeoff: string | null;
}

const angleText = (angle: number | null) => (angle === null ? 'no entry' : `entry ${Math.round(angle)}°`);
/** how high the takeoff carried the diver: what a coach sees first of a takeoff */
const riseText = (rise: number | null) => (rise === null ? 'no takeoff' : `rise ${rise.toFixed(2)} m`);

const notYet = (d: DivingGalleryEntry) =>
  `this motion now simulates as ${d.recognized ?? 'no dive number'}: it has not yet been re-authored for takeoffs from the feet`;

export const DIVING_GALLERY_VIEW: GalleryView<DivingGalleryEntry> = {
  title: 'the thesis’s platform dives',
  check: (e) => {
    if (typeof e.platform !== 'number') return 'no platform';
    if (!(e.bad === null || e.bad === 'entry' || e.bad === 'takeoff')) return 'bad "bad"';
    if (typeof e.valid !== 'boolean') return 'no valid flag';
    const numbers = ['dd', 'entryAngle', 'entryRms', 'rise', 'flightTime'] as const;
    if (!numbers.every((key) => nullableNumber(e[key])))
      return `${numbers.join(', ')} must be numbers or null`;
    if (!nullableString(e.verdict)) return 'bad verdict';
    if (!nullableString(e.takeoff)) return 'bad takeoff';
    return null;
  },
  dd: (d) => ddText(d.dd, (dd) => dd.toFixed(1)),
  facts: (d) => [`${d.platform} m`, riseText(d.rise), angleText(d.entryAngle)],
  badge: (d) => (d.bad ? `bad ${d.bad}` : null),
  notes: (d) =>
    [
      d.bad === 'entry'
        ? { className: 'gallery-verdict', text: d.verdict ?? 'the entry is not clean' }
        : null,
      d.takeoff ? { className: 'gallery-takeoff', text: d.takeoff } : null,
      d.recognized !== d.code ? { className: 'gallery-not-yet', text: notYet(d) } : null,
    ].filter((n) => n !== null),
  nameOf: (code) => diveName(parseDiveCode(code)),
};
