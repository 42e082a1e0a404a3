/**
 * The motion's files and memory, in the top bar: export the motion on the timeline as a .json
 * download (or its recording for other tools: ExportMenu), import one with the file picker or by
 * dropping it anywhere on the page, and reopen a recent motion (each motion replaced by another
 * was kept there).
 */
import { useEffect, useRef } from 'react';
import { sportOf } from '../sports';
import { serializeMotion } from '../motion/document';
import { useMotions, useOffline } from './driverContext';
import { motionFileName } from './currentMotion';
import { download } from './download';
import { ExportMenu } from './ExportMenu';

export function MotionMenu() {
  const { opener, keeper } = useMotions();
  const { active, recent } = useOffline((s) => ({ active: s.active, recent: s.recent }));
  const picker = useRef<HTMLInputElement>(null);

  useEffect(() => {
    const over = (e: DragEvent) => {
      if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
    };
    const drop = (e: DragEvent) => {
      const file = e.dataTransfer?.files[0];
      if (!file) return;
      e.preventDefault();
      void opener.openFile(file);
    };
    window.addEventListener('dragover', over);
    window.addEventListener('drop', drop);
    return () => {
      window.removeEventListener('dragover', over);
      window.removeEventListener('drop', drop);
    };
  }, [opener]);

  const exportMotion = () => {
    const doc = keeper.current();
    download(motionFileName(doc.meta.title), serializeMotion(doc), 'application/json');
  };

  return (
    <div className="motion-menu group" role="group" aria-label="motion">
      <button type="button" disabled={!active} onClick={exportMotion}>
        Export
      </button>
      <ExportMenu />
      <button type="button" onClick={() => picker.current?.click()}>
        Import
      </button>
      <input
        ref={picker}
        type="file"
        accept=".json,application/json"
        aria-label="motion file to import"
        hidden
        onChange={(e) => {
          const file = e.target.files?.[0];
          e.target.value = '';
          if (file) void opener.openFile(file);
        }}
      />
      <details className="recent-motions">
        <summary>Recent ({recent.length})</summary>
        <ul>
          {recent.length === 0 && <li className="muted">none yet</li>}
          {recent.map((r, i) => (
            <li key={`${r.savedAt}-${i}`}>
              <button type="button" onClick={() => void opener.open(r.motion, 'The recent motion')}>
                {r.motion.meta.title ??
                  `${r.motion.events.length} events, ${sportOf(r.motion.sport).environment.label(r.motion.environment)}`}
                <span className="muted"> · {new Date(r.savedAt).toLocaleString()}</span>
              </button>
            </li>
          ))}
        </ul>
      </details>
    </div>
  );
}
