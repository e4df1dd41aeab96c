// While a figure's numbers stream (a drag), its fixed-size number boxes are painted into canvases over them instead of
// written into the DOM (src/embed/painted-text.ts). What the reader sees must not change at the swap: the painted
// panel is the same picture as the DOM panel of the same state, pixel for pixel, at 1 and 2 device pixels a px. The
// DOM catches up when the drag ends and when it rests while still pressed (what assistive technology reads), and with
// forced colours nothing is painted.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { openPage } from './harness.ts';
import { rawMouse, twoFrames, type RawMouse } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

const FIG = 'tg-figure';
const R_LABEL = 'R, columns t, u, v';

interface Fig extends HTMLElement {
  status: string;
  state: { axis: [number, number, number] };
  handlePosition(id: string): { x: number; y: number } | null;
}

/** What the panel holds now: how many boxes are painted, and the DOM text of R's cells. */
const panelNow = (page: Page) => page.evaluate(([s, label]) => {
  const root = document.querySelector(s)!.shadowRoot!;
  const cells = [...root.querySelector(`table[aria-label="${label}"]`)!.querySelectorAll('td')].map((td) => td.textContent ?? '');
  return { painted: root.querySelectorAll('.painted').length, canvases: root.querySelectorAll('.paint-canvas').length, cells };
}, [FIG, R_LABEL] as const);

/** R = [t u v] of the figure's current axis as the panel writes it (two decimals, U+2212 minus, no −0.00). */
const expectedCells = (page: Page) => page.evaluate(() => {
  const [x, y, z] = (document.querySelector('tg-figure') as unknown as Fig).state.axis;
  // The frame of (6.57)–(6.59) for an axis away from ±y: t = y × v / ‖y × v‖, u = v × t.
  const n = Math.hypot(z, x);
  const t = [z / n, 0, -x / n];
  const u = [y * t[2]! - z * t[1]!, z * t[0]! - x * t[2]!, x * t[1]! - y * t[0]!];
  const m = [t[0], u[0], x, 0, t[1], u[1], y, 0, t[2], u[2], z, 0, 0, 0, 0, 1] as number[];
  return m.map((v) => {
    const s = v.toFixed(2);
    return /^-0\.00$/.test(s) ? '0.00' : s.replace('-', '\u2212');
  });
});

async function openEmbed(deviceScaleFactor: number, colorScheme: 'light' | 'dark', forcedColors: 'active' | 'none' = 'none') {
  const w = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=arbitrary-axis`, {
    viewport: { width: 760, height: 1400 }, deviceScaleFactor, colorScheme, forcedColors,
  });
  await w.page.waitForFunction((s) => (document.querySelector(s) as Fig | null)?.status === 'live', FIG, { timeout: 60_000 });
  await w.page.waitForTimeout(500);
  return w;
}

/** Presses on the axis handle and drags it 30 moves along a diagonal (each move awaited), keeping it pressed. */
async function dragAndHold(page: Page): Promise<RawMouse> {
  const p = (await page.evaluate((s) => (document.querySelector(s) as Fig).handlePosition('axis'), FIG))!;
  expect(p, 'the axis handle is on screen').not.toBeNull();
  const mouse = rawMouse(await page.context().newCDPSession(page));
  await mouse.move(p.x, p.y);
  await mouse.down();
  for (let i = 1; i <= 30; i++) await mouse.move(p.x + 2 * i, p.y + i);
  await twoFrames(page);
  return mouse;
}

/** A picture of the panel, taken at once (CDP, no waiting for anything to settle: the panel rests STREAM_REST_MS after
 * the last move of a drag). */
const panelShot = async (page: Page): Promise<Buffer> => {
  const r = await page.evaluate((s) => {
    const b = document.querySelector(s)!.shadowRoot!.querySelector('.below')!.getBoundingClientRect();
    return { x: b.left + scrollX, y: b.top + scrollY, width: b.width, height: b.height };
  }, FIG);
  const cdp = await page.context().newCDPSession(page);
  try {
    const { data } = await cdp.send('Page.captureScreenshot', { format: 'png', clip: { ...r, scale: 1 }, captureBeyondViewport: false });
    return Buffer.from(data, 'base64');
  } finally {
    await cdp.detach();
  }
};

/**
 * How far apart two same-sized PNG pictures are (decoded in the page): for each shift of the second by −1, 0 or 1 px
 * in x and y, how many pixels differ by more than 40 levels in some channel. `centre` is that count unshifted,
 * `nearest` the least of the eight shifted ones; −1 when the sizes differ.
 */
const alignment = (page: Page, a: Buffer, b: Buffer): Promise<{ centre: number; nearest: number }> => page.evaluate(async ([a64, b64]) => {
  const pixels = async (b64: string) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const ctx = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
    ctx.drawImage(bitmap, 0, 0);
    return ctx.getImageData(0, 0, bitmap.width, bitmap.height);
  };
  const [pa, pb] = await Promise.all([pixels(a64), pixels(b64)]);
  if (pa.width !== pb.width || pa.height !== pb.height) return { centre: -1, nearest: -1 };
  const count = (dx: number, dy: number) => {
    let n = 0;
    for (let y = 1; y < pa.height - 1; y++) {
      for (let x = 1; x < pa.width - 1; x++) {
        const i = (y * pa.width + x) * 4, j = ((y + dy) * pa.width + x + dx) * 4;
        if (Math.abs(pa.data[i]! - pb.data[j]!) > 40 || Math.abs(pa.data[i + 1]! - pb.data[j + 1]!) > 40 || Math.abs(pa.data[i + 2]! - pb.data[j + 2]!) > 40) n++;
      }
    }
    return n;
  };
  let nearest = Infinity;
  for (const dy of [-1, 0, 1]) for (const dx of [-1, 0, 1]) if (dx || dy) nearest = Math.min(nearest, count(dx, dy));
  return { centre: count(0, 0), nearest };
}, [a.toString('base64'), b.toString('base64')] as const);

const browser = useBrowser();

describe('the panel’s numbers during a drag (src/embed/painted-text.ts)', () => {
  for (const [dpr, scheme] of [[1, 'light'], [2, 'dark'], [1.5, 'light']] as const) {
    it(`at ${dpr} device px a px (${scheme}): the painted panel shows the current numbers where the DOM puts them`, async () => {
      const w = await openEmbed(dpr, scheme);
      try {
        const { page } = w;
        // A busy machine can take longer than STREAM_REST_MS between the last move and the picture, and the panel has
        // rested by then: try again (at most 4 times) until the picture is of the painted panel.
        for (let attempt = 1; ; attempt++) {
          await page.evaluate((s) => (document.querySelector(s) as unknown as { setState(p: object): boolean }).setState({ axis: [0.2, 0.3, 1] }), FIG);
          await twoFrames(page);
          const before = await panelNow(page);
          const mouse = await dragAndHold(page);
          // The panel follows a drag PANEL_MS (200 ms) behind at most: wait for its last refresh, which paints, and
          // take the picture before the drag rests (STREAM_REST_MS, 500 ms after the last move).
          await page.waitForTimeout(300);
          const mid = await panelNow(page);
          const shotPainted = await panelShot(page);
          const want = await expectedCells(page);
          const stillPainted = (await panelNow(page)).painted;
          await mouse.up();
          const after = await panelNow(page);
          const shotDom = await panelShot(page);
          if (stillPainted !== 7 && attempt < 4) continue;
          // The boxes were painted (4 matrices and 3 fixed texts) and the DOM did not hold the numbers shown (a drag
          // that rests on the way writes them, so it holds those of an earlier moment): the first picture is the
          // canvases', not the DOM's.
          expect(mid.painted, 'boxes painted mid-drag').toBe(7);
          expect(stillPainted, `still painted when the first picture was taken (attempt ${attempt})`).toBe(7);
          expect(mid.cells, 'the DOM does not hold the numbers shown mid-drag').not.toEqual(want);
          expect(want, 'the drag changed R').not.toEqual(before.cells);
          // Once the drag ends the DOM has the last numbers and shows them; the picture is the same.
          expect(after.painted).toBe(0);
          expect(after.cells).toEqual(want);
          // The same picture, to the device pixel: the painted glyphs are where the DOM's are (no shift of either by
          // a pixel matches better, by far). Their edges are not identical: a canvas draws text with antialiasing of
          // its own, so some pixels of a glyph's edge differ (measured here at 1, 1.5 and 2: 1.7–2.2 % of the
          // panel's pixels by more than 40 levels, against 2.8–3.4 times as many for either picture 1 px off).
          const { centre, nearest } = await alignment(page, shotPainted, shotDom);
          expect(centre, 'the two pictures have the same size').toBeGreaterThanOrEqual(0);
          expect(centre, `pixels that differ unshifted (${centre}) against shifted by 1 px (at least ${nearest})`).toBeLessThan(nearest / 2);
          break;
        }
        expect(w.problems).toEqual([]);
      } finally {
        await w.close();
      }
    });
  }

  it('a drag that rests while still pressed puts its numbers into the DOM (what a screen reader reads)', async () => {
    const w = await openEmbed(1, 'light');
    try {
      const { page } = w;
      const mouse = await dragAndHold(page);
      const want = await expectedCells(page);
      await page.waitForFunction(([s, label, cells]) => {
        const root = document.querySelector(s)!.shadowRoot!;
        const shown = [...root.querySelector(`table[aria-label="${label}"]`)!.querySelectorAll('td')].map((td) => td.textContent);
        return root.querySelectorAll('.painted').length === 0 && shown.every((t, i) => t === cells[i]);
      }, [FIG, R_LABEL, want] as const, { timeout: 10_000 });
      // A new move paints again.
      const p = (await page.evaluate((s) => (document.querySelector(s) as Fig).handlePosition('axis'), FIG))!;
      await mouse.move(p.x + 3, p.y + 2);
      await twoFrames(page);
      expect((await panelNow(page)).painted).toBe(7);
      await mouse.up();
      expect((await panelNow(page)).painted).toBe(0);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('with forced colours nothing is painted: the DOM is written during the drag', async () => {
    const w = await openEmbed(1, 'light', 'active');
    try {
      const { page } = w;
      const before = await panelNow(page);
      const mouse = await dragAndHold(page);
      await page.waitForTimeout(400); // a panel refresh (PANEL_MS) has come during the drag
      const mid = await panelNow(page);
      await mouse.up();
      expect(mid.painted).toBe(0);
      expect(mid.canvases).toBe(0);
      expect(mid.cells).not.toEqual(before.cells);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });
});
