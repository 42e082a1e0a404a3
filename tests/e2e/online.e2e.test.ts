/**
 * The online mode in headless Chromium: the page opens cleanly and draws the scene at both ends of
 * the supported window sizes, a dive pressed on the palette at chosen points and times ends in the
 * water with a result card, one pad works by keyboard alone and one by touch, and the worker's
 * simulated clock keeps up with the wall clock. Screenshots and measurements go to test-results/.
 */
import { afterAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import {
  expectSceneDrawn,
  openApp,
  pad,
  pressPad,
  divingState,
  sessionState,
  waitForRecording,
  waitForStatus,
  waitForView,
  type AppPage,
} from './appPage';
import { recordMeasurement, RESULTS_DIR } from './measurements';
import { readFileSync } from 'node:fs';
import { MAX_PUSH_IMPULSE, parseMotionJson } from '../../src/motion/document';
import { simulateMotion } from '../../src/analysis/motionRun';
import { PAD_INSET_PX } from '../../src/ui/padMath';

const url = inject('appUrl');
const browser = browserForFile();

/**
 * The 1024x768 page the first test loaded: the keyboard's, the clock's and the touch's tests go on
 * in it (each from a diver standing ready), rather than each loading the app again.
 */
let tablet: AppPage | undefined;
const tabletPage = async (): Promise<AppPage> => {
  const app = tablet ?? (await openApp(browser.context, url, 1024, 768));
  tablet = app;
  await waitForView(app.page);
  // a diver standing ready, the focus on the page
  if ((await sessionState(app.page)).status !== 'ready') {
    await app.page.keyboard.press('Alt+KeyR');
    await waitForStatus(app.page, 'ready');
  }
  await app.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  return app;
};
afterAll(async () => {
  await tablet?.page.close();
});

/**
 * Pauses the dive in the page as soon as its clock runs (a stand pressed on a diver standing ready
 * starts it), so a loaded machine's round trips cannot let it run past the first chosen time;
 * resolves with whether it ran.
 */
const pauseOnStart = (page: Page) =>
  page.evaluate(() => {
    const w = window as unknown as { started?: Promise<boolean> };
    w.started = new Promise<boolean>((resolve) => {
      const off = window.__ap!.store.subscribe((s) => {
        if (s.status !== 'running') return;
        off();
        window.__ap!.driver.pause();
        resolve(true);
      });
    });
  });
/**
 * ms of main-thread work per animation frame while the page runs for `ms`: from each frame's
 * start (the timestamp every animation-frame callback of it is given) to the first task after it
 * (a message posted from the frame's callback runs once its callbacks, their microtasks (React's
 * renders from store updates) and the frame's style, layout and paint are done). Sorted.
 */
const frameWork = (page: Page, ms: number) =>
  page.evaluate(
    (duration) =>
      new Promise<number[]>((resolve) => {
        const work: number[] = [];
        const channel = new MessageChannel();
        let frameStart = 0;
        channel.port1.onmessage = () => work.push(performance.now() - frameStart);
        const until = performance.now() + duration;
        const frame = (t: number) => {
          if (performance.now() > until) {
            channel.port1.close();
            resolve(work.sort((a, b) => a - b));
            return;
          }
          requestAnimationFrame(frame);
          frameStart = t;
          channel.port2.postMessage(0);
        };
        requestAnimationFrame(frame);
      }),
    ms,
  );
/**
 * ms of main-thread work per playhead move, the UI's own share of a frame (without the 3D view's
 * drawing, which on a software renderer takes hundreds of ms): the offline store's drawn time set
 * `n` times across the recording as the render loop sets it, each time until its subscribers,
 * React's renders (flushed in microtasks) and the style and layout they cause are done. Sorted.
 */
const playheadWork = (page: Page, n: number) =>
  page.evaluate(async (count) => {
    const store = window.__ap!.refiner.store;
    const { duration, drawnTime } = store.getState();
    const work: number[] = [];
    for (let i = 0; i < count; i++) {
      const start = performance.now();
      store.setState({ drawnTime: (duration * i) / count });
      for (let k = 0; k < 4; k++) await Promise.resolve();
      void document.body.offsetHeight;
      work.push(performance.now() - start);
    }
    store.setState({ drawnTime });
    return work.sort((a, b) => a - b);
  }, n);
const percentile = (sorted: readonly number[], p: number): number =>
  Math.round(sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))] * 10) / 10;

const started = (page: Page) =>
  page.evaluate(() => (window as unknown as { started?: Promise<boolean> }).started);

describe('the online mode in a browser', () => {
  it('opens without console errors, can be pressed soon, and draws the scene (1920x1080 and 1024x768)', async () => {
    const firstPress: Record<string, { paletteReadyMs: number; pageAnswersMs: number; viewDrawnMs: number }> =
      {};
    for (const [width, height] of [
      [1920, 1080],
      [1024, 768],
    ]) {
      const { page, problems } = await openApp(browser.context, url, width, height);
      // openApp waited for the diver standing ready: the palette could be pressed from readyAt on,
      // and a press is handled once the page answers; the 3D view appears when its first frame is
      // done (seconds on a software renderer, without holding the page)
      const answersAt = await page.evaluate(() => performance.now());
      await waitForView(page);
      const [readyAt, viewAt] = await page.evaluate(() => [window.__ap!.readyAt!, performance.now()]);
      firstPress[`${width}x${height}`] = {
        paletteReadyMs: Math.round(readyAt),
        pageAnswersMs: Math.round(answersAt),
        viewDrawnMs: Math.round(viewAt),
      };
      // every pad is on screen, none cut off
      for (const label of ['stand forward', 'takeoff backward', 'tuck', 'straight extend']) {
        const box = (await pad(page, label).boundingBox())!;
        expect(box.x).toBeGreaterThanOrEqual(0);
        expect(box.y + box.height).toBeLessThanOrEqual(height);
        expect(box.width).toBeGreaterThan(120);
      }
      await page.waitForTimeout(500);
      await expectSceneDrawn(page, `${RESULTS_DIR}/scene-${width}x${height}.png`);
      await page.screenshot({ path: `${RESULTS_DIR}/page-${width}x${height}.png` });
      expect(problems).toEqual([]);
      if (width === 1024) tablet = { page, problems };
      else await page.close();
    }
    recordMeasurement('firstPressMs', firstPress);
    console.log(`time to first press (goal < 3000 ms): ${JSON.stringify(firstPress)}`);
  });

  it('a dive pressed on the palette at chosen points ends in the water with a result card', async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    await page.getByRole('button', { name: '5 m' }).click();
    await waitForStatus(page, 'ready');
    // the physics plots opened (src/ui/plots/PhysicsPlots.tsx): they follow the live dive below
    await page.locator('.physics-plots summary').click();
    // the stand begins the dive (in slow motion, and paused in the page as soon as it runs, so the
    // pause comes before the first chosen time); then the test hook steps to each chosen time and
    // the press applies there
    await page.getByRole('button', { name: '0.1x' }).click();
    await pauseOnStart(page);
    // the gallery's 101A (public/motions/diving/101a.json), its points pressed on the pads
    await pressPad(page, 'stand forward', 0.313, 0.864);
    expect(await started(page)).toBe(true);
    const presses = [
      { t: 0.324, label: 'crouch arms-up', x: 0.881, y: 0.144 },
      { t: 1.022, label: 'takeoff forward', x: 0.213, y: 0.925 },
      { t: 1.422, label: 'straight extend', x: 0.2, y: 0.3 },
    ];
    for (const p of presses) {
      const stats = await page.evaluate((t) => window.__ap!.stepTo(t), p.t);
      expect(stats?.time).toBeCloseTo(p.t, 6);
      await pressPad(page, p.label, p.x, p.y);
      await page.waitForFunction((n) => window.__ap!.state().events.length === n, presses.indexOf(p) + 2);
    }
    // the rest in slow motion, resumed with PhET's play/pause key
    await page.getByRole('button', { name: '0.5x' }).click();
    await page.keyboard.press('Alt+KeyK');
    await waitForStatus(page, 'running');
    // the plots are drawn while the dive runs, from its recording so far, and grow with it
    const plotted = (quantity: string) =>
      page
        .locator(`.physics-plot[data-quantity="${quantity}"]`)
        .getAttribute('data-frames', { timeout: 30_000 });
    const early = Number(await plotted('momentum'));
    expect(early).toBeGreaterThan(0);
    await expect.poll(async () => Number(await plotted('momentum'))).toBeGreaterThan(early);
    const card = page.getByRole('region', { name: 'result' });
    await card.waitFor({ timeout: 60_000 });
    const s = divingState(await sessionState(page));
    expect(s.status).toBe('finished');
    expect(s.events.map((e) => e.action)).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'takeoff-forward',
      'straight-extend',
    ]);
    s.events.slice(1).forEach((e, i) => {
      expect(e.t).toBeCloseTo(presses[i].t, 6);
      expect(e.x).toBeCloseTo(presses[i].x, 2);
      expect(e.y).toBeCloseTo(presses[i].y, 2);
    });
    expect(s.stats?.phase).toBe('water');
    const code = await card.getByTestId('motion-code').textContent();
    expect(code).toMatch(/^[1-5]\d{2,3}[A-D]$/);
    expect(code).toBe(s.report?.code);
    await expect.poll(() => card.textContent()).toMatch(/flight time\s*\d\.\d\d s/);
    // the entry's one verdict in words
    expect(await card.getByTestId('entry-verdict').textContent()).toMatch(
      /^(Clean entry|Acceptable entry|Over-rotated|Short \(under-rotated\)|Twisted|Flat): /,
    );
    // the dive ended: its events are on the timeline, resimulated by the worker's offline mode
    const timeline = page.getByRole('region', { name: 'timeline' });
    await timeline.waitFor();
    await expect.poll(() => timeline.locator('.timeline-marker').count()).toBe(4);
    // the offline replay of the online recording is the same trajectory, bit for bit
    await waitForRecording(page);
    expect((await sessionState(page)).report?.trajectoryHash).toBe(s.report?.trajectoryHash);
    // scrubbing the recording: each plot's cursor follows the playhead, each with its unit
    if (await page.evaluate(() => window.__ap!.offline().playing))
      await page.evaluate(() => window.__ap!.refiner.togglePlay());
    for (const t of [0.5, 1.6]) {
      await page.evaluate((at) => window.__ap!.refiner.seek(at), t);
      await expect
        .poll(() => page.getByTestId('plot-cursor-inertia').getAttribute('data-time'))
        .toBe(t.toFixed(3));
      expect(await page.getByTestId('plot-cursor-momentum').getAttribute('data-time')).toBe(t.toFixed(3));
    }
    expect(await page.getByTestId('plot-value-momentum').textContent()).toMatch(/^-?\d+\.\d\d kg m²\/s$/);
    expect(await page.getByTestId('plot-value-inertia').textContent()).toMatch(/^\d+\.\d\d kg m²$/);
    expect(await page.getByTestId('plot-value-somersaultRate').textContent()).toMatch(/^-?\d+\.\d\d rad\/s$/);
    // the HUD's physics readout (issue 13): L, I, omega, height, speed at the playhead, the plots' numbers
    await page.getByRole('checkbox', { name: 'the physics beside the HUD' }).check();
    const readout = page.getByRole('group', { name: 'physics readout' });
    for (const key of ['momentum', 'inertia', 'somersaultRate'])
      await expect
        .poll(() => readout.getByTestId(`readout-${key}`).textContent())
        .toBe(await page.getByTestId(`plot-value-${key}`).textContent());
    expect(await readout.getByTestId('readout-height').textContent()).toMatch(/^-?\d+\.\d\d m$/);
    expect(await readout.getByTestId('readout-speed').textContent()).toMatch(/^\d+\.\d\d m\/s$/);
    expect(await readout.textContent()).toContain('L = I ω stays constant');
    await page.evaluate(() => window.__ap!.refiner.seek(0.5));
    // the plot's number read once its cursor is at the new time (read at once, it could still be
    // the last time's: the readout then waited for a number it had already left)
    await expect.poll(() => page.getByTestId('plot-cursor-inertia').getAttribute('data-time')).toBe('0.500');
    await expect
      .poll(() => readout.getByTestId('readout-inertia').textContent())
      .toBe(await page.getByTestId('plot-value-inertia').textContent());
    // another quantity chosen: its plot appears
    await page.getByRole('checkbox', { name: 'COM height' }).check();
    expect(await page.locator('.physics-plot').count()).toBe(4);
    // the strobe picture: a valid PNG of 1200 x 800 with the body drawn (ink) and the COM's trail (red)
    const [strobe] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download strobe PNG' }).click(),
    ]);
    expect(strobe.suggestedFilename()).toMatch(/-strobe\.png$/);
    const png = readFileSync((await strobe.path())!);
    expect([...png.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([1200, 800]);
    const inked = await page.evaluate(async (data) => {
      const img = new Image();
      img.src = `data:image/png;base64,${data}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const px = g.getImageData(0, 0, c.width, c.height).data;
      let body = 0;
      let trail = 0;
      for (let i = 0; i < px.length; i += 4) {
        if (px[i + 2] > px[i] + 20 && px[i] < 200) body++;
        if (px[i] > 180 && px[i + 1] < 90 && px[i + 2] < 90) trail++;
      }
      return { body, trail };
    }, png.toString('base64'));
    expect(inked.body).toBeGreaterThan(5000);
    expect(inked.trail).toBeGreaterThan(100);
    // the same strobe in the 3D view: a pose per 0.2 s of the flight and the COM's trail
    const drawnBefore = await page.evaluate(() => window.__ap!.framesDrawn());
    await page.getByRole('checkbox', { name: 'in the 3D view' }).check();
    const strobeIn3d = () =>
      page.evaluate(() => {
        const scene = (window.__ap!.driver.view as unknown as { scene: { scene: import('three').Scene } })
          .scene.scene;
        const strobe = scene.getObjectByName('strobe');
        return strobe
          ? {
              poses: strobe.children.filter((c) => c.name.startsWith('strobe-pose-')).length,
              trail: !!strobe.getObjectByName('strobe-trail'),
            }
          : null;
      });
    await expect.poll(strobeIn3d).toEqual({ poses: expect.any(Number), trail: true });
    const flight = s.report!.flightTime!;
    expect((await strobeIn3d())!.poses).toBeGreaterThanOrEqual(Math.floor(flight / 0.2));
    await expect.poll(() => page.evaluate(() => window.__ap!.framesDrawn())).toBeGreaterThan(drawnBefore);
    await page.getByRole('checkbox', { name: 'in the 3D view' }).uncheck();
    await expect.poll(strobeIn3d).toBeNull();
    // issue 13's performance: main-thread work per frame while the recording plays, with the four
    // plots (their cursor moved by a store subscription, not React) and the readout on, and folded
    const playing = async () => {
      await page.evaluate(() => window.__ap!.refiner.playFromStart());
      const work = await frameWork(page, 1500);
      if (await page.evaluate(() => window.__ap!.offline().playing))
        await page.evaluate(() => window.__ap!.refiner.togglePlay());
      return { frames: work.length, p50Ms: percentile(work, 0.5), p95Ms: percentile(work, 0.95) };
    };
    const moves = async () => {
      const work = await playheadWork(page, 100);
      return { moves: work.length, p50Ms: percentile(work, 0.5), p95Ms: percentile(work, 0.95) };
    };
    const withPlots = await playing();
    const movesWithPlots = await moves();
    await page.locator('.physics-plots summary').click();
    const movesFolded = await moves();
    await page.locator('.physics-plots summary').click();
    recordMeasurement('framesWhilePlaying', {
      framesWithPlotsAndReadout: withPlots,
      playheadMovesWithPlotsAndReadout: movesWithPlots,
      playheadMovesPlotsFolded: movesFolded,
    });
    console.log(
      `main thread while a recording plays with the plots and the readout: ${withPlots.p50Ms} ms median, ${withPlots.p95Ms} ms p95 a frame (${withPlots.frames} frames, the 3D view drawn by the software renderer); a playhead move's UI work ${movesWithPlots.p50Ms} ms median, ${movesWithPlots.p95Ms} ms p95 (plots folded: ${movesFolded.p50Ms} / ${movesFolded.p95Ms} ms)`,
    );
    expect(withPlots.frames).toBeGreaterThan(0);
    expect(movesWithPlots.moves).toBe(100);
    expect(await page.getByTestId('motion-notice').count()).toBe(0);
    // exported, imported and resimulated: still the same trajectory, in the browser and in Node
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export' }).click(),
    ]);
    const exported = parseMotionJson(readFileSync((await download.path())!, 'utf8'));
    expect(exported.meta.trajectoryHash).toBe(s.report?.trajectoryHash);
    expect(simulateMotion(exported).report.trajectoryHash).toBe(s.report?.trajectoryHash);
    await page.getByLabel('motion file to import').setInputFiles((await download.path())!);
    await waitForRecording(page);
    expect((await sessionState(page)).report?.trajectoryHash).toBe(s.report?.trajectoryHash);
    expect(await page.getByTestId('motion-notice').count()).toBe(0);
    await page.waitForTimeout(300);
    await page.screenshot({ path: `${RESULTS_DIR}/result-card.png` });
    // the card folds to its title line (the entry can be watched again) and opens again
    const unfolded = (await card.boundingBox())!.height;
    await card.getByRole('button', { name: 'Fold' }).click();
    expect(await card.getByText('flight time').isVisible()).toBe(false);
    expect((await card.boundingBox())!.height).toBeLessThan(unfolded / 2);
    await card.getByRole('button', { name: 'Show' }).click();
    expect(await card.getByText('flight time').isVisible()).toBe(true);
    recordMeasurement('pressedDive', { code, name: s.report?.name, entryAngle: s.report?.entryAngle });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('one pad operated by keyboard alone', async () => {
    const { page, problems } = await tabletPage();
    const focused = () => page.evaluate(() => document.activeElement?.getAttribute('aria-label') ?? '');
    // Tab to the "stand backward" pad
    for (let i = 0; i < 40 && (await focused()) !== 'stand backward'; i++) await page.keyboard.press('Tab');
    expect(await focused()).toBe('stand backward');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('Enter');
    await waitForStatus(page, 'running');
    const s = divingState(await sessionState(page));
    expect(s.events[0]).toEqual({ t: 0, action: 'stand-backward', x: 0.4, y: 0.75 });
    // the crosshair marks the point pressed; the pad now can follow itself, "stand forward" cannot
    await expect.poll(() => pad(page, 'stand backward').getByTestId('crosshair').count()).toBe(1);
    await expect.poll(() => pad(page, 'stand forward').getAttribute('aria-disabled')).toBe('true');
    // Tab onward to a pad that cannot follow: its reason is shown and is part of its description
    for (let i = 0; i < 10 && (await focused()) !== 'pike'; i++) await page.keyboard.press('Tab');
    expect(await focused()).toBe('pike');
    const reason = page.locator('[data-action="pike"] [role="tooltip"]');
    await expect.poll(() => reason.isVisible()).toBe(true);
    expect(await reason.textContent()).toMatch(/"pike" \(aerial\) cannot follow "stand backward"/);
    // PhET keys: pause, step, restart
    await page.keyboard.press('Alt+KeyK');
    await waitForStatus(page, 'paused');
    const before = (await sessionState(page)).stats!.time;
    await page.keyboard.press('Alt+KeyL');
    await expect.poll(async () => (await sessionState(page)).stats!.time).toBeGreaterThan(before);
    await page.keyboard.press('Alt+KeyR');
    await waitForStatus(page, 'ready');
    expect(problems).toEqual([]);
  });

  it("the worker's simulated clock keeps up with the wall clock at 1x", async () => {
    const { page, problems } = await tabletPage();
    // The clock is timed in the worker's own time: each clock report (10 Hz) is stamped with the
    // worker's performance.now() as it is posted (a wrapper on the worker's postMessage: test
    // instrumentation only). Timed by the page's receipt instead, a page busy drawing on a loaded
    // machine delays every report of a stretch, which looks like a drift the worker never had.
    await expect.poll(() => page.workers().length).toBeGreaterThan(0);
    await page.workers()[0].evaluate(() => {
      const scope = self as unknown as { postMessage(m: unknown, transfer?: Transferable[]): void };
      const post = scope.postMessage.bind(scope);
      scope.postMessage = (m, transfer = []) => {
        if ((m as { type?: string }).type === 'clock') (m as { sentAt?: number }).sentAt = performance.now();
        post(m, transfer);
      };
    });
    // with the physics plots open: they read the live recording as it grows, on the main thread
    await page.locator('.physics-plots summary').click();
    await page.getByRole('button', { name: 'Start', exact: true }).click();
    await waitForStatus(page, 'running');
    await page.waitForTimeout(1000);
    // The reports of the diver standing on the running clock, until the worker has kept up (said
    // it was not behind) for 8 s in a row, or for 30 s at most; each with whether the page shows
    // the slow-down notice as it arrives.
    const samples = await page.evaluate(
      ({ keptUp, atMost }) =>
        new Promise<{ sent: number; sim: number; behind: boolean; achieved: number; notice: boolean }[]>(
          (resolve) => {
            const out: { sent: number; sim: number; behind: boolean; achieved: number; notice: boolean }[] =
              [];
            let runFrom: number | null = null;
            let stopAt: number | null = null;
            const off = window.__ap!.client.on('clock', (c) => {
              const sentAt = (c as { sentAt?: number }).sentAt;
              if (!c.running || sentAt === undefined) return;
              const sent = sentAt / 1000;
              const notice = document.querySelector('[data-testid="behind-notice"]') !== null;
              out.push({ sent, sim: c.stats.time, behind: c.behind, achieved: c.achievedSpeed, notice });
              runFrom = c.behind ? null : (runFrom ?? sent);
              // once enough is measured, 1 s more for the notice of a late report saying behind
              if (
                stopAt === null &&
                ((runFrom !== null && sent - runFrom >= keptUp) || sent - out[0].sent >= atMost)
              )
                stopAt = sent + 1;
              if (stopAt !== null && sent >= stopAt) {
                off();
                resolve(out);
              }
            });
          },
        ),
      { keptUp: 8, atMost: 30 },
    );
    // Where the machine cannot keep up (other programs take the CPU) the clock may fall behind:
    // then the worker says so, the speed it reports drops, and the page tells the user (the
    // notice, on screen within the 3 s it stays up after such a report).
    const behind = samples.filter((s) => s.behind);
    // (The achieved speed is averaged over the last second, so it shows a drop within a second
    // of it, not always in the very report: a backlog a second earlier can outweigh a small drop.)
    const within = (b: { sent: number }, from: number, to: number) =>
      samples.filter((s) => s.sent >= b.sent + from && s.sent <= b.sent + to);
    for (const b of behind.filter((b) => b.sent <= samples[samples.length - 1].sent - 1)) {
      expect(Math.min(...within(b, -1, 1).map((s) => s.achieved))).toBeLessThan(1);
      expect(within(b, 0, 3).some((s) => s.notice)).toBe(true);
    }
    // Between reports saying behind, none of simulated time may be lost. sent - simulated =
    // start + lag: lag >= 0 is the stepping of the report's tick and any backlog (at most 50 ms
    // by design), so the least value over the first and over the last 2 s of a stretch is the
    // start plus the least lag (~0); time dropped in between raises the end's: that rise is the
    // drift, which must stay within 50 ms (plus one 8 ms worker tick of timer jitter at each end)
    // over every stretch of at least 4 s the worker called kept up (two 2 s ends).
    const stretches: { sent: number; sim: number }[][] = [[]];
    for (const s of samples) {
      if (s.behind) stretches.push([]);
      else stretches[stretches.length - 1].push(s);
    }
    const least = (st: { sent: number; sim: number }[], from: number, to: number) =>
      Math.min(...st.filter((s) => s.sent >= from && s.sent <= to).map((s) => s.sent - s.sim));
    const measured = stretches
      .filter((st) => st.length > 1 && st[st.length - 1].sent - st[0].sent >= 4)
      .map((st) => {
        const first = st[0].sent;
        const last = st[st.length - 1].sent;
        return {
          wallSeconds: Math.round((last - first) * 1000) / 1000,
          simulatedSeconds: Math.round((st[st.length - 1].sim - st[0].sim) * 1000) / 1000,
          driftMs: Math.round((least(st, last - 2, last) - least(st, first, first + 2)) * 10000) / 10,
        };
      });
    recordMeasurement('clock', {
      plotsOpen: true,
      seconds: Math.round((samples[samples.length - 1].sent - samples[0].sent) * 10) / 10,
      reportsSayingBehind: behind.length,
      keptUp: measured,
    });
    console.log(
      `clock at 1x (worker's time): ${behind.length} of ${samples.length} reports said behind (the user was told); ` +
        (measured.length
          ? measured
              .map(
                (m) =>
                  `over ${m.wallSeconds.toFixed(1)} s kept up simulated time fell behind by ${m.driftMs} ms`,
              )
              .join('; ')
          : 'no stretch of 4 s kept up: the 50 ms bound was not measurable on this machine now'),
    );
    for (const m of measured) expect(Math.abs(m.driftMs)).toBeLessThan(50 + 16);
    // the plots followed the standing diver's recording all along; folded again for the next test
    expect(Number(await page.locator('.physics-plot[data-quantity="height"]').count())).toBe(0);
    expect(Number(await page.locator('.physics-plot').first().getAttribute('data-frames'))).toBeGreaterThan(
      500,
    );
    await page.locator('.physics-plots summary').click();
    expect(problems).toEqual([]);
  });

  it('a drag on the live diver pushes it: an arrow while dragging, the push on the timeline, the hash as in Node', async () => {
    const { page, problems } = await tabletPage();
    await pauseOnStart(page);
    // the gallery's 101A's take-off, then a push in its flight
    await pressPad(page, 'stand forward', 0.313, 0.864);
    expect(await started(page)).toBe(true);
    const presses = [
      { t: 0.324, label: 'crouch arms-up', x: 0.881, y: 0.144 },
      { t: 1.022, label: 'takeoff forward', x: 0.213, y: 0.925 },
    ];
    for (const [i, p] of presses.entries()) {
      await page.evaluate((t) => window.__ap!.stepTo(t), p.t);
      await pressPad(page, p.label, p.x, p.y);
      await page.waitForFunction((n) => window.__ap!.state().events.length === n, i + 2);
    }
    await page.evaluate(() => window.__ap!.stepTo(1.3));
    // the view has drawn the diver at 1.3 s
    await page.waitForFunction(() => Math.abs(window.__ap!.driver.view!.time - 1.3) < 0.01);
    // the chest's centre as drawn, in page pixels
    const at = await page.evaluate(() => {
      const view = window.__ap!.driver.view as unknown as {
        scene: { scene: import('three').Scene; camera: import('three').Camera };
      };
      const chest = view.scene.scene.getObjectByName('athlete')!.getObjectByName('chest')!;
      const p = chest.getWorldPosition(chest.position.clone()).project(view.scene.camera);
      const box = document.querySelector('canvas.scene-canvas')!.getBoundingClientRect();
      return { x: box.left + ((p.x + 1) / 2) * box.width, y: box.top + ((1 - p.y) / 2) * box.height };
    });
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 60, at.y - 10, { steps: 4 });
    const arrow = page.getByTestId('push-arrow');
    await expect.poll(() => arrow.isVisible()).toBe(true);
    const named = (await arrow.getAttribute('aria-label'))!;
    expect(named).toMatch(/^push on the \w+$/);
    await page.mouse.up();
    await expect.poll(() => arrow.count()).toBe(0);
    await page.waitForFunction(() => window.__ap!.state().pushes.length === 1, null, { timeout: 10_000 });
    const push = (await sessionState(page)).pushes[0];
    expect(`push on the ${push.link}`).toBe(named);
    expect(push.t).toBeCloseTo(1.3, 6);
    // N s: a drag of 60 px at the body, within a hand's push
    expect(Math.hypot(...push.impulse)).toBeGreaterThan(1);
    expect(Math.hypot(...push.impulse)).toBeLessThanOrEqual(MAX_PUSH_IMPULSE);
    // on to the end (in the water), then on the timeline
    await page.evaluate(() => window.__ap!.driver.run());
    await waitForStatus(page, 'finished', 60_000);
    const live = (await sessionState(page)).report!.trajectoryHash;
    await waitForRecording(page);
    const o = await page.evaluate(() => window.__ap!.offline());
    expect(o.pushes).toEqual([push]);
    expect(await page.locator('.push-marker').count()).toBe(1);
    expect(await page.locator('.push-marker').getAttribute('aria-label')).toMatch(
      /^push on the \w+, \d+\.\d N s at 1\.300 s$/,
    );
    const replayed = (await sessionState(page)).report!.trajectoryHash;
    const s = await sessionState(page);
    const doc = parseMotionJson(
      JSON.stringify({ version: 3, ...s.setting, events: o.history.present, pushes: o.pushes, meta: {} }),
    );
    const node = simulateMotion(doc).report.trajectoryHash;
    expect(replayed).toBe(live);
    expect(node).toBe(live);
    expect(problems).toEqual([]);
  });

  it('a pad pressed by touch (a tablet) gets the point touched', async () => {
    // (the last on the tablet page: the touch emulation stays on)
    const { page, problems } = await tabletPage();
    const cdp = await browser.context.newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 5 });
    const box = (await pad(page, 'stand backward').boundingBox())!;
    // the pad's points fill the box PAD_INSET_PX inside its edges
    const m = PAD_INSET_PX;
    const touch = {
      x: box.x + m + 0.25 * (box.width - 2 * m),
      y: box.y + m + (1 - 0.8) * (box.height - 2 * m),
    };
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [touch] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await waitForStatus(page, 'running');
    const first = (await sessionState(page)).events[0];
    expect(first.action).toBe('stand-backward');
    expect(first.x).toBeCloseTo(0.25, 2);
    expect(first.y).toBeCloseTo(0.8, 2);
    expect(problems).toEqual([]);
    await cdp.detach();
  });
});
