/**
 * The offline refinement in headless Chromium: a shipped dive opened on the timeline, an event
 * moved by keyboard changes the outcome (resimulated in the worker), undo and redo bring each
 * outcome back exactly, a refused deletion changes nothing, a pad press moves the selected event's
 * point, the cursor slider scrubs the recording (the view shows the frame at the cursor), a
 * marker dragged with the mouse retimes its event, the motion downloads as a .json file, and a
 * pad press inserts its action at the cursor.
 */
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import { readFileSync } from 'node:fs';
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, pressPad, sessionState, waitForRecording, waitForView } from './appPage';
import { recordMeasurement, RESULTS_DIR } from './measurements';
import type { MotionEventData } from '../../src/worker/protocol';
import { DIVE_101B } from './dives';

/** s: the 101B's pike and extension, as its file has them */
const PIKE = DIVE_101B[3].t;
const EXTEND = DIVE_101B[4].t;
const at = (t: number) => `${t.toFixed(3)} s`;
/** the pike 100 ms later, then 1 ms back */
const PIKE_MOVED = Math.round((PIKE + 0.099) * 1000) / 1000;

const url = inject('appUrl');
const browser = browserForFile();

const outcome = (page: Page) =>
  page.evaluate(() => {
    const r = window.__ap!.state().report as MotionReport;
    return { entryAngle: r.entryAngle, code: r.code, duration: window.__ap!.offline().duration };
  });

const settled = waitForRecording;

describe('the offline refinement in a browser', () => {
  it('retime by keyboard, undo, redo, refusals, a pad edit, and scrubbing', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    await page.evaluate(
      (events) => window.__ap!.refiner.open({ sport: 'diving', environment: { platform: 5 } }, events),
      DIVE_101B,
    );
    await settled(page);
    const timeline = page.getByRole('region', { name: 'timeline' });
    await expect.poll(() => timeline.locator('.timeline-marker').count()).toBe(5);
    const original = await outcome(page);
    expect(original.code).toBe('101B');

    // the pike 100 ms later, by keyboard: the worker resimulates from the snapshot before it
    const pike = timeline.getByRole('button', { name: `pike at ${at(PIKE)}` });
    await pike.focus();
    await page.keyboard.press('Shift+ArrowRight');
    await settled(page);
    await expect
      .poll(() => timeline.getByRole('button', { name: `pike at ${at(PIKE + 0.1)}` }).count())
      .toBe(1);
    const later = await outcome(page);
    expect(later.entryAngle).not.toBe(original.entryAngle);
    const o = await page.evaluate(() => window.__ap!.offline());
    // resimulated from the saved state before the pike, not from zero
    expect(o.lastSteps).toBeLessThan(o.duration * 1000);
    recordMeasurement('offlineEdit', {
      stepsResimulated: o.lastSteps,
      recordingMs: Math.round(o.duration * 1000),
    });

    // Alt: 1 ms; then undo both and redo both, each outcome exactly as before
    await page.keyboard.press('Alt+ArrowLeft');
    await settled(page);
    expect(await page.evaluate(() => window.__ap!.offline().history.present[3].t)).toBe(PIKE_MOVED);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await settled(page);
    expect(await outcome(page)).toEqual(original);
    await page.keyboard.press('Shift+Control+z');
    await settled(page);
    expect(await outcome(page)).toEqual(later);
    await page.getByRole('button', { name: 'Redo' }).click();
    await settled(page);
    expect(await page.evaluate(() => window.__ap!.offline().history.present[3].t)).toBe(PIKE_MOVED);

    // deleting the takeoff is refused with the reason, and nothing changes
    const before = await page.evaluate(() => window.__ap!.offline().history.present);
    await timeline.getByRole('button', { name: /^takeoff forward at/ }).click();
    await page.getByRole('button', { name: 'Delete event' }).click();
    await expect.poll(() => timeline.getByRole('alert').textContent()).toMatch(/Edit refused: event \d/);
    expect(await page.evaluate(() => window.__ap!.offline().history.present)).toEqual(before);

    // the selected takeoff's point on its pad, and a press elsewhere there moves it
    await expect
      .poll(() =>
        page.getByRole('button', { name: 'takeoff forward', exact: true }).getByTestId('crosshair').count(),
      )
      .toBe(1);
    await pressPad(page, 'takeoff forward', 0.3, 0.5);
    await settled(page);
    const takeoff = await page.evaluate(() => window.__ap!.offline().history.present[2]);
    expect(takeoff.x).toBeCloseTo(0.3, 1);
    expect(takeoff.y).toBeCloseTo(0.5, 1);

    // scrubbing: the slider's keys, and the view shows the frame at the cursor at once
    const slider = timeline.getByRole('slider', { name: 'time in the recording' });
    await slider.focus();
    await page.keyboard.press('End');
    const duration = await page.evaluate(() => window.__ap!.offline().duration);
    expect(await slider.getAttribute('aria-valuetext')).toBe(`${duration.toFixed(3)} s`);
    await page.keyboard.press('Home');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('ArrowRight');
    expect(await slider.getAttribute('aria-valuetext')).toBe('0.510 s');
    await page.waitForFunction(() => Math.abs(window.__ap!.driver.view!.time - 0.51) < 1e-9);
    // dragging on the track
    const box = (await timeline.locator('.timeline-track').boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.5, box.y + 5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.75, box.y + 5, { steps: 4 });
    await page.mouse.up();
    const cursor = await page.evaluate(() => window.__ap!.offline().cursor);
    expect(cursor).toBeCloseTo(duration * 0.75, 1);
    await page.waitForFunction((c) => Math.abs(window.__ap!.driver.view!.time - c) < 1e-9, cursor);

    // playing the recording at 0.25x moves the cursor and stops at the end
    await page.getByRole('button', { name: '0.25x' }).click();
    await page.getByRole('button', { name: 'Play recording' }).click();
    // the rate is measured inside the page (recording seconds per wall second), so a slow test
    // machine's round trips do not count as playback, and between drawn frames (a software renderer
    // draws a few a second: a fixed window's ends fall between them and can miss most of one)
    const rate = await page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const view = window.__ap!.driver.view!;
          const drawn: { t: number; wall: number }[] = [{ t: view.time, wall: performance.now() }];
          const watch = () => {
            const now = performance.now();
            if (view.time !== drawn[drawn.length - 1].t) drawn.push({ t: view.time, wall: now });
            // from the first frame drawn after the start to the latest, over a second at least (or
            // what was drawn in 5 s, if the recording ended first)
            const [first, last] = [drawn[1], drawn[drawn.length - 1]];
            if (drawn.length >= 4 && (last.wall - first.wall >= 1000 || now - drawn[0].wall > 5000))
              resolve((last.t - first.t) / ((last.wall - first.wall) / 1000));
            else requestAnimationFrame(watch);
          };
          requestAnimationFrame(watch);
        }),
    );
    const t = await page.evaluate(() => window.__ap!.driver.view!.time);
    expect(t).toBeGreaterThan(cursor);
    expect(rate).toBeGreaterThan(0.15);
    expect(rate).toBeLessThan(0.35);
    await page.screenshot({ path: `${RESULTS_DIR}/timeline.png` });
    expect((await sessionState(page)).report).not.toBeNull();
    expect(problems).toEqual([]);
    await page.close();
  });

  it('a marker dragged with the mouse retimes its event; the motion exported as a file; an insert', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await page.evaluate(
      (events) => window.__ap!.refiner.open({ sport: 'diving', environment: { platform: 5 } }, events),
      DIVE_101B,
    );
    await settled(page);
    const original = await outcome(page);
    const marker = page.getByRole('button', { name: `straight extend at ${at(EXTEND)}` });
    const box = (await marker.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 - 60, box.y + box.height / 2, { steps: 6 });
    await page.mouse.up();
    await settled(page);
    const t = await page.evaluate(() => window.__ap!.offline().history.present[4].t);
    expect(t).toBeLessThan(EXTEND - 0.005);
    expect(t).toBeGreaterThan(PIKE);
    expect((await outcome(page)).entryAngle).not.toBe(original.entryAngle);

    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export' }).click(),
    ]);
    const path = await download.path();
    const doc = JSON.parse(readFileSync(path, 'utf8')) as { version: number; events: MotionEventData[] };
    expect(doc.version).toBe(3);
    expect(doc.events[4].t).toBe(t);

    // a pad pressed with no event of its action selected inserts that action at the cursor
    await page.evaluate(() => window.__ap!.refiner.seek(1.5));
    await pressPad(page, 'tuck', 0.5, 0.3);
    await settled(page);
    const events = await page.evaluate(() => window.__ap!.offline().history.present);
    expect(events.map((e) => e.action)).toEqual([
      'stand-forward',
      DIVE_101B[1].action,
      'takeoff-forward',
      'pike',
      'tuck',
      'straight-extend',
    ]);
    expect(events[4].t).toBe(1.5);
    expect(await page.evaluate(() => window.__ap!.offline().selected)).toBe(4);
    expect(problems).toEqual([]);
    await page.close();
  });
});
