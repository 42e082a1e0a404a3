/**
 * The gallery: a modal dialog listing the gallery of the sport on screen from its manifest, in the
 * sport's words (./sports/: diving's dive number, name, DD, platform, rise and entry angle; aerials'
 * code, name, DD, kicker, landed or crash, air time, height, landing error, take-off speed), each
 * with a pose strip; the codes the sport has not authored yet follow, marked so (the gallery is
 * growing). A click (or Enter, or Space) on a motion opens it through the motion opener, so the
 * motion it replaces is kept in Recent, and plays it from the start. Each has its short ?demo=
 * link, copyable. Arrow keys move between the motions; Escape closes.
 */
import { Fragment, useEffect, useMemo, useRef, useState, type KeyboardEvent } from 'react';
import { sportOf, type SportId } from '../../sports';
import { useMotions, useRefiner, useSession } from '../driverContext';
import { demoLink, loadGallery } from './galleryLoad';
import { listKey, type GalleryEntryBase, type GalleryFigure, type GalleryManifest } from './galleryManifest';
import { PoseStrip, stripCell } from './PoseStrip';
import { GALLERY_VIEWS } from './sports';
import type { GalleryView } from './sports/view';

const BASE = import.meta.env.BASE_URL;

/** Everything a row says, for its accessible name. */
const rowLabel = (e: GalleryEntryBase, view: GalleryView) => {
  const badge = view.badge(e);
  return [`${e.code} ${e.name}`, ...(view.dd ? [view.dd(e)] : []), ...view.facts(e)]
    .concat(badge ? [badge] : [])
    .concat(view.notes(e).map((n) => n.text))
    .join(', ');
};

/** The keys that move the focus in the list, to the index they go to. */
const MOVES: Readonly<Record<string, (i: number, n: number) => number>> = {
  ArrowDown: (i, n) => Math.min(n - 1, i + 1),
  ArrowUp: (i) => Math.max(0, i - 1),
  Home: () => 0,
  End: (_, n) => n - 1,
};

function CopyLink({ url, code }: { url: string; code: string }) {
  const [said, setSaid] = useState<string | null>(null);
  const copy = async () => {
    try {
      await navigator.clipboard.writeText(url);
      setSaid('copied');
    } catch {
      setSaid('select the link to copy it');
    }
  };
  return (
    <span className="gallery-link">
      <a href={url}>{url.replace(/^https?:\/\//, '')}</a>
      <button type="button" onClick={() => void copy()} aria-label={`copy the link to ${code}`}>
        Copy link
      </button>
      {said && (
        <span className="muted" role="status">
          {said}
        </span>
      )}
    </span>
  );
}

function GalleryRow({
  entry,
  view,
  figure,
  cell,
  onPick,
}: {
  entry: GalleryEntryBase;
  view: GalleryView;
  figure: GalleryFigure;
  cell: number;
  onPick: (entry: GalleryEntryBase) => void;
}) {
  const dd = view.dd?.(entry);
  const facts = view.facts(entry);
  const badge = view.badge(entry);
  return (
    <li className={entry.bad ? 'gallery-row gallery-bad' : 'gallery-row'} data-code={entry.code}>
      <button
        type="button"
        className="gallery-pick"
        aria-label={rowLabel(entry, view)}
        onClick={() => onPick(entry)}
      >
        <PoseStrip
          figure={figure}
          poses={entry.poses}
          cell={cell}
          label={`${entry.code}: ${entry.poses.length} side views across the flight`}
        />
        <span className="gallery-code">{entry.code}</span>
        <span className="gallery-name">{entry.name}</span>
        <span className="gallery-facts">
          {dd !== undefined && <span className="gallery-dd">{dd}</span>}
          {facts.map((fact, i) => {
            const after = dd !== undefined || i > 0;
            // the space outside the span: the facts wrap between one another, never inside one
            return (
              <Fragment key={fact}>
                {after && ' '}
                <span className="gallery-fact">
                  {after && '· '}
                  {fact}
                </span>
              </Fragment>
            );
          })}
        </span>
        {badge && <span className="gallery-badge">{badge}</span>}
      </button>
      {view.notes(entry).map((note) => (
        <p key={note.className} className={note.className}>
          {note.text}
        </p>
      ))}
      <CopyLink url={demoLink(location.href, BASE, entry.demo)} code={entry.code} />
    </li>
  );
}

/** A code the sport's gallery will have, not authored yet: listed so the gallery reads as growing. */
function PendingRow({ code, name }: { code: string; name: string }) {
  return (
    <li
      className="gallery-row gallery-pending"
      data-code={code}
      aria-label={`${code} ${name}, not authored yet`}
    >
      <span className="gallery-code">{code}</span>
      <span className="gallery-name">{name}</span>
      <span className="gallery-facts muted">not authored yet</span>
    </li>
  );
}

/** The sport's codes that have no motion in its manifest yet (a bad one is not the code made), in the sport's order. */
const unauthored = (sport: SportId, manifest: GalleryManifest): string[] =>
  sportOf(sport).gallery.pending.filter((code) => !manifest.entries.some((e) => e.code === code && !e.bad));

export function GalleryPanel({ onClose }: { onClose: () => void }) {
  const { opener } = useMotions();
  const refiner = useRefiner();
  const sport = useSession((s) => s.setting.sport);
  const view = GALLERY_VIEWS[sport];
  const dialog = useRef<HTMLDialogElement>(null);
  const list = useRef<HTMLOListElement>(null);
  // the manifest with the sport it is of: a manifest of the sport before is never listed as this one's
  const [shown, setShown] = useState<{ sport: SportId; manifest: GalleryManifest } | null>(null);
  const [problem, setProblem] = useState<string | null>(null);
  const manifest = shown?.sport === sport ? shown.manifest : null;
  const cell = useMemo(() => stripCell(manifest?.entries.flatMap((e) => e.poses) ?? []), [manifest]);

  useEffect(() => {
    const d = dialog.current;
    if (d && !d.open) d.showModal();
    let live = true;
    setProblem(null);
    loadGallery(BASE, sport).then(
      (m) => live && setShown({ sport, manifest: m }),
      (err: unknown) => live && setProblem(err instanceof Error ? err.message : String(err)),
    );
    return () => {
      live = false;
    };
  }, [sport]);

  // once the motions are listed, the keyboard starts on the first one (Enter opens it, arrows move)
  useEffect(() => {
    list.current?.querySelector<HTMLButtonElement>('.gallery-pick')?.focus();
  }, [manifest]);

  const pick = async (entry: GalleryEntryBase) => {
    dialog.current?.close();
    // through the opener: the motion on the timeline goes to Recent first
    if (!(await opener.openDemo(entry.demo))) return;
    refiner.seek(0);
    if (!refiner.playhead.playing) refiner.togglePlay();
  };

  const move = (e: KeyboardEvent<HTMLOListElement>) => {
    const to = MOVES[e.key];
    const buttons = [...(list.current?.querySelectorAll<HTMLButtonElement>('.gallery-pick') ?? [])];
    const at = buttons.findIndex((b) => b === document.activeElement);
    if (!to || at < 0) return;
    e.preventDefault();
    buttons[to(at, buttons.length)].focus();
  };

  return (
    <dialog ref={dialog} className="gallery" aria-labelledby="gallery-title" onClose={onClose}>
      <header className="gallery-head">
        <h2 id="gallery-title">Gallery: {view.title}</h2>
        <button type="button" onClick={() => dialog.current?.close()} aria-label="close the gallery">
          Close
        </button>
      </header>
      {problem && <p className="gallery-problem">{problem}</p>}
      {!manifest && !problem && <p className="muted">Loading the gallery…</p>}
      {manifest && (
        <ol ref={list} className="gallery-list" aria-label={`gallery ${listKey(sport)}`} onKeyDown={move}>
          {manifest.entries.map((entry) => (
            <GalleryRow
              key={entry.file}
              entry={entry}
              view={view}
              figure={manifest.figure}
              cell={cell}
              onPick={(e) => void pick(e)}
            />
          ))}
          {unauthored(sport, manifest).map((code) => (
            <PendingRow key={code} code={code} name={view.nameOf(code)} />
          ))}
        </ol>
      )}
    </dialog>
  );
}
