/** The online-mode page: the time controls on top, the 3D view, and the palette below it (beside it on wide screens). */
import { Palette } from './Palette';
import { SceneView } from './SceneView';
import { TimeControls } from './TimeControls';

export function App() {
  return (
    <div className="app">
      <header className="topbar">
        <h1>
          Animation Palette <span>platform diving</span>
        </h1>
        <TimeControls />
        <p className="topbar-help">
          Press a pad where you want it (x to the right, y up) · Alt+K play/pause · Alt+L step · Alt+R restart
        </p>
      </header>
      <SceneView />
      <Palette />
    </div>
  );
}
