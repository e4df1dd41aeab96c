// The figures in a real Chromium, on the built chapter and the embed page: mount, one WebGL context, dragging, the
// keyboard, refused states, lost contexts, no WebGL, and a screenshot of each figure (light and dark) to look at.
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { frameMatrix, isSpecialOrthogonal, orthonormalFrame, type Vec3 } from '../../src/math/index.ts';
import { COUNT_WEBGL_CONTEXTS, drawStats, gotoPage, launchChromium, openPage, scrollThrough, type WatchedPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const SHOTS = resolve(import.meta.dirname, 'screenshots');

interface Fig extends HTMLElement {
  state: Record<string, unknown>;
  status: string;
  built: boolean;
  setState(p: unknown): boolean;
  handlePosition(id: string): { x: number; y: number } | null;
}

/** Waits until the figure is live (or, when it has no interactive module or no WebGL, shows its still). */
async function waitSettled(page: Page, selector: string): Promise<string> {
  await page
    .waitForFunction((sel) => {
      const el = document.querySelector(sel) as Fig | null;
      const s = el?.status;
      // 'still' is also the state of a built figure scrolled far away: wait for 'live' unless there is no WebGL.
      const noGl = !!el?.shadowRoot?.querySelector('.strip')?.textContent?.includes('No 3-D view');
      return s === 'live' || s === 'error' || (s === 'still' && (!el!.built || noGl));
    }, selector, { timeout: 30_000 })
    .catch(() => {});
  return page.evaluate((sel) => (document.querySelector(sel) as Fig).status, selector);
}

/** The text of the live matrix cells of one MatrixView (by its aria-label), row-major. */
async function cells(page: Page, selector: string, label: string): Promise<number[]> {
  return page.evaluate(
    ([sel, lab]) => {
      const table = (document.querySelector(sel) as Fig).shadowRoot!.querySelector(`table[aria-label="${lab}"]`)!;
      return [...table.querySelectorAll('td')].map((td) => Number(td.textContent!.replace('−', '-')));
    },
    [selector, label] as const,
  );
}

describe('figures on the chapter page', () => {
  const browser = useBrowser();
  let watched: WatchedPage;
  let page: Page;

  beforeAll(async () => {
    mkdirSync(SHOTS, { recursive: true });
    watched = await openPageWithInit(browser(), inject('siteUrl'));
    page = watched.page;
  });

  afterAll(async () => {
    await watched?.close();
  });

  it('has all thirteen figures', async () => {
    const names = await page.evaluate(() => [...document.querySelectorAll('tg-figure')].map((f) => f.getAttribute('name')));
    expect([...names].sort()).toEqual([...FIGURE_NAMES].sort());
  });

  it('every figure mounts (live when built, else its still) with no console error or warning', async () => {
    const results: Record<string, string> = {};
    for (const name of FIGURE_NAMES) {
      const sel = `tg-figure[name="${name}"]`;
      await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
      const status = await waitSettled(page, sel);
      const built = await page.evaluate((s) => (document.querySelector(s) as Fig).built, sel);
      results[name] = `${status}${built ? '' : ' (not built)'}`;
      expect(status, name).toBe(built ? 'live' : 'still');
    }
    console.log('[figures]', JSON.stringify(results));
    expect(watched.problems).toEqual([]);
  });

  it('after scrolling the whole chapter: exactly one WebGL context created, none lost', async () => {
    await scrollThrough(page);
    await page.evaluate(() => window.scrollTo(0, 0));
    await scrollThrough(page, 60);
    // The page's main thread makes no WebGL context; the draw thread made one and kept it.
    const gl = await page.evaluate(() => (window as unknown as { __gl: { created: number; lost: number } }).__gl);
    expect(gl).toEqual({ created: 0, lost: 0 });
    const drawn = await drawStats(page);
    expect([drawn.created, drawn.lost]).toEqual([1, 0]);
    expect(drawn.frames).toBeGreaterThan(0);
    // Each built figure has its own canvas in its stage (the draw thread's picture of it), and there is no other.
    const canvases = await page.evaluate(() => {
      const figs = [...document.querySelectorAll('tg-figure')] as (HTMLElement & { status: string })[];
      return { outside: document.querySelectorAll('canvas').length, live: figs.filter((f) => f.status === 'live').length, inFigures: figs.reduce((n, f) => n + f.shadowRoot!.querySelectorAll('canvas.view').length, 0) };
    });
    expect(canvases.outside).toBe(0);
    expect(canvases.inFigures).toBe(canvases.live);
    expect(watched.problems).toEqual([]);
  });

  it('dragging the arbitrary-axis handle changes state.axis and the live numbers; the frame stays orthonormal', async () => {
    const sel = 'tg-figure[name="arbitrary-axis"]';
    await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
    expect(await waitSettled(page, sel)).toBe('live');
    await page.waitForTimeout(200);
    const before = await page.evaluate((s) => (document.querySelector(s) as Fig).state.axis as Vec3, sel);
    const cellsBefore = await cells(page, sel, 'R, columns t, u, v');
    const p = (await page.evaluate((s) => (document.querySelector(s) as Fig).handlePosition('axis'), sel))!;
    expect(p).not.toBeNull();
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 20; i++) await page.mouse.move(p.x + i * 4, p.y + i * 2);
    await page.mouse.up();
    const after = await page.evaluate((s) => (document.querySelector(s) as Fig).state.axis as Vec3, sel);
    expect(after).not.toEqual(before);
    expect(Math.hypot(...after)).toBeCloseTo(1, 9);
    // The handle followed the pointer.
    const q = (await page.evaluate((s) => (document.querySelector(s) as Fig).handlePosition('axis'), sel))!;
    expect(Math.hypot(q.x - (p.x + 80), q.y - (p.y + 40))).toBeLessThan(6);
    // The live numbers are R = [t u v] of the new axis, from src/math, and it is special orthogonal.
    const f = orthonormalFrame(after);
    const R = frameMatrix(f.t, f.u, f.v);
    expect(isSpecialOrthogonal(R)).toBe(true);
    const shown = await cells(page, sel, 'R, columns t, u, v');
    expect(shown).not.toEqual(cellsBefore);
    shown.forEach((x, i) => expect(Math.abs(x - R[i])).toBeLessThanOrEqual(0.005 + 1e-9));
    const checks = await page.evaluate((s) => (document.querySelector(s) as Fig).shadowRoot!.querySelectorAll('.check .yes').length, sel);
    expect(checks).toBeGreaterThanOrEqual(2); // RᵀR = I ✓, det R = 1 ✓
    expect(watched.problems).toEqual([]);
  });

  it('the keyboard moves the axis (Tab to the handle, arrow keys) and +/− change the angle', async () => {
    const sel = 'tg-figure[name="arbitrary-axis"]';
    await page.evaluate((s) => ((document.querySelector(s) as Fig).shadowRoot!.querySelector('.stage') as HTMLElement).focus(), sel);
    await page.keyboard.press('Tab');
    const focused = await page.evaluate((s) => (document.querySelector(s) as Fig).shadowRoot!.activeElement?.getAttribute('data-handle'), sel);
    expect(focused).toBe('axis');
    const before = await page.evaluate((s) => (document.querySelector(s) as Fig).state, sel);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    const mid = await page.evaluate((s) => (document.querySelector(s) as Fig).state, sel);
    expect(mid.axis).not.toEqual(before.axis);
    await page.keyboard.press('+');
    const after = await page.evaluate((s) => (document.querySelector(s) as Fig).state, sel);
    expect(after.angle as number).toBeCloseTo((mid.angle as number) + (5 * Math.PI) / 180, 9);
    // Up to the pole: the ±y special case, exactly.
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowUp');
    const pole = await page.evaluate((s) => (document.querySelector(s) as Fig).state.axis, sel);
    expect(pole).toEqual([0, 1, 0]);
    const badge = await page.evaluate((s) => (document.querySelector(s) as Fig).shadowRoot!.querySelector('.badge')!.textContent, sel);
    expect(badge).toMatch(/special case v = \+y/);
  });

  it('setState with bad values is refused with a visible message, and the last good state stays', async () => {
    const sel = 'tg-figure[name="arbitrary-axis"]';
    await page.evaluate((s) => (document.querySelector(s) as Fig).setState({ axis: '1 1 0', angle: '30deg' }), sel);
    const good = await page.evaluate((s) => (document.querySelector(s) as Fig).state, sel);
    for (const bad of [{ axis: [0, 0, 0] }, { axis: 'NaN' }, { angle: 'NaN' }, { axis: [1, NaN, 0] }, { axis: 'one two three' }, { angle: {} }, 'junk', null, { nope: 1 }]) {
      const r = await page.evaluate(
        ([s, b]) => {
          const el = document.querySelector(s) as Fig;
          const ok = el.setState(b);
          const strip = el.shadowRoot!.querySelector('.strip') as HTMLElement;
          const box = strip.getBoundingClientRect();
          return { ok, text: strip.textContent, role: strip.getAttribute('role'), visible: box.height > 10 && getComputedStyle(strip).visibility === 'visible', state: el.state };
        },
        [sel, bad] as const,
      );
      expect(r.ok, JSON.stringify(bad)).toBe(false);
      expect(r.role).toBe('alert');
      expect(r.visible).toBe(true);
      expect(r.text).toMatch(/Refused/);
      expect(r.state).toEqual(good);
    }
    expect(good.axis).toEqual([1, 1, 0]);
    expect(good.angle as number).toBeCloseTo(Math.PI / 6, 12);
    expect(watched.problems).toEqual([]);
  });

  it('a lost WebGL context shows the stills, and the figures come back when it is restored', async () => {
    const sel = 'tg-figure[name="arbitrary-axis"]';
    await page.evaluate(() => (window as unknown as { __tgRenderer: { loseContext(): void } }).__tgRenderer.loseContext());
    await page.waitForFunction((s) => (document.querySelector(s) as Fig).status === 'still', sel);
    await page.evaluate(() => (window as unknown as { __tgRenderer: { restoreContext(): void } }).__tgRenderer.restoreContext());
    await page.waitForFunction((s) => (document.querySelector(s) as Fig).status === 'live', sel, { timeout: 10_000 });
    const gl = await drawStats(page);
    expect(gl.created).toBe(1);
    expect(gl.lost).toBe(1);
    expect(watched.problems).toEqual([]);
  });
});

async function openPageWithInit(browser: Browser, url: string): Promise<WatchedPage> {
  // Like harness.openPage, with the context counter installed before the page's scripts.
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  await context.addInitScript(COUNT_WEBGL_CONTEXTS);
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (msg) => {
    // The browser's own favicon probe belongs to the page shell, not to a figure (the chapter tests own it).
    if (msg.location().url.endsWith('/favicon.ico')) return;
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()} (${msg.location().url})`);
  });
  page.on('pageerror', (error) => problems.push(`uncaught: ${error.message}`));
  await gotoPage(page, url);
  return { page, problems, close: () => context.close() };
}

describe('each figure on the embed page, light and dark (screenshots for people to look at)', () => {
  const browser = useBrowser();
  beforeAll(() => {
    mkdirSync(SHOTS, { recursive: true });
  });

  for (const theme of ['light', 'dark'] as const) {
    it(`${theme}: every figure mounts with no console problem; screenshots written`, async () => {
      for (const width of [760, 360]) {
        const w = await openPage(browser(), 'about:blank', { viewport: { width, height: 1100 }, colorScheme: theme });
        for (const name of FIGURE_NAMES) {
          await w.page.goto('about:blank');
          await w.page.goto(`${inject('siteUrl')}embed.html#figure=${name}`);
          const status = await waitSettled(w.page, 'tg-figure');
          const built = await w.page.evaluate(() => (document.querySelector('tg-figure') as Fig).built);
          expect(status, name).toBe(built ? 'live' : 'still');
          await w.page.waitForTimeout(250);
          await w.page.locator('tg-figure').screenshot({ path: resolve(SHOTS, `${name}-${theme}-${width}.png`) });
        }
        expect(w.problems).toEqual([]);
        await w.close();
      }
    });
  }

  it('the reserved height holds: nothing below a figure moves when its numbers fill in', async () => {
    for (const width of [760, 360]) {
      const w = await openPage(browser(), 'about:blank', { viewport: { width, height: 1100 } });
      for (const name of FIGURE_NAMES) {
        await w.page.goto('about:blank');
        await w.page.goto(`${inject('siteUrl')}embed.html#figure=${name}`);
        const before = await w.page.evaluate(() => document.querySelector('tg-figure')!.getBoundingClientRect().height);
        await waitSettled(w.page, 'tg-figure');
        await w.page.waitForTimeout(100);
        const after = await w.page.evaluate(() => document.querySelector('tg-figure')!.getBoundingClientRect().height);
        expect(after, `${name} at ${width}px`).toBeCloseTo(before, 0);
      }
      await w.close();
    }
  });
});

describe('WebGL start-up (src/scenes/draw/port.ts)', () => {
  it('happens on the draw thread: the page\'s main thread makes no WebGL context at all', async () => {
    // A fresh browser: its GPU process has not started WebGL yet (the driver's start is 0.25–1.4 s here).
    const browser = await launchChromium();
    try {
      const w = await openPageWithInit(browser, `${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
      expect(await waitSettled(w.page, 'tg-figure')).toBe('live');
      const main = await w.page.evaluate(() => (window as unknown as { __gl: { created: number } }).__gl.created);
      const draw = await drawStats(w.page);
      console.log(`[webgl start] main-thread contexts ${main}; draw-thread contexts ${draw.created}, its last frame ${draw.lastMs.toFixed(1)} ms`);
      expect(main).toBe(0);
      expect(draw.created).toBe(1);
      expect(w.problems).toEqual([]);
      await w.close();
    } finally {
      await browser.close();
    }
  });
});

describe('no WebGL', () => {
  const sharedBrowser = useBrowser();

  it('the draw worker finds none: the figure shows its still picture and its numbers, and says why', async () => {
    // The worker's script, replaced by one that finds no WebGL (what src/scenes/draw/core.ts says then).
    const context = await sharedBrowser().newContext({ viewport: { width: 1440, height: 900 } });
    try {
      await context.route(/\/assets\/worker-[^/]*\.js$/, (route) => route.fulfill({ contentType: 'text/javascript', body: "postMessage({ type: 'failed', reason: 'this browser could not start WebGL (a test).' });" }));
      const page = await context.newPage();
      await gotoPage(page, `${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
      expect(await waitSettled(page, 'tg-figure')).toBe('still');
      const notice = await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.strip')!.textContent);
      expect(notice).toMatch(/No 3-D view: this browser could not start WebGL \(a test\)/);
    } finally {
      await context.close();
    }
  });

  it('none in the page either: the figure shows its still picture and its numbers, and says why', async () => {
    // Chromium's switches below do not reach a worker's OffscreenCanvas (measured: it still gets WebGL 2), so the
    // page is also given no workers: it then draws on its own thread, where they do.
    const browser = await launchChromium({ args: ['--disable-webgl', '--disable-webgl2', '--disable-3d-apis'] });
    try {
      const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
      await context.addInitScript(() => Object.defineProperty(window, 'Worker', { value: undefined }));
      const page = await context.newPage();
      await gotoPage(page, `${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
      const w = { page, close: () => context.close() };
      expect(await waitSettled(w.page, 'tg-figure')).toBe('still');
      const r = await w.page.evaluate(() => {
        const root = document.querySelector('tg-figure')!.shadowRoot!;
        const still = root.querySelector('.own-still') as HTMLImageElement | null;
        return {
          notice: root.querySelector('.strip')!.textContent,
          cells: root.querySelectorAll('td').length,
          stillShown: !!still && still.complete && still.naturalWidth === 800,
        };
      });
      expect(r.notice).toMatch(/No 3-D view/);
      expect(r.cells).toBeGreaterThanOrEqual(64);
      expect(r.stillShown).toBe(true);
      // The keyboard still moves the axis, and the numbers follow.
      await w.page.evaluate(() => (document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage') as HTMLElement).focus());
      const before = await w.page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis);
      await w.page.keyboard.press('ArrowLeft');
      expect(await w.page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis)).not.toEqual(before);
      await w.close();
    } finally {
      await browser.close();
    }
  });
});
