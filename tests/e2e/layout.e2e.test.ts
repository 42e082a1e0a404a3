/**
 * Every screen size issue 12 names, checked with element boxes in headless Chromium: a phone upright
 * (390x844) and on its side (844x390), a 1024x768 tablet, a 1280x800 laptop, and a 1920x1080
 * projector in presentation mode. In the live mode and with a dive on the timeline and its result
 * card: the 3D view is at least 35 % of the screen's area (a phone's: 30 % of its height), no control
 * or overlay (HUD, inset, camera buttons, notices, result card) overlaps another, no label is cut
 * (inside the screen and inside every box that clips it), the timeline's labels do not overlap, and
 * in presentation mode every text is 28 px or more. In the side view the standing diver is at least
 * a fifth of the view's height. No pad's word breaks across lines; on a phone, aerials' sixteen
 * pads keep the view's share as diving's thirteen do.
 */
import { afterAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, waitForRecording, waitForView } from './appPage';
import { recordMeasurement, RESULTS_DIR } from './measurements';

const url = inject('appUrl');
const browser = browserForFile();

interface Size {
  readonly name: string;
  readonly width: number;
  readonly height: number;
  readonly phone: boolean;
  readonly present?: boolean;
}

const SIZES: readonly Size[] = [
  { name: 'phone portrait', width: 390, height: 844, phone: true },
  { name: 'phone landscape', width: 844, height: 390, phone: true },
  { name: 'tablet', width: 1024, height: 768, phone: false },
  { name: 'laptop', width: 1280, height: 800, phone: false },
  { name: 'desktop presentation', width: 1920, height: 1080, phone: false, present: true },
];

interface LayoutFindings {
  stage: { width: number; height: number };
  overlaps: string[];
  clipped: string[];
  smallText: string[];
}

/** What the page's boxes say (run in the page). */
function inspect(presentation: boolean): LayoutFindings {
  const name = (el: Element) => {
    const label = el.getAttribute('aria-label') ?? el.textContent?.trim().slice(0, 30) ?? '';
    return `${el.tagName.toLowerCase()}.${[...el.classList].join('.')} "${label}"`;
  };
  const shown = (el: Element) => {
    // a closed menu's items keep boxes in Chromium, though nothing of them is drawn
    const menu = el.closest('details');
    if (menu && !menu.open && !el.closest('summary')) return false;
    const r = el.getBoundingClientRect();
    const cs = getComputedStyle(el);
    return r.width > 0 && r.height > 0 && cs.visibility !== 'hidden' && !el.closest('.visually-hidden');
  };
  const box = (el: Element) => el.getBoundingClientRect();
  const stageBox = box(document.querySelector('.stage')!);

  // controls and the overlays over the view, each one box
  const boxes = [
    ...document.querySelectorAll(
      'button, summary, input:not([type="file"]), [role="slider"], a[href], .hud, .inset, .notice, .result-card, .camera-presets, .mode-badge, .guide-panel',
    ),
  ].filter(shown);
  const overlaps: string[] = [];
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i];
      const b = boxes[j];
      if (a.contains(b) || b.contains(a)) continue;
      const p = box(a);
      const q = box(b);
      const w = Math.min(p.right, q.right) - Math.max(p.left, q.left);
      const h = Math.min(p.bottom, q.bottom) - Math.max(p.top, q.top);
      if (w > 0.5 && h > 0.5) overlaps.push(`${name(a)} and ${name(b)}: ${w.toFixed(0)}x${h.toFixed(0)} px`);
    }
  // the timeline's labels, flat on their lanes
  const labels = [...document.querySelectorAll('.marker-label')].filter(shown);
  for (let i = 0; i < labels.length; i++)
    for (let j = i + 1; j < labels.length; j++) {
      const p = box(labels[i]);
      const q = box(labels[j]);
      if (
        Math.min(p.right, q.right) > Math.max(p.left, q.left) &&
        Math.min(p.bottom, q.bottom) > Math.max(p.top, q.top)
      )
        overlaps.push(`timeline labels ${name(labels[i])} and ${name(labels[j])}`);
    }

  // every label: on the screen, and inside each box that clips it (a scrolled box shows it by scrolling)
  const texts = [
    ...document.querySelectorAll(
      'button, summary, label, .pad-label, .pad-axes span, .hud dt, .hud dd, .result-card h2, .result-card dt, .result-card dd, .verdict, .marker-label, .mode-badge, .palette-mode, .timeline-status, .inset-title, .notice, .guide-panel p, .pad-mark-label',
    ),
  ].filter(shown);
  const clipped: string[] = [];
  const vw = document.documentElement.clientWidth;
  const vh = document.documentElement.clientHeight;
  for (const el of texts) {
    if (el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).overflowX !== 'visible')
      clipped.push(`${name(el)} is cut at its own edge`);
    // walking out: each box that clips must hold it; a box that scrolls shows it when scrolled
    // to, so from there on it is that box that must be held
    let r: { left: number; top: number; right: number; bottom: number } = box(el);
    let cut: string | null = null;
    for (let a = el.parentElement; a && a !== document.body && !cut; a = a.parentElement) {
      const cs = getComputedStyle(a);
      if (cs.overflowX === 'visible' && cs.overflowY === 'visible') continue;
      const q = box(a);
      const scrollsY = /auto|scroll/.test(cs.overflowY) && a.scrollHeight > a.clientHeight + 1;
      const outX = r.left < q.left - 0.5 || r.right > q.right + 0.5;
      const outY = r.top < q.top - 0.5 || r.bottom > q.bottom + 0.5;
      if (outX || (outY && !scrollsY)) cut = `${name(el)} is cut by ${name(a)}`;
      else if (outY) r = q;
    }
    if (!cut && (r.left < -0.5 || r.top < -0.5 || r.right > vw + 0.5 || r.bottom > vh + 0.5))
      cut = `${name(el)} leaves the screen`;
    if (cut) clipped.push(cut);
  }
  // a pad's words may wrap between them but not break inside one (a narrow pad's safety net)
  for (const el of document.querySelectorAll('.pad-label')) {
    if (!shown(el) || !el.firstChild) continue;
    const text = el.textContent ?? '';
    for (const m of text.matchAll(/[^\s-]+-?/g)) {
      const range = document.createRange();
      range.setStart(el.firstChild, m.index);
      range.setEnd(el.firstChild, m.index + m[0].length);
      const lines = new Set([...range.getClientRects()].map((r) => Math.round(r.top)));
      if (lines.size > 1) clipped.push(`${name(el)}: "${m[0]}" breaks across lines`);
    }
  }

  const smallText: string[] = [];
  if (presentation) {
    const all = [...document.querySelectorAll('.topbar *, .stage *, .timeline *')].filter(shown);
    for (const el of all) {
      const own = [...el.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim());
      const size = parseFloat(getComputedStyle(el).fontSize);
      if (own && size < 28) smallText.push(`${name(el)}: ${size} px`);
    }
  }
  return { stage: { width: stageBox.width, height: stageBox.height }, overlaps, clipped, smallText };
}

async function check(page: Page, size: Size, state: string): Promise<LayoutFindings> {
  const found = await page.evaluate(inspect, !!size.present);
  const area = (found.stage.width * found.stage.height) / (size.width * size.height);
  const share = size.phone ? found.stage.height / size.height : area;
  expect(share, `${size.name}, ${state}: the 3D view's share`).toBeGreaterThanOrEqual(
    size.phone ? 0.3 : 0.35,
  );
  expect(found.overlaps, `${size.name}, ${state}: overlaps`).toEqual([]);
  expect(found.clipped, `${size.name}, ${state}: cut labels`).toEqual([]);
  expect(found.smallText, `${size.name}, ${state}: small text`).toEqual([]);
  return found;
}

/**
 * Waits for the page to settle at its size: the 3D view drawn again after a resize (`framesBefore`:
 * the frames drawn before it), no CSS animation or transition running, and two more frames laid out.
 */
async function settled(page: Page, framesBefore: number | null): Promise<void> {
  if (framesBefore !== null)
    await page.waitForFunction((n) => window.__ap!.framesDrawn() > n, framesBefore, { polling: 20 });
  await page.waitForFunction(() => document.getAnimations().every((a) => a.playState !== 'running'), null, {
    polling: 50,
  });
  await page.evaluate(
    () => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))),
  );
}

/** Resizes the page to `size` (the view is drawn again at the new size) and waits for it to settle. */
async function resizeTo(page: Page, size: Size): Promise<void> {
  const current = page.viewportSize();
  if (current?.width === size.width && current.height === size.height) return settled(page, null);
  const frames = await page.evaluate(() => window.__ap!.framesDrawn());
  await page.setViewportSize({ width: size.width, height: size.height });
  await settled(page, frames);
}

/**
 * The live mode at every size, then a dive on the timeline (its result card on screen, paused at its
 * end) at every size: one page per mode (the presentation mode's own, opened by its address),
 * resized from one size to the next as a window is, instead of a fresh page and dive per size.
 */
describe('layouts', () => {
  const normal = SIZES.filter((s) => !s.present);
  const present = SIZES.filter((s) => s.present);
  const found = new Map<string, { live?: LayoutFindings['stage']; dive?: LayoutFindings['stage'] }>();
  const pages: { page: Page; problems: string[] }[] = [];
  afterAll(async () => {
    for (const { page } of pages) await page.close();
  });

  for (const [group, presentation] of [
    [normal, ''],
    [present, '&present=1'],
  ] as const) {
    let app: { page: Page; problems: string[] } | undefined;
    for (const size of group)
      it(`${size.name} ${size.width}x${size.height}, live: the view large, nothing overlapping, no label cut`, async () => {
        if (!app) {
          app = await openApp(browser.context, `${url}?x=1${presentation}`, size.width, size.height);
          pages.push(app);
          await waitForView(app.page);
        }
        const { page, problems } = app;
        await resizeTo(page, size);
        const live = await check(page, size, 'live');
        if (!size.present) {
          // the side view frames the standing diver readably
          const diver = await page.evaluate(() => window.__ap!.athleteHeightInView());
          expect(diver, `${size.name}: the diver's height in the view`).toBeGreaterThanOrEqual(0.2);
          recordMeasurement(`layout-${size.width}x${size.height}-diver`, diver);
        }
        found.set(size.name, { live: live.stage });
        expect(problems).toEqual([]);
      });
    if (!presentation)
      it('phone portrait and landscape, live on aerials: its sixteen pads (B.2, go limp and the tilt), the view large, no label cut', async () => {
        if (!app) throw new Error('the live mode was not opened');
        const { page, problems } = app;
        await page.getByRole('group', { name: 'sport' }).getByRole('button', { name: 'aerials' }).click();
        await page.waitForFunction(() => document.querySelectorAll('.pads .pad').length === 16);
        for (const size of group.filter((s) => s.phone)) {
          await resizeTo(page, size);
          const live = await check(page, size, 'live on aerials');
          recordMeasurement(`layout-${size.width}x${size.height}-aerials`, live.stage);
        }
        expect(problems).toEqual([]);
      });
    let dived = false;
    for (const size of group)
      it(`${size.name} ${size.width}x${size.height}, a dive on the timeline: the view large, nothing overlapping, no label cut`, async () => {
        if (!app) throw new Error('the live mode was not opened');
        const { page, problems } = app;
        if (!dived) {
          // a dive on the timeline, its result card on screen (paused at its end)
          await page.goto(`${url}?demo=101a&autoplay=0${presentation}`);
          await waitForRecording(page);
          await page.evaluate(() => window.__ap!.refiner.seek(window.__ap!.offline().duration));
          await page.getByRole('region', { name: 'result' }).waitFor();
          dived = true;
        }
        await resizeTo(page, size);
        await page.waitForTimeout(300);
        const dive = await check(page, size, 'a dive on the timeline');
        await page.screenshot({ path: `${RESULTS_DIR}/layout-${size.width}x${size.height}.png` });
        recordMeasurement(`layout-${size.width}x${size.height}`, {
          live: found.get(size.name)?.live,
          dive: dive.stage,
        });
        expect(problems).toEqual([]);
      });
  }
});
