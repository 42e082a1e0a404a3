/**
 * Issue 12's "first five minutes" in headless Chromium: a share link and a ?demo= link play their
 * dive, the result card appearing only once the entry is on screen; on an opened motion the time
 * controls play the recording (play/pause, a frame either way, loop) and no live simulation runs
 * until a new live dive is asked for; the page says which mode it is in; a broken link shows its
 * message and no unrelated stored motion; `?` opens the keyboard help and every page-wide shortcut
 * does what it says; idle, the 3D view draws next to nothing; the water reflects.
 */
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import { afterAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import {
  openApp,
  sessionState,
  waitForAutosave,
  waitForRecording,
  waitForStatus,
  waitForView,
  type AppPage,
} from './appPage';
import { readFileSync } from 'node:fs';
import { recordMeasurement, RESULTS_DIR } from './measurements';
import { encodeMotionLink } from '../../src/motion/link';
import type { MotionDocument } from '../../src/motion/document';
import { galleryDive } from './dives';
import { SHORTCUT_GROUPS } from '../../src/ui/shortcuts';
import type { DiveRenderLoop } from '../../src/ui/renderLoop';
import type { Reflector } from 'three/examples/jsm/objects/Reflector.js';

const url = inject('appUrl');
const browser = browserForFile();

/** public/motions/diving/101a.json */
const DIVE_101A: MotionDocument = galleryDive('101a.json');
/** s: its extension, and that extension retimed 50 ms later and then 10 ms more */
const EXTEND = DIVE_101A.events[3].t;
const RETIMED = Math.round((EXTEND + 0.05) * 1000) / 1000;
const NUDGED = Math.round((RETIMED + 0.01) * 1000) / 1000;

interface Sample {
  /** simulated time on screen */
  t: number;
  playing: boolean;
  card: boolean;
}

type Playback = { samples: Sample[]; entryTime: number | null };

/**
 * Samples every animation frame, from the page's first script on (an init script: the page's first
 * document only), whether the result card is on screen and the time the view shows, until the
 * recording has played to its end. Installed before the page loads, so a loaded machine's delay in
 * getting to the page cannot miss the start of the playback.
 */
async function samplePlayback(page: Page): Promise<void> {
  await page.addInitScript(() => {
    if (sessionStorage.getItem('ap-test-playback')) return;
    sessionStorage.setItem('ap-test-playback', '1');
    (window as unknown as { playback: Promise<Playback> }).playback = new Promise<Playback>((resolve) => {
      const samples: Sample[] = [];
      // frames sampled since the playback ended and the view drew its last frame (the card then
      // comes with React's next render)
      let after = 0;
      const tick = () => {
        const ap = window.__ap;
        if (!ap) return requestAnimationFrame(tick);
        const o = ap.offline();
        const t = ap.driver.view?.time ?? NaN;
        samples.push({ t, playing: o.playing, card: !!document.querySelector('.result-card') });
        const ended =
          o.active &&
          !o.resimulating &&
          o.simulated === o.history.present &&
          samples.some((s) => s.playing) &&
          !o.playing &&
          t === o.cursor;
        if (ended) after++;
        if (after >= 3) resolve({ samples, entryTime: (ap.state().report as MotionReport).entryTime });
        else requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
  });
}

/** What samplePlayback saw, once the recording has played to its end. */
const watchPlayback = (page: Page): Promise<Playback> =>
  page.evaluate(() => (window as unknown as { playback: Promise<Playback> }).playback);

function expectCardOnlyAfterEntry({ samples, entryTime }: Playback) {
  expect(entryTime).not.toBeNull();
  expect(
    samples.some((s) => s.playing),
    'it played',
  ).toBe(true);
  const shownAt = samples.findIndex((s) => s.card);
  expect(shownAt, 'the card came').toBeGreaterThan(0);
  // never before the entry was on screen (the view's time is at or past the cursor the card reads)
  for (const s of samples.filter((s) => s.card)) expect(s.t).toBeGreaterThanOrEqual(entryTime! - 1e-6);
  expect(samples.slice(0, shownAt).some((s) => s.t < entryTime!)).toBe(true);
  expect(samples[samples.length - 1].card).toBe(true);
}

const mode = (page: Page) => page.getByTestId('mode').getAttribute('data-mode');

/** the plain page, idle after loading, then the keyboard's */
let plainPage: AppPage | undefined;
afterAll(async () => {
  await plainPage?.page.close();
});

describe('the first five minutes in a browser', () => {
  it('a share link and a ?demo= link play their dive; the card comes with the entry', async () => {
    const a = await openApp(browser.context, `${url}#${encodeMotionLink(DIVE_101A)}`, 1280, 800, {
      init: samplePlayback,
    });
    await waitForView(a.page);
    const link = await watchPlayback(a.page);
    expectCardOnlyAfterEntry(link);
    // the card names the report's dive (which dive the shipped motion makes is the physics' business)
    const code = (r: Page) => r.evaluate(() => window.__ap!.state().report?.code ?? 'no dive number');
    expect(await a.page.getByTestId('motion-code').textContent()).toBe(await code(a.page));
    expect(a.problems).toEqual([]);
    await a.page.close();

    const b = await openApp(browser.context, `${url}?demo=201a`, 1280, 800, { init: samplePlayback });
    await waitForView(b.page);
    const demo = await watchPlayback(b.page);
    expectCardOnlyAfterEntry(demo);
    expect(await b.page.getByTestId('motion-code').textContent()).toBe(await code(b.page));
    recordMeasurement('linkPlayback', {
      shareLinkEntry: link.entryTime,
      demoEntry: demo.entryTime,
      framesSampled: link.samples.length + demo.samples.length,
    });
    expect(b.problems).toEqual([]);
    await b.page.close();
  });

  it('on an opened motion Start is the recording’s play; no live simulation runs until a new live dive', async () => {
    const { page, problems } = await openApp(
      browser.context,
      `${url}?autoplay=0#${encodeMotionLink(DIVE_101A)}`,
      1280,
      800,
    );
    await waitForView(page);
    await waitForRecording(page);
    // every clock report of a running live clock, from here on
    await page.evaluate(() => {
      const w = window as unknown as { liveReports: number };
      w.liveReports = 0;
      window.__ap!.client.on('clock', (m) => {
        if (m.running) w.liveReports++;
      });
    });
    const liveReports = () => page.evaluate(() => (window as unknown as { liveReports: number }).liveReports);
    expect(await mode(page)).toBe('editing');
    expect(await page.getByRole('button', { name: 'Start', exact: true }).count()).toBe(0);
    expect(await page.getByTestId('palette-mode').textContent()).toMatch(/^Editing: a press inserts/);
    const play = page.locator('button.play-recording');
    expect(await play.textContent()).toBe('Play recording');

    // Alt+K and the button play and pause the recording
    await page.keyboard.press('Alt+KeyK');
    await expect.poll(() => mode(page)).toBe('replay');
    expect(await page.getByTestId('palette-mode').textContent()).toMatch(/^Replay: a press pauses/);
    await expect.poll(() => page.evaluate(() => window.__ap!.driver.view!.time)).toBeGreaterThan(0.1);
    await page.keyboard.press('Alt+KeyK');
    await expect.poll(() => mode(page)).toBe('editing');
    // (from the start: on a loaded machine the rest of the recording may play out before a poll)
    await page.evaluate(() => window.__ap!.refiner.seek(0));
    await play.click();
    await expect.poll(() => play.textContent()).toBe('Pause recording');
    await play.click();
    await expect.poll(() => play.textContent()).toBe('Play recording');

    // a frame either way, by key and by button
    const cursor = () => page.evaluate(() => window.__ap!.offline().cursor);
    const interval = await page.evaluate(() => window.__ap!.offline().frameInterval);
    await page.evaluate(() => window.__ap!.refiner.seek(1));
    await page.keyboard.press('Alt+KeyL');
    expect(await cursor()).toBeCloseTo(1 + interval, 9);
    await page.keyboard.press('Alt+KeyJ');
    await page.keyboard.press('Alt+KeyJ');
    expect(await cursor()).toBeCloseTo(1 - interval, 9);
    await page.getByRole('button', { name: 'frame on' }).click();
    expect(await cursor()).toBeCloseTo(1, 9);
    await page.getByRole('button', { name: 'frame back' }).click();
    expect(await cursor()).toBeCloseTo(1 - interval, 9);
    await page.waitForFunction((c) => Math.abs(window.__ap!.driver.view!.time - c) < 1e-9, 1 - interval);

    // loop: past the end it plays on from the start
    await page.getByRole('button', { name: 'Loop' }).click();
    const duration = await page.evaluate(() => window.__ap!.offline().duration);
    await page.evaluate((d) => window.__ap!.refiner.seek(d - 0.2), duration);
    await play.click();
    await page.waitForFunction(() => {
      const o = window.__ap!.offline();
      return o.playing && o.cursor < 1;
    });
    await play.click();
    await page.getByRole('button', { name: 'Loop' }).click();

    // none of that ran the live simulation
    expect((await sessionState(page)).status).toBe('ready');
    expect(await liveReports()).toBe(0);

    // a new live dive: the live mode, and now Start runs it
    await page.getByRole('button', { name: 'New live dive' }).click();
    await waitForStatus(page, 'ready');
    expect(await mode(page)).toBe('live');
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitForStatus(page, 'running');
    await expect.poll(liveReports).toBeGreaterThan(0);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('a broken link shows its message over the live diver, not the stored motion; it comes back later', async () => {
    const { page, problems } = await openApp(browser.context, `${url}?demo=101a`, 1280, 800);
    await waitForRecording(page);
    const saved = await page.evaluate(() => window.__ap!.offline().history.present);
    await waitForAutosave(page);
    // the coach, where the card calls for one, done before the page is left (its worker loaded;
    // the card, and so the coach, comes only once the playing demo reaches the entry)
    await page.getByRole('region', { name: 'result' }).waitFor({ timeout: 120_000 });
    await page.waitForFunction(
      () =>
        !document.querySelector('[data-testid="coach-hint"]') ||
        !!document.querySelector('[data-testid="coach-advice"], [data-testid="coach-none"]'),
      null,
      { timeout: 120_000, polling: 50 },
    );
    await page.goto(`${url}?again=1#m2.this-is-not-a-motion`);
    await waitForStatus(page, 'ready');
    await expect
      .poll(() => page.getByTestId('motion-notice').textContent())
      .toMatch(/^This link cannot be opened: /);
    await page.waitForTimeout(1000);
    expect(await page.evaluate(() => window.__ap!.offline().active)).toBe(false);
    expect(await page.getByRole('region', { name: 'timeline' }).count()).toBe(0);
    expect(await page.getByRole('region', { name: 'result' }).count()).toBe(0);
    expect(await mode(page)).toBe('live');
    // without the link, the motion stored in this tab opens again, its result on screen
    await page.goto(url);
    await waitForRecording(page);
    expect(await page.evaluate(() => window.__ap!.offline().history.present)).toEqual(saved);
    await page.getByRole('region', { name: 'result' }).waitFor();
    // (the card's coach may start its worker again as the demo's report settles: leaving the page
    // aborts that script's download, which is no fault of the page)
    expect(problems.filter((p) => !/coach\.worker-.*ERR_ABORTED/.test(p))).toEqual([]);
    await page.close();
  });

  it('idle after loading, the 3D view draws fewer than 10 frames in 5 s', async () => {
    plainPage = await openApp(browser.context, url, 1280, 800);
    const { page, problems } = plainPage;
    await waitForView(page);
    // the first frames (the canvas shown, the sizes settled)
    await page.waitForTimeout(1500);
    const before = await page.evaluate(() => window.__ap!.framesDrawn());
    await page.waitForTimeout(5000);
    const idle = (await page.evaluate(() => window.__ap!.framesDrawn())) - before;
    recordMeasurement('idleFramesIn5s', idle);
    console.log(`idle for 5 s after loading: ${idle} frames drawn (goal < 10)`);
    expect(idle).toBeLessThan(10);
    // the initial JS this page loaded, as the build before the tests measured it
    const measured = JSON.parse(readFileSync(`${RESULTS_DIR}/measurements.json`, 'utf8')) as {
      bundle: { initialJsGzipKb: number };
    };
    expect(measured.bundle.initialJsGzipKb).toBeLessThan(400);
    // and the view is really drawing: a camera change draws
    await page.getByRole('button', { name: 'front' }).click();
    await expect.poll(() => page.evaluate(() => window.__ap!.framesDrawn())).toBeGreaterThan(before + idle);
    // the water reflects (item 8): the reflection pass draws what stands above it, and the water
    // at the foot of the front view takes its colour from the mirror (a red mirror turns it red)
    const water = await page.evaluate(() => {
      const scene = (window.__ap!.driver.view as DiveRenderLoop).scene;
      const { renderer } = scene;
      const probe = scene.scene.getObjectByName('water-reflection') as Reflector;
      const gl = renderer.getContext();
      const pixel = new Uint8Array(4);
      const bottom = (): number[] => {
        gl.readPixels(
          gl.drawingBufferWidth >> 1,
          gl.drawingBufferHeight >> 4,
          1,
          1,
          gl.RGBA,
          gl.UNSIGNED_BYTE,
          pixel,
        );
        return Array.from(pixel);
      };
      const render = renderer.render.bind(renderer);
      let passCalls = 0;
      renderer.render = (s, c) => {
        render(s, c);
        if (c !== scene.camera) passCalls = renderer.info.render.calls;
      };
      scene.render();
      renderer.render = render;
      const plain = bottom();
      probe.visible = false;
      renderer.setRenderTarget(probe.getRenderTarget());
      // (a Color from the page's three: the fog's, copied)
      const clear = renderer.getClearColor(scene.scene.fog!.color.clone());
      const alpha = renderer.getClearAlpha();
      renderer.setClearColor(0xff0000, 1);
      renderer.clear();
      renderer.setClearColor(clear, alpha);
      renderer.setRenderTarget(null);
      scene.render();
      const red = bottom();
      probe.visible = true;
      scene.render();
      return { passCalls, plain, red };
    });
    console.log(
      `the water's reflection: ${water.passCalls} draw calls; water ${water.plain} and with a red mirror ${water.red}`,
    );
    expect(water.passCalls).toBeGreaterThanOrEqual(3);
    expect(water.red[0] - water.plain[0]).toBeGreaterThan(20);
    expect(problems).toEqual([]);
    // (the page goes on with the keyboard's test)
  });

  it('? opens the keyboard help listing every shortcut; each page-wide one does what it says', async () => {
    // the plain page the idle test loaded (a camera changed), or one opened here
    const { page, problems } = plainPage ?? (await openApp(browser.context, url, 1280, 800));
    plainPage = undefined;
    await waitForView(page);
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Shift+Slash');
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await help.waitFor();
    for (const group of SHORTCUT_GROUPS) {
      const section = help.getByRole('region', { name: group.where });
      for (const s of group.shortcuts) {
        const row = section.locator(`[data-keys="${s.keys}"]`);
        expect(await row.locator('kbd').textContent()).toBe(s.keys);
        expect(await row.locator('dd').textContent()).toBe(s.does);
      }
    }
    await page.keyboard.press('Escape');
    await expect.poll(() => help.count()).toBe(0);

    // live: Alt+K starts and pauses, Alt+L steps 16 ms, Alt+R restarts
    const time = async () => (await sessionState(page)).stats?.time ?? 0;
    await page.keyboard.press('Alt+KeyK');
    await waitForStatus(page, 'running');
    // where the worker's clock stopped: its first report not running, listened for before the
    // pause (on a loaded machine the report can come before the page says it is paused)
    const stoppedAt = page.evaluate(
      () =>
        new Promise<number>((resolve) => {
          const off = window.__ap!.client.on('clock', (m) => {
            if (m.running) return;
            off();
            resolve(m.stats.time);
          });
        }),
    );
    await page.keyboard.press('Alt+KeyK');
    await waitForStatus(page, 'paused');
    const t0 = await stoppedAt;
    await expect.poll(time).toBe(t0);
    await page.keyboard.press('Alt+KeyL');
    await expect.poll(time).toBeCloseTo(t0 + 0.016, 6);
    await page.keyboard.press('Alt+KeyR');
    await waitForStatus(page, 'ready');
    expect((await sessionState(page)).events).toHaveLength(1);

    // a recording: Ctrl+Z undoes an edit, Ctrl+Y and Shift+Ctrl+Z redo it
    await page.evaluate(
      (events) => window.__ap!.refiner.open({ sport: 'diving', environment: { platform: 5 } }, events),
      DIVE_101A.events as never,
    );
    await waitForRecording(page);
    await page.evaluate((t) => window.__ap!.refiner.retime(3, t), RETIMED);
    await waitForRecording(page);
    const last = () => page.evaluate(() => window.__ap!.offline().history.present[3].t);
    expect(await last()).toBeCloseTo(RETIMED, 9);
    await page.keyboard.press('Control+z');
    await expect.poll(last).toBeCloseTo(EXTEND, 9);
    await page.keyboard.press('Control+y');
    await expect.poll(last).toBeCloseTo(RETIMED, 9);
    await page.keyboard.press('Control+z');
    await expect.poll(last).toBeCloseTo(EXTEND, 9);
    await page.keyboard.press('Shift+Control+z');
    await expect.poll(last).toBeCloseTo(RETIMED, 9);
    await waitForRecording(page);

    // on the timeline's cursor: Home, End, arrows, Page Up
    const slider = page.getByRole('slider', { name: 'time in the recording' });
    const cursor = () => page.evaluate(() => window.__ap!.offline().cursor);
    await slider.focus();
    await page.keyboard.press('End');
    expect(await cursor()).toBe(await page.evaluate(() => window.__ap!.offline().duration));
    await page.keyboard.press('Home');
    expect(await cursor()).toBe(0);
    await page.keyboard.press('ArrowRight');
    expect(await cursor()).toBeCloseTo(0.01, 9);
    await page.keyboard.press('PageUp');
    expect(await cursor()).toBeCloseTo(0.26, 9);
    // on a marker: an arrow retimes by 10 ms, Delete removes it
    const marker = page.getByRole('button', { name: `straight extend at ${RETIMED.toFixed(3)} s` });
    await marker.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(last).toBeCloseTo(NUDGED, 9);
    await waitForRecording(page);
    await page.getByRole('button', { name: `straight extend at ${NUDGED.toFixed(3)} s` }).focus();
    await page.keyboard.press('Delete');
    await expect.poll(() => page.evaluate(() => window.__ap!.offline().history.present.length)).toBe(3);
    await waitForRecording(page);

    // on a pad: arrows move its point (Shift: further), Enter presses it (here: inserts at the
    // cursor, after the takeoff)
    await page.evaluate(() => window.__ap!.refiner.seek(1.2));
    const pad = page.getByRole('button', { name: 'straight extend', exact: true });
    await pad.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('Enter');
    await expect.poll(() => page.evaluate(() => window.__ap!.offline().history.present.length)).toBe(4);
    const inserted = await page.evaluate(() => window.__ap!.offline().history.present[3]);
    expect(inserted.action).toBe('straight-extend');
    expect(inserted.x).toBeCloseTo(0.55, 9);
    expect(inserted.y).toBeCloseTo(0.75, 9);
    await waitForRecording(page);
    expect(problems).toEqual([]);
    await page.close();
  }, 300_000);
});
