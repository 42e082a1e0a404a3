/**
 * Issue 12's defects found on the way, each checked in headless Chromium, and the coaching button:
 * the slow-machine notice (its words, its close, clear of the HUD); after a live dive the recording
 * stays at its end under the splash; scrubbing back before the entry calms the water; the inset
 * follows the recording; the orbit camera keeps the diver in view; crosshairs at a pad's edges are
 * whole; close events' timeline labels do not overlap; the result card's fold does not carry over;
 * the coach's change, applied, is the edit it names and gives the outcome it said.
 */
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, pressPad, waitForRecording, waitForStatus, waitForView } from './appPage';
import { recordMeasurement } from './measurements';
import { DIVE_101B } from './dives';

const url = inject('appUrl');
const browser = browserForFile();

const overlap = (a: DOMRect, b: DOMRect) =>
  Math.min(a.right, b.right) > Math.max(a.left, b.left) &&
  Math.min(a.bottom, b.bottom) > Math.max(a.top, b.top);

async function boxOf(page: Page, selector: string) {
  return page
    .locator(selector)
    .first()
    .evaluate((el) => el.getBoundingClientRect().toJSON() as DOMRect);
}

describe('the defects found on the way', () => {
  it('the slow-machine notice says its speeds alike, closes, and leaves the HUD free', async () => {
    const { page, problems } = await openApp(browser.context, url, 1024, 768);
    await waitForView(page);
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitForStatus(page, 'running');
    // as the worker says when it fell behind for a moment, and (after each of its clock reports)
    // as if every report said so: on a loaded machine seconds pass between the checks below, and
    // the notice would go 3 s after the last report of being behind
    await page.evaluate(() => {
      const behind = () =>
        window.__ap!.store.setState({ behind: true, behindAt: performance.now(), achievedSpeed: 0.998 });
      window.__ap!.client.on('clock', (m) => {
        if (m.running) behind();
      });
      behind();
    });
    const notice = page.getByTestId('behind-notice');
    await notice.waitFor();
    // (on a loaded machine the worker may really be behind, and its reports say by how much)
    expect(await notice.textContent()).toMatch(
      /^This machine (fell behind for a moment at 1x|cannot keep up: the simulation runs at 0\.\d{1,2}x instead of 1x)\. /,
    );
    expect(await notice.textContent()).not.toContain('1.00x');
    expect(overlap(await boxOf(page, '[data-testid="behind-notice"]'), await boxOf(page, '.hud'))).toBe(
      false,
    );
    expect(
      overlap(await boxOf(page, '[data-testid="behind-notice"]'), await boxOf(page, '.camera-presets')),
    ).toBe(false);
    await notice.getByRole('button', { name: 'Dismiss the slow-down notice' }).click();
    expect(await notice.count()).toBe(0);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('after a live dive the recording stays at its end, the splash on; scrubbing back calms the water', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    await page.getByRole('button', { name: '0.25x' }).click();
    // paused in the page as soon as the stand starts the clock, so a loaded machine's round trips
    // cannot let it run past the first press's time; then stepped to each press's time
    await page.evaluate(() => {
      (window as unknown as { started: Promise<boolean> }).started = new Promise<boolean>((resolve) => {
        const off = window.__ap!.store.subscribe((s) => {
          if (s.status !== 'running') return;
          off();
          window.__ap!.driver.pause();
          resolve(true);
        });
      });
    });
    await pressPad(page, 'stand forward', 0.9, 0.05);
    expect(await page.evaluate(() => (window as unknown as { started: Promise<boolean> }).started)).toBe(
      true,
    );
    for (const p of [
      { t: 0.4, label: 'crouch arms-up', x: 1, y: 0.2 },
      { t: 0.9, label: 'takeoff forward', x: 0.4, y: 1 },
      { t: 1.3, label: 'straight extend', x: 0.2, y: 0.3 },
    ]) {
      await page.evaluate((t) => window.__ap!.stepTo(t), p.t);
      await pressPad(page, p.label, p.x, p.y);
    }
    // from the entry on, every frame the view shows, until the recording is on the timeline and a second more
    await page.getByRole('button', { name: '1x', exact: true }).click();
    await page.keyboard.press('Alt+KeyK');
    const seen = await page.evaluate(
      () =>
        new Promise<{ t: number; entry: number | null; splashing: boolean }[]>((resolve) => {
          const out: { t: number; entry: number | null; splashing: boolean }[] = [];
          let doneAt: number | null = null;
          const tick = (now: number) => {
            const ap = window.__ap!;
            const entry = ap.driver.impactWatch?.impact?.time ?? null;
            const o = ap.offline();
            if (entry !== null && ap.driver.view!.time >= entry)
              out.push({ t: ap.driver.view!.time, entry, splashing: ap.splashing() });
            if (doneAt === null && o.active && !o.resimulating && o.simulated === o.history.present)
              doneAt = now;
            if (doneAt !== null && now - doneAt > 1000) resolve(out);
            else requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        }),
    );
    expect(seen.length).toBeGreaterThan(0);
    // the view never went back before the entry (it went back to 0 once, under the splash)
    for (const s of seen) expect(s.t).toBeGreaterThanOrEqual(s.entry! - 1e-6);
    const o = await page.evaluate(() => window.__ap!.offline());
    expect(o.cursor).toBe(o.duration);
    expect(seen.some((s) => s.splashing)).toBe(true);
    // scrubbed back before the entry: no splash left on the water
    await page.evaluate(() => window.__ap!.refiner.seek(0.5));
    await page.waitForFunction(() => Math.abs(window.__ap!.driver.view!.time - 0.5) < 1e-9);
    expect(await page.evaluate(() => window.__ap!.splashing())).toBe(false);
    recordMeasurement('liveDiveToRecording', { framesAfterEntry: seen.length });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('the inset follows the recording; the orbit camera keeps the diver; crosshairs whole at the edges', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    // crosshairs: a press at a pad's corner draws the crosshair's arms inside the pad (the dive
    // paused as soon as the stand starts it: leaning back off the edge it is soon in the water,
    // and then the pads show the recording's points, not the live press)
    await page.evaluate(() => {
      const off = window.__ap!.store.subscribe((s) => {
        if (s.status !== 'running') return;
        off();
        window.__ap!.driver.pause();
      });
    });
    await pressPad(page, 'stand backward', 0, 1);
    await waitForStatus(page, 'paused', 120_000);
    await page
      .locator('.pad[data-action="stand-backward"] [data-testid="crosshair"]')
      .waitFor({ state: 'attached' });
    const corner = await page.locator('.pad[data-action="stand-backward"]').evaluate((pad) => {
      const p = pad.getBoundingClientRect();
      const c = pad.querySelector('[data-testid="crosshair"]')!.getBoundingClientRect();
      return { pad: p.toJSON() as DOMRect, x: c.x, y: c.y };
    });
    expect(corner.x - 11).toBeGreaterThanOrEqual(corner.pad.left);
    expect(corner.y - 11).toBeGreaterThanOrEqual(corner.pad.top);
    expect(corner.x + 11).toBeLessThanOrEqual(corner.pad.right);

    // the inset after a load: the recording's event at the cursor, not the live dive's stand (the
    // mouse off the pads first: a pad under the pointer previews its own pose, as it should)
    await page.mouse.move(1, 1);
    await page.evaluate(
      (events) => window.__ap!.refiner.open({ sport: 'diving', environment: { platform: 5 } }, events),
      DIVE_101B,
    );
    await waitForRecording(page);
    const inset = page.getByRole('complementary', { name: 'target pose' });
    await page.evaluate(() => window.__ap!.refiner.seek(0.8));
    await expect.poll(() => inset.locator('.inset-title strong').textContent()).toBe('crouch arms-up');
    await page.evaluate(() => window.__ap!.refiner.seek(1.8));
    await expect.poll(() => inset.locator('.inset-title strong').textContent()).toBe('pike');

    // the timeline's labels of close events (takeoff, then the pike 0.15 s later) do not overlap
    const labels = await page
      .locator('.marker-label')
      .evaluateAll((els) => els.map((e) => e.getBoundingClientRect().toJSON() as DOMRect));
    expect(labels).toHaveLength(DIVE_101B.length);
    for (let i = 0; i < labels.length; i++)
      for (let j = i + 1; j < labels.length; j++)
        expect(overlap(labels[i], labels[j]), `${i} ${j}`).toBe(false);

    // the orbit camera turns round the diver: in view all through the dive
    await page.getByRole('button', { name: 'orbit' }).click();
    const duration = await page.evaluate(() => window.__ap!.offline().duration);
    for (const t of [0.2, 1.0, 1.8, 2.4, duration]) {
      await page.evaluate((t) => window.__ap!.refiner.seek(t), t);
      await page.waitForFunction((t) => Math.abs(window.__ap!.driver.view!.time - t) < 1e-9, t);
      const box = (await page.evaluate(() => window.__ap!.athleteOnScreen()))!;
      expect(box.left, `at ${t} s`).toBeGreaterThan(-1);
      expect(box.right, `at ${t} s`).toBeLessThan(1);
      expect(box.bottom, `at ${t} s`).toBeGreaterThan(-1);
      expect(box.top, `at ${t} s`).toBeLessThan(1);
    }
    expect(problems).toEqual([]);
    await page.close();
  });

  it('the result card opens unfolded for each new result; the coach’s change is the edit it names', async () => {
    const { page, problems } = await openApp(
      browser.context,
      `${url}?demo=403b-bad-entry&autoplay=0`,
      1280,
      800,
    );
    await waitForRecording(page);
    const card = page.getByRole('region', { name: 'result' });
    await card.waitFor();
    const fold = card.getByRole('button', { name: 'Fold' });
    await fold.click();
    expect(await card.getAttribute('data-folded')).toBe('true');
    await card.getByRole('button', { name: 'Show' }).click();

    // the coach: a hint for the failure, then the change the simulation found (in its worker)
    const hint = card.getByTestId('coach-hint');
    expect((await hint.textContent())!.length).toBeGreaterThan(20);
    await page.waitForFunction(
      () => !!document.querySelector('[data-testid="coach-advice"], [data-testid="coach-none"]'),
      null,
      { timeout: 120_000 },
    );
    const before = await page.evaluate(() => ({
      events: window.__ap!.offline().history.present,
      past: window.__ap!.offline().history.past.length,
    }));
    if ((await card.getByTestId('coach-none').count()) === 1) {
      // (possible with other physics: then no button is offered)
      expect(await card.locator('button.coach-apply').count()).toBe(0);
    } else {
      const button = card.locator('button.coach-apply');
      const words = (await button.textContent())!;
      const said = (await card.getByTestId('coach-advice').textContent())!;
      await card.getByRole('button', { name: 'Fold' }).click();
      await button.evaluate((b) => (b as HTMLButtonElement).click());
      await waitForRecording(page);
      const after = await page.evaluate(() => ({
        events: window.__ap!.offline().history.present,
        past: window.__ap!.offline().history.past.length,
        report: window.__ap!.state().report as MotionReport,
      }));
      // one undoable edit, of the event and by the amount the words name
      expect(after.past).toBe(before.past + 1);
      const changed = after.events
        .map((_, i) => i)
        .filter((i) => JSON.stringify(after.events[i]) !== JSON.stringify(before.events[i]));
      expect(changed).toHaveLength(1);
      const timed = /^(Extend|Take off|Press .+) ([\d.]+) s (earlier|later)$/.exec(words);
      if (timed) {
        const dt = Number(timed[2]) * (timed[3] === 'earlier' ? -1 : 1);
        expect(after.events[changed[0]].t - before.events[changed[0]].t).toBeCloseTo(dt, 9);
      }
      // the outcome is the one the coach said
      if (after.report.entrySummary) expect(said).toContain(after.report.entrySummary);
      // and the new result's card comes unfolded (the fold was for the dive before)
      await page.waitForFunction(() => !window.__ap!.offline().playing, null, { timeout: 60_000 });
      await card.waitFor();
      expect(await card.getAttribute('data-folded')).toBe('false');
      recordMeasurement('coaching403B', { advice: words, entry: after.report.entrySummary });
      console.log(`coaching on 403B (bad entry): "${words}" gives ${after.report.entrySummary}`);
    }
    expect(problems).toEqual([]);
    await page.close();
  });
});
