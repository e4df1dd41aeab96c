// Keyboard only, on the chapter page: the flagship `arbitrary-axis` figure through a full interaction with
// page.keyboard and no mouse at all — Tab into the figure, move the axis with the arrow keys (it stays a unit vector),
// change θ with + and −, the θ slider, Play/Pause and the step chooser, read the live region (it says the axis and the
// angle in numbers), see the focus at every stop, and Tab out again (no keyboard trap).
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { openPage, type WatchedPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const FIG = 'tg-figure[name="arbitrary-axis"]';
const DEG = Math.PI / 180;
type V3 = [number, number, number];
interface Fig extends HTMLElement {
  state: { axis: V3; angle: number; step: number; playing: boolean };
  status: string;
}

const browser = useBrowser();
let w: WatchedPage;
let page: Page;

/** The focused element, through shadow roots, described; and its focus indicator (outline, ring, or ::after ring). */
const FOCUS_PROBE = () => {
  let a: Element | null = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  const el = a as HTMLElement | null;
  if (!el || el === document.body) return null;
  const fig = el.getRootNode() instanceof ShadowRoot ? ((el.getRootNode() as ShadowRoot).host as HTMLElement) : null;
  const transparent = (c: string) => /rgba\(\d+, \d+, \d+, 0\)|transparent/.test(c);
  const cs = getComputedStyle(el);
  const after = getComputedStyle(el, '::after');
  const indicator = {
    outline: cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 1 && !transparent(cs.outlineColor) ? `${cs.outlineStyle} ${cs.outlineWidth} ${cs.outlineColor}` : '',
    boxShadow: cs.boxShadow !== 'none' ? cs.boxShadow : '',
    ring: after.content !== 'none' && after.borderTopStyle !== 'none' && parseFloat(after.borderTopWidth) >= 2 && !transparent(after.borderTopColor) ? `::after ${after.borderTopStyle} ${after.borderTopWidth} ${after.borderTopColor}` : '',
  };
  return {
    inFigure: fig?.getAttribute('name') ?? null,
    tag: el.tagName.toLowerCase(),
    handle: el.dataset.handle ?? null,
    role: el.getAttribute('role'),
    type: el.getAttribute('type'),
    text: (el.getAttribute('aria-label') ?? el.textContent ?? '').trim().slice(0, 40),
    focusVisible: el.matches(':focus-visible'),
    indicator,
    shown: !!(indicator.outline || indicator.boxShadow || indicator.ring),
  };
};
type Focus = NonNullable<ReturnType<typeof FOCUS_PROBE>>;

async function focused(): Promise<Focus | null> {
  return page.evaluate(FOCUS_PROBE);
}
async function state(): Promise<Fig['state']> {
  return page.evaluate((s) => ({ ...(document.querySelector(s) as Fig).state }), FIG);
}
async function liveText(): Promise<string> {
  return page.evaluate((s) => document.querySelector(s)!.shadowRoot!.querySelector('[aria-live]')?.textContent ?? '', FIG);
}
function expectFocusShown(f: Focus | null, where: string): asserts f is Focus {
  expect(f, `${where}: something has the focus`).not.toBeNull();
  expect(f!.focusVisible, `${where}: ${f!.tag} matches :focus-visible`).toBe(true);
  expect(f!.shown, `${where}: ${f!.tag}${f!.handle ? `[handle=${f!.handle}]` : ''} shows a focus indicator (outline, ring or box-shadow): ${JSON.stringify(f!.indicator)}`).toBe(true);
}
/** Numbers in a text, with the typographic minus read as a minus. */
const numbersIn = (text: string) => [...text.replace(/\u2212/g, '-').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));

function azEl(v: V3): { az: number; el: number } {
  const n = Math.hypot(...v);
  return { az: Math.atan2(v[0] / n, v[2] / n), el: Math.asin(v[1] / n) };
}

beforeAll(async () => {
  // A reader following a link to the figure (#fig-arbitrary-axis), as from the contents or a cross-reference:
  // the fragment sets where sequential focus navigation starts, so the next Tab goes on from the figure.
  w = await openPage(browser(), `${inject('siteUrl')}#fig-arbitrary-axis`, { viewport: { width: 1280, height: 900 }, colorScheme: 'light' });
  page = w.page;
  await page.waitForFunction((s) => (document.querySelector(s) as Fig | null)?.status === 'live', FIG, { timeout: 30_000 });
  await page.evaluate(() => {
    const seen = ((window as unknown as { __pointer: string[] }).__pointer = [] as string[]);
    for (const t of ['pointerdown', 'mousedown', 'click', 'pointermove', 'wheel']) addEventListener(t, (e) => (e as MouseEvent).detail !== 0 || t !== 'click' ? seen.push(t) : undefined, true);
  });
});
afterAll(async () => {
  await w?.close();
});

describe('keyboard only: the arbitrary-axis figure on the chapter page', () => {
  const stops: Focus[] = [];

  it('Tab goes into the figure: first the 3-D view, then the axis handle; each shows its focus', async () => {
    let f: Focus | null = null;
    for (let i = 0; i < 8 && f?.inFigure !== 'arbitrary-axis'; i++) {
      await page.keyboard.press('Tab');
      f = await focused();
      if (f && f.inFigure !== 'arbitrary-axis') expectFocusShown(f, `Tab ${i + 1}, before the figure`);
    }
    expectFocusShown(f, 'the first stop in the figure');
    expect(f.inFigure).toBe('arbitrary-axis');
    expect(f.tag).toBe('div'); // the 3-D view (role=group, tabindex 0)
    expect(f.role).toBe('group');
    stops.push(f);
    await page.keyboard.press('Tab');
    const h = await focused();
    expectFocusShown(h, 'the axis handle');
    expect(h.handle).toBe('axis');
    expect(h.text).toMatch(/axis/i);
    // The 3-D view, no longer focused, no longer shows its indicator: it was the focus that did.
    const viewNow = await page.evaluate((sel) => {
      const stage = document.querySelector(sel)!.shadowRoot!.querySelector('.stage')!;
      const cs = getComputedStyle(stage), after = getComputedStyle(stage, '::after');
      return { outline: cs.outlineStyle === 'none' ? '' : cs.outlineStyle, boxShadow: cs.boxShadow === 'none' ? '' : cs.boxShadow, ring: after.content === 'none' ? '' : after.borderTopStyle };
    }, FIG);
    const was = stops[0]!.indicator;
    expect(was.ring || was.boxShadow || was.outline, 'the 3-D view showed an indicator').not.toBe('');
    expect(viewNow, 'and shows none now').toEqual({ outline: '', boxShadow: '', ring: '' });
    stops.push(h);
  });

  it('arrow keys move the axis (5° steps, Shift 1°), and it stays a unit vector', async () => {
    const s0 = await state();
    const a0 = azEl(s0.axis);
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
    for (let i = 0; i < 2; i++) await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowLeft');
    const s1 = await state();
    expect(s1.axis).not.toEqual(s0.axis);
    expect(Math.abs(Math.hypot(...s1.axis) - 1)).toBeLessThan(1e-12);
    const a1 = azEl(s1.axis);
    expect(a1.az - a0.az).toBeCloseTo(14 * DEG, 9); // +3 × 5°, −1°
    expect(a1.el - a0.el).toBeCloseTo(10 * DEG, 9);
    // Down past the equator and round the pole: still unit, exactly ±y at the pole.
    for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowDown');
    const s2 = await state();
    expect(s2.axis).toEqual([0, -1, 0]);
    for (let i = 0; i < 9; i++) await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowLeft');
    const s3 = await state();
    expect(Math.abs(Math.hypot(...s3.axis) - 1)).toBeLessThan(1e-12);
    expect(azEl(s3.axis).el).toBeCloseTo(-45 * DEG, 9);
    expect((await focused())?.handle).toBe('axis'); // the keys did not move the focus
  });

  it('+ and − change θ (5° a press), and the live region says the axis and the angle in numbers', async () => {
    const s0 = await state();
    await page.keyboard.press('+');
    await page.keyboard.press('+');
    await page.keyboard.press('-');
    const s1 = await state();
    expect(s1.angle - s0.angle).toBeCloseTo(5 * DEG, 12);
    expect(s1.axis).toEqual(s0.axis);
    // The live region (polite, atomic) is written a moment after the keys stop.
    await page.waitForFunction(
      ([sel, deg]) => {
        const t = document.querySelector(sel)!.shadowRoot!.querySelector('[aria-live]')?.textContent ?? '';
        return t.includes(`${Math.round(deg)}°`);
      },
      [FIG, (s1.angle * 180) / Math.PI] as const,
      { timeout: 5_000 },
    );
    const text = await liveText();
    const attrs = await page.evaluate((s) => {
      const live = document.querySelector(s)!.shadowRoot!.querySelector('[aria-live]')!;
      return { live: live.getAttribute('aria-live'), atomic: live.getAttribute('aria-atomic') };
    }, FIG);
    expect(attrs.live).toBe('polite');
    console.log(`[keyboard] live region: “${text}”`);
    expect(text).toMatch(/axis/i);
    expect(text).toMatch(/θ|theta|angle/i);
    const nums = numbersIn(text);
    const [x, y, z] = s1.axis;
    const axisAt = nums.findIndex((n, i) => Math.abs(n - x) <= 0.0051 && Math.abs(nums[i + 1]! - y) <= 0.0051 && Math.abs(nums[i + 2]! - z) <= 0.0051);
    expect(axisAt, `the axis (${s1.axis.map((c) => c.toFixed(2)).join(', ')}) in “${text}”`).toBeGreaterThanOrEqual(0);
    const deg = (s1.angle * 180) / Math.PI;
    expect(nums.some((n) => Math.abs(n - deg) <= 0.51), `θ = ${deg.toFixed(1)}° in “${text}”`).toBe(true);
  });

  it('the θ slider, Play/Pause and the step chooser work from the keyboard, each with its focus shown', async () => {
    // Tab on from the handle to the slider.
    let f: Focus | null = null;
    for (let i = 0; i < 4 && f?.type !== 'range'; i++) {
      await page.keyboard.press('Tab');
      f = await focused();
      expectFocusShown(f, `Tab ${i + 1} after the handle`);
      expect(f.inFigure).toBe('arbitrary-axis');
    }
    expect(f!.type).toBe('range');
    stops.push(f!);
    const s0 = await state();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const s1 = await state();
    expect((s1.angle - s0.angle) / DEG).toBeCloseTo(2, 6); // the slider's own step: 1°
    // + / − inside the slider belong to the slider (a range input), not to the figure's angle keys: no double step.
    await page.keyboard.press('Tab');
    const play = await focused();
    expectFocusShown(play, 'Play');
    expect(play.tag).toBe('button');
    expect(play.text).toMatch(/play/i);
    stops.push(play);
    await page.keyboard.press('Enter');
    expect((await state()).playing).toBe(true);
    await page.waitForTimeout(300);
    await page.keyboard.press('Space');
    const paused = await state();
    expect(paused.playing).toBe(false);
    await page.keyboard.press('Tab');
    const step = await focused();
    expectFocusShown(step, 'the step chooser');
    expect(step.role).toBe('radio');
    stops.push(step);
    await page.keyboard.press('ArrowRight');
    expect((await state()).step).toBe(1);
    await page.keyboard.press('ArrowRight');
    expect((await state()).step).toBe(2);
    const moved = await focused();
    expect(moved?.role).toBe('radio');
    expect(moved?.focusVisible).toBe(true);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    expect((await state()).step).toBe(0);
  });

  it('Tab leaves the figure (no keyboard trap), and Shift+Tab comes back in', async () => {
    let f: Focus | null = null;
    for (let i = 0; i < 12; i++) {
      await page.keyboard.press('Tab');
      f = await focused();
      if (!f || f.inFigure !== 'arbitrary-axis') break;
      expectFocusShown(f, `Tab ${i + 1} inside the figure's panel`);
    }
    expect(f?.inFigure ?? null, 'focus left the figure').not.toBe('arbitrary-axis');
    if (f) expectFocusShown(f, 'the first stop after the figure');
    for (let i = 0; i < 12; i++) {
      await page.keyboard.press('Shift+Tab');
      f = await focused();
      if (f?.inFigure === 'arbitrary-axis') break;
    }
    expect(f?.inFigure).toBe('arbitrary-axis');
    expectFocusShown(f, 'back in the figure');
  });

  it('used no pointer at all, and logged no console problem', async () => {
    const pointer = await page.evaluate(() => (window as unknown as { __pointer: string[] }).__pointer);
    expect(pointer).toEqual([]);
    expect(w.problems).toEqual([]);
    expect(stops.length).toBeGreaterThanOrEqual(5);
  });
});

describe('keyboard only: a free handle (the cross figure’s a), from the zero vector', () => {
  let fw: WatchedPage;
  const CROSS = 'tg-figure';
  const a = () => fw.page.evaluate((s) => [...(document.querySelector(s) as unknown as { state: { a: V3 } }).state.a] as V3, CROSS);
  const len = (v: V3) => Math.hypot(...v);

  beforeAll(async () => {
    fw = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=cross&a=0,0,0`, { viewport: { width: 800, height: 1000 } });
    await fw.page.waitForFunction((s) => (document.querySelector(s) as unknown as { status: string } | null)?.status === 'live', CROSS, { timeout: 30_000 });
    for (let i = 0; i < 8; i++) {
      await fw.page.keyboard.press('Tab');
      const h = await fw.page.evaluate(() => {
        let el: Element | null = document.activeElement;
        while (el?.shadowRoot?.activeElement) el = el.shadowRoot.activeElement;
        return (el as HTMLElement | null)?.dataset?.handle ?? null;
      });
      if (h === 'a') return;
    }
    throw new Error('Tab never reached the handle of a');
  });
  afterAll(() => fw?.close());

  it('says Page Up / Page Down in its name and its hint; Page Up grows a zero a, the arrows turn it at the same length, Page Down never reaches zero', async () => {
    const name = await fw.page.evaluate((s) => document.querySelector(s)!.shadowRoot!.querySelector('[data-handle="a"]')!.getAttribute('aria-label'), CROSS);
    expect(name).toMatch(/Page Up and Page Down/);
    const hint = await fw.page.evaluate((s) => document.querySelector(s)!.shadowRoot!.querySelector('.strip')!.textContent, CROSS);
    expect(hint, 'the visible hint under the 3-D view').toMatch(/Page Up\/Down: length/);
    expect(await a()).toEqual([0, 0, 0]);
    await fw.page.keyboard.press('ArrowRight'); // no direction to turn yet: nothing happens, nothing breaks
    expect(await a()).toEqual([0, 0, 0]);
    await fw.page.keyboard.press('PageUp');
    const grown = await a();
    expect(len(grown)).toBeCloseTo(0.5, 12);
    await fw.page.keyboard.press('PageUp');
    expect(len(await a())).toBeCloseTo(0.55, 12);
    const before = await a();
    await fw.page.keyboard.press('ArrowRight');
    const turned = await a();
    expect(len(turned)).toBeCloseTo(0.55, 12);
    const cos = (before[0] * turned[0] + before[1] * turned[1] + before[2] * turned[2]) / (len(before) * len(turned));
    expect(Math.acos(Math.min(1, cos)) / DEG).toBeCloseTo(5, 6);
    for (let i = 0; i < 40; i++) await fw.page.keyboard.press('PageDown');
    expect(len(await a())).toBeCloseTo(0.05, 12);
    expect(fw.problems).toEqual([]);
  });
});
