/**
 * Fetches the gallery's manifest (public/motions/diving/gallery.json) the first time the panel
 * opens, never at start: the page's first load stays small. A failed fetch is forgotten, so the
 * next opening tries again.
 */
import { readManifest, type GalleryManifest } from './galleryManifest';

/** The manifest's address under the app's base. */
export const galleryUrl = (base: string): string => `${base}motions/diving/gallery.json`;

let loading: Promise<GalleryManifest> | null = null;

export function loadGallery(base: string): Promise<GalleryManifest> {
  loading ??= fetch(galleryUrl(base))
    .then(async (response) => {
      if (!response.ok) throw new Error(`the gallery could not be fetched (HTTP ${response.status})`);
      return readManifest(await response.json());
    })
    .catch((err: unknown) => {
      loading = null;
      throw err;
    });
  return loading;
}

/** The short link that opens a gallery dive (?demo=NAME), absolute, from the page's address. */
export const demoLink = (pageUrl: string, base: string, demo: string): string =>
  new URL(`${base}?demo=${encodeURIComponent(demo)}`, pageUrl).href;
