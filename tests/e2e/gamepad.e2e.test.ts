/**
 * A dive made with a gamepad only (issue 15), in headless Chromium: a scripted gamepad stands in
 * for a real one (navigator.getGamepads overridden before the app loads, standard layout; the
 * page polls it as it would a real one). The hint appears; the face buttons' glyphs sit beside the
 * pads they press; the shoulders set the speed, Start pauses and resumes, the d-pad moves the
 * focus and the stick the point; the dive's five events are pressed with buttons at the points the
 * stick set. Offline, Start plays the recording and a face button inserts its pad's action at the
 * cursor, as a click would.
 */
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, pad, waitForRecording, waitForStatus } from './appPage';
import type { PadPoint } from '../../src/state/sessionStore';
import { RESULTS_DIR } from './measurements';

const url = inject('appUrl');
const browser = browserForFile();

interface ScriptedPad {
  axes: number[];
  buttons: { pressed: boolean; touched: boolean; value: number }[];
  timestamp: number;
}
declare global {
  interface Window {
    __pad?: ScriptedPad;
  }
}

/** a gamepad in the standard layout, connected from the start */
async function scriptedGamepad(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const gamepad = {
      id: 'Xbox Wireless Controller (STANDARD GAMEPAD Vendor: 045e Product: 0b13)',
      index: 0,
      connected: true,
      mapping: 'standard',
      timestamp: 0,
      axes: [0, 0, 0, 0],
      buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })),
    };
    window.__pad = gamepad;
    navigator.getGamepads = () => [gamepad as unknown as Gamepad, null, null, null];
  });
}

const A = 0;
const START = 9;
const LB = 4;
const RB = 5;
const DPAD_LEFT = 14;
const DPAD_RIGHT = 15;

/** Resolves after `n` animation frames of the page (the app polls the gamepad once a frame). */
const frames = (page: Page, n: number) =>
  page.evaluate(
    (n) =>
      new Promise<void>((resolve) => {
        let left = n;
        const next = () => (--left <= 0 ? resolve() : requestAnimationFrame(next));
        requestAnimationFrame(next);
      }),
    n,
  );

/**
 * A button held for a few animation frames, then let go: held until the page has polled it (two
 * frames: a poll comes in each), and let go until the page has seen that too, however slow the
 * machine's frames are.
 */
async function tap(page: Page, button: number): Promise<void> {
  await page.evaluate((b) => {
    window.__pad!.buttons[b] = { pressed: true, touched: true, value: 1 };
  }, button);
  await frames(page, 2);
  await page.evaluate((b) => {
    window.__pad!.buttons[b] = { pressed: false, touched: false, value: 0 };
  }, button);
  await frames(page, 2);
}

const focus = (page: Page) => page.evaluate(() => window.__ap!.gamepad().focus);

/** Pushes the stick towards `target` on the pad in focus until the point gets there (one axis at a time). */
async function steer(page: Page, target: PadPoint): Promise<PadPoint> {
  for (const axis of ['x', 'y'] as const) {
    const at = () =>
      page.evaluate((a) => {
        const g = window.__ap!.gamepad();
        const p = g.points[g.focus!] ??
          window.__ap!.state().lastPressed[g.focus as never] ?? { x: 0.5, y: 0.5 };
        return p[a];
      }, axis);
    const start = await at();
    const sign = target[axis] > start ? 1 : -1;
    if (Math.abs(target[axis] - start) < 0.02) continue;
    // stick y is down, the pad's y up
    await page.evaluate(
      ([a, s]) => {
        window.__pad!.axes = a === 'x' ? [s as number, 0, 0, 0] : [0, -(s as number), 0, 0];
      },
      [axis, sign] as const,
    );
    // to a pad's edge: pushed until the point is on it (the stick's steps need not land there)
    const edge = target[axis] === 0 || target[axis] === 1;
    await expect
      .poll(async () => sign * ((await at()) - target[axis]), { timeout: 10_000, interval: 5 })
      .toBeGreaterThanOrEqual(edge ? 0 : -0.005);
    await page.evaluate(() => {
      window.__pad!.axes = [0, 0, 0, 0];
    });
  }
  return page.evaluate(() => {
    const g = window.__ap!.gamepad();
    return g.points[g.focus!];
  });
}

/** When a gamepad press was made: what pressAt saw in the page. */
interface PressSeen {
  /** animation frames from the button going down to the press sent (the app polls once a frame) */
  frames: number;
  /** the newest simulated time the page had when the press was sent */
  sentAfter: number;
  /** the simulated time of the first clock report after the event was applied */
  reportedAfter: number;
}

/**
 * Waits for the dive's simulated time to reach t, then presses A (the pad in focus): watched in
 * the page itself, so a loaded machine's round trips to the test add no delay to the press. It
 * counts the animation frames until the app sends the press (a wrapper on the driver's press: test
 * instrumentation only) and the clock around it, to place the event's time without a wall clock.
 */
async function pressAt(page: Page, t: number, events: number): Promise<PressSeen> {
  const seen = await page.evaluate(
    ([time, button, n]) =>
      new Promise<PressSeen>((resolve) => {
        const ap = window.__ap!;
        let frames = 0;
        let down = false;
        let sentAfter: number | null = null;
        let sentFrames = 0;
        const counting = () => {
          frames++;
          if (down && sentAfter === null) requestAnimationFrame(counting);
        };
        const driver = ap.driver as unknown as { press: (...a: unknown[]) => Promise<void> };
        const original = driver.press;
        driver.press = function (...a: unknown[]) {
          if (down && sentAfter === null) {
            sentAfter = ap.state().stats?.time ?? 0;
            sentFrames = frames;
            delete (driver as { press?: unknown }).press;
          }
          return original.apply(this, a);
        };
        const off = ap.store.subscribe((s) => {
          if (down || (s.stats?.time ?? 0) < time) return;
          off();
          down = true;
          window.__pad!.buttons[button] = { pressed: true, touched: true, value: 1 };
          requestAnimationFrame(counting);
          // let go once the press is sent and a frame more has polled
          const release = () => {
            if (sentAfter === null) return void requestAnimationFrame(release);
            requestAnimationFrame(() => {
              window.__pad!.buttons[button] = { pressed: false, touched: false, value: 0 };
            });
          };
          requestAnimationFrame(release);
          // the first clock report after the event is in
          const offClock = ap.client.on('clock', (m) => {
            if (ap.state().events.length < n) return;
            offClock();
            resolve({ frames: sentFrames, sentAfter: sentAfter!, reportedAfter: m.stats.time });
          });
        });
      }),
    [t, A, events] as const,
  );
  await expect.poll(() => page.evaluate(() => window.__ap!.state().events.length)).toBe(events);
  return seen;
}

/** Advances the paused dive's clock to simulated time t (exactly, by the test hook). */
const stepTo = (page: Page, t: number) => page.evaluate((t) => window.__ap!.stepTo(t), t);

/** Taps the d-pad `button` until `action` is in focus (at most `most` taps, which a test may state exactly). */
async function focusOn(page: Page, action: string, button: number, most = 11): Promise<void> {
  for (let i = 0; i < most && (await focus(page)) !== action; i++) await tap(page, button);
  expect(await focus(page)).toBe(action);
}

async function paused(page: Page, yes: boolean): Promise<void> {
  await tap(page, START);
  await expect.poll(() => page.evaluate(() => window.__ap!.state().status)).toBe(yes ? 'paused' : 'running');
}

describe('a gamepad in a browser', () => {
  it('makes a dive with the stick and the buttons only, live, and edits it offline', async () => {
    const { page, problems } = await openApp(browser.context, url, 1024, 768, { init: scriptedGamepad });
    const hint = page.getByTestId('gamepad-hint');
    await expect.poll(() => hint.textContent()).toMatch(/^Gamepad connected \(Xbox Wireless Controller/);
    // a diver standing ready takes only the stands: A and B sit beside them
    await expect.poll(() => focus(page)).toBe('stand-forward');
    expect(await pad(page, 'stand forward').getByTestId('pad-glyph').textContent()).toBe('A');
    expect(await pad(page, 'stand backward').getByTestId('pad-glyph').textContent()).toBe('B');
    expect(await pad(page, 'pike').getByTestId('pad-glyph').count()).toBe(0);
    await page.screenshot({ path: `${RESULTS_DIR}/gamepad-ready.png` });

    // the left shoulder three times: 1x -> 0.5x -> 0.25x -> 0.1x
    for (let i = 0; i < 3; i++) await tap(page, LB);
    expect(await page.evaluate(() => window.__ap!.state().speed)).toBe(0.1);

    // stand forward at the far right of its pad, a little up; A starts the dive
    const stand = await steer(page, { x: 1, y: 0.6 });
    expect(stand.x).toBe(1);
    await tap(page, A);
    await waitForStatus(page, 'running');
    await paused(page, true);
    // the d-pad to crouch arms-up, its point, then A at 0.46 s
    await focusOn(page, 'crouch-arms-up', DPAD_RIGHT);
    const crouch = await steer(page, { x: 0.8, y: 0 });
    // (the paused clock stepped to 0.1 s before the press, which runs at 0.1x: 1 s of wall time)
    await stepTo(page, 0.36);
    await paused(page, false);
    const pressed = [await pressAt(page, 0.46, 2)];
    // takeoff forward, further on, at the top of its pad, at 0.826 s
    await paused(page, true);
    await focusOn(page, 'takeoff-forward', DPAD_RIGHT);
    const takeoff = await steer(page, { x: 0.7, y: 1 });
    await stepTo(page, 0.726);
    await paused(page, false);
    pressed.push(await pressAt(page, 0.826, 3));
    // once in the air the takeoffs cannot be pressed: the focus moves on to the pike by itself
    await paused(page, true);
    await expect.poll(() => focus(page)).toBe('pike');
    const pike = await steer(page, { x: 0, y: 0.06 });
    await paused(page, false);
    pressed.push(await pressAt(page, 0.923, 4));
    // back round the pressable pads, past go limp (the last pad), to straight extend, at 2.216 s
    await paused(page, true);
    await focusOn(page, 'straight-extend', DPAD_LEFT, 2);
    const extend = await steer(page, { x: 0.2, y: 0.02 });
    await stepTo(page, 2.116);
    await paused(page, false);
    pressed.push(await pressAt(page, 2.216, 5));
    // the right shoulder back to 1x for the rest of the dive
    for (let i = 0; i < 3; i++) await tap(page, RB);
    expect(await page.evaluate(() => window.__ap!.state().speed)).toBe(1);
    await waitForStatus(page, 'finished', 120_000);

    const { events, report: sportReport } = await page.evaluate(() => window.__ap!.state());
    const report = sportReport as MotionReport | null;
    expect(events.map((e) => e.action)).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'takeoff-forward',
      'pike',
      'straight-extend',
    ]);
    // each at the point the stick set on its pad (pushed to the pad's edges where asked)
    const points = events.map(({ x, y }) => ({ x, y }));
    expect(points).toEqual([stand, crouch, takeoff, pike, extend]);
    expect([stand.x, crouch.y, takeoff.y, pike.x]).toEqual([1, 0, 1, 0]);
    // the times the buttons were pressed at: at or after each one asked for, late by what the page
    // needs to poll the gamepad and send the press: sent at the first or second poll (animation
    // frame) after the button went down, and applied at the running clock's time then, between the
    // newest time the page had when sending and the first clock report after (counted in frames and
    // the worker's own clock, not in wall time: a loaded machine's slow frames do not fail it)
    for (const [i, t] of [0.46, 0.826, 0.923, 2.216].entries()) {
      expect(events[i + 1].t).toBeGreaterThanOrEqual(t);
      expect(pressed[i].frames, `press ${i + 2}: frames until sent`).toBeLessThanOrEqual(1);
      expect(events[i + 1].t).toBeGreaterThanOrEqual(pressed[i].sentAfter);
      expect(events[i + 1].t).toBeLessThanOrEqual(pressed[i].reportedAfter);
    }
    // a dive that somersaults, whatever its worth: the points and times are the stick’s and the buttons’
    // (those of the gallery’s 105b.json, itself not yet re-authored for the driven takeoff)
    console.log(`gamepad dive: ${report?.code} ${report?.name}, entry ${report?.entryAngle?.toFixed(1)} deg`);
    expect(report?.somersaultDegrees).toBeGreaterThan(180);

    // offline: Start plays the recording and pauses it; A on the focused pad inserts at the cursor
    await waitForRecording(page);
    await tap(page, START);
    expect(await page.evaluate(() => window.__ap!.offline().playing)).toBe(true);
    await tap(page, START);
    expect(await page.evaluate(() => window.__ap!.offline().playing)).toBe(false);
    await page.evaluate(() => window.__ap!.refiner.seek(1.2));
    // every pad can be pressed offline; the focus moves from straight extend back to tuck
    await focusOn(page, 'tuck', DPAD_LEFT, 3);
    await tap(page, A);
    await waitForRecording(page);
    const offline = await page.evaluate(() => window.__ap!.offline().history.present);
    expect(offline.map((e) => e.action)).toEqual([
      'stand-forward',
      'crouch-arms-up',
      'takeoff-forward',
      'pike',
      'tuck',
      'straight-extend',
    ]);
    expect(offline[4].t).toBe(1.2);
    // the hint goes when dismissed
    await page.getByRole('button', { name: 'Dismiss' }).click();
    expect(await hint.count()).toBe(0);
    expect(problems).toEqual([]);
    await page.close();
  }, 300_000);
});
