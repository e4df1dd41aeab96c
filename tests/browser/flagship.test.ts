// The flagship's budgets (issue 4): main-thread time per pointermove while dragging the axis, no long task, a flat
// heap over 5,000 moves, and the size of the JavaScript (the <tg-figure> entry without three; everything).
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { timeLimit } from './harness.ts';
import { dragAgainstPeer, describeAttempts } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

const DIST = inject('distDir'); // what global-setup built
const VIEWPORT = { width: 1000, height: 900 };

interface Fig extends HTMLElement {
  state: Record<string, unknown>;
  status: string;
  handlePosition(id: string): { x: number; y: number } | null;
}

async function metric(cdp: CDPSession, name: string): Promise<number> {
  const { metrics } = (await cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  return metrics.find((m) => m.name === name)!.value;
}

/** The i-th point of a small circle about (cx, cy), 60 points a turn (the axis tip stays on the front of the sphere). */
const onCircle = (cx: number, cy: number, i: number): [number, number] => {
  const a = (i / 60) * 2 * Math.PI;
  return [cx + 30 * Math.cos(a), cy + 30 * Math.sin(a)];
};

describe('arbitrary-axis budgets', () => {
  const browser = useBrowser();
  let page: Page;
  let cdp: CDPSession;
  let start: { x: number; y: number };

  beforeAll(async () => {
    const context = await browser().newContext({ viewport: VIEWPORT });
    page = await context.newPage();
    await page.goto(`${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
    await page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live');
    await page.waitForTimeout(300);
    cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
  });

  afterAll(async () => {
    await page?.mouse.up().catch(() => {});
  });

  it('≤ 2 ms of main-thread time per pointermove over a 300-move drag, and no task over 50 ms', async () => {
    const axis0 = await page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis);
    const longTask = timeLimit(50);
    // 20 warm-up moves, then 300 counted ones round a small circle about the handle (the tip stays on the sphere's front)
    const { best, all } = await dragAgainstPeer({ page, cdp, browser: browser(), viewport: VIEWPORT, path: (p, i) => onCircle(p.x, p.y, i), budget: 2, longTaskLimit: longTask.limit });
    const axis1 = await page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis);
    const frames = await page.evaluate(() => (window as unknown as { __tgRenderer: { frames: number } }).__tgRenderer.frames);
    console.log(`[flagship] main-thread time per pointermove (CDP TaskDuration ÷ 300), ${describeAttempts(all)}; frames so far ${frames}`);
    expect(axis1).not.toEqual(axis0);
    expect(best.figure.moves).toBeGreaterThanOrEqual(300);
    expect(best.figure.taskMsPerMove, `main-thread ms per pointermove, limit ${best.limit.why}`).toBeLessThanOrEqual(best.limit.limit);
    expect(best.figure.longest, `longest task during the drag (ms), limit ${longTask.why}`).toBeLessThanOrEqual(longTask.limit);
    start = (await page.evaluate(() => (document.querySelector('tg-figure') as Fig).handlePosition('axis')))!;
    await page.mouse.move(start.x, start.y);
    await page.mouse.down(); // hold the handle for the heap test
  });

  it('the JS heap after 5,000 drag moves is within 2 MB of its value after the first 500', async () => {
    // The same pointermove events the mouse sends (pointer 1, captured by the handle), dispatched in the page so
    // 5,000 of them take seconds, not minutes; a frame is drawn after every second move.
    const drag = (from: number, n: number) =>
      page.evaluate(
        async ([cx, cy, from, n]) => {
          const handle = document.querySelector('tg-figure')!.shadowRoot!.querySelector('.handle')!;
          for (let i = from; i < from + n; i++) {
            const a = (i / 60) * 2 * Math.PI;
            const init = { pointerId: 1, pointerType: 'mouse', isPrimary: true, buttons: 1, bubbles: true, composed: true, clientX: cx + 30 * Math.cos(a), clientY: cy + 30 * Math.sin(a) };
            handle.dispatchEvent(new PointerEvent('pointermove', init));
            if (i % 2) await new Promise(requestAnimationFrame);
          }
        },
        [start.x, start.y, from, n] as const,
      );
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      return metric(cdp, 'JSHeapUsedSize');
    };
    const axis0 = await page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis);
    await drag(0, 500);
    const h500 = await heap();
    await drag(500, 4500);
    const h5000 = await heap();
    const axis1 = await page.evaluate(() => (document.querySelector('tg-figure') as Fig).state.axis);
    console.log(`[flagship] heap after 500 moves ${(h500 / 1e6).toFixed(2)} MB, after 5,000 ${(h5000 / 1e6).toFixed(2)} MB`);
    expect(axis1).not.toEqual(axis0); // the events really dragged
    expect(h5000 - h500).toBeLessThan(2 * 1024 * 1024);
  }, 600_000);
});

describe('JavaScript size', () => {
  const gz = (file: string) => gzipSync(readFileSync(file)).length;
  const assets = readdirSync(resolve(DIST, 'assets')).filter((f) => f.endsWith('.js'));

  it('the <tg-figure> entry (define chunk and its static imports) is ≤ 60 KB gzip and has no three.js', () => {
    const define = assets.find((f) => f.startsWith('define-'));
    expect(define, 'a define-*.js chunk').toBeTruthy();
    const seen = new Set<string>();
    const visit = (f: string) => {
      if (seen.has(f)) return;
      seen.add(f);
      const text = readFileSync(resolve(DIST, 'assets', f), 'utf8');
      // static imports only: `import … from "./x.js"` / `import "./x.js"` (dynamic import() chunks are lazy)
      for (const m of text.matchAll(/(?:^|[;}\n])\s*import\s*(?:[^'"();]*?from\s*)?["']\.\/([^"']+\.js)["']/g)) visit(m[1]);
    };
    visit(define!);
    const total = [...seen].reduce((s, f) => s + gz(resolve(DIST, 'assets', f)), 0);
    const text = [...seen].map((f) => readFileSync(resolve(DIST, 'assets', f), 'utf8')).join('\n');
    console.log(`[size] tg-figure entry: ${[...seen].join(', ')} = ${(total / 1024).toFixed(1)} KB gzip`);
    expect(total).toBeLessThanOrEqual(60 * 1024);
    expect(text).not.toMatch(/WebGLRenderer|THREE\.WebGLRenderer|"WebGL2RenderingContext"/);
  });

  it('all JavaScript ≤ 250 KB gzip', () => {
    const all = [...assets.map((f) => resolve(DIST, 'assets', f)), resolve(DIST, 'embed/tg-embed.js')];
    const total = all.reduce((s, f) => s + gz(f), 0);
    console.log(`[size] all JS: ${(total / 1024).toFixed(1)} KB gzip in ${all.length} files`);
    expect(total).toBeLessThanOrEqual(250 * 1024);
  });
});
