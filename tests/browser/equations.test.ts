// The chapter's equation boxes (src/app/equations.ts): a box whose formula is wider than it is a focusable region
// named after its equation, and no other box is, at every width the reader gives the page, whether the chapter was
// laid out in slices or at once; and once it is laid out, no box is watched on its own (the browser re-checks every
// watched box in every frame, which a drag pays for).
import { beforeAll, describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { gotoPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;
beforeAll(() => {
  url = inject('siteUrl');
});

/** Counts, per element, the ResizeObserver observations that are live (observe, less unobserve and disconnect). */
const WATCH_OBSERVERS = () => {
  const live = new Map<ResizeObserver, Set<Element>>();
  const P = ResizeObserver.prototype;
  const { observe, unobserve, disconnect } = P;
  P.observe = function (this: ResizeObserver, target: Element, options?: ResizeObserverOptions) {
    if (!live.has(this)) live.set(this, new Set());
    live.get(this)!.add(target);
    return observe.call(this, target, options);
  };
  P.unobserve = function (this: ResizeObserver, target: Element) {
    live.get(this)?.delete(target);
    return unobserve.call(this, target);
  };
  P.disconnect = function (this: ResizeObserver) {
    live.delete(this);
    return disconnect.call(this);
  };
  (window as unknown as { __watchedBoxes(): number }).__watchedBoxes = () =>
    [...live.values()].reduce((n, s) => n + [...s].filter((el) => el.matches('.eq-body')).length, 0);
};

interface Marks { boxes: number; overflowing: number; wrong: string[]; labels: string[] }

/** Each box's overflow against its marks, after two frames (the observers' callbacks have run). */
function marks(page: Page): Promise<Marks> {
  return page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const boxes = [...document.querySelectorAll<HTMLElement>('.eq-body')];
    const wrong: string[] = [], labels: string[] = [];
    let overflowing = 0;
    for (const b of boxes) {
      const over = b.scrollWidth > b.clientWidth + 1;
      if (over) overflowing++;
      const marked = b.tabIndex === 0 && b.getAttribute('role') === 'region' && /scrolls sideways$/.test(b.getAttribute('aria-label') ?? '');
      const bare = !b.hasAttribute('tabindex') && !b.hasAttribute('role') && !b.hasAttribute('aria-label');
      if (over ? !marked : !bare) wrong.push(`${b.closest('.equation')?.id || '?'}: overflows ${over}, tabindex ${b.getAttribute('tabindex')}, role ${b.getAttribute('role')}`);
      const number = b.closest('.equation')?.querySelector('.eq-number')?.textContent?.replace(/[()]/g, '');
      if (over && number) labels.push(`${number}: ${b.getAttribute('aria-label')}`);
    }
    return { boxes: boxes.length, overflowing, wrong, labels };
  });
}

const laidOut = (page: Page) => page.waitForFunction(() => document.documentElement.hasAttribute('data-tg-laid-out') || !document.documentElement.classList.contains('tg-later'), null, { timeout: 60_000 });

describe('equation boxes', () => {
  it('laid out in slices: the overflowing boxes are named regions at 320 px, fewer at 1440, and again at 320; then no box is watched on its own', async () => {
    const context = await browser().newContext({ viewport: { width: 320, height: 720 } });
    const page = await context.newPage();
    await page.addInitScript(WATCH_OBSERVERS);
    await gotoPage(page, url);
    expect(await page.evaluate(() => document.documentElement.classList.contains('tg-later')), 'the chapter is laid out in slices').toBe(true);
    await laidOut(page);
    await page.evaluate(() => document.fonts.ready);
    const narrow = await marks(page);
    expect(narrow.boxes).toBeGreaterThan(60);
    expect(narrow.overflowing, 'some formulas are wider than a 320 px phone').toBeGreaterThan(5);
    expect(narrow.wrong).toEqual([]);
    expect(narrow.labels.length).toBeGreaterThan(0);
    for (const l of narrow.labels) expect(l).toMatch(/^(6\.\d+): Equation \1, scrolls sideways$/); // named after its own number
    expect(await page.evaluate(() => (window as unknown as { __watchedBoxes(): number }).__watchedBoxes()), 'equation boxes watched one by one').toBe(0);

    await page.setViewportSize({ width: 1440, height: 900 });
    const wide = await marks(page);
    expect(wide.wrong).toEqual([]);
    expect(wide.overflowing).toBeLessThan(narrow.overflowing);

    await page.setViewportSize({ width: 320, height: 720 });
    const again = await marks(page);
    expect(again.wrong).toEqual([]);
    expect(again.overflowing).toBe(narrow.overflowing);
    await context.close();
  });

  it('laid out at once (opened at an equation): the same marks at 320 px', async () => {
    const context = await browser().newContext({ viewport: { width: 320, height: 720 } });
    const page = await context.newPage();
    await gotoPage(page, `${url}#eq-6.60`);
    expect(await page.evaluate(() => document.documentElement.classList.contains('tg-later'))).toBe(false);
    await page.evaluate(() => document.fonts.ready);
    const m = await marks(page);
    expect(m.overflowing).toBeGreaterThan(5);
    expect(m.wrong).toEqual([]);
    await context.close();
  });
});
