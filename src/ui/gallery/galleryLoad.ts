/**
 * Fetches a sport's gallery manifest (its gallery dir's gallery.json) the first time the panel
 * opens on that sport, never at start: the page's first load stays small. A failed fetch is
 * forgotten, so the next opening tries again.
 */
import { sportOf, type SportId } from '../../sports';
import { galleryPath } from '../addressOptions';
import { readManifest, type GalleryManifest } from './galleryManifest';
import { GALLERY_VIEWS } from './sports';

/** The sport's manifest's address under the app's base. */
export const galleryUrl = (base: string, sport: SportId): string =>
  `${base}${galleryPath(sport)}/${sportOf(sport).gallery.manifest}`;

const loading = new Map<SportId, Promise<GalleryManifest>>();

export function loadGallery(base: string, sport: SportId): Promise<GalleryManifest> {
  const known = loading.get(sport);
  if (known) return known;
  const load = fetch(galleryUrl(base, sport))
    .then(async (response) => {
      if (!response.ok) throw new Error(`the gallery could not be fetched (HTTP ${response.status})`);
      return readManifest(await response.json(), sport, GALLERY_VIEWS[sport].check);
    })
    .catch((err: unknown) => {
      loading.delete(sport);
      throw err;
    });
  loading.set(sport, load);
  return load;
}

/**
 * The short link that opens a gallery motion (?demo=NAME, or ?demo=SPORT/NAME), absolute, from
 * the page's address; the slash is left as it is, legal in a query and easier to read.
 */
export const demoLink = (pageUrl: string, base: string, demo: string): string =>
  new URL(`${base}?demo=${encodeURIComponent(demo).replace(/%2F/gi, '/')}`, pageUrl).href;
