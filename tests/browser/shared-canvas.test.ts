// Each figure's canvas (src/scenes/renderer.ts; the draw thread draws into it, src/scenes/draw/) covers its stage and
// nothing else, scrolls with the page without being drawn again, and what it shows is on the stage only. At 320 px
// and 2 device pixels per px, where the figures scroll with the text.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { drawStats, openPage } from './harness.ts';
import { twoFrames } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

const FIG = 'tg-figure[name="arbitrary-axis"]';

interface Read { canvas: number[]; stage: number[]; below: number[]; frames: number }

const read = (page: Page): Promise<Read> => page.evaluate((s) => {
  const root = document.querySelector(s)!.shadowRoot!;
  const box = (r: DOMRect) => [r.left, r.top, r.right, r.bottom];
  const frames = (window as unknown as { __tgRenderer: { frames: number } }).__tgRenderer.frames;
  return { canvas: box(root.querySelector('canvas.view')!.getBoundingClientRect()), stage: box(root.querySelector('.stage')!.getBoundingClientRect()), below: box(root.querySelector('.strip')!.getBoundingClientRect()), frames };
}, FIG);

describe('a figure’s canvas', () => {
  const browser = useBrowser();

  it('covers its stage exactly, scrolls with it without a new frame, and draws on the stage only', async () => {
    const w = await openPage(browser(), inject('siteUrl'), { viewport: { width: 320, height: 640 }, deviceScaleFactor: 2 });
    try {
      const { page } = w;
      await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), FIG);
      await page.waitForFunction((s) => (document.querySelector(s) as HTMLElement & { status: string }).status === 'live', FIG, { timeout: 30_000 });
      await twoFrames(page);
      await page.waitForTimeout(300);
      const a = await read(page);
      expect(a.canvas).toEqual(a.stage);

      // scrolled by a fraction of a pixel and more: it moves with the stage, and nothing is drawn for it
      for (const dy of [37.5, 11.25, -60]) {
        const before = await read(page);
        await page.evaluate((d) => window.scrollBy(0, d), dy);
        await twoFrames(page);
        const after = await read(page);
        expect(Math.abs(after.stage[1]! - before.stage[1]!), `the stage moved (scrollBy ${dy})`).toBeGreaterThan(5);
        expect(after.canvas).toEqual(after.stage);
        expect(after.frames, 'no frame posted for a scroll').toBe(before.frames);
      }

      // the drawing: the stage looks different with the canvas hidden; the strip under the stage looks the same
      const b = await read(page);
      const shot = (r: number[]) => page.screenshot({ clip: { x: r[0]!, y: r[1]!, width: r[2]! - r[0]!, height: r[3]! - r[1]! } });
      const stageOn = await shot(b.stage), belowOn = await shot(b.below);
      const hide = (v: string) => page.evaluate(([s, x]) => (document.querySelector(s!)!.shadowRoot!.querySelector<HTMLCanvasElement>('canvas.view')!.style.visibility = x!), [FIG, v]);
      await hide('hidden');
      await twoFrames(page);
      const stageOff = await shot(b.stage), belowOff = await shot(b.below);
      await hide('');
      expect(stageOn.equals(stageOff), 'the 3-D drawing is on the stage').toBe(false);
      expect(belowOn.equals(belowOff), 'nothing is drawn under the stage').toBe(true);
      expect((await drawStats(page)).created).toBe(1);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });
});
