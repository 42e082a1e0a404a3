/**
 * The page: the time controls on top, the 3D view, the timeline under it once a dive has ended, and
 * the palette below (beside them on wide screens). The minimal interface (?minimal=1, for classes
 * and slides) has the view and the play controls only.
 */
import { Palette } from './Palette';
import { SceneView } from './SceneView';
import { TimeControls } from './TimeControls';
import { Timeline } from './Timeline';
import { MotionMenu } from './MotionMenu';
import { GalleryButton } from './gallery/GalleryButton';

export function App({ minimal = false }: { minimal?: boolean }) {
  return (
    <div className={minimal ? 'app app-minimal' : 'app'}>
      <header className="topbar">
        <h1>
          Animation Palette <span>platform diving</span>
        </h1>
        <TimeControls />
        {!minimal && <MotionMenu />}
        {!minimal && <GalleryButton />}
        <p className="topbar-help">
          Press a pad where you want it (x to the right, y up) · Alt+K play/pause · Alt+L step · Alt+R restart
        </p>
      </header>
      <SceneView />
      <Timeline minimal={minimal} />
      {!minimal && <Palette />}
    </div>
  );
}
