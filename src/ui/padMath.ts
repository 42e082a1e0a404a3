/**
 * A pad's geometry and words: where a press lands in the pad's [0,1]^2 (x to the right, y up),
 * how the arrow keys move the point, and how an axis reads in words and units
 * ("x: waist bend 0..60 deg").
 */
import { axisValue, type ActionAxis } from '../sports/sport';
import type { PadPoint } from '../state/sessionStore';

/** arrow-key step on a pad, and with Shift */
export const KEY_STEP = 0.05;
export const BIG_KEY_STEP = 0.25;
/** where a pad's point starts before anything was pressed on it */
export const PAD_CENTRE: PadPoint = { x: 0.5, y: 0.5 };

export const clampUnit = (u: number): number => (Number.isFinite(u) ? Math.min(1, Math.max(0, u)) : 0.5);

/** Rounds a coordinate to 1/1000 so keyboard steps do not collect float noise. */
const tidy = (u: number): number => Math.round(u * 1000) / 1000;

/**
 * px kept clear inside each edge of a pad: its points map to the box inside that margin, so a
 * crosshair (22 px across) at x = 0 or y = 1 is drawn whole rather than cut by the pad's edge
 */
export const PAD_INSET_PX = 12;

/**
 * The pad point under a pointer at (clientX, clientY) over a pad occupying `rect` on the page, its
 * points spread over the box `inset` px inside its edges (a press in the margin is the edge's).
 */
export function pointOnPad(
  clientX: number,
  clientY: number,
  rect: { left: number; top: number; width: number; height: number },
  inset = 0,
): PadPoint {
  const w = rect.width - 2 * inset;
  const h = rect.height - 2 * inset;
  const x = w > 0 ? (clientX - rect.left - inset) / w : 0.5;
  const y = h > 0 ? 1 - (clientY - rect.top - inset) / h : 0.5;
  return { x: tidy(clampUnit(x)), y: tidy(clampUnit(y)) };
}

/** Where a pad point is drawn, as fractions of the inner box's width and height from its top left. */
export const padPosition = (p: PadPoint): { left: number; top: number } => ({ left: p.x, top: 1 - p.y });

/** A pad point's CSS position inside a pad with `inset` px margins (the inverse of pointOnPad). */
export function padPositionCss(p: PadPoint, inset = PAD_INSET_PX): { left: string; top: string } {
  const { left, top } = padPosition(p);
  return {
    left: `calc(${inset}px + ${left} * (100% - ${2 * inset}px))`,
    top: `calc(${inset}px + ${top} * (100% - ${2 * inset}px))`,
  };
}

/** The point after an arrow key (null for any other key); Shift takes bigger steps. */
export function pointAfterKey(p: PadPoint, key: string, shift: boolean): PadPoint | null {
  const d = shift ? BIG_KEY_STEP : KEY_STEP;
  const moves: Record<string, [number, number]> = {
    ArrowLeft: [-d, 0],
    ArrowRight: [d, 0],
    ArrowUp: [0, d],
    ArrowDown: [0, -d],
    Home: [-1, 0],
    End: [1, 0],
    PageUp: [0, 1],
    PageDown: [0, -1],
  };
  const m = moves[key];
  return m ? { x: tidy(clampUnit(p.x + m[0])), y: tidy(clampUnit(p.y + m[1])) } : null;
}

const formatNumber = (v: number): string => {
  const r = Math.round(v * 100) / 100;
  return Object.is(r, -0) ? '0' : String(r);
};

/** "x: waist bend 0..60 deg", or "x: not used" for an action without that parameter. */
export function axisText(axis: 'x' | 'y', param: ActionAxis | null): string {
  if (!param) return `${axis}: not used`;
  return `${axis}: ${param.meaning} ${formatNumber(param.from)}..${formatNumber(param.to)} ${param.unit}`;
}

/** A parameter's value at u in words, e.g. "24 deg" (null without the parameter). */
export function valueText(param: ActionAxis | null, u: number): string | null {
  if (!param) return null;
  const v = axisValue(param, u);
  const digits = param.unit === 's' ? 2 : 0;
  return `${formatNumber(Number(v.toFixed(digits)))} ${param.unit}`;
}

/** A point in words: "x 24 deg, y 0.3 s" (the used axes only). */
export function pointText(point: PadPoint, x: ActionAxis | null, y: ActionAxis | null): string {
  const parts = [x && `x ${valueText(x, point.x)}`, y && `y ${valueText(y, point.y)}`].filter(
    (p): p is string => !!p,
  );
  return parts.length ? parts.join(', ') : 'no parameters';
}
