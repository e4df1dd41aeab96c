// The built chapter with JavaScript off: every equation typeset (KaTeX ran at build time), the text, figures' stills.
import { beforeAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { useBrowser } from './use-browser.ts';

const EQUATIONS = Array.from({ length: 64 }, (_, i) => `6.${i + 1}`);

const browser = useBrowser();
let page: Page;
const problems: string[] = [];

beforeAll(async () => {
  const context = await browser().newContext({ javaScriptEnabled: false, viewport: { width: 1280, height: 900 } });
  page = await context.newPage();
  // Stills are generated later (a missing one is allowed); with scripts off Chromium drops the module preloads.
  page.on('response', (r) => {
    if (r.status() >= 400 && !/\/stills\//.test(r.url())) problems.push(`${r.status()} ${r.url()}`);
  });
  page.on('requestfailed', (r) => {
    if (!/\/stills\/|\.js$/.test(r.url())) problems.push(`request failed: ${r.url()}`);
  });
  await page.goto(inject('siteUrl'), { waitUntil: 'load' });
});

describe('the chapter with JavaScript disabled', () => {
  it('really has scripts off', async () => {
    expect(await page.evaluate(() => document.documentElement.classList.contains('js'))).toBe(false);
  });

  it('shows all 64 numbered equations typeset, with no KaTeX error', async () => {
    const found = await page.evaluate((numbers) =>
      numbers.map((n) => {
        const eq = document.getElementById(`eq-${n}`);
        return {
          n,
          katex: !!eq?.querySelector('.katex .katex-html'),
          mathml: !!eq?.querySelector('.katex-mathml math'),
          number: eq?.querySelector('.eq-number')?.textContent ?? null,
          height: eq?.getBoundingClientRect().height ?? 0,
        };
      }),
    EQUATIONS);
    expect(found.filter((f) => !f.katex || !f.mathml || f.number !== `(${f.n})` || f.height < 10)).toEqual([]);
    expect(await page.locator('.katex-error').count()).toBe(0);
  });

  it('styles the math with the site’s own KaTeX stylesheet and fonts', async () => {
    await page.evaluate(() => document.fonts.ready);
    const fonts = await page.evaluate(() => ({
      main: document.fonts.check('20px KaTeX_Main'),
      math: document.fonts.check('italic 20px KaTeX_Math'),
      // KaTeX's rules and ours hide every MathML copy in a box of 1 px (inline: ours; display: KaTeX's).
      mathmlHidden: [...document.querySelectorAll('.katex-mathml')].every((m) => { const r = m.getBoundingClientRect(); return r.width <= 1 && r.height <= 1; }),
      sheets: [...document.styleSheets].map((s) => s.href ?? 'inline'),
    }));
    expect(fonts.main && fonts.math && fonts.mathmlHidden).toBe(true);
    const origin = new URL(inject('siteUrl')).origin;
    expect(fonts.sheets.every((h) => h.startsWith(origin))).toBe(true);
  });

  it('has its six sections, the contents and the text', async () => {
    for (let n = 1; n <= 6; n++) expect(await page.locator(`section#sec-6\\.${n} > h2`).count()).toBe(1);
    expect(await page.locator('h1').textContent()).toBe('Chapter 6: 3-D Transformational Geometry');
    expect(await page.locator('.toc-side a[href="#sec-6.6"]').count()).toBe(1);
    const words = await page.evaluate(() => (document.querySelector('main')!.innerText.match(/[A-Za-z]+/g) ?? []).length);
    expect(words).toBeGreaterThan(3000);
  });

  it('shows each figure as its still picture (width and height reserved) with a caption', async () => {
    const figures = await page.evaluate(() =>
      [...document.querySelectorAll('figure.figure')].map((f) => {
        const img = f.querySelector<HTMLImageElement>('tg-figure > img.tg-still');
        const box = img?.getBoundingClientRect();
        return { id: f.id, alt: img?.alt ?? '', ratio: box ? box.width / box.height : 0, caption: f.querySelector('figcaption')?.textContent?.trim() ?? '' };
      }),
    );
    expect(figures).toHaveLength(13);
    for (const f of figures) {
      expect(f.alt.length, f.id).toBeGreaterThan(10);
      expect(f.caption.length, f.id).toBeGreaterThan(10);
      expect(f.ratio, f.id).toBeCloseTo(4 / 3, 1);
    }
  });

  it('works from a sub-path too (every URL relative)', async () => {
    const sub = await page.context().newPage();
    const bad: string[] = [];
    sub.on('response', (r) => {
      if (r.status() >= 400 && !/\/stills\//.test(r.url())) bad.push(`${r.status()} ${r.url()}`);
    });
    await sub.goto(inject('subPathUrl'), { waitUntil: 'load' });
    await sub.evaluate(() => document.fonts.ready);
    const styled = await sub.evaluate(() => ({
      sheet: getComputedStyle(document.querySelector('.equation')!).display,
      font: document.fonts.check('20px KaTeX_Main'),
    }));
    expect(styled).toEqual({ sheet: 'flex', font: true });
    expect(bad).toEqual([]);
    await sub.close();
  });

  it('hides what needs a script (theme toggle, "show all steps"), and loads nothing that fails but the stills', async () => {
    expect(await page.locator('.theme-toggle').isVisible()).toBe(false);
    expect(await page.locator('.step-all').first().isVisible()).toBe(false);
    expect(problems).toEqual([]);
  });
});
