// What every page test shares: the Chromium launcher and a page that records console problems and uncaught errors.
import { cpus, loadavg } from 'node:os';
import type { Browser, BrowserContextOptions, Page, Response } from 'playwright-core';
import type { DrawStats } from '../../src/scenes/draw/protocol.ts';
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
  await gotoPage(page, url);
  return { page, problems, close: () => context.close() };
}

/**
 * Opens `url` and waits for its load event and, on the chapter, until the chapter has laid itself out: from
 * DOMContentLoaded on it brings its blocks in a few at a time (src/app/reveal-boot.js), so a test that scrolls a
 * figure into view right after the load event could otherwise find that figure not laid out yet.
 */
export async function gotoPage(page: Page, url: string): Promise<Response | null> {
  const response = await page.goto(url, { waitUntil: 'load' });
  await chapterLaidOut(page);
  return response;
}

/** Opens figure `name` alone on the embed page of the site at `site` and waits until its 3-D view is live. */
export async function openFigure(page: Page, site: string, name: string, timeout = 60_000): Promise<void> {
  await gotoPage(page, `${site}embed.html#figure=${name}`);
  await page.waitForFunction(() => (document.querySelector('tg-figure') as unknown as { status?: string } | null)?.status === 'live', null, { timeout });
}

/** The page's (first) figure's setState(partial): whether it was taken. */
export function setFigureState(page: Page, partial: Record<string, unknown>): Promise<boolean> {
  return page.evaluate((p) => (document.querySelector('tg-figure') as unknown as { setState(p: unknown): boolean }).setState(p), partial);
}

/** Resolves once the chapter's sliced first layout is done (at once on any other page, or with the slicing off). */
export async function chapterLaidOut(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(
    () => !document.documentElement.classList.contains('tg-later') || document.documentElement.hasAttribute('data-tg-laid-out'),
    null,
    { timeout, polling: 50 },
  );
}

/**
 * An init script (context.addInitScript, before any page script, in every frame): counts the WebGL contexts the page
 * creates and loses, in `window.__gl = { created, lost }`, by wrapping getContext. Self-contained: it is serialized.
 */
export const COUNT_WEBGL_CONTEXTS = () => {
  const w = window as unknown as { __gl: { created: number; lost: number } };
  w.__gl = { created: 0, lost: 0 };
  const original = HTMLCanvasElement.prototype.getContext;
  const seen = new WeakSet<HTMLCanvasElement>();
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    const ctx = (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    if (ctx && /webgl/i.test(type) && !seen.has(this)) {
      seen.add(this);
      w.__gl.created++;
      this.addEventListener('webglcontextlost', () => w.__gl.lost++);
    }
    return ctx;
  } as typeof original;
};

/** What the page's draw thread reports (src/scenes/draw/protocol.ts DrawStats): the WebGL contexts it made and lost
 *  (the page's main thread makes none; COUNT_WEBGL_CONTEXTS counts those), the frames it drew, and the pixel ratio
 *  of the last one. */
export function drawStats(page: Page): Promise<DrawStats> {
  return page.evaluate(() => (window as unknown as { __tgRenderer: { stats(): Promise<DrawStats> } }).__tgRenderer.stats());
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
 * A time budget on a shared machine. Timings mean little while other work loads the CPUs, and `npm test` must
 * not turn red on a noisy neighbour, so by default the limit is `busyFactor` × the budget (more under heavy load,
 * in proportion to it): that still catches a real regression, and the message prints the budget and the load. With TG_STRICT_TIMING=1 (on a quiet machine)
 * the budget itself is the limit. `npm run bench:pages` measures the same budgets on demand.
 */
export function timeLimit(budget: number, busyFactor = 4): { limit: number; why: string } {
  const perCpu = loadavg()[0]! / Math.max(1, cpus().length);
  const load = `load ${perCpu.toFixed(2)} per CPU`;
  // Time slices shrink as the run queue grows: past ~1.5 per CPU the allowance grows with the load.
  const factor = Math.max(busyFactor, 1 + 2 * perCpu);
  return process.env.TG_STRICT_TIMING === '1'
    ? { limit: budget, why: `the budget ${budget} (TG_STRICT_TIMING=1; ${load})` }
    : { limit: budget * factor, why: `${factor.toFixed(1)} × the budget ${budget} (${load}; TG_STRICT_TIMING=1 checks the budget itself)` };
}
