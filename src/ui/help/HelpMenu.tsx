/**
 * The top bar's Help menu: the guided first motion of the sport on screen (again, after it was
 * done or skipped), the keyboard help (`?`), and the projector layout.
 */
import { useStore } from 'zustand';
import { uiStore } from '../../state/uiStore';
import { sessionStore } from '../../state/sessionStore';
import { useGuide } from './guideContext';
import { sportOf } from '../../sports';
import { useSession } from '../driverContext';

export function HelpMenu() {
  const guide = useGuide();
  const motion = useSession((s) => sportOf(s.setting.sport).words.motion);
  const presentation = useStore(uiStore, (s) => s.presentation);
  const close = (e: { currentTarget: HTMLElement }) =>
    e.currentTarget.closest('details')?.removeAttribute('open');
  return (
    <details className="help-menu">
      <summary>Help</summary>
      <ul>
        <li>
          <button
            type="button"
            onClick={(e) => {
              close(e);
              void guide.begin();
            }}
          >
            Guided first {motion}
          </button>
        </li>
        <li>
          <button
            type="button"
            aria-keyshortcuts="Shift+Slash"
            onClick={(e) => {
              close(e);
              uiStore.setState({ overlay: 'keyboard-help' });
            }}
          >
            Keyboard shortcuts (?)
          </button>
        </li>
        <li>
          <button
            type="button"
            aria-pressed={presentation}
            onClick={(e) => {
              close(e);
              setPresentation(!presentation);
            }}
          >
            Presentation mode
          </button>
        </li>
      </ul>
    </details>
  );
}

/**
 * Projector layout on or off, with the follow camera (the athlete framed large) while it is on, and
 * fullscreen when asked from a click.
 */
export function setPresentation(on: boolean, fullscreen = true): void {
  uiStore.setState({ presentation: on });
  sessionStore.setState({ camera: on ? 'follow' : 'side' });
  const doc = document as Document & { fullscreenElement: Element | null };
  // (only from a click: the browser refuses fullscreen without one, and ?present=1 has none)
  if (on && fullscreen && !doc.fullscreenElement)
    void document.documentElement.requestFullscreen?.().catch(() => {});
  if (!on && doc.fullscreenElement) void document.exitFullscreen().catch(() => {});
}
