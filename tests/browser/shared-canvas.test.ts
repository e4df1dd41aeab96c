// The page's one WebGL canvas (src/scenes/renderer.ts) covers the visible figures' stages, not the viewport: it sits
// on the stage, keeps its size (and its drawing buffer) while the page scrolls, and what it draws is on the stage and
// nowhere else. At 320 px and 2 device pixels per px, where the figures scroll with the text.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { openPage } from './harness.ts';
import { twoFrames } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

const FIG = 'tg-figure[name="arbitrary-axis"]';

interface Read { canvas: number[]; buffer: number[]; stage: number[]; below: number[] }

const read = (page: Page): Promise<Read> => page.evaluate((s) => {
  const c = document.querySelector<HTMLCanvasElement>('canvas[data-tg-renderer]')!;
  const root = document.querySelector(s)!.shadowRoot!;
  const box = (r: DOMRect) => [r.left, r.top, r.right, r.bottom];
  return { canvas: box(c.getBoundingClientRect()), buffer: [c.width, c.height], stage: box(root.querySelector('.stage')!.getBoundingClientRect()), below: box(root.querySelector('.strip')!.getBoundingClientRect()) };
}, FIG);

describe('the shared WebGL canvas', () => {
  const browser = useBrowser();

  it('covers the visible figure’s stage and no more, keeps its size while the page scrolls, and draws on the stage only', async () => {
    const w = await openPage(browser(), inject('siteUrl'), { viewport: { width: 320, height: 640 }, deviceScaleFactor: 2 });
    try {
      const { page } = w;
      await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), FIG);
      await page.waitForFunction((s) => (document.querySelector(s) as HTMLElement & { status: string }).status === 'live', FIG, { timeout: 30_000 });
      await twoFrames(page);
      const a = await read(page);
      const [cl, ct, cr, cb] = a.canvas, [sl, st, sr, sb] = a.stage;
      // on the stage, at most one device pixel beyond its edges rounded out (the canvasBox rule), one buffer pixel per device pixel
      expect(cl).toBeLessThanOrEqual(sl);
      expect(ct).toBeLessThanOrEqual(st);
      expect(cr).toBeGreaterThanOrEqual(sr);
      expect(cb).toBeGreaterThanOrEqual(sb);
      expect(cr - cl).toBeLessThanOrEqual(sr - sl + 1);
      expect(cb - ct).toBeLessThanOrEqual(sb - st + 1);
      expect(a.buffer).toEqual([Math.round((cr - cl) * 2), Math.round((cb - ct) * 2)]);

      // scrolled by a fraction of a pixel and more: it moves with the stage, same size, same buffer
      for (const dy of [37.5, 11.25, -60]) {
        const before = await read(page);
        await page.evaluate((d) => window.scrollBy(0, d), dy);
        await twoFrames(page);
        const after = await read(page);
        const moved = after.stage[1]! - before.stage[1]!;
        expect(Math.abs(moved), `the stage moved (scrollBy ${dy})`).toBeGreaterThan(5);
        expect(Math.abs(after.canvas[1]! - before.canvas[1]! - moved)).toBeLessThanOrEqual(0.5);
        expect(after.canvas[2]! - after.canvas[0]!).toBe(before.canvas[2]! - before.canvas[0]!);
        expect(after.canvas[3]! - after.canvas[1]!).toBe(before.canvas[3]! - before.canvas[1]!);
        expect(after.buffer).toEqual(a.buffer);
      }

      // the drawing: the stage looks different with the canvas hidden; the strip under the stage looks the same
      const b = await read(page);
      const shot = (r: number[]) => page.screenshot({ clip: { x: r[0]!, y: r[1]!, width: r[2]! - r[0]!, height: r[3]! - r[1]! } });
      const stageOn = await shot(b.stage), belowOn = await shot(b.below);
      await page.evaluate(() => (document.querySelector<HTMLCanvasElement>('canvas[data-tg-renderer]')!.style.visibility = 'hidden'));
      await twoFrames(page);
      const stageOff = await shot(b.stage), belowOff = await shot(b.below);
      await page.evaluate(() => (document.querySelector<HTMLCanvasElement>('canvas[data-tg-renderer]')!.style.visibility = ''));
      expect(stageOn.equals(stageOff), 'the 3-D drawing is on the stage').toBe(false);
      expect(belowOn.equals(belowOff), 'nothing is drawn under the stage').toBe(true);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });
});
