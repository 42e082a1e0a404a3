/**
 * Two tabs on the same motion storage (issue 16): when the second tab saves another motion over
 * the first tab's, the first is told and chooses; neither motion is lost (the other goes to Recent).
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, waitForAutosave, waitForRecording, waitForStatus } from './appPage';
import { MOTION_STORAGE_KEYS } from '../../src/motion/library';

const url = inject('appUrl');
const browser = browserForFile();

/** the stored current motion's event count and the recent list's, in the page's storage */
const stored = (page: Page) =>
  page.evaluate((keys) => {
    const current = JSON.parse(localStorage.getItem(keys.current) ?? 'null') as { events: unknown[] } | null;
    const recent = JSON.parse(localStorage.getItem(keys.recent) ?? '[]') as {
      motion: { events: unknown[] };
    }[];
    return { current: current?.events.length ?? 0, recent: recent.map((r) => r.motion.events.length) };
  }, MOTION_STORAGE_KEYS);

describe('two tabs', () => {
  it('the second save tells the first, which chooses; nothing is lost', async () => {
    const a = await openApp(browser.context, `${url}?demo=105b`, 1280, 800);
    await waitForRecording(a.page);
    await waitForAutosave(a.page);
    expect((await stored(a.page)).current).toBe(5);

    // a second tab of the same browser (not cleared as openApp clears a new tab) opens another dive
    const b = await browser.context.newPage();
    await b.setViewportSize({ width: 1280, height: 800 });
    await b.goto(`${url}?demo=101a`);
    await waitForStatus(b, 'ready');
    await waitForRecording(b);
    const other = await b.evaluate(() => window.__ap!.offline().history.present.length);
    expect(other).not.toBe(5);
    // the save is debounced after the recording: wait for it rather than for a time
    await waitForAutosave(b);
    expect(await stored(b)).toEqual({ current: other, recent: [5] });

    // the first tab is told, and saves nothing over the other meanwhile
    const notice = a.page.getByTestId('other-tab-notice');
    await expect.poll(() => notice.count()).toBe(1);
    await a.page.evaluate(() => window.__ap!.refiner.seek(0.5));
    await a.page.waitForTimeout(600);
    expect((await stored(a.page)).current).toBe(other);

    // it keeps its own: the other tab's goes to Recent, and now the second tab is told
    await notice.getByRole('button', { name: "Keep this tab's" }).click();
    expect(await notice.count()).toBe(0);
    const after = await stored(a.page);
    expect(after.current).toBe(5);
    expect(after.recent).toContain(other);
    await expect.poll(() => b.getByTestId('other-tab-notice').count()).toBe(1);

    // the second tab takes the first tab's: its own goes to Recent, the first tab's opens
    await b.getByTestId('other-tab-notice').getByRole('button', { name: "Open the other tab's" }).click();
    await waitForRecording(b);
    expect(await b.evaluate(() => window.__ap!.offline().history.present.length)).toBe(5);
    expect((await stored(b)).recent).toContain(other);
    expect(a.problems).toEqual([]);
    await a.page.close();
    await b.close();
  });
});
