/**
 * The 3D view: a canvas that fills its box, the render loop on it, and over it the HUD, the
 * inset, the camera presets, the notices and, at the end, the result card.
 */
import { useEffect, useRef } from 'react';
import { CAMERA_PRESETS } from '../state/sessionStore';
import { useDriver, useSession } from './driverContext';
import { Hud } from './Hud';
import { Inset } from './Inset';
import { Notices } from './Notices';
import { DiveRenderLoop } from './renderLoop';
import { ResultCard } from './ResultCard';

export function SceneView() {
  const driver = useDriver();
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const camera = useSession((s) => s.camera);

  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    const loop = new DiveRenderLoop(canvas, driver, driver.store);
    driver.view = loop;
    const observer = new ResizeObserver(([entry]) => {
      const { width, height } = entry.contentRect;
      loop.resize(width, height);
    });
    observer.observe(canvas);
    return () => {
      observer.disconnect();
      if (driver.view === loop) driver.view = null;
      loop.dispose();
    };
  }, [driver]);

  return (
    <section className="stage" aria-label="3D view">
      <canvas ref={canvasRef} className="scene-canvas" aria-label="the diver on the tower, 3D view" />
      <Hud />
      <Inset />
      <div className="camera-presets" role="group" aria-label="camera">
        {CAMERA_PRESETS.map((c) => (
          <button
            key={c}
            type="button"
            className="toggle"
            aria-pressed={camera === c}
            onClick={() => driver.store.setState({ camera: c })}
          >
            {c}
          </button>
        ))}
      </div>
      <Notices />
      <ResultCard />
    </section>
  );
}
