/** The HUD over the 3D view: time, COM height, somersaults and twists so far, the current action. */
import { useSession } from './driverContext';
import { hudLines } from './hudText';

export function Hud() {
  const { stats, standing } = useSession((s) => ({ stats: s.stats, standing: s.status === 'ready' }));
  return (
    <dl className="hud" aria-label="live numbers">
      {hudLines(stats, standing).map((l) => (
        <div key={l.label} className="hud-line" data-hud={l.label}>
          <dt>{l.label}</dt>
          <dd>{l.value}</dd>
        </div>
      ))}
    </dl>
  );
}
