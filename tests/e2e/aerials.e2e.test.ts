/**
 * Freestyle aerial skiing in headless Chromium: the sport chosen in the top bar brings its own
 * pads (the fourteen of table B.2), kickers and cameras; a straight jump pressed on the pads at
 * the times of tests/sports/aerials/skierHelpers.ts STRAIGHT_JUMP on the small kicker shows the
 * HUD in the sport's words and ends in a result card that says the jump's code and whether it
 * landed or which crash it was (the physics is still being tuned: either may come); its share link
 * opened in a fresh tab replays the same jump, bit for bit (and so does Node); a link whose start
 * is for the other kicker is refused in words, nothing opened.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { deflateSync } from 'fflate';
import { browserForFile } from './browser';
import {
  expectSceneDrawn,
  openApp,
  pad,
  pressPad,
  sessionState,
  waitForAutosave,
  waitForRecording,
  waitForStatus,
  waitForView,
} from './appPage';
import { expectJudgesScore } from './judgesScore';
import { recordMeasurement, RESULTS_DIR } from './measurements';
import { readFileSync } from 'node:fs';
import { parseMotionJson } from '../../src/motion/document';
import { encodeBase64url } from '../../src/motion/base64url';
import { LEGACY_LINK_PREFIX } from '../../src/motion/link';
import { OfflineMotion } from '../../src/worker/offline';
import { AERIALS } from '../../src/sports/aerials';
import type { AerialsReport } from '../../src/sports/aerials/engine';
import { STRAIGHT_JUMP } from '../sports/aerials/skierHelpers';

const url = inject('appUrl');
const browser = browserForFile();

/** the crashes the landing judge names (src/sports/aerials/landing.ts CrashKind) */
const CRASH = /^Crash: (hand drag|back-slap|fell forward|fell on the side|sat down|not upright)\b/;

const replay = (page: Page) =>
  page.evaluate(() => {
    const r = window.__ap!.state().report;
    return {
      sport: window.__ap!.state().setting.sport,
      events: window.__ap!.offline().history.present,
      code: r?.code ?? null,
      hash: r?.trajectoryHash,
    };
  });
const hud = (page: Page, label: string) => page.locator(`[data-hud="${label}"] dd`).textContent();
const labelOf = (id: string) => AERIALS.actions.find((a) => a.id === id)!.label;

describe('freestyle aerial skiing in a browser', () => {
  it('a straight jump pressed on the small kicker ends in a result card; its link replays it in a fresh tab', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    // the sport chooser: aerials, its kickers (small by default) and its sixteen pads (B.2, go limp and the tilt)
    await page.getByRole('group', { name: 'sport' }).getByRole('button', { name: 'aerials' }).click();
    await waitForStatus(page, 'ready');
    expect((await sessionState(page)).setting).toEqual({
      sport: 'aerials',
      environment: { kicker: 'small' },
    });
    const kickers = page.getByRole('group', { name: 'kicker' });
    expect(await kickers.getByRole('button', { name: 'small kicker' }).getAttribute('aria-pressed')).toBe(
      'true',
    );
    expect(await kickers.getByRole('button', { name: 'big kicker' }).count()).toBe(1);
    expect(await page.locator('.pads .pad').count()).toBe(16);
    for (const a of AERIALS.actions) expect(await pad(page, a.label).count(), a.label).toBe(1);
    // the big kicker's start cannot begin a jump on the small kicker, and says why
    expect(await pad(page, 'start big').getAttribute('aria-disabled')).toBe('true');
    // the skier's cameras, and the skier's words in the HUD before the start
    const cameras = page.getByRole('group', { name: 'camera' }).getByRole('button');
    expect(await cameras.allTextContents()).toEqual(AERIALS.cameras.map((c) => c.label));
    expect(await hud(page, 'phase')).toBe('on the in-run');

    // the start begins the jump (paused in the page as soon as it runs); the test hook steps to
    // each of STRAIGHT_JUMP's times and the press applies there
    await page.getByRole('button', { name: '0.5x' }).click();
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
    const [start, ...rest] = STRAIGHT_JUMP;
    await pressPad(page, labelOf(start.action), start.x, start.y);
    await page.evaluate(() => (window as unknown as { started?: Promise<void> }).started);
    for (const [i, e] of rest.entries()) {
      // the live clock steps whole milliseconds: the press applies at the millisecond of e.t
      const stats = await page.evaluate((t) => window.__ap!.stepTo(t), e.t);
      expect(stats?.time).toBeCloseTo(Math.round(e.t * 1000) / 1000, 6);
      if (e.action === 'takeoff-forward') {
        // on the table, rolling at the speed of a single's start; the height is the table's
        await expect.poll(() => hud(page, 'speed')).toMatch(/^\d+\.\d km\/h$/);
        const kmh = Number.parseFloat((await hud(page, 'speed'))!);
        // measured: 49.9 km/h on the table before the kicker (the take-off at the lip, up the
        // kicker, is some 39 km/h: the single's class)
        expect(kmh).toBeGreaterThan(30);
        expect(kmh).toBeLessThan(60);
        expect(await hud(page, 'height above the table')).toMatch(/^-?\d+\.\d\d m$/);
        recordMeasurement('aerialsSpeedAtTakeoffPressKmh', kmh);
      }
      await pressPad(page, labelOf(e.action), e.x, e.y);
      await page.waitForFunction((n) => window.__ap!.state().events.length === n, i + 2);
    }
    await page.keyboard.press('Alt+KeyK');
    await waitForStatus(page, 'running');
    const card = page.getByRole('region', { name: 'result' });
    await card.waitFor({ timeout: 120_000 });
    const s = await sessionState(page);
    expect(s.status).toBe('finished');
    expect(s.events.map((e) => e.action)).toEqual(STRAIGHT_JUMP.map((e) => e.action));
    const report = s.report as AerialsReport;
    expect(report.sport).toBe('aerials');
    expect(await card.getAttribute('data-sport')).toBe('aerials');
    // the code as the report has it (a straight jump may read as no somersault, or as one)
    expect(await card.getByTestId('motion-code').textContent()).toBe(report.code ?? 'no jump code');
    // landed, or the crash named (the physics is being tuned: either may come)
    const verdict = (await card.getByTestId('landing-verdict').textContent())!;
    if (report.landed) expect(verdict).toBe('Landed.');
    else {
      expect(verdict).toMatch(CRASH);
      expect(verdict).toContain(report.crash!);
    }
    const text = (await card.textContent())!;
    expect(text).toMatch(/air time\s*\d\.\d\d s/);
    expect(text).toMatch(/height above the table\s*\d+\.\d\d m/);
    expect(text).toMatch(/landing error\s*(\d+\.\d° RMS|–)/);
    expect(text).toMatch(/take-off speed\s*\d+\.\d km\/h/);
    expect(text).toContain('DD');
    // the judges' score, by the FIS panel (src/sports/aerials/judging.ts)
    await expectJudgesScore(card, report);
    expect(await card.getByRole('button', { name: 'Jump again' }).count()).toBe(1);
    recordMeasurement('aerialsStraightJump', {
      code: report.code,
      landed: report.landed,
      crash: report.crash,
      airTime: report.airTime,
      heightAboveTable: report.heightAboveTable,
      takeoffSpeedKmh: report.takeoffSpeedKmh,
      landingErrorDeg: report.landingErrorDeg,
    });
    console.log(`aerials straight jump: ${verdict} (${report.code ?? 'no code'}, ${report.name})`);

    // on the timeline, resimulated by the worker's offline mode: the same trajectory, bit for bit,
    // and the same in Node
    await waitForRecording(page);
    const original = await replay(page);
    expect(original.hash).toBe(report.trajectoryHash);
    expect(await page.getByTestId('motion-notice').count()).toBe(0);
    expect(s.error).toBeNull();
    const nodeHash = new OfflineMotion(s.setting, original.events).report().trajectoryHash;
    recordMeasurement('trajectoryHashAerials', { browser: original.hash, node: nodeHash });
    expect(nodeHash).toBe(original.hash);
    await page.screenshot({ path: `${RESULTS_DIR}/aerials-result.png` });

    // exported as a motion file: an aerials document with the replay's hash
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export' }).click(),
    ]);
    const file = (await download.path())!;
    const exported = parseMotionJson(readFileSync(file, 'utf8'));
    expect([exported.sport, exported.environment, exported.meta.trajectoryHash]).toEqual([
      'aerials',
      { kicker: 'small' },
      original.hash,
    ]);
    // the timeline edits the jump by aerials' rule: its last event 50 ms later is resimulated (from
    // the snapshot before it) to another trajectory; undo brings the jump back bit for bit, redo the edit
    const last = STRAIGHT_JUMP.length - 1;
    const later = Math.round((original.events[last].t + 0.05) * 1000) / 1000;
    await page.evaluate(([i, t]) => window.__ap!.refiner.retime(i, t), [last, later]);
    await waitForRecording(page);
    const edited = await replay(page);
    expect(edited.events[last].t).toBeCloseTo(later, 6);
    expect(edited.hash).not.toBe(original.hash);
    // from the snapshot before the edited event, not from the start
    const { lastSteps, duration } = await page.evaluate(() => window.__ap!.offline());
    expect(lastSteps!).toBeLessThanOrEqual(Math.round((duration - original.events[last].t) * 1000) + 20);
    await page.evaluate(() => window.__ap!.refiner.undo());
    await waitForRecording(page);
    expect(await replay(page)).toEqual(original);
    await page.evaluate(() => window.__ap!.refiner.redo());
    await waitForRecording(page);
    expect(await replay(page)).toEqual(edited);
    await waitForAutosave(page);
    // the exported file imported: the jump as it was; the edited one goes to Recent
    await page.getByLabel('motion file to import').setInputFiles(file);
    // (the edited jump's recording is still on screen until the import's is in)
    await expect.poll(async () => (await replay(page)).events).toEqual(original.events);
    await waitForRecording(page);
    expect(await replay(page)).toEqual(original);
    // kept in this browser: a reload brings it back
    await waitForAutosave(page);
    await page.reload();
    await waitForRecording(page);
    expect(await replay(page)).toEqual(original);

    await page.getByRole('button', { name: 'Share' }).click();
    const link = await page.getByRole('textbox', { name: 'share link' }).inputValue();
    expect(link).toContain('#m2.');
    // the edited jump reopens from Recent, named by its events and kicker
    await page.getByText(/^Recent \([1-9]\d*\)$/).click();
    await page
      .getByRole('button', { name: new RegExp(`^${STRAIGHT_JUMP.length} events, small kicker`) })
      .first()
      .click();
    await expect.poll(async () => (await replay(page)).events).toEqual(edited.events);
    await waitForRecording(page);
    expect((await replay(page)).hash).toBe(edited.hash);
    expect(problems).toEqual([]);
    await page.close();

    // a fresh tab: aerials on the small kicker, the same jump, bit for bit, with its card
    const b = await openApp(browser.context, link, 1280, 800);
    await waitForRecording(b.page);
    expect(await replay(b.page)).toEqual(original);
    expect((await sessionState(b.page)).setting).toEqual(s.setting);
    expect(await b.page.getByTestId('motion-notice').count()).toBe(0);
    const again = b.page.getByRole('region', { name: 'result' });
    await again.waitFor({ timeout: 120_000 });
    expect(await again.getByTestId('motion-code').textContent()).toBe(report.code ?? 'no jump code');
    // scrubbed back to the kicker and on to the landing hill, from the side and from behind: the
    // site is drawn round the skier
    await again.getByRole('button', { name: 'Fold' }).click();
    for (const [t, camera] of [
      [5.9, 'side'],
      [8.5, 'follow'],
      [7.5, 'front'],
    ] as const) {
      await b.page.getByRole('group', { name: 'camera' }).getByRole('button', { name: camera }).click();
      await b.page.evaluate((at) => window.__ap!.refiner.seek(at), t);
      await b.page.waitForTimeout(400);
      await expectSceneDrawn(b.page, `${RESULTS_DIR}/aerials-${camera}-${t}s.png`);
    }
    // nothing went wrong on the way (the inset previews the skier's pose, not a diver's)
    expect((await sessionState(b.page)).error).toBeNull();
    expect(b.problems).toEqual([]);
    await b.page.close();
  }, 300_000);

  it('a link whose start is for the other kicker is refused in words and opens nothing', async () => {
    const doc = {
      version: 3,
      sport: 'aerials',
      environment: { kicker: 'small' },
      meta: {},
      events: [{ t: 0, action: 'start-big', x: 0, y: 0.3 }],
    };
    // written by hand (the app's own encoder refuses such a document), in the first link format
    const link =
      LEGACY_LINK_PREFIX + encodeBase64url(deflateSync(new TextEncoder().encode(JSON.stringify(doc))));
    const { page, problems } = await openApp(browser.context, `${url}#${link}`, 1280, 800);
    await expect
      .poll(() => page.getByTestId('motion-notice').textContent())
      .toMatch(
        /^This link cannot be opened: in this link's motion, event 1: "start big" is the start for the big kicker, and this jump is on the small kicker/,
      );
    expect(await page.evaluate(() => window.__ap!.offline().active)).toBe(false);
    expect(problems).toEqual([]);
    await page.close();
  });
});
