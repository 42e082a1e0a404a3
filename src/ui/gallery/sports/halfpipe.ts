/**
 * The half-pipe's gallery rows: the trick recognized, its spin (degrees and direction), the grab
 * and its hold, the amplitude above the lip, landed or crashed and why (the engine's report,
 * src/sports/halfpipe/engine.ts).
 */
import { nullableNumber, type GalleryEntryBase } from '../galleryManifest';
import type { GalleryView } from './view';

export interface HalfpipeGalleryEntry extends GalleryEntryBase {
  readonly pipe: string;
  /** deg about the board's normal in the air (the rider's long axis), + anticlockwise seen from above the board, to the degree */
  readonly spin: number | null;
  readonly direction: string | null;
  /** "left hand on the heel edge, 0.42 s" (null: no grab) */
  readonly grab: string | null;
  /** m above the lip, to the cm */
  readonly amplitude: number | null;
  readonly landed: boolean;
  /** why it is no landing (null: landed) */
  readonly problem: string | null;
}

/** "back grab" from "back-grab" */
const nameOf = (code: string): string =>
  code
    .replace(/-grab$/, ' with grab')
    .replace(/-/g, ' ')
    .replace(/^(front|back) with grab$/, '$1 grab');

export const HALFPIPE_GALLERY_VIEW: GalleryView<HalfpipeGalleryEntry> = {
  title: 'the thesis’s half-pipe tricks',
  check: (e) => {
    if (typeof e.landed !== 'boolean') return 'landed must be true or false';
    if (![e.spin, e.amplitude].every(nullableNumber)) return 'spin and amplitude must be numbers or null';
    return null;
  },
  facts: (e) => [
    e.spin === null ? 'no air' : `spin ${Math.abs(e.spin)}°${e.direction ? ` ${e.direction}` : ''}`,
    e.grab === null ? 'no grab' : `grab: ${e.grab}`,
    e.amplitude === null ? '' : `${e.amplitude.toFixed(2)} m above the lip`,
    e.landed ? 'landed' : (e.problem ?? 'not landed'),
  ],
  badge: (e) => (e.bad ? `bad ${e.bad}` : null),
  notes: (e) =>
    e.recognized !== e.code
      ? [
          {
            className: 'gallery-not-yet',
            text: `this run now simulates as ${nameOf(e.recognized ?? 'no air')}`,
          },
        ]
      : [],
  nameOf,
};
