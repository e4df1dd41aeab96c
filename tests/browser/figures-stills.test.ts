// The figures' still pictures (public/stills/NAME.png and NAME-dark.png, 800×600): shown before a scene loads, without
// WebGL, and (the light one) in print.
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

function pngSize(file: string): { width: number; height: number } {
  const b = readFileSync(file);
  return { width: b.readUInt32BE(16), height: b.readUInt32BE(20) };
}

describe.runIf(process.env.TG_WRITE_STILLS === '1')('writing the stills from the real scenes', () => {
  const browser = useBrowser();

  it.each(THEMES)('writes one 800×600 still per figure, %s', async (theme) => {
    mkdirSync(STILLS, { recursive: true });
    const site = inject('siteUrl');
    // The stage is the figure's width minus its 1 px border, so an 802 px wide page gives an 800 px stage.
    const context = await browser().newContext({ viewport: { width: W + 2, height: 1200 }, deviceScaleFactor: 1, colorScheme: theme });
    const page = await context.newPage();
    const card = await context.newPage();
    for (const name of FIGURE_NAMES) {
      await page.goto('about:blank'); // a fresh document each time (a hash-only change would not reload)
      await page.goto(`${site}embed.html#figure=${name}&theme=${theme}`);
      await page.waitForFunction(() => ['live', 'still', 'error'].includes((document.querySelector('tg-figure') as { status?: string } | null)?.status ?? ''));
      const live = await page.evaluate(() => (document.querySelector('tg-figure') as unknown as { status: string }).status === 'live');
      const file = resolve(STILLS, stillFile(name, theme));
      if (live) {
        await page.waitForTimeout(400); // two frames and the overlay labels
        const box = await page.evaluate(() => {
          const r = document.querySelector('tg-figure')!.shadowRoot!.querySelector('.stage')!.getBoundingClientRect();
          return { x: r.left, y: r.top, width: r.width, height: r.height };
        });
        expect(Math.round(box.width)).toBe(W);
        const png = await page.screenshot({ clip: { x: box.x, y: box.y, width: W, height: H } });
        writeFileSync(file, png);
      } else {
        // No interactive module yet: a plain card with the figure's title, replaced once the figure is built.
        const p = PALETTES[theme];
        const title = SCHEMAS[name].title.replace(/[<&>]/g, '');
        await card.setContent(
          `<body style="margin:0"><div style="width:${W}px;height:${H}px;display:flex;flex-direction:column;align-items:center;justify-content:center;gap:12px;background:${p.stage};color:${p.fg};font:600 30px Georgia,serif">` +
            `<div>${title}</div><div style="font:18px system-ui,sans-serif;color:${p.muted}">The interactive figure is on its way.</div></div></body>`,
        );
        writeFileSync(file, await card.screenshot({ clip: { x: 0, y: 0, width: W, height: H } }));
      }
    }
    await context.close();
  });
});

describe('the stills', () => {
  it.each(FIGURE_NAMES.flatMap((name) => THEMES.map((theme) => [name, theme] as const)))('%s has an 800×600 %s still in public/stills', (name, theme) => {
    const file = resolve(STILLS, stillFile(name, theme));
    expect(existsSync(file), `${file} is missing; run the still writer (see this file's header)`).toBe(true);
    expect(pngSize(file)).toEqual({ width: W, height: H });
  });
});
