/**
 * The playground's gallery rows: what the recording shows (its code's words), how far the
 * character went and turned, its top speed, whether and when it fell, and what it met (the engine's
 * report, src/sports/playground/engine.ts).
 */
import { PLAYGROUND_CODES, type PlaygroundCode } from '../../../sports/playground/analysis';
import { nullableNumber, type GalleryEntryBase } from '../galleryManifest';
import type { GalleryView } from './view';

export interface PlaygroundGalleryEntry extends GalleryEntryBase {
  /** m, the root's path on the ground, to the cm */
  readonly distance: number;
  /** deg, the heading's change, + to the left, to the degree */
  readonly turned: number;
  /** m/s, to the cm/s */
  readonly topSpeed: number;
  /** s: the first touch of the ground by a part other than the feet, the block's, the tree's (null: none) */
  readonly fellAt: number | null;
  readonly blockContact: number | null;
  readonly treeContact: number | null;
}

const nameOf = (code: string): string =>
  Object.prototype.hasOwnProperty.call(PLAYGROUND_CODES, code)
    ? PLAYGROUND_CODES[code as PlaygroundCode]
    : code;

export const PLAYGROUND_GALLERY_VIEW: GalleryView<PlaygroundGalleryEntry> = {
  title: 'the playground’s kinematic and dynamic actions',
  check: (e) => {
    if (![e.distance, e.turned, e.topSpeed].every((n) => typeof n === 'number'))
      return 'distance, turned and topSpeed must be numbers';
    if (![e.fellAt, e.blockContact, e.treeContact].every(nullableNumber))
      return 'fellAt, blockContact and treeContact must be numbers or null';
    return null;
  },
  facts: (e) => [
    `${e.distance.toFixed(1)} m walked`,
    `turned ${Math.round(Math.abs(e.turned))}°${e.turned === 0 ? '' : e.turned > 0 ? ' left' : ' right'}`,
    `top speed ${e.topSpeed.toFixed(2)} m/s`,
    e.fellAt === null ? 'did not fall' : `fell at ${e.fellAt.toFixed(2)} s`,
    ...(e.blockContact === null ? [] : [`met the block at ${e.blockContact.toFixed(2)} s`]),
    ...(e.treeContact === null ? [] : [`met the tree at ${e.treeContact.toFixed(2)} s`]),
  ],
  badge: () => null,
  notes: (e) =>
    e.recognized !== e.code
      ? [{ className: 'gallery-not-yet', text: `this motion now simulates as ${nameOf(e.recognized ?? '')}` }]
      : [],
  nameOf,
};
