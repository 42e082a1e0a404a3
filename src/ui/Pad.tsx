/**
 * One action button of the palette: a 2D pad. Pressing at (x, y) applies the action with those
 * parameters (y up); the pad states its axes in words and units, marks the last point pressed with
 * a crosshair, and when the action cannot follow the current one it is disabled with the reason
 * shown on hover and focus. Keyboard: arrows move the point (Shift: bigger steps), Enter or Space
 * applies. Pointer events, so mouse, pen and touch all work; hovering previews the pose.
 */
import { useEffect, useId, useState, type KeyboardEvent, type PointerEvent } from 'react';
import type { SportAction } from '../sports/sport';
import type { PadPoint } from '../state/sessionStore';
import {
  axisText,
  PAD_CENTRE,
  PAD_INSET_PX,
  padPositionCss,
  pointAfterKey,
  pointOnPad,
  pointText,
} from './padMath';

/** A preset's point on a pad: its place in the dive and its time. */
export interface PadMark {
  readonly n: number;
  readonly point: PadPoint;
  readonly label: string;
}

export interface PadProps {
  action: SportAction;
  /** what a press does in the present mode, in words */
  does: string;
  /** the guided first dive's point to press here, when this is the pad it waits for */
  guide?: PadPoint;
  /** a "try this" preset's points on this pad */
  marks?: readonly PadMark[];
  /** why it cannot be pressed now, null when it can */
  reason: string | null;
  lastPressed: PadPoint | undefined;
  onPress: (point: PadPoint) => void;
  /** the point under the pointer or the keyboard point, null when neither is over the pad */
  onPreview: (point: PadPoint | null) => void;
  /** the gamepad's stick moves this pad's point */
  gamepadFocus?: boolean;
  /** the point the gamepad's stick set on this pad, shown as its point */
  gamepadPoint?: PadPoint;
  /** the glyph of the gamepad's face button that presses this pad now */
  glyph?: string;
}

const at = (p: PadPoint) => padPositionCss(p);

export function Pad({
  action,
  reason,
  does,
  guide,
  marks,
  lastPressed,
  onPress,
  onPreview,
  gamepadFocus = false,
  gamepadPoint,
  glyph,
}: PadProps) {
  const [point, setPoint] = useState<PadPoint>(lastPressed ?? PAD_CENTRE);
  // the stick's point is this pad's point, as an arrow key's would be
  useEffect(() => {
    if (gamepadPoint) setPoint(gamepadPoint);
  }, [gamepadPoint]);
  /** where a press under the pointer would land, shown faintly */
  const [hover, setHover] = useState<PadPoint | null>(null);
  const descriptionId = useId();
  const reasonId = useId();
  const disabled = reason !== null;

  const press = (p: PadPoint) => {
    setPoint(p);
    if (!disabled) onPress(p);
  };
  const onPointerDown = (e: PointerEvent<HTMLButtonElement>) => {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    // a tap has no hover: a preview left from before would keep the inset on another pose
    if (e.pointerType === 'touch') onPreview(null);
    press(pointOnPad(e.clientX, e.clientY, e.currentTarget.getBoundingClientRect(), PAD_INSET_PX));
  };
  const onPointerMove = (e: PointerEvent<HTMLButtonElement>) => {
    if (e.pointerType === 'touch') return;
    const p = pointOnPad(e.clientX, e.clientY, e.currentTarget.getBoundingClientRect(), PAD_INSET_PX);
    setHover(p);
    onPreview(p);
  };
  const onKeyDown = (e: KeyboardEvent<HTMLButtonElement>) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      if (!e.repeat) press(point);
      return;
    }
    const next = pointAfterKey(point, e.key, e.shiftKey);
    if (!next) return;
    e.preventDefault();
    setPoint(next);
    onPreview(next);
  };

  return (
    <button
      type="button"
      className={`pad pad-${action.stage}${guide ? ' pad-guided' : ''}${gamepadFocus ? ' pad-gamepad-focus' : ''}`}
      title={disabled ? undefined : `press: ${does}`}
      aria-label={action.label}
      aria-disabled={disabled}
      aria-describedby={disabled ? `${reasonId} ${descriptionId}` : descriptionId}
      data-action={action.id}
      onPointerDown={onPointerDown}
      onPointerMove={onPointerMove}
      onPointerLeave={() => {
        setHover(null);
        onPreview(null);
      }}
      // the keyboard's focus previews the pad's point; a tap's or click's focus does not (it would
      // preview the point before the press, and keep the inset on it)
      onFocus={(e) => {
        if (e.currentTarget.matches(':focus-visible')) onPreview(point);
      }}
      onBlur={() => onPreview(null)}
      onKeyDown={onKeyDown}
      onContextMenu={(e) => e.preventDefault()}
    >
      <span className="pad-label" aria-hidden="true">
        {action.label}
      </span>
      <span className="pad-axes" aria-hidden="true">
        <span>{axisText('x', action.x)}</span>
        <span>{axisText('y', action.y)}</span>
      </span>
      {lastPressed && (
        <span className="pad-crosshair" style={at(lastPressed)} aria-hidden="true" data-testid="crosshair" />
      )}
      <span className="pad-cursor" style={at(point)} aria-hidden="true" />
      {marks?.map((m) => (
        <span
          key={m.n}
          // the label on the side of the point with room, so it is not cut by the pad's edge
          className={`pad-mark${m.point.x > 0.5 ? ' pad-mark-left' : ''}${m.point.y > 0.75 ? ' pad-mark-below' : ''}`}
          style={at(m.point)}
          aria-hidden="true"
          data-mark={m.n}
        >
          <span className="pad-mark-label">{m.label}</span>
        </span>
      ))}
      {guide && (
        <span className="pad-guide-mark" style={at(guide)} aria-hidden="true" data-testid="guide-mark" />
      )}
      {glyph && (
        <span className="pad-glyph" aria-hidden="true" data-testid="pad-glyph">
          {glyph}
        </span>
      )}
      {hover && !disabled && <span className="pad-hover" style={at(hover)} aria-hidden="true" />}
      <span id={descriptionId} className="visually-hidden">
        {`${action.note}. ${axisText('x', action.x)}; ${axisText('y', action.y)}. Point: ${pointText(point, action.x, action.y)}. A press ${does}.${glyph ? ` Gamepad button ${glyph}.` : ''}`}
        {guide ? ` The guide waits for this pad, at ${pointText(guide, action.x, action.y)}.` : ''}
      </span>
      {disabled && (
        <span id={reasonId} role="tooltip" className="pad-reason">
          {reason}
        </span>
      )}
    </button>
  );
}
