/**
 * The app in a browser page, for the browser tests: open it at a window size, wait for the diver
 * standing ready, press a pad at a point of its [0,1]^2 with the mouse (y up), read the session's
 * state through the test hook (window.__ap, src/ui/testHook.ts), wait for the offline recording,
 * and check a screenshot is a drawn scene rather than a blank canvas. Each new tab starts with
 * an empty localStorage.
 */
import { expect } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import type { SessionState, SessionStatus } from '../../src/state/sessionStore';
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import { collectProblems } from './browser';
import { PAD_INSET_PX } from '../../src/ui/padMath';
import { GUIDE_SEEN_KEY } from '../../src/ui/help/guide';
import { MOTION_STORAGE_KEYS } from '../../src/motion/library';

export interface AppPage {
  readonly page: Page;
  /** console errors and warnings, page errors and failed requests so far */
  readonly problems: string[];
}

/**
 * `firstVisit`: the browser has never seen the app, so the guided first dive is offered; otherwise
 * (as for a returning user) it was seen before and is not.
 */
export async function openApp(
  context: BrowserContext,
  url: string,
  width: number,
  height: number,
  {
    firstVisit = false,
    init,
  }: {
    firstVisit?: boolean;
    /** runs before the page loads (e.g. an init script standing in for a device) */
    init?: (page: Page) => Promise<void>;
  } = {},
): Promise<AppPage> {
  const page = await context.newPage();
  const problems = collectProblems(page);
  await init?.(page);
  // each new tab starts without a saved motion (a reload of the same tab keeps it)
  await page.addInitScript(
    ({ firstVisit, key }) => {
      if (sessionStorage.getItem('ap-test-tab')) return;
      localStorage.clear();
      if (!firstVisit) localStorage.setItem(key, 'skipped');
      sessionStorage.setItem('ap-test-tab', '1');
    },
    { firstVisit, key: GUIDE_SEEN_KEY },
  );
  await page.setViewportSize({ width, height });
  await page.goto(url);
  await waitForStatus(page, 'ready');
  return { page, problems };
}

/**
 * Waits for the 3D view's first frame on screen: the view is built after the palette is ready, and
 * its canvas is shown once the GPU has finished that frame (src/ui/firstFrameGate.ts).
 */
export async function waitForView(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    () =>
      Number.isFinite(window.__ap?.driver.view?.time) &&
      document.querySelector<HTMLCanvasElement>('canvas.scene-canvas')?.style.visibility === '',
    null,
    { timeout, polling: 50 },
  );
}

/** Waits until the motion on the timeline is resimulated (nothing with the worker, nothing stale). */
export async function waitForRecording(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    () => {
      const o = window.__ap?.offline();
      return !!o && o.active && !o.resimulating && o.simulated === o.history.present;
    },
    null,
    { timeout, polling: 20 },
  );
}

/**
 * Waits until the motion on the timeline is the one saved in this browser's storage (the autosave),
 * with its trajectory hash once its recording is on screen: the save the recording brings is done
 * too, so none is still pending.
 */
export async function waitForAutosave(page: Page, timeout = 30_000): Promise<void> {
  await page.waitForFunction(
    (key) => {
      const text = localStorage.getItem(key);
      if (!text) return false;
      const doc = JSON.parse(text) as {
        events?: Record<string, unknown>[];
        meta?: { trajectoryHash?: string };
      };
      const saved = doc.events ?? [];
      const o = window.__ap!.offline();
      const open = o.history.present as unknown as Record<string, unknown>[];
      const hash =
        o.simulated === o.history.present ? window.__ap!.state().report?.trajectoryHash : undefined;
      return (
        saved.length === open.length &&
        saved.every((e, i) => ['t', 'action', 'x', 'y'].every((k) => e[k] === open[i][k])) &&
        (!hash || doc.meta?.trajectoryHash === hash)
      );
    },
    MOTION_STORAGE_KEYS.current,
    { timeout, polling: 50 },
  );
}

export const sessionState = (page: Page): Promise<SessionState> => page.evaluate(() => window.__ap!.state());

/** A session's state read as a dive's (the tests of diving read its report's own fields). */
export const divingState = (s: SessionState) => ({ ...s, report: s.report as MotionReport | null });

export async function waitForStatus(page: Page, status: SessionStatus, timeout = 30_000): Promise<void> {
  await page.waitForFunction((s) => window.__ap?.state().status === s, status, { timeout, polling: 20 });
}

/** The pad of an action, by its accessible name. */
export const pad = (page: Page, label: string) => page.getByRole('button', { name: label, exact: true });

/**
 * Presses the pad of `label` at (x, y) in its [0,1]^2, y up, with the mouse (the points fill the
 * box PAD_INSET_PX inside the pad's edges).
 */
export async function pressPad(page: Page, label: string, x: number, y: number): Promise<void> {
  const box = await pad(page, label).boundingBox();
  if (!box) throw new Error(`no pad "${label}" on the page`);
  const m = PAD_INSET_PX;
  await page.mouse.move(box.x + m + x * (box.width - 2 * m), box.y + m + (1 - y) * (box.height - 2 * m));
  await page.mouse.down();
  await page.mouse.up();
}

/** Statistics of a PNG's pixels, decoded in the page: distinct colours and the spread of brightness. */
export async function imageStats(
  page: Page,
  png: Buffer,
): Promise<{ colours: number; brightnessSpread: number }> {
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const g = canvas.getContext('2d')!;
    g.drawImage(image, 0, 0);
    const data = g.getImageData(0, 0, canvas.width, canvas.height).data;
    const colours = new Set<number>();
    let sum = 0;
    let sum2 = 0;
    const n = data.length / 4;
    for (let i = 0; i < data.length; i += 4) {
      colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      const b = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
      sum += b;
      sum2 += b * b;
    }
    return { colours: colours.size, brightnessSpread: Math.sqrt(Math.max(0, sum2 / n - (sum / n) ** 2)) };
  }, png.toString('base64'));
}

/** The canvas shows a scene: many colours and real contrast (a blank or cleared canvas has neither). */
export async function expectSceneDrawn(page: Page, screenshotPath: string): Promise<void> {
  const png = await page.locator('canvas.scene-canvas').screenshot({ path: screenshotPath });
  const stats = await imageStats(page, png);
  expect(stats.colours).toBeGreaterThan(200);
  expect(stats.brightnessSpread).toBeGreaterThan(15);
}
