/**
 * What a sport tells the gallery panel about its entries: the panel (../GalleryPanel.tsx) is one
 * for every sport and shows a row through these words alone, so a new sport brings its own view
 * and the panel is not touched.
 */
import type { EntryCheck, GalleryEntryBase } from '../galleryManifest';

/** A line under a row (a verdict, why the motion is not its code yet), with its class for the style. */
export interface RowNote {
  readonly className: string;
  readonly text: string;
}

export interface GalleryView<E extends GalleryEntryBase = GalleryEntryBase> {
  /** the dialog's heading after "Gallery: " */
  readonly title: string;
  /** the check of the sport's own fields in the fetched manifest */
  readonly check: EntryCheck;
  /** the row's degree of difficulty, first of its facts, where the sport's judges give one */
  readonly dd?: (e: E) => string;
  /** the row's facts after its code, name and DD, in order */
  readonly facts: (e: E) => readonly string[];
  /** the row's badge ("bad entry"), or null */
  readonly badge: (e: E) => string | null;
  readonly notes: (e: E) => readonly RowNote[];
  /** a pending code's name in words, for its "not authored yet" row */
  readonly nameOf: (code: string) => string;
}

/** A DD as its sport's judges write it (`write`: diving's one decimal, the FIS list's own digits). */
export const ddText = (dd: number | null, write: (dd: number) => string): string =>
  dd === null ? 'DD –' : `DD ${write(dd)}`;
