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
      </header>
      <SceneView />
      <Palette />
    </div>
  );
}
