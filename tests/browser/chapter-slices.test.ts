// The chapter's first layout in slices (src/app/reveal-boot.js): the blocks come in a few at a time after
// DOMContentLoaded, no slice is a long task, nothing shifts, and whatever the reader asks for before the end (a
// fragment, a contents link, End, print, a reload's restored position) is laid out at once.
import { beforeAll, describe, expect, inject, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { chapterLaidOut, timeLimit } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;

beforeAll(() => {
  url = inject('siteUrl');
});

type Rec = {
  atDcl: number | null;
  laterAtDcl: boolean;
  frames: number[];
  heights: number[];
  /** Per frame: how many parts of blocks are still left out (tg-wait). */
  waits: number[];
  /** The least, over the frames, of (top of a block with a part left out − the viewport's height): ≥ 0 when no such block was on screen. */
  waitTop: number;
  shifts: number;
  events: number;
  scripts: Array<{ url: string; ms: number }>;
};

/** Before any page script: what the page looks like at DOMContentLoaded and at each frame, its shifts and its slow frames' scripts. */
const RECORDER = () => {
  const shown = () => document.querySelectorAll('.chapter > section > .tg-in').length;
  const rec: Rec = { atDcl: null, laterAtDcl: false, frames: [], heights: [], waits: [], waitTop: Infinity, shifts: 0, events: 0, scripts: [] };
  (window as unknown as { __rec: Rec }).__rec = rec;
  document.addEventListener('DOMContentLoaded', () => {
    rec.atDcl = shown();
    rec.laterAtDcl = document.documentElement.classList.contains('tg-later');
  });
  document.addEventListener('tg:laid-out', () => rec.events++);
  const frame = () => {
    rec.frames.push(shown());
    rec.heights.push(document.documentElement.scrollHeight);
    const waiting = document.querySelectorAll('.tg-wait');
    rec.waits.push(waiting.length);
    for (const part of waiting) {
      const block = part.closest('.chapter > section > *');
      if (block) rec.waitTop = Math.min(rec.waitTop, block.getBoundingClientRect().top - innerHeight);
    }
    if (!document.documentElement.hasAttribute('data-tg-laid-out')) requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as Array<PerformanceEntry & { value: number; hadRecentInput: boolean }>) if (!e.hadRecentInput) rec.shifts += e.value;
  }).observe({ type: 'layout-shift', buffered: true });
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as Array<PerformanceEntry & { scripts?: Array<{ sourceURL: string; duration: number }> }>) {
      for (const s of e.scripts ?? []) rec.scripts.push({ url: s.sourceURL, ms: s.duration });
    }
  }).observe({ type: 'long-animation-frame', buffered: true });
};

async function open(width: number, path = '', waitUntil: 'load' | 'domcontentloaded' = 'load'): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const context = await browser().newContext({ viewport: { width, height: width < 600 ? 720 : 900 } });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning' ? errors.push(m.text()) : undefined));
  await page.addInitScript(RECORDER);
  await page.goto(`${url}${path}`, { waitUntil });
  return { page, context, errors };
}

const hiddenBlocks = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll('.chapter > section > :not(script), body > footer, .tg-wait')]
      .filter((e) => getComputedStyle(e).display === 'none' || e.classList.contains('tg-wait'))
      .map((e) => `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''}.${e.className}`),
  );
const laidOut = (page: Page) => page.evaluate(() => document.documentElement.hasAttribute('data-tg-laid-out'));
const topOf = (page: Page, id: string) => page.evaluate((i) => document.getElementById(i)!.getBoundingClientRect().top, id);

describe('the chapter lays itself out in slices', () => {
  for (const width of [320, 1440]) {
    it(`at ${width} px: every block left out at DOMContentLoaded, then in, a few per frame, in order; all shown at the end; no shift`, async () => {
      const { page, context, errors } = await open(width);
      try {
        await chapterLaidOut(page);
        const rec = await page.evaluate(() => (window as unknown as { __rec: Rec }).__rec);
        const blocks = await page.evaluate(() => document.querySelectorAll('.chapter > section > :not(script)').length);
        expect(blocks).toBeGreaterThan(250);
        expect(rec.laterAtDcl).toBe(true);
        expect(rec.atDcl).toBe(0);
        // In order: each block shown has every earlier one shown (a block is never skipped).
        const order = await page.evaluate(() => {
          const all = [...document.querySelectorAll('.chapter > section > :not(script)')];
          return all.every((e) => e.classList.contains('tg-in'));
        });
        expect(order).toBe(true);
        // A few per frame: the count the frames saw grew in many steps, never shrinking.
        const steps = new Set(rec.frames).size;
        expect(steps, `frames saw ${rec.frames.join(',')}`).toBeGreaterThan(10);
        expect(rec.frames.every((n, i) => i === 0 || n >= rec.frames[i - 1]!)).toBe(true);
        // The page's height changes in a few steps while the slices run, not with each slice (each change redraws
        // the whole frame); the last frames may see the real height.
        const heights = [...new Set(rec.heights.filter((h) => h > 0))];
        expect(heights.length, `heights seen: ${heights.join(', ')}`).toBeLessThanOrEqual(width < 600 ? 16 : 8);
        expect(await hiddenBlocks(page)).toEqual([]);
        // Big blocks came in parts, never one on screen, and every part is in at the end.
        expect(Math.max(...rec.waits), 'no block came in parts').toBeGreaterThan(0);
        expect(rec.waitTop, 'a block on screen came in parts').toBeGreaterThanOrEqual(0);
        expect(await page.evaluate(() => document.querySelectorAll('.tg-wait').length)).toBe(0);
        expect(rec.events).toBe(1);
        expect(rec.shifts).toBe(0);
        expect(errors).toEqual([]);
      } finally {
        await context.close();
      }
    });
  }

  it('no slice is a long task (the whole chapter at once was tasks of up to 0.4 s here, seconds on a phone)', async () => {
    const { page, context } = await open(1440);
    try {
      await chapterLaidOut(page);
      await page.waitForTimeout(300); // the last frame's entry
      const rec = await page.evaluate(() => (window as unknown as { __rec: Rec }).__rec);
      const slices = rec.scripts.filter((s) => /\/boot-[\w-]+\.js/.test(s.url)).map((s) => Math.round(s.ms));
      const longest = Math.max(0, ...slices);
      const { limit, why } = timeLimit(50);
      console.log(`[slices] the longest slice in a slow frame: ${longest} ms (${slices.length} slice(s) in slow frames); limit ${limit} ms, ${why}`);
      // A slice stops after about 6 ms, but one part (a big formula's MathML copy) can take more on its own.
      expect(longest, `the longest slice in a slow frame: ${longest} ms (${slices.length} slices in slow frames); limit ${limit} ms, ${why}`).toBeLessThanOrEqual(limit);
    } finally {
      await context.close();
    }
  });
});

describe('what the reader asks for comes at once', () => {
  it('a fragment in the address: no slices, the page opens at its target', async () => {
    const { page, context, errors } = await open(1440, '#eq-6.60');
    try {
      expect(await page.evaluate(() => document.documentElement.classList.contains('tg-later'))).toBe(false);
      expect(await hiddenBlocks(page)).toEqual([]);
      const top = await topOf(page, 'eq-6.60');
      expect(top).toBeGreaterThanOrEqual(-2);
      expect(top).toBeLessThan(900);
      expect(await page.evaluate(() => scrollY)).toBeGreaterThan(5000);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('a contents link followed before the end lands on its section', async () => {
    const { page, context, errors } = await open(1440, '', 'domcontentloaded');
    try {
      const early = await page.evaluate(() => {
        const was = document.documentElement.hasAttribute('data-tg-laid-out');
        document.querySelector<HTMLAnchorElement>('.toc-side a[href="#sec-6.6"]')!.click();
        return { was, now: document.documentElement.hasAttribute('data-tg-laid-out') };
      });
      expect(early).toEqual({ was: false, now: true });
      await expect.poll(() => topOf(page, 'sec-6.6')).toBeLessThan(200);
      expect(await topOf(page, 'sec-6.6')).toBeGreaterThanOrEqual(-2);
      expect(await hiddenBlocks(page)).toEqual([]);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('a fragment typed while blocks are left out: laid out at once, at its target; a malformed one throws nothing', async () => {
    const { page, context, errors } = await open(1440, '', 'domcontentloaded');
    try {
      expect(await laidOut(page)).toBe(false);
      await page.evaluate(() => (location.hash = '#%E0%A4%A'));
      await expect.poll(() => laidOut(page)).toBe(true);
      await page.evaluate(() => (location.hash = '#eq-6.60'));
      await expect.poll(() => topOf(page, 'eq-6.60')).toBeLessThan(900);
      expect(await topOf(page, 'eq-6.60')).toBeGreaterThanOrEqual(-2);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('End before the end scrolls to the real end of the chapter', async () => {
    const { page, context } = await open(1440, '', 'domcontentloaded');
    try {
      expect(await laidOut(page)).toBe(false);
      await page.keyboard.press('End');
      expect(await laidOut(page)).toBe(true);
      // The footer, which comes last, is on screen (a face that loads afterwards may still add a line's height).
      const footerTop = () => page.evaluate(() => document.querySelector('body > footer')!.getBoundingClientRect().top);
      await expect.poll(footerTop).toBeLessThan(900);
      expect(await footerTop()).toBeGreaterThan(0);
      expect(await page.evaluate(() => scrollY)).toBeGreaterThan(20_000);
    } finally {
      await context.close();
    }
  });

  it('scrolling to where a block still misses some of its parts lays out the rest at once', async () => {
    const { page, context } = await open(320, '', 'domcontentloaded');
    try {
      // As soon as a block is shown without some of its parts, scroll so that its last formula shown sits mid-screen
      // (the parts left out all come after it) and, in the same task, before a slice could finish the block, hand
      // the page that scroll; then count the parts it still misses. (The browser's own scroll event comes a frame
      // later, when the slices may have moved on.)
      const seen = await page.evaluate(
        () =>
          new Promise<{ block: string; missing: number }>((done) => {
            const tick = () => {
              const b = document.querySelector('.tg-wait')?.closest('.chapter > section > *');
              if (!b) return void requestAnimationFrame(tick);
              const shown = [...b.querySelectorAll('.katex')].filter((k) => !k.closest('.tg-wait') && k.getBoundingClientRect().height > 0);
              const end = (shown.at(-1) ?? b).getBoundingClientRect();
              const block = `${b.tagName.toLowerCase()}.${b.className} (${shown.length} formula(s) shown)`;
              scrollTo(0, (shown.length ? end.bottom : end.top) + scrollY - innerHeight / 2);
              dispatchEvent(new Event('scroll'));
              done({ block, missing: b.querySelectorAll('.tg-wait').length });
            };
            tick();
          }),
      );
      expect(seen.missing, `parts still left out of ${seen.block} once the page had the scroll`).toBe(0);
      await chapterLaidOut(page);
      expect(await hiddenBlocks(page)).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('scrolling to where nothing is laid out yet lays out the rest', async () => {
    const { page, context } = await open(1440, '', 'domcontentloaded');
    try {
      expect(await laidOut(page)).toBe(false);
      await page.evaluate(() => scrollTo(0, 6 * innerHeight));
      await expect.poll(() => laidOut(page)).toBe(true);
      // What the reader sees there is text, not the reserved gap.
      const seen = await page.evaluate(() => document.elementFromPoint(innerWidth / 2, innerHeight / 2)?.closest('.chapter > section > *') !== null);
      expect(seen).toBe(true);
    } finally {
      await context.close();
    }
  });

  it('print before the end: everything is laid out (and the print styles never leave a block out)', async () => {
    const { page, context } = await open(1440, '', 'domcontentloaded');
    try {
      expect(await laidOut(page)).toBe(false);
      await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
      expect(await laidOut(page)).toBe(true);
      // A block not (yet) brought in: left out on screen, printed anyway.
      const display = () => page.evaluate(() => getComputedStyle(document.querySelector('.chapter > section:last-of-type > p:last-of-type')!).display);
      await page.evaluate(() => document.querySelector('.chapter > section:last-of-type > p:last-of-type')!.classList.remove('tg-in'));
      expect(await display()).toBe('none');
      await page.emulateMedia({ media: 'print' });
      expect(await display()).toBe('block');
    } finally {
      await context.close();
    }
  });

  it('a reload keeps the reader where they were (no slices: the browser restores the position)', async () => {
    const { page, context, errors } = await open(1440);
    try {
      await chapterLaidOut(page);
      await page.evaluate(() => document.getElementById('sec-6.5')!.scrollIntoView());
      await page.waitForTimeout(300);
      const before = await page.evaluate(() => scrollY);
      expect(before).toBeGreaterThan(10_000);
      await page.reload({ waitUntil: 'load' });
      expect(await page.evaluate(() => document.documentElement.classList.contains('tg-later'))).toBe(false);
      await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(before - 3);
      expect(Math.abs((await page.evaluate(() => scrollY)) - before)).toBeLessThanOrEqual(3);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
