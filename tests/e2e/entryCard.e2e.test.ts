/**
 * The result card's entry in headless Chromium, for the back dive a new user makes on 5 m (stand
 * backward, crouch arms down, take off backward, straight extension), opened from a share link:
 * the card names exactly one angle at first contact and one through the water, each the report's
 * own number in the shared words (src/sports/diving/analysis/entryWords.ts), any other degree figure on it is a
 * limit of the one verdict, which is the report's; and the card says the dive was not a real
 * takeoff, as the report's takeoff analysis finds.
 */
import { afterAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserForFile } from './browser';
import { openApp, waitForRecording } from './appPage';
import { expectJudgesScore } from './judgesScore';
import { RESULTS_DIR } from './measurements';
import { encodeMotionLink } from '../../src/motion/link';
import type { MotionDocument } from '../../src/motion/document';
import type { MotionReport } from '../../src/sports/diving/analysis/report';
import {
  ACCEPTABLE_CONTACT_ANGLE,
  ACCEPTABLE_WATER_ANGLE,
} from '../../src/sports/diving/analysis/entryVerdict';
import {
  ENTRY_LABELS,
  ENTRY_LIMITS,
  contactText,
  maxText,
  verdictText,
  waterText,
} from '../../src/sports/diving/analysis/entryWords';

const url = inject('appUrl');
const browser = browserForFile();

/** The new user's back dive, 5 m, as the issue gives it. */
const BACK_DIVE: MotionDocument = {
  version: 3,
  sport: 'diving',
  environment: { platform: 5 },
  events: [
    { t: 0, action: 'stand-backward', x: 0.2, y: 0.6 },
    { t: 0.4, action: 'crouch-arms-down', x: 0.1, y: 0.25 },
    { t: 0.9, action: 'takeoff-backward', x: 0.3, y: 0.75 },
    { t: 1.75, action: 'straight-extend', x: 0.5, y: 0.5 },
  ],
  meta: { title: "a new user's back dive" },
};

/**
 * The back dive opened from its share link, its card on screen: once for the file (both tests only
 * read the card), closed after them.
 */
let opened: Promise<{ page: Page; problems: string[]; report: MotionReport }> | undefined;
const openBackDive = () => (opened ??= openBackDiveNow());
afterAll(async () => {
  await (await opened?.catch(() => undefined))?.page.close();
});

async function openBackDiveNow(): Promise<{ page: Page; problems: string[]; report: MotionReport }> {
  const { page, problems } = await openApp(
    browser.context,
    `${url}#${encodeMotionLink(BACK_DIVE)}`,
    1280,
    800,
  );
  await waitForRecording(page);
  const report = await page.evaluate(() => window.__ap!.state().report as MotionReport);
  await page.getByRole('region', { name: 'result' }).waitFor();
  return { page, problems, report };
}

/** The card's value beside a label (exactly one such label on it). */
async function valueOf(page: Page, label: string): Promise<string> {
  const card = page.getByRole('region', { name: 'result' });
  const terms = card.locator('dt', { hasText: label });
  expect(await terms.count(), `labels "${label}"`).toBe(1);
  return (await terms.locator('xpath=following-sibling::dd').textContent())!;
}

describe("the result card's entry", () => {
  it('shows one angle at first contact and one through the water, the report’s, and one verdict', async () => {
    const { page, problems, report } = await openBackDive();
    expect(report.entryAngle).not.toBeNull();
    expect(report.entryRmsAngle).not.toBeNull();
    const card = page.getByRole('region', { name: 'result' });

    const contact = await valueOf(page, ENTRY_LABELS.contact);
    const water = await valueOf(page, ENTRY_LABELS.water);
    const max = await valueOf(page, ENTRY_LABELS.max);
    expect(contact).toBe(contactText(report.entryAngle, report.entryContactSense));
    expect(water).toBe(waterText(report.entryRmsAngle, report.entrySense));
    expect(max).toBe(maxText(report.entryMaxAngle));
    // the numbers are the report's: the contact angle, sqrt(C) in degrees
    const deg = (text: string) => Number(text.match(/^([\d.]+)°/)![1]);
    expect(Math.abs(deg(contact) - report.entryAngle!)).toBeLessThanOrEqual(0.5);
    expect(Math.abs(deg(water) - (Math.sqrt(report.entryCost!) * 180) / Math.PI)).toBeLessThanOrEqual(0.5);
    // the old unnamed "entry angle" and a pose-derived "N° past vertical" are gone
    expect(await card.locator('dt', { hasText: /^entry angle$/ }).count()).toBe(0);
    expect(await card.textContent()).not.toMatch(/\d° (past|before) vertical/);

    // one verdict, the report's, in its words; every other degree figure on the card is one of its limits
    const verdict = card.getByTestId('entry-verdict');
    expect(await verdict.getAttribute('data-verdict')).toBe(report.entryVerdict);
    expect(await verdict.textContent()).toBe(verdictText(report.entryVerdict!));
    const shown = new Set([contact, water, max].map(deg));
    // the judges' score says the entry in the same words; its other degrees are the flight's shape
    const score = card.getByTestId('judges-score');
    expect(await score.locator('tr[data-element="entry"] td').first().textContent()).toBe(
      `${contact} at first contact, ${water} through the water`,
    );
    const scoreText = (await score.textContent())!;
    const figures = [...(await card.textContent())!.replace(scoreText, '').matchAll(/([\d.]+)°/g)].map((m) =>
      Number(m[1]),
    );
    for (const f of figures) expect(shown.has(f) || ENTRY_LIMITS.includes(f), `${f}° on the card`).toBe(true);
    // the first contact is not clean-looking while the water says otherwise: one verdict from both
    if (report.entryRmsAngle! > ACCEPTABLE_WATER_ANGLE || report.entryAngle! > ACCEPTABLE_CONTACT_ANGLE)
      expect(['clean', 'acceptable']).not.toContain(report.entryVerdict);
    await card.screenshot({ path: `${RESULTS_DIR}/entry-card.png` });
    expect(problems).toEqual([]);
  });

  it('says the dive was not a real takeoff, as the report’s takeoff analysis finds', async () => {
    const { page, problems, report } = await openBackDive();
    const problem = report.takeoff?.problem;
    expect(problem).toMatch(/^not a real takeoff: /);
    const wrong = page.getByRole('region', { name: 'result' }).getByRole('list', { name: 'what went wrong' });
    // said once in the list (the report's problem is the same words, not said twice)
    expect(await wrong.getByText(problem!, { exact: true }).count()).toBe(1);
    const items = await wrong.locator('li').allTextContents();
    expect(items.filter((t) => t.includes('not a real takeoff'))).toHaveLength(1);
    // a dive that is none is a failed dive to the judges: 0 from each
    await expectJudgesScore(page.getByRole('region', { name: 'result' }), report);
    expect(problems).toEqual([]);
  });
});
