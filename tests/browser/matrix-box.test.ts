// Every live matrix is ONE strictly contained box whose CSS size (--rows × --cols cells) is exactly its grid's, so
// writing its numbers re-lays out that box only, and nothing is clipped or left over. The cells themselves are not
// contained: on the chapter page each contained box that is re-laid out costs about 0.35 ms, so 48 contained cells
// made a panel update of the flagship figure cost 15–19 ms of layout; four contained grids cost 2–4 (measured
// 2026-12-18, forced layout after writing every cell). The second test holds the chapter to that. The third: every
// number a matrix shows, in states at the ends of each field's range, fits inside its cell's padding in the font the
// browser picked (here DejaVu Sans, whose minus sign is a third wider than its digits).
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { SCHEMAS } from '../../src/scenes/schemas.ts';
import { extremeState, seededRand } from './extreme-states.ts';
import { gotoPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const browser = useBrowser();
let url: string;

beforeAll(() => {
  url = inject('siteUrl');
});

interface Grid { w: number; h: number; tw: number; th: number; contain: string; cells: string[] }

describe('live matrices: one contained box each, the size of its grid', () => {
  for (const width of [1440, 360]) {
    it(`every matrix of every figure at ${width} px`, async () => {
      const context = await browser().newContext({ viewport: { width, height: 900 } });
      try {
        const page = await context.newPage();
        let matrices = 0;
        for (const name of FIGURE_NAMES) {
          await gotoPage(page, `${url}embed.html#figure=${name}`);
          await page.waitForFunction(() => ['live', 'still'].includes((document.querySelector('tg-figure') as unknown as { status: string })?.status), null, { timeout: 60_000 });
          const grids: Grid[] = await page.evaluate(() =>
            [...document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll<HTMLElement>('.matrix')].map((g) => {
              const r = g.getBoundingClientRect(), t = g.querySelector('table')!.getBoundingClientRect();
              return { w: r.width, h: r.height, tw: t.width, th: t.height, contain: getComputedStyle(g).contain,
                cells: [...new Set([...g.querySelectorAll('.num')].map((n) => getComputedStyle(n).contain))] };
            }));
          for (const g of grids) {
            expect(g.contain, name).toBe('strict');
            expect(g.cells, name).toEqual(['none']);
            expect(Math.abs(g.w - g.tw), `${name}: grid ${g.w} wide, its table ${g.tw}`).toBeLessThanOrEqual(0.5);
            expect(Math.abs(g.h - g.th), `${name}: grid ${g.h} high, its table ${g.th}`).toBeLessThanOrEqual(0.5);
          }
          matrices += grids.length;
        }
        expect(matrices).toBeGreaterThan(20);
      } finally {
        await context.close();
      }
    }, 240_000);
  }

  it('on the chapter page, writing every number of the flagship figure lays out in a few ms, as on the embed page', async () => {
    const context = await browser().newContext({ viewport: { width: 1440, height: 900 } });
    try {
      const page = await context.newPage();
      const cost = async (path: string, fig: string) => {
        await gotoPage(page, `${url}${path}`);
        await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), fig);
        await page.waitForFunction((s) => (document.querySelector(s) as unknown as { status: string })?.status === 'live', fig, { timeout: 60_000 });
        return page.evaluate(async (s) => {
          const nums = [...document.querySelector(s)!.shadowRoot!.querySelectorAll('.matrix .num')].map((n) => n.firstChild as Text);
          const times: number[] = [];
          for (let k = 0; k < 21; k++) {
            for (const t of nums) t.data = (Math.sin(k + nums.indexOf(t))).toFixed(2);
            const t0 = performance.now();
            void document.body.offsetHeight;
            times.push(performance.now() - t0);
            await new Promise((r) => requestAnimationFrame(r));
          }
          return { cells: nums.length, median: times.sort((a, b) => a - b)[10]! };
        }, fig);
      };
      // 48 contained cells made it 15–19 ms on the chapter against 2–4 on the embed page. Today's layout costs the
      // chapter 1–3 × the embed page's (its big document; README), near the limit on a loaded machine (CI once
      // measured 2.96 ×, and a fresh npm test 5.4 ms against a floor of 6): as with the drag budget, a neighbour's burst lands on one measurement, a regression on
      // every one, so up to 3 attempts, each page measured afresh, and the first within the limit passes.
      const limit = (embedMs: number) => Math.max(3 * embedMs, 6);
      const attempts: { chapter: { cells: number; median: number }; embed: { cells: number; median: number } }[] = [];
      for (let k = 0; k < 3; k++) {
        const embed = await cost('embed.html#figure=arbitrary-axis', 'tg-figure');
        const chapter = await cost('', '#fig-arbitrary-axis tg-figure');
        attempts.push({ chapter, embed });
        if (chapter.median <= limit(embed.median)) break;
      }
      const last = attempts.at(-1)!;
      console.log(`[matrix-box] writing ${last.chapter.cells} numbers, forced layout: ${attempts.map((a, i) => `#${i + 1}: chapter ${a.chapter.median.toFixed(2)} ms, embed page ${a.embed.median.toFixed(2)} ms`).join('; ')}`);
      expect(last.chapter.cells).toBe(last.embed.cells);
      expect(last.chapter.median, `the chapter's layout in every attempt, limit max(3 × the embed page's, 6 ms)`).toBeLessThanOrEqual(limit(last.embed.median));
    } finally {
      await context.close();
    }
  }, 240_000);

  it('every number fits inside its cell, in states at the ends of every range, at 760 and 360 px', async () => {
    const rand = seededRand(7);
    const context = await browser().newContext({ viewport: { width: 760, height: 1000 } });
    try {
      const page = await context.newPage();
      const over: string[] = [];
      let checked = 0;
      for (const width of [760, 360]) {
        await page.setViewportSize({ width, height: 1000 });
        for (const name of FIGURE_NAMES) {
          await gotoPage(page, `${url}embed.html#figure=${name}`);
          await page.waitForFunction(() => ['live', 'still'].includes((document.querySelector('tg-figure') as unknown as { status: string })?.status), null, { timeout: 60_000 });
          for (let k = 0; k < 7; k++) {
            const state = extremeState(SCHEMAS[name].fields, k, rand);
            const ok = await page.evaluate((p) => (document.querySelector('tg-figure') as unknown as { setState(p: unknown): boolean }).setState(p), state);
            expect(ok, `${name}: setState(${JSON.stringify(state)})`).toBe(true);
            await page.waitForTimeout(300); // the panel is rewritten at most 5 times a second
            const found = await page.evaluate(() => [...document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll<HTMLElement>('.matrix .num')].flatMap((n) => {
              const text = n.firstChild;
              const box = n.getBoundingClientRect().width; // not clientWidth: that is rounded to a whole px
              if (!text || !text.textContent || !box) return []; // not shown (a matrix of another mode)
              const range = document.createRange();
              range.selectNodeContents(text);
              const cs = getComputedStyle(n);
              const room = box - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
              const ink = range.getBoundingClientRect().width;
              return [{ text: text.textContent, ink, room }];
            }));
            checked += found.length;
            const worst = found.filter((c) => c.ink > c.room + 0.01).sort((a, b) => b.ink - b.room - (a.ink - a.room))[0];
            if (worst) over.push(`${name} at ${width} px: "${worst.text}" is ${worst.ink.toFixed(1)} px in a cell with ${worst.room.toFixed(1)} px of room`);
          }
        }
      }
      expect(checked).toBeGreaterThan(5000);
      expect(over).toEqual([]);
    } finally {
      await context.close();
    }
  }, 400_000);
});
