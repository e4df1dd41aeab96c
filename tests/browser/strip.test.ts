// The message strip under a figure's view (src/embed/strip.ts): two lines high whatever it says; a longer message
// (a phone's hint, a refusal) gets a "more" button that opens the strip to show all of it, and "less" closes it.
// Before it, at 360 px the end of most hints ("Drag elsewhere to turn the view") and of every refusal ("Kept the last
// good state") was cut off, for readers who could not hover for the title.
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { openFigure, openPage, setFigureState } from './harness.ts';
import { twoFrames } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

interface Fig extends HTMLElement { status: string; setState(p: unknown): boolean }

const read = (page: Page) => page.evaluate(() => {
  const root = document.querySelector('tg-figure')!.shadowRoot!;
  const strip = root.querySelector<HTMLElement>('.strip')!, msg = root.querySelector<HTMLElement>('.strip .msg')!;
  const more = root.querySelector<HTMLButtonElement>('.strip-box .more')!;
  const below = root.querySelector('.below')!.getBoundingClientRect();
  const b = more.getBoundingClientRect(), s = strip.getBoundingClientRect();
  return {
    text: msg.textContent ?? '', role: strip.getAttribute('role'), stripHeight: s.height, belowTop: below.top,
    allShown: msg.scrollHeight <= msg.clientHeight + 1, button: !more.hidden && b.height > 0, label: more.textContent, expanded: more.getAttribute('aria-expanded'),
    buttonInside: b.left >= s.left && b.right <= s.right && b.top >= s.top && b.bottom <= s.bottom, liveHasButton: strip.contains(more),
    buttonTarget: b.width >= 24 && b.height >= 24, // WCAG 2.2's minimum target size
  };
});
const press = (page: Page) => page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector<HTMLButtonElement>('.strip-box .more')!.click());

describe('the message strip', () => {
  const browser = useBrowser();

  it('at 360 px a hint that does not fit gets “more”, which shows all of it, and “less”; a hint that fits gets none; nothing moves until pressed', async () => {
    const w = await openPage(browser(), 'about:blank', { viewport: { width: 360, height: 1000 } });
    try {
      let withButton = 0, without = 0;
      for (const name of FIGURE_NAMES) {
        await openFigure(w.page, inject('siteUrl'), name);
        await twoFrames(w.page);
        const closed = await read(w.page);
        expect(closed.liveHasButton, `${name}: the button is outside the live region`).toBe(false);
        if (!closed.button) {
          expect(closed.allShown, `${name}: “${closed.text}” is cut off, with no button`).toBe(true);
          without++;
          continue;
        }
        withButton++;
        expect(closed.allShown, `${name}: a button for a hint that fits`).toBe(false);
        expect([closed.label, closed.expanded, closed.buttonInside, closed.buttonTarget], name).toEqual(['more', 'false', true, true]);
        await press(w.page);
        await twoFrames(w.page);
        const open = await read(w.page);
        expect([open.allShown, open.label, open.expanded, open.text], name).toEqual([true, 'less', 'true', closed.text]);
        expect(open.stripHeight, `${name}: opened`).toBeGreaterThan(closed.stripHeight);
        await press(w.page);
        await twoFrames(w.page);
        const again = await read(w.page);
        expect([again.label, again.stripHeight, again.belowTop], `${name}: closed again`).toEqual(['more', closed.stripHeight, closed.belowTop]);
      }
      expect(withButton, 'hints longer than two lines at 360 px').toBeGreaterThan(3);
      expect(without, 'hints that fit (or none)').toBeGreaterThan(0);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('a refusal too long for two lines gets “more” too, from the keyboard; the next message closes the strip; the strip keeps its height', async () => {
    const w = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=arbitrary-axis`, { viewport: { width: 360, height: 1000 } });
    try {
      await w.page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live', null, { timeout: 30_000 });
      await twoFrames(w.page);
      const before = await read(w.page);
      expect(await setFigureState(w.page, { spin: 1 })).toBe(false);
      await twoFrames(w.page);
      const alert = await read(w.page);
      expect(alert.role).toBe('alert');
      expect(alert.text).toMatch(/Kept the last good state/);
      expect([alert.button, alert.allShown, alert.stripHeight, alert.belowTop]).toEqual([true, false, before.stripHeight, before.belowTop]);
      await w.page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector<HTMLButtonElement>('.strip-box .more')!.focus());
      await w.page.keyboard.press('Enter');
      await twoFrames(w.page);
      expect((await read(w.page)).allShown, 'Enter opens it').toBe(true);
      expect(await setFigureState(w.page, { angle: 'north' })).toBe(false);
      await twoFrames(w.page);
      const next = await read(w.page);
      expect([next.label, next.expanded, next.stripHeight]).toEqual(['more', 'false', before.stripHeight]);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('says how to use every figure’s view, with handles or without; on a touch screen, to press Turn view first (the button it names)', async () => {
    // The three figures without handles (axis-rotations, handedness, noncommuting) had an empty strip.
    for (const touch of [false, true]) {
      const w = await openPage(browser(), 'about:blank', { viewport: { width: 760, height: 1000 }, hasTouch: touch, isMobile: touch });
      try {
        for (const name of FIGURE_NAMES) {
          await openFigure(w.page, inject('siteUrl'), name);
          const r = await w.page.evaluate(() => {
            const root = document.querySelector('tg-figure')!.shadowRoot!;
            return { text: root.querySelector('.strip .msg')!.textContent ?? '', handles: root.querySelectorAll('.handle').length, buttons: [...root.querySelectorAll('button')].map((b) => b.textContent) };
          });
          const turn = touch ? /Press Turn view, then drag (the view to turn it|elsewhere to turn the view)\.$/ : /^(Drag the view to turn it|.* Drag elsewhere to turn the view)\.$/;
          expect(r.text, name).toMatch(turn);
          expect(r.text.startsWith('Drag the tip of'), `${name}: names its handles`).toBe(r.handles > 0);
          if (touch) expect(r.buttons, `${name}: has the button its hint names`).toContain('Turn view');
          if (!touch && r.handles === 0) {
            // And it does: a mouse drag across the view (from a point with no handle) turns it, its labels move.
            const labels = () => w.page.evaluate(() => (document.querySelector('tg-figure') as unknown as { labelBoxes(): { text: string; left: number; top: number }[] }).labelBoxes().map((l) => `${l.text} ${Math.round(l.left)},${Math.round(l.top)}`));
            await w.page.waitForFunction(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage.drawn') !== null);
            await twoFrames(w.page);
            const before = await labels();
            const box = (await w.page.evaluate(() => { const r = document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage')!.getBoundingClientRect(); return { x: r.left + r.width * 0.2, y: r.top + r.height * 0.8 }; }));
            await w.page.mouse.move(box.x, box.y);
            await w.page.mouse.down();
            for (let i = 1; i <= 8; i++) await w.page.mouse.move(box.x + i * 12, box.y - i * 4);
            await w.page.mouse.up();
            await twoFrames(w.page);
            expect(await labels(), `${name}: turned by a drag`).not.toEqual(before);
          }
        }
        expect(w.problems).toEqual([]);
      } finally {
        await w.close();
      }
    }
  });

  it('at 760 px the hints fit in two lines: no button', async () => {
    const w = await openPage(browser(), 'about:blank', { viewport: { width: 760, height: 1000 } });
    try {
      for (const name of FIGURE_NAMES) {
        await openFigure(w.page, inject('siteUrl'), name);
        await twoFrames(w.page);
        const r = await read(w.page);
        expect([r.button, r.allShown], name).toEqual([false, true]);
      }
    } finally {
      await w.close();
    }
  });
});
