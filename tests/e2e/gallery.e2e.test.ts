/**
 * The gallery in headless Chromium: the top bar's Gallery button opens a dialog listing every dive
 * of public/motions/diving/gallery.json with its number, DD and a pose-strip thumbnail (the bad
 * entry marked, with its verdict); arrow keys move between the dives and Escape closes; a click on
 * 101B opens it through the opener and plays it from the start, the result card says 101B, the
 * trajectory is the manifest's (Node's hash), and the motion it replaced is in Recent. With aerials
 * chosen, the gallery is aerials': its jumps in a skier's words with their pose strips (the
 * thesis's twelve; any not authored would be marked so), and a jump's ?demo= link opens it in a fresh page
 * in aerials, on its kicker, to its code and the manifest's trajectory.
 */
import { describe, expect, inject, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { browserForFile } from './browser';
import { expectJudgesScore } from './judgesScore';
import { openApp, sessionState, waitForRecording, waitForStatus, waitForView } from './appPage';
import { recordMeasurement } from './measurements';
import { readManifest } from '../../src/ui/gallery/galleryManifest';
import { DIVING_GALLERY_VIEW, type DivingGalleryEntry } from '../../src/ui/gallery/sports/diving';
import {
  AERIALS_GALLERY_VIEW,
  outcomeWords,
  type AerialsGalleryEntry,
} from '../../src/ui/gallery/sports/aerials';
import { AERIALS, THESIS_JUMPS } from '../../src/sports/aerials';
import { galleryDive } from './dives';

const url = inject('appUrl');
const diving = readManifest<DivingGalleryEntry>(
  JSON.parse(readFileSync('public/motions/diving/gallery.json', 'utf8')),
  'diving',
  DIVING_GALLERY_VIEW.check,
);
const manifest = { ...diving, dives: diving.entries };
const aerials = readManifest<AerialsGalleryEntry>(
  JSON.parse(readFileSync('public/motions/aerials/gallery.json', 'utf8')),
  'aerials',
  AERIALS_GALLERY_VIEW.check,
);
const motion101B = galleryDive('101b.json');
const browser = browserForFile();

describe('the gallery in a browser', () => {
  it('lists the dives with numbers, DDs and pose strips; one click loads and plays 101B, the previous motion kept in Recent', async () => {
    // the motion on the timeline before: 101A, opened as a demo
    const { page, problems } = await openApp(browser.context, `${url}?demo=101a`, 1280, 800);
    await waitForRecording(page);
    const dialog = page.getByRole('dialog', { name: /^Gallery/ });
    const opening = Date.now();
    await page.getByRole('button', { name: 'Gallery', exact: true }).click();
    const list = dialog.getByRole('list', { name: 'gallery dives' });
    await list.waitFor();
    recordMeasurement('galleryOpenMs', Date.now() - opening);

    // keyboard: the first dive has the focus, the arrows move between the dives, Escape closes
    expect(await page.evaluate(() => document.activeElement?.closest('li')?.dataset.code)).toBe(
      manifest.dives[0].code,
    );
    await page.keyboard.press('ArrowDown');
    expect(await page.evaluate(() => document.activeElement?.closest('li')?.dataset.code)).toBe(
      manifest.dives[1].code,
    );
    await page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden' });
    await page.getByRole('button', { name: 'Gallery', exact: true }).click();
    await list.waitFor();

    // every manifest entry, in order, with its number, name, DD and a thumbnail of its poses
    const rows = list.getByRole('listitem');
    expect(await rows.count()).toBe(manifest.dives.length);
    for (const [i, dive] of manifest.dives.entries()) {
      const row = rows.nth(i);
      expect(await row.getAttribute('data-code')).toBe(dive.code);
      const pick = row.locator('.gallery-pick');
      expect(await pick.getAttribute('aria-label')).toMatch(new RegExp(`^${dive.code} ${dive.name}, DD `));
      expect(await row.locator('.gallery-dd').textContent()).toBe(`DD ${dive.dd!.toFixed(1)}`);
      const strip = row.getByRole('img');
      expect(await strip.getAttribute('data-poses')).toBe(String(dive.poses.length));
      expect(await strip.locator('line').count()).toBe(dive.poses.length * manifest.figure.bones.length);
      const box = await strip.boundingBox();
      expect(box!.width).toBeGreaterThan(100);
      expect(await row.getByRole('link').getAttribute('href')).toMatch(new RegExp(`\\?demo=${dive.demo}$`));
      expect(await row.locator('.gallery-badge').count()).toBe(dive.bad ? 1 : 0);
      if (dive.bad === 'entry')
        expect(await row.locator('.gallery-verdict').textContent()).toBe(dive.verdict);
      if (dive.takeoff) expect(await row.locator('.gallery-takeoff').textContent()).toBe(dive.takeoff);
    }
    await page.screenshot({ path: 'test-results/gallery.png' });

    // a dive's short link, copied
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], {
      origin: new URL(url).origin,
    });
    const row101B = list.locator('li[data-code="101B"]').first();
    await row101B.getByRole('button', { name: 'copy the link to 101B' }).click();
    await expect.poll(() => row101B.getByRole('status').textContent()).toBe('copied');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(`${url}?demo=101b`);

    // one click on 101B: opened through the opener, resimulated and played from the start
    await list.getByRole('button', { name: /^101B forward dive pike, DD 1\.3, 5 m/ }).click();
    await dialog.waitFor({ state: 'hidden' });
    await expect
      .poll(() => page.evaluate(() => window.__ap!.offline().history.present), { timeout: 60_000 })
      .toEqual(motion101B.events);
    await waitForRecording(page);
    await expect
      .poll(() => page.evaluate(() => window.__ap!.refiner.playhead.time), { timeout: 10_000 })
      .toBeGreaterThan(0.2);
    expect(await page.getByRole('region', { name: 'result' }).getByTestId('motion-code').textContent()).toBe(
      '101B',
    );
    const hash = await page.evaluate(() => window.__ap!.state().report?.trajectoryHash);
    expect(hash).toBe(manifest.dives.find((d) => d.code === '101B' && !d.bad)!.trajectoryHash);
    // the judges' score of the dive, by diving's panel (src/sports/diving/judging.ts)
    await expectJudgesScore(
      page.getByRole('region', { name: 'result' }),
      (await page.evaluate(() => window.__ap!.state().report))!,
    );

    // the motion it replaced is in Recent
    await page.getByText(/^Recent \(\d+\)$/).click();
    expect(await page.getByRole('button', { name: /^101A forward dive straight, 5 m/ }).count()).toBe(1);
    expect(problems).toEqual([]);
    await page.close();
  });

  it("with aerials chosen lists aerials' jumps and the ones not authored yet; a jump's demo link opens it in aerials on its kicker", async () => {
    const { page, problems } = await openApp(browser.context, url, 1280, 800);
    await waitForView(page);
    await page.getByRole('group', { name: 'sport' }).getByRole('button', { name: 'aerials' }).click();
    await waitForStatus(page, 'ready');
    const dialog = page.getByRole('dialog', { name: "Gallery: the thesis's aerial jumps" });
    const opening = Date.now();
    await page.getByRole('button', { name: 'Gallery', exact: true }).click();
    const list = dialog.getByRole('list', { name: 'gallery jumps' });
    await list.waitFor();
    recordMeasurement('aerialsGalleryOpenMs', Date.now() - opening);
    expect(await dialog.getByRole('list', { name: 'gallery dives' }).count()).toBe(0);

    // the jumps, in the slots' order, each in a skier's words with its pose strip and demo link
    const jumps = list.locator('li:has(.gallery-pick)');
    expect(aerials.entries.map((j) => j.file)).toEqual(AERIALS.gallery.slots.map((s) => s.file));
    expect(await jumps.count()).toBe(aerials.entries.length);
    for (const [i, jump] of aerials.entries.entries()) {
      const row = jumps.nth(i);
      expect(await row.getAttribute('data-code')).toBe(jump.code);
      const label = await row.locator('.gallery-pick').getAttribute('aria-label');
      expect(label).toMatch(new RegExp(`^${jump.code} ${jump.name.replace(/[()]/g, '\\$&')}, DD `));
      const outcome = outcomeWords(jump);
      expect(label).toContain(`${jump.kicker} kicker, ${outcome}, air ${jump.airTime!.toFixed(2)} s`);
      if (jump.bad) expect(label).toContain(`bad ${jump.bad}`);
      expect(label).toContain(`landing error ${jump.landingError!.toFixed(1)}° RMS`);
      const strip = row.getByRole('img');
      expect(await strip.getAttribute('data-poses')).toBe(String(jump.poses.length));
      expect(await strip.locator('line').count()).toBe(jump.poses.length * aerials.figure.bones.length);
      expect(await row.getByRole('link').getAttribute('href')).toBe(`${url}?demo=${jump.demo}`);
    }
    expect(await list.locator('li[data-code="bL"] .gallery-dd').textContent()).toBe('DD 2.05');
    // the jumps to come (none now: the thesis's twelve are all authored): listed, not broken, with nothing to open
    const pending = list.locator('li.gallery-pending');
    const unauthored = AERIALS.gallery.pending.filter(
      (code) => !aerials.entries.some((j) => j.code === code && !j.bad),
    );
    for (const code of THESIS_JUMPS)
      expect(await list.locator(`li[data-code="${code}"]`).count(), code).toBeGreaterThan(0);
    expect(await pending.count()).toBe(unauthored.length);
    for (const [i, code] of unauthored.entries()) {
      expect(await pending.nth(i).getAttribute('data-code')).toBe(code);
      expect(await pending.nth(i).textContent()).toContain('not authored yet');
      expect(await pending.nth(i).getByRole('link').count()).toBe(0);
    }
    await page.screenshot({ path: 'test-results/gallery-aerials.png' });
    const bpp = aerials.entries.find((j) => j.code === 'bPP')!;
    const href = await list.locator('li[data-code="bPP"]').getByRole('link').getAttribute('href');
    expect(problems).toEqual([]);
    await page.close();

    // the link in a fresh page: aerials on the big kicker, bPP on the result card, the manifest's trajectory
    const fresh = await openApp(browser.context, href!, 1280, 800);
    await waitForRecording(fresh.page);
    const card = fresh.page.getByRole('region', { name: 'result' });
    await card.waitFor({ timeout: 120_000 });
    expect(await card.getByTestId('motion-code').textContent()).toBe('bPP');
    const state = await sessionState(fresh.page);
    expect(state.setting).toEqual({ sport: 'aerials', environment: { kicker: bpp.kicker } });
    expect(state.report?.trajectoryHash).toBe(bpp.trajectoryHash);
    expect(fresh.problems).toEqual([]);
    await fresh.page.close();
  }, 300_000);
});
