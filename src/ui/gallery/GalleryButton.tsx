/**
 * The top bar's Gallery button. The panel (and the manifest it fetches) is loaded only when it is
 * first opened, so the page's first JavaScript stays small.
 */
import { lazy, Suspense, useState } from 'react';
import './gallery.css';

const GalleryPanel = lazy(() => import('./GalleryPanel').then((m) => ({ default: m.GalleryPanel })));

export function GalleryButton() {
  const [open, setOpen] = useState(false);
  return (
    <>
      <button
        type="button"
        className="gallery-open"
        aria-haspopup="dialog"
        aria-expanded={open}
        onClick={() => setOpen(true)}
      >
        Gallery
      </button>
      {open && (
        <Suspense fallback={null}>
          <GalleryPanel onClose={() => setOpen(false)} />
        </Suspense>
      )}
    </>
  );
}
