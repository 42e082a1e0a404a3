/**
 * The 3D view: a canvas that fills its box, the render loop on it, and over it the HUD, the
 * inset, the sport's cameras, the notices and, once the outcome is on screen, the result card;
 * a drag on the athlete pushes it (./PushDrag.tsx).
 */
import { useEffect, useRef } from 'react';
import { sportOf } from '../sports';
import { useDriver, useRefiner, useSession } from './driverContext';
import { Hud } from './Hud';
import { Inset } from './Inset';
import { Notices } from './Notices';
import { DiveRenderLoop } from './renderLoop';
import { ResultCard } from './ResultCard';
import { PushDrag } from './PushDrag';

export function SceneView({ minimal = false }: { minimal?: boolean }) {
  const driver = useDriver();
  const refiner = useRefiner();
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const loopRef = useRef<DiveRenderLoop | null>(null);
  const camera = useSession((s) => s.camera);
  const sport = sportOf(useSession((s) => s.setting.sport));
  const cameras = sport.cameras;
  // another sport may not have the camera in use (aerials has no orbit): its first camera instead
  useEffect(() => {
    if (!cameras.some((c) => c.id === camera)) driver.store.setState({ camera: cameras[0].id });
  }, [driver, camera, cameras]);

  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    let loop: DiveRenderLoop | null = null;
    let observer: ResizeObserver | null = null;
    let cancelled = false;
    const begin = () => {
      if (cancelled) return;
      const view = new DiveRenderLoop(canvas, driver, driver.store, refiner);
      loop = view;
      loopRef.current = view;
      driver.view = view;
      observer = new ResizeObserver(([entry]) =>
        view.resize(entry.contentRect.width, entry.contentRect.height),
      );
      observer.observe(canvas);
    };
    // The 3D view is built once the palette can be pressed and has been painted: on a software
    // renderer its first frame (shader compilation) can hold the page for seconds, and the worker's
    // "ready" should not wait behind it.
    const whenPressable = () => {
      if (driver.store.getState().status === 'loading') return;
      off();
      requestAnimationFrame(() => setTimeout(begin, 0));
    };
    const off = driver.store.subscribe(whenPressable);
    whenPressable();
    return () => {
      cancelled = true;
      off();
      observer?.disconnect();
      if (loop && driver.view === loop) driver.view = null;
      if (loopRef.current === loop) loopRef.current = null;
      loop?.dispose();
    };
  }, [driver, refiner]);

  return (
    <section className="stage" aria-label="3D view">
      <canvas
        ref={canvasRef}
        className="scene-canvas"
        aria-label={`the ${sport.words.athlete} at the venue, 3D view`}
      />
      <PushDrag loop={loopRef} canvas={canvasRef} readOnly={minimal} />
      <Hud />
      <Inset />
      <div className="camera-presets" role="group" aria-label="camera">
        {cameras.map((c) => (
          <button
            key={c.id}
            type="button"
            className="toggle"
            aria-pressed={camera === c.id}
            onClick={() => driver.store.setState({ camera: c.id })}
          >
            {c.label}
          </button>
        ))}
      </div>
      <Notices />
      <ResultCard minimal={minimal} />
    </section>
  );
}
