// The figures' labels never cover one another (src/scenes/label-layout.ts): in every figure at 360 and 760 px, and
// in the flagship at 320 px through a sweep of axes; nor the ring round a focused handle. Before the rule, the
// flagship's u and θ overlapped at 320 px, and its label v lay under the ring when the handle had the focus. And no
// label is cut by the stage's edge: before keepInside, at 360 px the cross figure's y lost its top in every state,
// and dot-shadow's b half of itself.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { SCHEMAS } from '../../src/scenes/schemas.ts';
import { extremeState, seededRand } from './extreme-states.ts';
import { openFigure, openPage, setFigureState, type WatchedPage } from './harness.ts';
import { twoFrames } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

interface Fig extends HTMLElement { status: string; built: boolean; setState(p: unknown): boolean }

/** Pairs of shown labels whose boxes overlap (by more than half a pixel), as 'a/b'. */
const overlaps = (page: Page, sel: string) => page.evaluate((s) => {
  // The labels the draw thread drew in the last frame (text and box, client CSS px).
  const drawn = (document.querySelector(s) as HTMLElement & { labelBoxes(): { text: string; left: number; top: number; width: number; height: number }[] }).labelBoxes();
  const boxes = drawn.map((l) => ({ t: l.text, r: { left: l.left, top: l.top, right: l.left + l.width, bottom: l.top + l.height } }));
  const out: string[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = 0; j < i; j++) {
      const a = boxes[i]!.r, b = boxes[j]!.r;
      if (a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5) out.push(`${boxes[j]!.t}/${boxes[i]!.t}`);
    }
  }
  return { shown: boxes.length, out };
}, sel);

/** The page's figure's handles (where a reader grabs each: handlePosition) that lie outside its stage. Before
 * shortenBeyondRadius, cayley's v of length 173 (its state's limit) had its knob 1,000–2,700 px above a 569 px stage. */
const handlesOffStage = (page: Page) => page.evaluate(() => {
  const f = document.querySelector('tg-figure') as HTMLElement & { handlePosition(id: string): { x: number; y: number } | null };
  const root = f.shadowRoot!;
  const st = root.querySelector('.stage')!.getBoundingClientRect();
  const knobs = [...root.querySelectorAll<HTMLElement>('.handle')].map((hd) => ({ id: hd.dataset.handle!, p: f.handlePosition(hd.dataset.handle!)! }));
  const off = knobs.filter(({ p }) => !(p.x >= st.left && p.x <= st.right && p.y >= st.top && p.y <= st.bottom));
  return { handles: knobs.length, off: off.map(({ id, p }) => `handle ${id} at ${Math.round(p.x - st.left)}, ${Math.round(p.y - st.top)} in a ${Math.round(st.width)} × ${Math.round(st.height)} stage`) };
});

/** A unit axis at azimuth a and elevation e (radians) about y. */
const axisAt = (a: number, e: number) => [Math.cos(e) * Math.cos(a), Math.sin(e), Math.cos(e) * Math.sin(a)];

describe('labels', () => {
  const browser = useBrowser();

  /** The flagship alone (the embed page) at 320 px, live. */
  const openFlagship = async (): Promise<WatchedPage> => {
    const w = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=arbitrary-axis`, { viewport: { width: 320, height: 900 } });
    await w.page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live', null, { timeout: 30_000 });
    return w;
  };

  it('no two labels of a figure overlap, in every figure at 760 and 360 px', async () => {
    for (const width of [760, 360]) {
      const w = await openPage(browser(), 'about:blank', { viewport: { width, height: 1100 } });
      try {
        let shownAll = 0;
        for (const name of FIGURE_NAMES) {
          await w.page.goto(`${inject('siteUrl')}embed.html#figure=${name}`);
          await w.page.waitForFunction(() => { const f = document.querySelector('tg-figure') as Fig | null; return f?.status === 'live' || (f?.status === 'still' && !f.built); }, null, { timeout: 30_000 });
          await twoFrames(w.page);
          const r = await overlaps(w.page, 'tg-figure');
          shownAll += r.shown;
          expect(r.out, `${name} at ${width} px`).toEqual([]);
        }
        expect(shownAll, 'labels were shown').toBeGreaterThan(40);
        expect(w.problems).toEqual([]);
      } finally {
        await w.close();
      }
    }
  });

  it('no label is cut by the stage’s edge (one partly on the stage is wholly on it) and no handle leaves the stage, in every figure at 760 and 360 px, at the ends of its ranges', async () => {
    const rand = seededRand(5);
    for (const width of [760, 360]) {
      const w = await openPage(browser(), 'about:blank', { viewport: { width, height: 1100 } });
      try {
        const cut: string[] = [];
        const offStage: string[] = [];
        let seen = 0;
        let handlesSeen = 0;
        for (const name of FIGURE_NAMES) {
          await openFigure(w.page, inject('siteUrl'), name);
          for (let k = -1; k < 7; k++) {
            if (k >= 0) expect(await setFigureState(w.page, extremeState(SCHEMAS[name].fields, k, rand)), `${name} state ${k}`).toBe(true);
            await twoFrames(w.page);
            const r = await w.page.evaluate(() => {
              const root = document.querySelector('tg-figure')!.shadowRoot!;
              const st = root.querySelector('.stage')!.getBoundingClientRect();
              const drawn = (document.querySelector('tg-figure') as HTMLElement & { labelBoxes(): { text: string; left: number; top: number; width: number; height: number }[] }).labelBoxes();
              const shown = drawn.filter((l) => l.text.trim()).map((l) => ({ t: l.text, r: { left: l.left, top: l.top, right: l.left + l.width, bottom: l.top + l.height } }));
              const onStage = shown.filter(({ r }) => r.right > st.left && r.left < st.right && r.bottom > st.top && r.top < st.bottom);
              const cutOff = onStage.filter(({ r }) => r.left < st.left - 0.5 || r.right > st.right + 0.5 || r.top < st.top - 0.5 || r.bottom > st.bottom + 0.5);
              return { seen: onStage.length, cut: cutOff.map(({ t, r }) => `"${t}" at ${Math.round(r.left - st.left)}, ${Math.round(r.top - st.top)} in a ${Math.round(st.width)} × ${Math.round(st.height)} stage`) };
            });
            seen += r.seen;
            for (const c of r.cut) cut.push(`${name} at ${width} px, state ${k}: ${c}`);
            // The handles: on the stage once the vector figures have eased their zoom to fit (320 ms).
            let knobs = await handlesOffStage(w.page);
            if (knobs.off.length) {
              await w.page.waitForTimeout(400);
              await twoFrames(w.page);
              knobs = await handlesOffStage(w.page);
            }
            handlesSeen += knobs.handles;
            for (const o of knobs.off) offStage.push(`${name} at ${width} px, state ${k}: ${o}`);
          }
        }
        expect(seen, 'labels were on the stages').toBeGreaterThan(300);
        expect(handlesSeen, 'handles were checked').toBeGreaterThan(50);
        expect(cut).toEqual([]);
        expect(offStage).toEqual([]);
        expect(w.problems).toEqual([]);
      } finally {
        await w.close();
      }
    }
  });

  it('cayley: a v longer than a drag reaches is drawn shortened to that length, its label and the live region say so, and Page Up keeps its length', async () => {
    const w = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=cayley&v=0,20,0`, { viewport: { width: 360, height: 1000 } });
    try {
      const { page } = w;
      await page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live', null, { timeout: 30_000 });
      await twoFrames(page);
      const look = () => page.evaluate(() => {
        const f = document.querySelector('tg-figure') as unknown as Fig & { labelBoxes(): { text: string }[]; handlePosition(id: string): { x: number; y: number }; state: { v: number[] } };
        const st = f.shadowRoot!.querySelector('.stage')!.getBoundingClientRect();
        const p = f.handlePosition('v');
        return { labels: f.labelBoxes().map((l) => l.text), knob: [p.x - st.left, p.y - st.top, st.width, st.height], len: Math.hypot(...f.state.v), live: f.shadowRoot!.querySelector('[aria-live]')!.textContent ?? '' };
      });
      const long = await look();
      expect(long.labels).toContain('v (shortened)');
      const [x, y, sw, sh] = long.knob as [number, number, number, number];
      expect(x > 0 && x < sw && y > 0 && y < sh, `knob at ${Math.round(x)}, ${Math.round(y)} in ${Math.round(sw)} × ${Math.round(sh)}`).toBe(true);
      // The knob sits at the tip shortened to the reach (1.8, straight up): above the origin, below the stage's top.
      expect(y).toBeLessThan(sh / 2);
      await page.waitForFunction(() => /drawn shortened to length 1\.80/.test(document.querySelector('tg-figure')!.shadowRoot!.querySelector('[aria-live]')!.textContent ?? ''), null, { timeout: 10_000 });
      await page.evaluate(() => (document.querySelector('tg-figure')!.shadowRoot!.querySelector('[data-handle="v"]') as HTMLElement).focus());
      await page.keyboard.press('PageUp'); // before: PageUp took ‖v‖ = 20 down to the reach
      expect((await look()).len).toBeCloseTo(20, 12);
      await page.keyboard.press('PageDown');
      expect((await look()).len).toBeCloseTo(20 / 1.1, 12);
      await page.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({ v: [0, 1.5, 0] }));
      await twoFrames(page);
      const short = await look();
      expect(short.labels).toContain('v');
      expect(short.labels).not.toContain('v (shortened)');
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('the flagship at 320 px keeps its labels apart through a sweep of axes and angles', async () => {
    const w = await openFlagship();
    try {
      await twoFrames(w.page);
      expect((await overlaps(w.page, 'tg-figure')).out, 'the default state (u and θ overlapped before)').toEqual([]);
      const found: string[] = [];
      for (let k = 0; k < 24; k++) {
        const a = (k / 24) * 2 * Math.PI;
        const axis = axisAt(a, 0.9 * Math.sin(3 * a));
        await setFigureState(w.page, { axis, angle: (k % 5) * 0.7 - 1.4 });
        await twoFrames(w.page);
        for (const o of (await overlaps(w.page, 'tg-figure')).out) found.push(`${o} at axis ${axis.map((x) => x.toFixed(2)).join(', ')}`);
      }
      expect(found).toEqual([]);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('a focused handle’s ring keeps the labels off it (without the focus they lie where it goes, for some axes)', async () => {
    const w = await openFlagship();
    try {
      const { page } = w;
      const ringHits = () => page.evaluate(() => {
        const root = document.querySelector('tg-figure')!.shadowRoot!;
        const hd = root.querySelector('.handle')!.getBoundingClientRect();
        const cx = hd.left + hd.width / 2, cy = hd.top + hd.height / 2; // the ring: 32 px across, centred on the handle
        const drawn = (document.querySelector('tg-figure') as HTMLElement & { labelBoxes(): { text: string; left: number; top: number; width: number; height: number }[] }).labelBoxes();
        return drawn.flatMap((l) => {
          const r = { left: l.left, top: l.top, right: l.left + l.width, bottom: l.top + l.height };
          return r.left < cx + 16 - 0.5 && cx - 16 < r.right - 0.5 && r.top < cy + 16 - 0.5 && cy - 16 < r.bottom - 0.5 ? [l.text] : [];
        });
      });
      const focused = () => page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.activeElement?.classList.contains('handle') ?? false);
      // Tab to the handle (the keyboard's way: its ring shows)
      for (let i = 0; i < 12 && !(await focused()); i++) await page.keyboard.press('Tab');
      expect(await focused(), 'Tab reaches the handle').toBe(true);
      let tried = 0;
      for (let k = 0; k < 36; k++) {
        const a = (k / 36) * 2 * Math.PI;
        const axis = axisAt(a, 0.2 + 0.6 * Math.sin(2 * a));
        expect(await focused(), 'the handle has the focus').toBe(true);
        await setFigureState(page, { axis });
        await twoFrames(page);
        expect(await ringHits(), `labels on the focused ring at axis ${axis.map((x) => x.toFixed(2)).join(', ')}`).toEqual([]);
        // without focus, is a label on the ring's place? then that axis showed the rule at work
        await page.evaluate(() => (document.querySelector('tg-figure')!.shadowRoot!.activeElement as HTMLElement).blur());
        await twoFrames(page);
        if ((await ringHits()).length) tried++;
        await page.keyboard.press('Tab'); // back to the handle from wherever blur left focus
        for (let i = 0; i < 12 && !(await focused()); i++) await page.keyboard.press('Shift+Tab');
        await twoFrames(page);
      }
      expect(tried, 'axes where, unfocused, a label lay where the ring goes').toBeGreaterThan(0);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });
});
