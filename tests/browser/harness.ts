// What every page test shares: the Chromium launcher and a page that records console problems and uncaught errors.
import { cpus, loadavg } from 'node:os';
import type { Browser, BrowserContextOptions, Page } from 'playwright-core';
export { launchChromium, chromiumPath, CHROMIUM_FLAGS } from './chromium.ts';

export interface WatchedPage {
  page: Page;
  /** console.error / console.warning texts and uncaught page errors, in order. */
  problems: string[];
  close(): Promise<void>;
}

/** Opens a page in a fresh context and records every console error or warning and every uncaught error. */
export async function openPage(browser: Browser, url: string, options: BrowserContextOptions = {}): Promise<WatchedPage> {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 }, ...options });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`uncaught: ${error.message}`));
  await page.goto(url, { waitUntil: 'load' });
  return { page, problems, close: () => context.close() };
}

/** Scrolls the whole document top to bottom in viewport steps, waiting a frame or two at each step. */
export async function scrollThrough(page: Page, stepPause = 120): Promise<void> {
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  const view = await page.evaluate(() => window.innerHeight);
  for (let y = 0; y <= height; y += Math.max(200, Math.floor(view * 0.8))) {
    await page.evaluate((top) => window.scrollTo(0, top), y);
    await page.waitForTimeout(stepPause);
  }
  await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
  await page.waitForTimeout(stepPause);
}

/**
 * A time budget checked honestly on a shared machine. Timings mean little while other work loads the CPUs, so:
 * when the machine is quiet (1-minute load average below 0.5 per CPU) or TG_STRICT_TIMING=1, the budget itself
 * is the limit; otherwise the limit is `busyFactor` × the budget, which still catches a real regression, and the
 * message says so. `npm run bench:pages` measures the same budgets on demand and prints them against the peers.
 */
export function timeLimit(budget: number, busyFactor = 4): { limit: number; why: string } {
  const perCpu = loadavg()[0]! / Math.max(1, cpus().length);
  const strict = process.env.TG_STRICT_TIMING === '1' || perCpu < 0.5;
  return strict
    ? { limit: budget, why: `budget ${budget} (machine quiet: load ${perCpu.toFixed(2)} per CPU)` }
    : { limit: budget * busyFactor, why: `${busyFactor} × budget ${budget} (machine busy: load ${perCpu.toFixed(2)} per CPU; TG_STRICT_TIMING=1 forces the budget)` };
}
