/**
 * The optimizer's plot (SVG): the sport's cost (diving's entry cost C) of each sample against the sampled values, the
 * timing window shaded (the values whose cost stays within the tolerance of the best), the
 * tolerance's level, the present value as a dashed line and the best (refined) value as a marker.
 * C is drawn on a log scale: a missed timing costs a hundred times a clean one, and on a linear
 * scale the valley around the best, where the window is, would be a flat line.
 */
import type { OptimizeResult } from '../../analysis/optimize';
import { PARAMETER_NAMES, valueText } from './optimizerText';
import type { MetricWords } from '../../sports/sport';

const W = 360;
const H = 150;
const M = { left: 46, right: 10, top: 10, bottom: 30 };

export function CostPlot({ result, metric }: { result: OptimizeResult; metric: MetricWords }) {
  const samples = [...result.samples].sort((a, b) => a.value - b.value);
  const xs = [...samples.map((s) => s.value), result.before.value, result.after.value];
  const x0 = Math.min(...xs);
  const x1 = Math.max(...xs);
  const limit = result.after.cost + metric.windowTolerance * metric.windowTolerance;
  const costs = [limit, ...samples.map((s) => s.cost), result.before.cost, result.after.cost];
  // a decade at least, bounded below so that a perfect entry (C = 0) stays on the plot
  const yMax = Math.max(...costs);
  const yMin = Math.max(1e-6, Math.min(yMax / 10, Math.min(...costs) / 1.5));
  const px = (v: number) => M.left + ((v - x0) / (x1 - x0 || 1)) * (W - M.left - M.right);
  const py = (c: number) =>
    H - M.bottom - (Math.log(Math.max(c, yMin) / yMin) / Math.log(yMax / yMin)) * (H - M.top - M.bottom);
  const costTick = (c: number) => (c < 0.01 ? c.toExponential(0) : c < 1 ? c.toFixed(2) : c.toFixed(1));
  const p = result.parameter;
  const axis = p === 't' ? 'time of the event (s)' : PARAMETER_NAMES[p];
  const tick = (v: number) => (p === 't' ? v.toFixed(2) : v.toFixed(2));
  const { from, to } = result.window;
  return (
    <svg
      className="optimizer-plot"
      viewBox={`0 0 ${W} ${H}`}
      role="img"
      aria-label={`${metric.label} against ${axis}: best ${valueText(p, result.after.value)}, window ${valueText(p, from)} to ${valueText(p, to)}`}
      data-testid="optimizer-plot"
    >
      <rect
        className="optimizer-window"
        data-testid="optimizer-window"
        x={px(from) - 2}
        y={M.top}
        width={Math.max(4, px(to) - px(from) + 4)}
        height={H - M.top - M.bottom}
      >
        <title>timing window</title>
      </rect>
      <line className="optimizer-axis" x1={M.left} y1={H - M.bottom} x2={W - M.right} y2={H - M.bottom} />
      <line className="optimizer-axis" x1={M.left} y1={M.top} x2={M.left} y2={H - M.bottom} />
      <line className="optimizer-limit" x1={M.left} y1={py(limit)} x2={W - M.right} y2={py(limit)} />
      <text className="optimizer-tick" x={M.left - 4} y={H - M.bottom} textAnchor="end">
        {costTick(yMin)}
      </text>
      <text className="optimizer-tick" x={M.left - 4} y={M.top + 8} textAnchor="end">
        {costTick(yMax)}
      </text>
      <text className="optimizer-tick" x={M.left} y={H - M.bottom + 12} textAnchor="start">
        {tick(x0)}
      </text>
      <text className="optimizer-tick" x={W - M.right} y={H - M.bottom + 12} textAnchor="end">
        {tick(x1)}
      </text>
      <text className="optimizer-axis-label" x={(M.left + W - M.right) / 2} y={H - 4} textAnchor="middle">
        {axis}
      </text>
      <text
        className="optimizer-axis-label"
        transform={`translate(11 ${(M.top + H - M.bottom) / 2}) rotate(-90)`}
        textAnchor="middle"
      >
        {metric.symbol} (rad², log)
      </text>
      <polyline
        className="optimizer-curve"
        points={samples.map((s) => `${px(s.value)},${py(s.cost)}`).join(' ')}
      />
      {samples.map((s) => (
        <circle key={s.value} className="optimizer-sample" cx={px(s.value)} cy={py(s.cost)} r={2.5}>
          <title>{`${valueText(p, s.value)}: ${metric.symbol} ${s.cost.toFixed(4)} rad²`}</title>
        </circle>
      ))}
      <line
        className="optimizer-current"
        x1={px(result.before.value)}
        y1={M.top}
        x2={px(result.before.value)}
        y2={H - M.bottom}
      >
        <title>{`present value ${valueText(p, result.before.value)}`}</title>
      </line>
      <circle
        className="optimizer-best"
        data-testid="optimizer-best"
        cx={px(result.after.value)}
        cy={py(result.after.cost)}
        r={5}
      >
        <title>{`best ${valueText(p, result.after.value)}`}</title>
      </circle>
    </svg>
  );
}
