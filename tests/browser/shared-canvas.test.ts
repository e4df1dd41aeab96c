// Each figure's canvas (src/scenes/renderer.ts; the draw thread draws into it, src/scenes/draw/) covers its stage and
// nothing else, scrolls with the page without being drawn again, and what it shows is on the stage only. At 320 px
// and 2 device pixels per px, where the figures scroll with the text. And its pace (src/scenes/draw/pace.ts): on a
// software rasterizer a large view is drawn with fewer pixels while it is dragged, and sharp again when it stops.
// And its first frame: the still shows until it, and the handles are on their knobs before it.
import type { BrowserContext, Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { drawStats, openPage } from './harness.ts';
import { rawMouse, stageBox, twoFrames } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';
import { MOVING_PIXELS, SETTLE_MS } from '../../src/scenes/draw/pace.ts';

const FIG = 'tg-figure[name="arbitrary-axis"]';

interface Read { canvas: number[]; stage: number[]; below: number[]; frames: number }

const read = (page: Page): Promise<Read> => page.evaluate((s) => {
  const root = document.querySelector(s)!.shadowRoot!;
  const box = (r: DOMRect) => [r.left, r.top, r.right, r.bottom];
  const frames = (window as unknown as { __tgRenderer: { frames: number } }).__tgRenderer.frames;
  return { canvas: box(root.querySelector('canvas.view')!.getBoundingClientRect()), stage: box(root.querySelector('.stage')!.getBoundingClientRect()), below: box(root.querySelector('.strip')!.getBoundingClientRect()), frames };
}, FIG);

/** The embed page's flagship, once its view has covered its still; its stage, and the stage less 4 px all round. */
async function coveredEmbed(context: BrowserContext) {
  const page = await context.newPage();
  await page.goto(`${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
  await page.waitForFunction(() => document.querySelector('tg-figure')?.shadowRoot?.querySelector('.stage.covered') !== null, null, { timeout: 30_000 });
  const stage = await stageBox(page);
  return { page, stage, clip: { x: stage.x + 4, y: stage.y + 4, width: stage.width - 8, height: stage.height - 8 } };
}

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
      // (the still too: it is under the view, covered by its opaque picture, and would show in its place)
      const hide = (v: string) => page.evaluate(([s, x]) => {
        for (const el of document.querySelector(s!)!.shadowRoot!.querySelectorAll<HTMLElement>('canvas.view, .still')) el.style.visibility = x!;
      }, [FIG, v]);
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

  it('a large view dragged on a software rasterizer is drawn with at most MOVING_PIXELS pixels, and sharp once it stops', async () => {
    const w = await openPage(browser(), `${inject('siteUrl')}embed.html#figure=arbitrary-axis`, { viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    try {
      const { page } = w;
      await page.waitForFunction(() => (document.querySelector('tg-figure') as HTMLElement & { status: string } | null)?.status === 'live', null, { timeout: 30_000 });
      await page.waitForTimeout(300);
      const stats = () => drawStats(page);
      const stage = await stageBox(page);
      expect(stage.width * stage.height, 'the view is larger than MOVING_PIXELS').toBeGreaterThan(MOVING_PIXELS);
      let rest = await stats();
      for (let t = 0; t < 100 && rest.frames < 1; t++) {
        await page.waitForTimeout(100);
        rest = await stats();
      }
      expect(rest.lastPixelRatio, 'at rest, drawn at the page’s ratio').toBe(1);

      const p = (await page.evaluate(() => (document.querySelector('tg-figure') as unknown as { handlePosition(id: string): { x: number; y: number } | null }).handlePosition('axis')))!;
      const mouse = rawMouse(await page.context().newCDPSession(page));
      await mouse.move(p.x, p.y);
      await mouse.down();
      for (let i = 1; i <= 24; i++) await mouse.move(p.x + 3 * i, p.y + 2 * i);
      await twoFrames(page);
      const moving = await stats();
      await mouse.up();
      if (rest.software) {
        // the ratio that makes the stage MOVING_PIXELS pixels, from pace.ts's rule
        expect(moving.lastPixelRatio).toBeCloseTo(Math.sqrt(MOVING_PIXELS / (stage.width * stage.height)), 2);
      } else {
        expect(moving.lastPixelRatio, 'a graphics card draws every pixel').toBe(1);
      }
      await page.waitForTimeout(SETTLE_MS + 250);
      await twoFrames(page);
      const settled = await stats();
      expect(settled.lastPixelRatio, 'drawn sharp again').toBe(1);
      if (rest.software) expect(settled.frames, 'one more frame once it stopped').toBeGreaterThan(moving.frames);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  });

  it('from the moment it is live its handle is on its knob, and its still shows until its first frame', async () => {
    // Every animation frame from the page's start, once the figure is live: how far the handle's element is from
    // where the knob is drawn (handlePosition), whether the still is hidden, and how many frames were sent.
    const sampler = `(() => {
      const samples = (window.__firstFrames = []);
      const tick = () => {
        const f = document.querySelector('tg-figure');
        if (f && f.status === 'live') {
          const root = f.shadowRoot;
          const r = root.querySelector('.handle').getBoundingClientRect();
          const p = f.handlePosition('axis');
          samples.push({ frames: window.__tgRenderer ? window.__tgRenderer.frames : 0,
            stillHidden: getComputedStyle(root.querySelector('.still')).visibility === 'hidden',
            viewHidden: getComputedStyle(root.querySelector('canvas.view')).visibility === 'hidden',
            covered: root.querySelector('.stage').classList.contains('covered'),
            off: Math.hypot(r.left + r.width / 2 - p.x, r.top + r.height / 2 - p.y) });
        }
        if (samples.length < 40) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    })()`;
    const context = await browser().newContext({ viewport: { width: 1000, height: 900 } });
    try {
      await context.addInitScript(sampler);
      const page = await context.newPage();
      await page.goto(`${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
      await page.waitForFunction(() => (window as unknown as { __firstFrames: unknown[] }).__firstFrames.length >= 40, null, { timeout: 30_000 });
      const samples = await page.evaluate(() => (window as unknown as { __firstFrames: { frames: number; stillHidden: boolean; viewHidden: boolean; covered: boolean; off: number }[] }).__firstFrames);
      expect(samples[0]!.frames, 'sampled from before the first frame').toBe(0);
      expect(samples.at(-1)!.frames, 'drawn by the end').toBeGreaterThan(0);
      for (const [i, s] of samples.entries()) {
        expect(s.off, `sample ${i}: the handle's element is on its knob`).toBeLessThan(1);
        expect(s.viewHidden, `sample ${i}: the view is over the still (empty until its first picture)`).toBe(false);
        if (!s.covered) expect(s.stillHidden, `sample ${i}: not yet covered, the still shows`).toBe(false);
      }
      expect(samples[0]!.covered, 'covered only after its first picture').toBe(false);
      // then the still, covered by the view's opaque picture, is hidden (for assistive technology too)
      await page.waitForFunction(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage.covered') !== null, null, { timeout: 10_000 });
      expect(await page.evaluate(() => getComputedStyle(document.querySelector('tg-figure')!.shadowRoot!.querySelector('.still')!).visibility)).toBe('hidden');
    } finally {
      await context.close();
    }
  });

  it('the stage is never empty while a figure comes to life: the still shows until the view has its first picture', async () => {
    // Screenshots of the stage from the moment it is live until a few after the view took the still's place; each is
    // compared with the stage with neither the still nor the view (its background only), which none may equal.
    const context = await browser().newContext({ viewport: { width: 640, height: 800 } });
    try {
      const page = await context.newPage();
      await page.goto(`${inject('siteUrl')}embed.html#figure=arbitrary-axis`);
      await page.waitForFunction(() => (document.querySelector('tg-figure') as HTMLElement & { status: string } | null)?.status === 'live', null, { timeout: 30_000, polling: 'raf' });
      const stage = await stageBox(page);
      const clip = { x: stage.x + 4, y: stage.y + 4, width: stage.width - 8, height: stage.height - 8 };
      const drawn = () => page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage')!.classList.contains('drawn'));
      // Until three shots after the view took over, or 40 s: on a busy machine (two cores shared with the Node tests
      // and the draw thread) a first picture can take seconds, longer than a fixed number of shots lasts.
      const shots: { shot: Buffer; drawn: boolean }[] = [];
      const started = Date.now();
      for (let after = 0; after < 3 && Date.now() - started < 40_000; ) {
        const d = await drawn();
        shots.push({ shot: await page.screenshot({ clip }), drawn: d });
        if (d) after++;
      }
      const waited = `${shots.length} shots in ${((Date.now() - started) / 1000).toFixed(1)} s`;
      await page.evaluate(() => {
        const root = document.querySelector('tg-figure')!.shadowRoot!;
        for (const el of root.querySelectorAll<HTMLElement>('.still, canvas.view')) el.style.visibility = 'hidden';
      });
      await twoFrames(page);
      const empty = await page.screenshot({ clip });
      expect(shots.filter((s) => s.drawn).length, `the view took the still’s place (${waited})`).toBe(3);
      for (const [i, s] of shots.entries()) expect(s.shot.equals(empty), `shot ${i} of ${waited} (${s.drawn ? 'view' : 'still'}): the stage is not empty`).toBe(false);
    } finally {
      await context.close();
    }
  });

  it('the view’s picture is opaque, the stage’s own colour where the scene draws nothing, and the focus ring is drawn over it', async () => {
    // Opaque: a magenta stage under it changes nothing on screen (an alpha picture would show it everywhere but the
    // scene). So the still under the view is covered from the moment the browser shows the picture, however late.
    const context = await browser().newContext({ viewport: { width: 640, height: 800 } });
    try {
      const { page, stage, clip } = await coveredEmbed(context);
      const setStage = (bg: string) => page.evaluate((c) => { document.querySelector('tg-figure')!.shadowRoot!.querySelector<HTMLElement>('.stage')!.style.background = c; }, bg);
      const frames = () => page.evaluate(() => (window as unknown as { __tgRenderer: { frames: number } }).__tgRenderer.frames);
      await twoFrames(page);
      const f0 = await frames();
      const plain = await page.screenshot({ clip });
      await setStage('#ff00ff');
      await twoFrames(page);
      const magenta = await page.screenshot({ clip });
      await setStage('');
      expect(await frames(), 'no frame drawn meanwhile').toBe(f0);
      expect(magenta.equals(plain), 'the magenta stage does not show through the view').toBe(true);

      // The ring round the focused 3-D view shows over its opaque picture: a strip along its left edge, inside the ring.
      const whole = { x: Math.ceil(stage.x) + 1, y: stage.y + stage.height / 4, width: 1, height: stage.height / 2 };
      const unfocused = await page.screenshot({ clip: whole });
      await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector<HTMLElement>('.stage')!.focus({ focusVisible: true } as FocusOptions));
      await twoFrames(page);
      const focusedShot = await page.screenshot({ clip: whole });
      expect(await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.activeElement?.matches('.stage:focus-visible') ?? false), 'the stage has the focus, visibly').toBe(true);
      expect(focusedShot.equals(unfocused), 'the focus ring is on screen').toBe(false);
    } finally {
      await context.close();
    }
  });

  it('a theme change on a live figure never leaves the stage empty: the old view shows until the new one has drawn', async () => {
    const context = await browser().newContext({ viewport: { width: 640, height: 800 } });
    try {
      const { page, clip } = await coveredEmbed(context);
      const views = () => page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll('canvas.view').length);
      const light = await page.screenshot({ clip });
      // Shots until the old view is gone and three more, or 40 s.
      const shots: Buffer[] = [];
      const counts: number[] = [];
      const started = Date.now();
      const shootUntilOneView = async () => {
        for (let after = 0; after < 3 && Date.now() - started < 40_000; ) {
          const n = await views();
          counts.push(n);
          shots.push(await page.screenshot({ clip }));
          if (n === 1) after++;
        }
      };
      await page.evaluate(() => document.querySelector('tg-figure')!.setAttribute('theme', 'dark'));
      await shootUntilOneView();
      // Twice in a row, the second before the first's view has drawn: the picture kept is the last one drawn.
      const lastDrawnKept = await page.evaluate(() => new Promise<boolean>((done) => {
        const f = document.querySelector('tg-figure')!;
        const drawnView = f.shadowRoot!.querySelector('canvas.view')!;
        // the second change as soon as the first one's view is on the stage (it has not drawn yet)
        const seen = new MutationObserver(() => {
          if (f.shadowRoot!.querySelectorAll('canvas.view').length < 2) return;
          seen.disconnect();
          f.setAttribute('theme', 'dark');
          setTimeout(() => done(drawnView.isConnected), 0);
        });
        seen.observe(f.shadowRoot!, { childList: true, subtree: true });
        f.setAttribute('theme', 'light');
      }));
      expect(lastDrawnKept, 'the view drawn last is kept through both rebuilds').toBe(true);
      await shootUntilOneView();
      const waited = `${shots.length} shots in ${((Date.now() - started) / 1000).toFixed(1)} s, views on the stage: ${counts.join(' ')}`;
      // The stage with neither still nor view (the theme changes at once, so in the dark one): no shot may be that.
      await page.evaluate(() => {
        for (const el of document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll<HTMLElement>('.still, canvas.view')) el.style.visibility = 'hidden';
      });
      await twoFrames(page);
      const empty = await page.screenshot({ clip });
      for (const [i, shot] of shots.entries()) expect(shot.equals(empty), `shot ${i} of ${waited}: the stage is not empty`).toBe(false);
      expect(counts.filter((n) => n === 1).length, `the old view went, each time (${waited})`).toBe(6);
      expect(Math.max(...counts), `the old and the new view were on the stage together (${waited})`).toBe(2);
      expect(shots.at(-1)!.equals(light), 'the view is in the dark theme now').toBe(false);
    } finally {
      await context.close();
    }
  });
});
