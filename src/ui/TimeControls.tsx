/**
 * The time controls: Start, Restart, Pause/Resume, Step, the speeds 1x to 0.1x and the platform,
 * with PhET's keys (Alt+K play/pause, Alt+L step, Alt+R restart) on the whole page.
 */
import { useEffect } from 'react';
import { canPause, canStart, canStep } from '../state/selectors';
import { SPEEDS, type Platform } from '../state/sessionStore';
import { useDriver, useSession } from './driverContext';
import { STEP_MS } from './onlineSession';

const PLATFORMS: readonly Platform[] = [5, 10];

export function TimeControls() {
  const driver = useDriver();
  const s = useSession((s) => ({
    start: canStart(s),
    pause: canPause(s),
    step: canStep(s),
    running: s.status === 'running',
    loading: s.status === 'loading',
    speed: s.speed,
    platform: s.platform,
  }));

  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      if (!e.altKey || e.ctrlKey || e.metaKey) return;
      const command = {
        KeyK: () => driver.togglePlay(),
        KeyL: () => void driver.step(),
        KeyR: () => void driver.restart(),
      }[e.code];
      if (!command) return;
      e.preventDefault();
      command();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [driver]);

  return (
    <div className="time-controls" role="toolbar" aria-label="time controls">
      <div className="group">
        <button type="button" className="primary" disabled={!s.start} onClick={() => driver.run()}>
          Start
        </button>
        <button
          type="button"
          disabled={!s.pause}
          aria-keyshortcuts="Alt+K"
          title="Alt+K"
          onClick={() => driver.togglePlay()}
        >
          {s.running || !s.pause ? 'Pause' : 'Resume'}
        </button>
        <button
          type="button"
          disabled={!s.step}
          aria-keyshortcuts="Alt+L"
          title={`advance ${STEP_MS} ms (Alt+L)`}
          onClick={() => void driver.step()}
        >
          Step
        </button>
        <button
          type="button"
          disabled={s.loading}
          aria-keyshortcuts="Alt+R"
          title="Alt+R"
          onClick={() => void driver.restart()}
        >
          Restart
        </button>
      </div>
      <div className="group" role="group" aria-label="speed">
        {SPEEDS.map((v) => (
          <button
            key={v}
            type="button"
            className="toggle"
            aria-pressed={s.speed === v}
            onClick={() => driver.setSpeed(v)}
          >
            {v}x
          </button>
        ))}
      </div>
      <div className="group" role="group" aria-label="platform">
        {PLATFORMS.map((p) => (
          <button
            key={p}
            type="button"
            className="toggle"
            aria-pressed={s.platform === p}
            disabled={s.loading}
            onClick={() => void driver.setPlatform(p)}
          >
            {p} m
          </button>
        ))}
      </div>
    </div>
  );
}
