/**
 * Headless Chromium for the browser tests: finds the executable (CHROMIUM_PATH, /usr/bin/chromium,
 * /usr/bin/chromium-browser; scripts/ensure-chromium.sh installs Debian's if none), launches it
 * with a fresh profile on the software WebGL renderer, and collects each page's console errors
 * and warnings.
 */
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll } from 'vitest';
import { chromium, type BrowserContext, type Page } from 'playwright-core';

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--headless=new',
  '--disable-gpu',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export function chromiumPath(): string {
  const candidates = [process.env.CHROMIUM_PATH, '/usr/bin/chromium', '/usr/bin/chromium-browser'];
  const found = candidates.find((c): c is string => !!c && existsSync(c));
  if (!found) throw new Error('Chromium not found: run scripts/ensure-chromium.sh or set CHROMIUM_PATH');
  return found;
}

export interface Browser {
  readonly context: BrowserContext;
  close(): Promise<void>;
}

export async function launchChromium(): Promise<Browser> {
  const profile = mkdtempSync(join(tmpdir(), 'ap-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath(),
    headless: false, // the headless mode is chosen by --headless=new in the arguments
    args: CHROMIUM_ARGS,
    viewport: { width: 1024, height: 768 },
  });
  return {
    context,
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * One browser for a test file: launched before its tests and closed after them. Its context is
 * there once the tests run.
 */
export function browserForFile(): { readonly context: BrowserContext } {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });
  return {
    get context() {
      if (!browser) throw new Error('the browser is launched before the tests run');
      return browser.context;
    },
  };
}

/**
 * Chromium's own performance note when, with --disable-gpu, the compositor reads every WebGL frame
 * back to the CPU (software compositing of the software-rendered canvas): a property of the test
 * browser's set-up, not of the page, and absent with GPU compositing.
 */
const SOFTWARE_COMPOSITING_NOTE =
  /GL Driver Message \(OpenGL, Performance, .*\): GPU stall due to ReadPixels/;

/** Console errors and warnings, uncaught page errors and failed requests of a page, as they happen. */
export function collectProblems(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() !== 'error' && m.type() !== 'warning') return;
    if (!SOFTWARE_COMPOSITING_NOTE.test(m.text())) problems.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) =>
    problems.push(`request failed: ${r.url()} ${r.failure()?.errorText ?? ''}`),
  );
  return problems;
}
