/**
 * The timeline's track: the cursor, an ARIA slider over the recording (press or drag on the track,
 * arrows, PageUp/PageDown, Home/End) that shows the recorded frame at its time at once, and every
 * event as a marker at its time labelled with its action. Select a marker to edit its point on its
 * pad; drag it (or use the arrows: 10 ms, Shift 100 ms, Alt 1 ms) to retime it, Delete removes it.
 * Read-only (the minimal interface for classes and slides): the markers show the events, the
 * cursor scrubs, nothing edits the motion.
 */
import { useEffect, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { actionOf } from '../sports';
import { useOffline, useRefiner, useSession } from './driverContext';
import { cursorAfterKey, labelPlaces, retimeStep, secondsText, timeAtX, trackPercent } from './timelineMath';

/** px: a marker's height, and each lane of labels over the markers */
const MARKER_PX = 26;
const LANE_PX = 15;

export function TimelineTrack({ readOnly = false }: { readOnly?: boolean }) {
  const refiner = useRefiner();
  const { events, selected, cursor, duration } = useOffline((s) => ({
    events: s.history.present,
    selected: s.selected,
    cursor: s.cursor,
    duration: s.duration,
  }));
  const sport = useSession((s) => s.setting.sport);
  const trackRef = useRef<HTMLDivElement>(null);
  /** the marker being dragged and where it is now (committed on release) */
  const [drag, setDrag] = useState<{ index: number; t: number } | null>(null);
  /** px: the track's width, for laying out the labels */
  const [width, setWidth] = useState(0);
  useEffect(() => {
    const track = trackRef.current;
    if (!track) return;
    const observer = new ResizeObserver(([entry]) => setWidth(entry.contentRect.width));
    observer.observe(track);
    return () => observer.disconnect();
  }, []);
  const labels = events.map((e, i) => ({
    t: drag?.index === i ? drag.t : e.t,
    text: actionOf(sport, e.action)?.label ?? e.action,
  }));
  const places = labelPlaces(labels, duration, width);
  const lanes = places.reduce((n, p) => Math.max(n, p.lane + 1), 1);

  const timeAt = (clientX: number) => {
    const box = trackRef.current?.getBoundingClientRect();
    return box ? timeAtX(clientX, box.left, box.width, duration) : 0;
  };

  const onTrackPointer = (e: PointerEvent<HTMLDivElement>) => {
    if (e.type === 'pointerdown') e.currentTarget.setPointerCapture(e.pointerId);
    else if (!e.currentTarget.hasPointerCapture(e.pointerId)) return;
    refiner.seek(timeAt(e.clientX));
  };
  const onCursorKey = (e: KeyboardEvent<HTMLDivElement>) => {
    const next = cursorAfterKey(e.key, cursor, duration);
    if (next === null) return;
    e.preventDefault();
    refiner.seek(next);
  };

  const onMarkerDown = (e: PointerEvent<HTMLButtonElement>, index: number) => {
    e.stopPropagation();
    refiner.select(index);
    if (index === 0) return; // the first stand stays at t = 0
    e.currentTarget.setPointerCapture(e.pointerId);
    setDrag({ index, t: events[index].t });
  };
  const onMarkerMove = (e: PointerEvent<HTMLButtonElement>) => {
    if (drag && e.currentTarget.hasPointerCapture(e.pointerId)) setDrag({ ...drag, t: timeAt(e.clientX) });
  };
  const onMarkerUp = () => {
    if (!drag) return;
    setDrag(null);
    if (drag.t !== events[drag.index].t) void refiner.retime(drag.index, drag.t);
  };
  const onMarkerKey = (e: KeyboardEvent<HTMLButtonElement>, index: number) => {
    if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      void refiner.remove(index);
      return;
    }
    const step = retimeStep(e.key, e.shiftKey, e.altKey);
    if (step === null || e.ctrlKey || e.metaKey) return;
    e.preventDefault();
    refiner.select(index);
    void refiner.retime(index, events[index].t + step);
  };

  return (
    <div
      className="timeline-track"
      ref={trackRef}
      style={{ height: MARKER_PX + 4 + lanes * LANE_PX }}
      onPointerDown={onTrackPointer}
      onPointerMove={onTrackPointer}
    >
      <div
        className="timeline-cursor"
        role="slider"
        tabIndex={0}
        aria-label="time in the recording"
        aria-valuemin={0}
        aria-valuemax={Number(duration.toFixed(3))}
        aria-valuenow={Number(cursor.toFixed(3))}
        aria-valuetext={secondsText(cursor)}
        style={{ left: trackPercent(cursor, duration) }}
        onKeyDown={onCursorKey}
      />
      {labels.map((l, i) => (
        <span
          key={`label-${i}-${l.text}`}
          className="marker-label"
          aria-hidden="true"
          data-event={i}
          style={{ left: places[i].left, bottom: MARKER_PX + 2 + places[i].lane * LANE_PX }}
        >
          {l.text}
        </span>
      ))}
      {events.map((e, i) => {
        const t = drag?.index === i ? drag.t : e.t;
        const label = actionOf(sport, e.action)?.label ?? e.action;
        const stage = actionOf(sport, e.action)?.stage ?? 'unknown';
        if (readOnly)
          return (
            <span
              key={`${i}-${e.action}`}
              className={`timeline-marker marker-${stage}`}
              style={{ left: trackPercent(t, duration) }}
              title={`${label} at ${secondsText(t)}`}
              data-event={i}
            />
          );
        return (
          <button
            key={`${i}-${e.action}`}
            type="button"
            className={`timeline-marker marker-${stage}`}
            style={{ left: trackPercent(t, duration) }}
            aria-pressed={selected === i}
            aria-label={`${label} at ${secondsText(e.t)}`}
            title={`${label} at ${secondsText(t)} (arrows 10 ms, Shift 100 ms, Alt 1 ms; Delete removes)`}
            data-event={i}
            onPointerDown={(ev) => onMarkerDown(ev, i)}
            onPointerMove={onMarkerMove}
            onPointerUp={onMarkerUp}
            onPointerCancel={() => setDrag(null)}
            onKeyDown={(ev) => onMarkerKey(ev, i)}
          />
        );
      })}
    </div>
  );
}
