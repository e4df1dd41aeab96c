// Each figure's still in the reader's theme: the chapter shows NAME-dark.png when the page is dark (by the reader's
// system or the theme button, with or without JavaScript) and NAME.png otherwise and in print, and fetches only the
// one it shows; the element's own still (embed page, script-tag embeds) follows the figure's theme.
import { beforeAll, describe, expect, inject, it } from 'vitest';
import type { BrowserContextOptions, Page } from 'playwright-core';
import { gotoPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;

beforeAll(() => {
  url = inject('siteUrl');
});

async function open(path: string, options: BrowserContextOptions): Promise<{ page: Page; stills: string[]; errors: string[]; close: () => Promise<void> }> {
  const context = await browser().newContext({ viewport: { width: 1440, height: 900 }, ...options });
  const page = await context.newPage();
  const stills: string[] = [];
  const errors: string[] = [];
  page.on('request', (r) => {
    if (/\/stills\//.test(r.url())) stills.push(r.url().replace(/^.*\/stills\//, ''));
  });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => (m.type() === 'error' ? errors.push(m.text()) : undefined));
  if (options.javaScriptEnabled === false) await page.goto(`${url}${path}`, { waitUntil: 'load' });
  else await gotoPage(page, `${url}${path}`);
  return { page, stills, errors, close: () => context.close() };
}

/** Which of the figure's two stills is displayed, and whether that one has loaded (800 px wide). */
const shown = (page: Page, id: string) =>
  page.evaluate((fig) => {
    const f = document.getElementById(fig)!;
    const light = f.querySelector<HTMLImageElement>('tg-figure > img.tg-still')!;
    const dark = f.querySelector<HTMLImageElement>('tg-figure > img.tg-still-dark')!;
    const on = (img: HTMLImageElement) => getComputedStyle(img).display !== 'none';
    const which = on(light) && !on(dark) ? 'light' : on(dark) && !on(light) ? 'dark' : `both or neither (${on(light)}, ${on(dark)})`;
    const img = which === 'dark' ? dark : light;
    return { which, loaded: img.complete && img.naturalWidth === 800 };
  }, id);

/** Scrolls a figure into view and waits until its displayed still has loaded. */
async function seeStill(page: Page, id: string): Promise<string> {
  await page.evaluate((fig) => document.getElementById(fig)!.scrollIntoView({ block: 'center' }), id);
  await expect.poll(async () => (await shown(page, id)).loaded, { timeout: 20_000 }).toBe(true);
  return (await shown(page, id)).which;
}

describe('the chapter shows the still of its theme', () => {
  for (const scheme of ['light', 'dark'] as const) {
    it(`a reader whose system is ${scheme}: the ${scheme} still, and only it is fetched`, async () => {
      const w = await open('', { colorScheme: scheme });
      try {
        expect(await seeStill(w.page, 'fig-scale')).toBe(scheme);
        // The chapter's own set (public/stills/chapter/, drawn for a stage of the chapter's width).
        const other = scheme === 'dark' ? 'chapter/scale.png' : 'chapter/scale-dark.png';
        expect(w.stills).toContain(scheme === 'dark' ? 'chapter/scale-dark.png' : 'chapter/scale.png');
        expect(w.stills).not.toContain(other);
        expect(w.errors).toEqual([]);
      } finally {
        await w.close();
      }
    });
  }

  it('the theme button switches the still too', async () => {
    const w = await open('', { colorScheme: 'dark' });
    try {
      expect((await shown(w.page, 'fig-cross')).which).toBe('dark');
      await w.page.click('.theme-toggle');
      expect(await w.page.evaluate(() => document.documentElement.getAttribute('data-theme'))).toBe('light');
      expect(await seeStill(w.page, 'fig-cross')).toBe('light');
      expect(w.errors).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('print shows the light still, whatever the theme', async () => {
    const w = await open('', { colorScheme: 'dark' });
    try {
      expect((await shown(w.page, 'fig-frame')).which).toBe('dark');
      await w.page.emulateMedia({ media: 'print' });
      expect((await shown(w.page, 'fig-frame')).which).toBe('light');
    } finally {
      await w.close();
    }
  });

  it('without JavaScript, a dark system gets the dark still', async () => {
    const w = await open('', { colorScheme: 'dark', javaScriptEnabled: false });
    try {
      expect(await seeStill(w.page, 'fig-arbitrary-axis')).toBe('dark');
    } finally {
      await w.close();
    }
  });
});

describe('the element’s own still follows the figure’s theme', () => {
  for (const theme of ['light', 'dark'] as const) {
    it(`embed.html#figure=frame&theme=${theme}`, async () => {
      const w = await open(`embed.html#figure=frame&theme=${theme}`, {});
      try {
        await expect
          .poll(() => w.page.evaluate(() => {
            const img = document.querySelector('tg-figure')!.shadowRoot!.querySelector<HTMLImageElement>('.own-still');
            return img && img.complete && img.naturalWidth === 800 ? img.src.replace(/^.*\/stills\//, '') : null;
          }), { timeout: 20_000 })
          .toBe(theme === 'dark' ? 'frame-dark.png' : 'frame.png');
        expect(w.stills).toEqual([theme === 'dark' ? 'frame-dark.png' : 'frame.png']);
        expect(w.errors).toEqual([]);
      } finally {
        await w.close();
      }
    });
  }

  it('a live figure whose theme changes fetches no still; when its context is lost it shows the new theme’s', async () => {
    const w = await open('embed.html#figure=frame', { colorScheme: 'light' });
    try {
      const own = () => w.page.evaluate(() => {
        const f = document.querySelector('tg-figure') as HTMLElement & { status: string };
        const img = f.shadowRoot!.querySelector<HTMLImageElement>('.own-still');
        return { status: f.status, src: img?.getAttribute('src')?.replace(/^.*\/stills\//, '') ?? null, loaded: !!img?.complete && img?.naturalWidth === 800 };
      });
      await expect.poll(async () => (await own()).status, { timeout: 20_000 }).toBe('live');
      await w.page.emulateMedia({ colorScheme: 'dark' });
      await expect
        .poll(() => w.page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.fig')!.getAttribute('data-theme')))
        .toBe('dark');
      await expect.poll(async () => (await own()).status, { timeout: 20_000 }).toBe('live');
      expect(w.stills.filter((f) => f === 'frame-dark.png')).toEqual([]);
      await w.page.evaluate(() => (window as unknown as { __tgRenderer: { loseContext(): void } }).__tgRenderer.loseContext());
      await expect.poll(async () => { const o = await own(); return `${o.status} ${o.src} ${o.loaded}`; }, { timeout: 20_000 }).toBe('still frame-dark.png true');
      expect(w.errors).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('back to a theme whose still is cached while the other one loads: that fetch finishes (none aborted), then the last theme’s shows', async () => {
    const context = await browser().newContext({ viewport: { width: 1440, height: 900 }, colorScheme: 'light' });
    try {
      const page = await context.newPage();
      // No WebGL: the figure stays on its still, so every theme change is the still's to follow. (No workers either:
      // the page then draws on its own thread, where getContext is the one below.)
      await page.addInitScript(() => {
        Object.defineProperty(window, 'Worker', { value: undefined });
        const get = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
          return /webgl/i.test(type) ? null : (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
        } as typeof get;
      });
      const stills: string[] = [];
      const failed: string[] = [];
      page.on('request', (r) => (/\/stills\//.test(r.url()) ? stills.push(r.url().replace(/^.*\/stills\//, '')) : undefined));
      page.on('requestfailed', (r) => failed.push(`${r.url()} ${r.failure()?.errorText}`));
      // Slow enough for the change below to land while the first still is on its way.
      const cdp = await context.newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: 600, downloadThroughput: 40_000, uploadThroughput: 40_000 });
      await page.goto(`${url}embed.html#figure=frame`, { waitUntil: 'domcontentloaded' });
      const own = () => page.evaluate(() => {
        const img = document.querySelector('tg-figure')?.shadowRoot?.querySelector<HTMLImageElement>('.own-still');
        return { src: img?.getAttribute('src')?.replace(/^.*\/stills\//, '') ?? null, loaded: !!img?.complete && img?.naturalWidth === 800 };
      });
      await expect.poll(async () => { const o = await own(); return `${o.src} ${o.loaded}`; }, { timeout: 30_000 }).toBe('frame.png true');
      await page.emulateMedia({ colorScheme: 'dark' });
      await expect.poll(async () => (await own()).src, { timeout: 30_000, interval: 20 }).toBe('frame-dark.png');
      expect((await own()).loaded).toBe(false);
      await page.emulateMedia({ colorScheme: 'light' }); // frame.png is in the memory cache: changing src now would abort the dark one
      await page.waitForTimeout(100);
      await expect.poll(async () => { const o = await own(); return `${o.src} ${o.loaded}`; }, { timeout: 30_000 }).toBe('frame.png true');
      expect(failed).toEqual([]);
      expect(stills).toEqual(['frame.png', 'frame-dark.png']);
    } finally {
      await context.close();
    }
  });
});
