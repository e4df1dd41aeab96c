// The figures' still pictures, 800×600 each, light and dark: shown before a scene loads and without WebGL, and (the
// light one) in print. Two sets, each drawn for the stage it is shown on, since a view's labels and handles keep
// their size in CSS px whatever the stage's width: public/stills/NAME.png and NAME-dark.png of an 800 px stage (the
// embed page, script-tag embeds), and public/stills/chapter/ of a CHAPTER_STAGE px one drawn at 800/CHAPTER_STAGE
// device pixels a px (the chapter's stages are 326–712 px wide, 468 at 1280 px). With the 800 px set the chapter
// showed its labels at 41–89 % of the size the live view then draws them at.
// `TG_WRITE_STILLS=1 npx vitest run --project browser tests/browser/figures-stills.test.ts` regenerates them from the
// real scenes (then rebuild); without it the test checks that every figure has one of the right size.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { SCHEMAS } from '../../src/scenes/schemas.ts';
import { PALETTES } from '../../src/embed/palette.ts';
import { useBrowser } from './use-browser.ts';

const STILLS = resolve(import.meta.dirname, '../../public/stills');
const THEMES = ['light', 'dark'] as const;
/** NAME.png in the light theme (print, and no-JS readers in a light scheme), NAME-dark.png in the dark one. */
const stillFile = (name: string, theme: (typeof THEMES)[number]) => `${name}${theme === 'dark' ? '-dark' : ''}.png`;
const W = 800;
const H = 600;
/** The stage the chapter's stills are drawn for, in CSS px (its bitmap is still W × H). */
const CHAPTER_STAGE = 480;
const SETS = [
  { dir: STILLS, stage: W, what: 'the embed page and script-tag embeds' },
  { dir: resolve(STILLS, 'chapter'), stage: CHAPTER_STAGE, what: 'the chapter page' },
] as const;

function pngSize(file: string | Buffer): { width: number; height: number } {
  const b = typeof file === 'string' ? readFileSync(file) : file;
  return { width: b.readUInt32BE(16), height: b.readUInt32BE(20) };
}

describe.runIf(process.env.TG_WRITE_STILLS === '1')('writing the stills from the real scenes', () => {
  const browser = useBrowser();

  it.each(SETS.flatMap((set) => THEMES.map((theme) => [set.what, theme, set] as const)))('writes one 800×600 still per figure for %s, %s', async (_what, theme, set) => {
    mkdirSync(set.dir, { recursive: true });
    const site = inject('siteUrl');
    const scale = W / set.stage, h = (set.stage * H) / W;
    // The stage is the figure's width minus its 1 px border, so a page 2 px wider than the stage gives that stage.
    const context = await browser().newContext({ viewport: { width: set.stage + 2, height: 1200 }, deviceScaleFactor: scale, colorScheme: theme });
    const page = await context.newPage();
    const card = await context.newPage();
    for (const name of FIGURE_NAMES) {
      await page.goto('about:blank'); // a fresh document each time (a hash-only change would not reload)
      await page.goto(`${site}embed.html#figure=${name}&theme=${theme}`);
      await page.waitForFunction(() => ['live', 'still', 'error'].includes((document.querySelector('tg-figure') as { status?: string } | null)?.status ?? ''));
      const live = await page.evaluate(() => (document.querySelector('tg-figure') as unknown as { status: string }).status === 'live');
      const file = resolve(set.dir, stillFile(name, theme));
      if (live) {
        await page.waitForFunction(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage.drawn') !== null);
        await page.waitForTimeout(400); // drawn sharp after its first frames (src/scenes/draw/pace.ts)
        const box = await page.evaluate(() => {
          const r = document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage')!.getBoundingClientRect();
          return { x: r.left, y: r.top, width: r.width, height: r.height };
        });
        expect(Math.round(box.width)).toBe(set.stage);
        const png = await page.screenshot({ clip: { x: box.x, y: box.y, width: set.stage, height: h } });
        expect(pngSize(png)).toEqual({ width: W, height: H });
        writeFileSync(file, png);
      } else {
        // No interactive module yet: a plain card with the figure's title, replaced once the figure is built.
        const p = PALETTES[theme];
        const title = SCHEMAS[name].title.replace(/[<&>]/g, '');
        await card.setContent(
          `<body style="margin:0"><div style="width:${set.stage}px;height:${h}px;display:flex;flex-direction:column;align-items:center;justify-content:center;gap:12px;background:${p.stage};color:${p.fg};font:600 30px Georgia,serif">` +
            `<div>${title}</div><div style="font:18px system-ui,sans-serif;color:${p.muted}">The interactive figure is on its way.</div></div></body>`,
        );
        writeFileSync(file, await card.screenshot({ clip: { x: 0, y: 0, width: set.stage, height: h } }));
      }
    }
    await context.close();
  });
});

describe('the stills', () => {
  it.each(SETS.flatMap((set) => FIGURE_NAMES.flatMap((name) => THEMES.map((theme) => [name, theme, set.what, set.dir] as const))))('%s has an 800×600 %s still for %s', (name, theme, _what, dir) => {
    const file = resolve(dir, stillFile(name, theme));
    expect(existsSync(file), `${file} is missing; run the still writer (see this file's header)`).toBe(true);
    expect(pngSize(file)).toEqual({ width: W, height: H });
  });
});
