/**
 * The playground in headless Chromium (one page load): chosen in the top bar it brings its own six
 * pads; Walk pressed at the top of its pad, then Fall 1.4 s later, and the body falls against the
 * block (the result card says when it met it); the recording replays to the same trajectory hash
 * in Node; and a gallery motion imported as a file replays to its stored hash. On the same page the
 * half-pipe: chosen, its six pads; crouch left rides at the right wall, takeoff pressed near the
 * lip, and the result card names the trick, its spin, grab, amplitude and the landing's verdict;
 * Node replays it to the same hash, and its share link opened in a fresh page gives the same trick
 * and hash; there the gallery's back 360 with grab, imported as a file, keeps its stored hash and
 * its card names the spin, the grab and the landing.
 */
import { describe, expect, inject, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { browserForFile } from './browser';
import {
  openApp,
  pad,
  pressPad,
  sessionState,
  waitForRecording,
  waitForStatus,
  waitForView,
} from './appPage';
import { recordMeasurement } from './measurements';
import { OfflineMotion } from '../../src/worker/offline';
import { encodeMotionLink } from '../../src/motion/link';
import { parseMotion } from '../../src/motion/document';
import { PLAYGROUND } from '../../src/sports/playground';
import type { PlaygroundReport } from '../../src/sports/playground/engine';
import { HALFPIPE } from '../../src/sports/halfpipe';
import type { HalfpipeReport } from '../../src/sports/halfpipe/engine';

const url = inject('appUrl');
const browser = browserForFile();
const labelOf = (id: string) => PLAYGROUND.actions.find((a) => a.id === id)!.label;

describe('the playground in a browser', () => {
  it('Walk then Fall: the body collides with the block; Node replays it alike, and a gallery file keeps its hash', async () => {
    const t0 = Date.now();
    const lap = (what: string) =>
      console.log(`playground e2e: ${what} at ${((Date.now() - t0) / 1000).toFixed(1)} s`);
    const { page } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    await page.getByRole('group', { name: 'sport' }).getByRole('button', { name: 'playground' }).click();
    await waitForStatus(page, 'ready');
    lap('ready');
    expect((await sessionState(page)).setting).toEqual({
      sport: 'playground',
      environment: { obstacles: 'block-and-tree' },
    });
    expect(await page.locator('.pads .pad').count()).toBe(PLAYGROUND.actions.length);
    for (const a of PLAYGROUND.actions) expect(await pad(page, a.label).count(), a.label).toBe(1);

    // Walk starts the motion (paused as soon as it runs); the test hook steps to 1.4 s, where Fall applies
    await page.evaluate(() => {
      const w = window as unknown as { started?: Promise<void> };
      w.started = new Promise<void>((resolve) => {
        const off = window.__ap!.store.subscribe((s) => {
          if (s.status !== 'running') return;
          off();
          window.__ap!.driver.pause();
          resolve();
        });
      });
    });
    await pressPad(page, labelOf('walk'), 0.5, 1);
    await page.evaluate(() => (window as unknown as { started?: Promise<void> }).started);
    await page.evaluate((t) => window.__ap!.stepTo(t), 1.4);
    await pressPad(page, labelOf('fall'), 0.5, 0.5);
    await page.waitForFunction(() => window.__ap!.state().events.length === 2);
    // stepped on to the motion's end (5 s after the last press at the latest), not played in real time
    await page.evaluate((t) => window.__ap!.stepTo(t), 6.5);
    const card = page.getByRole('region', { name: 'result' });
    await card.waitFor({ timeout: 60_000 });
    lap('result card');
    const s = await sessionState(page);
    const report = s.report as PlaygroundReport;
    expect(s.events.map((e) => e.action)).toEqual(['walk', 'fall']);
    expect(report.sport).toBe('playground');
    // the simulated body met the block after the switch at 1.4 s
    expect(report.blockContact).not.toBeNull();
    expect(report.blockContact!).toBeGreaterThan(1.4);
    expect(report.code).toBe('fall-on-block');
    expect(await card.getByTestId('playground-block').textContent()).toMatch(/^\d\.\d\d s$/);
    recordMeasurement('playgroundWalkFall', { blockContact: report.blockContact, distance: report.distance });

    // the timeline's recording, resimulated offline, is the live one; Node gives the same hash
    await waitForRecording(page);
    const replayed = await page.evaluate(() => ({
      events: window.__ap!.offline().history.present,
      hash: window.__ap!.state().report?.trajectoryHash,
    }));
    expect(replayed.hash).toBe(report.trajectoryHash);
    expect(new OfflineMotion(s.setting, replayed.events).report().trajectoryHash).toBe(replayed.hash);

    lap('replayed');
    // a gallery motion imported as a file replays to the hash its manifest stores
    const manifest = JSON.parse(readFileSync('public/motions/playground/gallery.json', 'utf8')) as {
      motions: { file: string; trajectoryHash: string }[];
    };
    const turn = manifest.motions.find((m) => m.file === 'walk-turn.json')!;
    await page.getByLabel('motion file to import').setInputFiles('public/motions/playground/walk-turn.json');
    await expect
      .poll(() => page.evaluate(() => window.__ap!.offline().history.present.length), { timeout: 30_000 })
      .toBe(3);
    await waitForRecording(page);
    await expect
      .poll(() => page.evaluate(() => window.__ap!.state().report?.trajectoryHash), { timeout: 30_000 })
      .toBe(turn.trajectoryHash);
    lap('gallery file replayed');

    // the half-pipe: ride at the wall, take off near the lip (0.78 s, 2.5 m up), the card names the air
    await page.getByRole('group', { name: 'sport' }).getByRole('button', { name: 'halfpipe' }).click();
    await waitForStatus(page, 'ready');
    expect((await sessionState(page)).setting).toEqual({
      sport: 'halfpipe',
      environment: { pipe: 'thesis' },
    });
    expect(await page.locator('.pads .pad').count()).toBe(HALFPIPE.actions.length);
    // the cameras in the sport's words: the front one stands on the deck
    expect(await page.getByRole('group', { name: 'camera' }).getByRole('button').allTextContents()).toEqual([
      'side',
      'follow',
      'deck',
    ]);
    const halfpipeLabel = (id: string) => HALFPIPE.actions.find((a) => a.id === id)!.label;
    await page.evaluate(() => {
      const w = window as unknown as { started?: Promise<void> };
      w.started = new Promise<void>((resolve) => {
        const off = window.__ap!.store.subscribe((s) => {
          if (s.status !== 'running') return;
          off();
          window.__ap!.driver.pause();
          resolve();
        });
      });
    });
    await pressPad(page, halfpipeLabel('crouch-left'), 0, 0.5);
    await page.evaluate(() => (window as unknown as { started?: Promise<void> }).started);
    await page.evaluate((t) => window.__ap!.stepTo(t), 0.78);
    await pressPad(page, halfpipeLabel('takeoff'), 0.25, 0.2);
    await page.waitForFunction(() => window.__ap!.state().events.length === 2);
    await page.evaluate((t) => window.__ap!.stepTo(t), 4.8);
    await card.waitFor({ timeout: 60_000 });
    await expect
      .poll(async () => ((await sessionState(page)).report as HalfpipeReport | null)?.sport, {
        timeout: 30_000,
      })
      .toBe('halfpipe');
    const air = (await sessionState(page)).report as HalfpipeReport;
    lap('half-pipe result card');
    expect(air.takeoff).not.toBeNull();
    expect(air.amplitude!).toBeGreaterThan(0.3);
    expect(await card.textContent()).toContain(air.name);
    expect(await card.getByTestId('halfpipe-spin').textContent()).toMatch(/°/);
    expect(await card.getByTestId('halfpipe-amplitude').textContent()).toMatch(/^\d\.\d\d m$/);
    expect(await card.getByTestId('landing-verdict').getAttribute('data-landed')).toBe(String(air.landed));
    const halfpipeSetting = (await sessionState(page)).setting;
    const halfpipeEvents = await page.evaluate(() => window.__ap!.offline().history.present);
    expect(new OfflineMotion(halfpipeSetting, halfpipeEvents).report().trajectoryHash).toBe(
      air.trajectoryHash,
    );
    recordMeasurement('halfpipeAir', { code: air.code, amplitude: air.amplitude, landed: air.landed });
    lap('half-pipe replayed in Node');

    // its share link in a fresh page: the same trick and the same hash
    const link = encodeMotionLink(
      parseMotion({
        version: 3,
        ...halfpipeSetting,
        events: halfpipeEvents,
        meta: { trajectoryHash: air.trajectoryHash },
      }),
    );
    const fresh = await openApp(browser.context, `${url}#${link}`, 1280, 800);
    await waitForRecording(fresh.page);
    await expect
      .poll(() => fresh.page.evaluate(() => window.__ap!.state().report?.trajectoryHash), { timeout: 30_000 })
      .toBe(air.trajectoryHash);
    const opened = (await sessionState(fresh.page)).report as HalfpipeReport;
    expect({ code: opened.code, name: opened.name }).toEqual({ code: air.code, name: air.name });
    lap('half-pipe share link opened in a fresh page');

    // on that page, the gallery's back 360 with grab imported as a file: its stored hash, and the
    // card names the trick, the spin, the grab and the landing
    const grab360 = (
      JSON.parse(readFileSync('public/motions/halfpipe/gallery.json', 'utf8')) as {
        tricks: { file: string; trajectoryHash: string }[];
      }
    ).tricks.find((t) => t.file === 'back-360-grab.json')!;
    await fresh.page
      .getByLabel('motion file to import')
      .setInputFiles('public/motions/halfpipe/back-360-grab.json');
    await expect
      .poll(() => fresh.page.evaluate(() => window.__ap!.offline().history.present.length), {
        timeout: 30_000,
      })
      .toBe(4);
    await waitForRecording(fresh.page);
    await expect
      .poll(() => fresh.page.evaluate(() => window.__ap!.state().report?.trajectoryHash), { timeout: 30_000 })
      .toBe(grab360.trajectoryHash);
    const grabCard = fresh.page.getByRole('region', { name: 'result' });
    await grabCard.waitFor({ timeout: 30_000 });
    expect(await grabCard.textContent()).toContain('back 360 with grab');
    expect(await grabCard.getByTestId('halfpipe-spin').textContent()).toMatch(
      /^3\d\d° backside \(named 360\)$/,
    );
    expect(await grabCard.getByTestId('halfpipe-grab').textContent()).toMatch(
      /^left hand on the heel edge, held 0\.\d\d s$/,
    );
    expect(await grabCard.getByTestId('landing-verdict').getAttribute('data-landed')).toBe('true');
    lap('half-pipe back 360 with grab imported');

    // the gallery's rows: each trick's code within its column, not over the name (back-360-grab
    // ran into it), and no DD, which half-pipe judging does not give
    await fresh.page.getByRole('button', { name: 'Gallery' }).click();
    const rows = fresh.page.locator('.gallery-row');
    await expect.poll(() => rows.count()).toBe(5);
    for (const row of await rows.all()) {
      const code = await row
        .locator('.gallery-code')
        .evaluate((el) => ({ text: el.textContent, content: el.scrollWidth, column: el.clientWidth }));
      expect(code.content, code.text!).toBeLessThanOrEqual(code.column);
      expect(await row.locator('.gallery-facts').textContent()).not.toContain('DD');
    }
    await fresh.page.close();
  }, 180_000);
});
