// The built chapter page in Chromium: no sideways scroll at 320 and 1440 px, contents, theme toggle (remembered, set
// before first paint), step cards and try-links, CLS 0.00 over a full scroll, accessibility, budgets, and screenshots.
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { mkdirSync, readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { BrowserContext, Page } from 'playwright-core';
import { gotoPage, scrollThrough } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const DIST = inject('distDir'); // what global-setup built
const SHOTS = resolve(import.meta.dirname, 'screenshots');
const AXE = readFileSync(resolve(import.meta.dirname, '../../node_modules/axe-core/axe.min.js'), 'utf8');
const WIDTHS = [320, 1440] as const;

const browser = useBrowser();
let url: string;

beforeAll(() => {
  mkdirSync(SHOTS, { recursive: true });
  url = inject('siteUrl');
});

/** Records layout shifts and CSP violations from the very start of the page. */
const RECORDER = () => {
  const w = window as unknown as { __shifts: Array<{ value: number; sources: string[]; t: number }>; __csp: string[]; __firstFrameTheme?: string | null };
  w.__shifts = [];
  w.__csp = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as Array<PerformanceEntry & { value: number; hadRecentInput: boolean; sources?: Array<{ node?: Node }> }>) {
      if (e.hadRecentInput) continue;
      const sources = (e.sources ?? []).map((s) => {
        const el = s.node instanceof Element ? s.node : s.node?.parentElement;
        return el ? `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : ''}` : '?';
      });
      w.__shifts.push({ value: e.value, sources, t: Math.round(e.startTime) });
    }
  }).observe({ type: 'layout-shift', buffered: true });
  document.addEventListener('securitypolicyviolation', (e) => w.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  requestAnimationFrame(() => {
    w.__firstFrameTheme = document.documentElement.getAttribute('data-theme');
  });
};

async function open(width: number, options: { colorScheme?: 'light' | 'dark'; context?: BrowserContext } = {}): Promise<{ page: Page; context: BrowserContext; errors: string[] }> {
  const context = options.context ?? (await browser().newContext({ viewport: { width, height: width < 600 ? 720 : 900 }, colorScheme: options.colorScheme ?? 'light' }));
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error' && /Content Security Policy|Refused to/.test(m.text())) errors.push(m.text());
  });
  await page.addInitScript(RECORDER);
  await gotoPage(page, url);
  return { page, context, errors };
}

const overflow = (page: Page) =>
  page.evaluate(() => ({ scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth }));

async function shoot(page: Page, name: string, target?: string): Promise<void> {
  if (target) {
    await page.evaluate((sel) => {
      const el = document.querySelector(sel)!;
      window.scrollTo(0, el.getBoundingClientRect().top + scrollY - 90);
    }, target);
  } else await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForTimeout(250);
  await page.screenshot({ path: resolve(SHOTS, `${name}.png`) });
}

describe.each(WIDTHS)('at %i px', (width) => {
  it('has no sideways page scroll, top to bottom, in light and dark', async () => {
    const { page, context } = await open(width);
    expect(await overflow(page)).toSatisfy((o: { scroll: number; client: number }) => o.scroll <= o.client);
    await page.click('.theme-toggle');
    expect(await overflow(page)).toSatisfy((o: { scroll: number; client: number }) => o.scroll <= o.client);
    // Nothing but equation boxes (and the contents) may be wider than the viewport.
    const wide = await page.evaluate(() => {
      const vw = document.documentElement.clientWidth;
      return [...document.querySelectorAll('main *')]
        .filter((el) => {
          const r = el.getBoundingClientRect();
          return r.width > 0 && (r.right > vw + 0.5 || r.left < -0.5) && !el.closest('.eq-body, .katex, tg-figure');
        })
        .map((el) => `${el.tagName.toLowerCase()}.${el.className}`)
        .slice(0, 5);
    });
    expect(wide).toEqual([]);
    await context.close();
  });

  it('the paint-layer rules (KaTeX boxes static, struts unclipped, the MathML copies in the flow, section blocks and the sections relative) move nothing: every element has the same box without them', async () => {
    const { page, context } = await open(width);
    const result = await page.evaluate(async () => {
      await document.fonts.ready;
      const all = [...document.body.querySelectorAll('*')];
      const boxes = () => all.map((el) => { const r = el.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; });
      const ours = boxes();
      const layers = () =>
        [...document.querySelectorAll('.katex .katex-base, .katex .vlist')].filter((el) => getComputedStyle(el).position !== 'static').length +
        [...document.querySelectorAll('.katex .vlist > span > .pstrut')].filter((el) => getComputedStyle(el).overflow !== 'visible').length +
        [...document.querySelectorAll(':not(.katex-display) > .katex, :not(.katex-display) > .katex > .katex-mathml')].filter((el) => getComputedStyle(el).position !== 'static').length;
      const positionedOurs = layers();
      const blocks = () => [...document.querySelectorAll('.chapter section > :not(.equation)')].filter((el) => getComputedStyle(el).position === 'relative').length;
      const sections = () => [...document.querySelectorAll('.chapter > section')].filter((el) => getComputedStyle(el).position === 'relative').length;
      const sectionsOurs = sections();
      const blocksOurs = blocks();
      const original = document.createElement('style'); // KaTeX's own rules, and the blocks' static position back
      original.textContent = '.katex .katex-base, .katex .vlist { position: relative !important; } .katex .vlist > span > .pstrut { overflow: hidden !important; } ' +
        ':where(.chapter section > :not(.equation), .chapter > section) { position: static; } .katex { position: relative !important; } ' +
        '.katex .katex-mathml { position: absolute !important; display: inline !important; margin: 0 !important; clip-path: inset(50%) !important; color: inherit !important; }';
      document.head.append(original);
      const theirs = boxes();
      const positionedTheirs = layers();
      const blocksTheirs = blocks();
      const sectionsTheirs = sections();
      const sectionCount = document.querySelectorAll('.chapter > section').length;
      original.remove();
      // The hidden MathML copies themselves are 1 px boxes either way (in the flow here, out of it in KaTeX's rules).
      const hidden = (el: Element) => el.closest('.katex-mathml') !== null;
      // A line that now ends after an inline formula's 1 px copy keeps its trailing space inside the inline element
      // that holds both: that element's box is wider by the space, at the same place and height, and nothing inside
      // it moves (checked: every element inside it is compared too). Any other change counts.
      const index = new Map(all.map((el, i) => [el, i]));
      const same = (i: number) => ours[i]!.every((v, k) => Math.abs(v - theirs[i]![k]!) <= 1e-3);
      const onlyTrailingSpace = (el: Element, i: number) => {
        const [x, y, w, h] = ours[i]!, [x2, y2, w2, h2] = theirs[i]!;
        const em = parseFloat(getComputedStyle(el).fontSize);
        return getComputedStyle(el).display === 'inline' && Math.abs(x - x2) <= 1e-3 && Math.abs(y - y2) <= 1e-3 && Math.abs(h - h2) <= 1e-3 &&
          Math.abs(w - w2) <= 0.5 * em && [...el.querySelectorAll('*')].every((d) => hidden(d) || same(index.get(d)!));
      };
      const moved = all.flatMap((el, i) => (!hidden(el) && !same(i) && !onlyTrailingSpace(el, i) ? [`${el.tagName.toLowerCase()}.${el.className} “${(el.textContent ?? '').slice(0, 40)}”`] : []));
      return { elements: all.length, moved: moved.slice(0, 5), movedCount: moved.length, positionedOurs, positionedTheirs, blocksOurs, blocksTheirs, sectionsOurs, sectionsTheirs, sectionCount };
    });
    await context.close();
    expect(result.elements).toBeGreaterThan(30_000);
    expect(result.blocksOurs, 'section blocks made relative').toBeGreaterThan(100);
    expect(result.blocksTheirs, 'with the rule undone, only blocks positioned by their own rules').toBeLessThan(result.blocksOurs / 4);
    expect(result.sectionCount).toBeGreaterThanOrEqual(6);
    expect(result.sectionsOurs, 'every top-level section relative').toBe(result.sectionCount);
    expect(result.sectionsTheirs, 'with the rule undone, none').toBe(0);
    expect(result.positionedOurs, 'our rule applies').toBe(0);
    expect(result.positionedTheirs, 'KaTeX positions or clips them itself').toBeGreaterThan(3_000);
    expect(result.moved, `${result.movedCount} elements moved`).toEqual([]);
  });

  it('every formula’s MathML copy is in the accessibility tree, and shows nothing', async () => {
    const { page, context } = await open(width);
    const cdp = await context.newCDPSession(page);
    const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: Array<{ ignored: boolean; role?: { value: string } }> };
    const mathInTree = nodes.filter((n) => !n.ignored && n.role?.value === 'MathMLMath').length;
    const copies = await page.evaluate(() => [...document.querySelectorAll('.katex .katex-mathml')].map((m) => {
      const r = m.getBoundingClientRect();
      const s = getComputedStyle(m);
      return { math: m.querySelectorAll(':scope > math').length, w: r.width, h: r.height, hidden: s.color === 'rgba(0, 0, 0, 0)' || s.clipPath !== 'none' };
    }));
    await context.close();
    expect(copies.length).toBeGreaterThan(900);
    expect(copies.filter((c) => c.math !== 1)).toEqual([]);
    expect(mathInTree, 'MathML trees in the accessibility tree').toBe(copies.length);
    expect(copies.filter((c) => c.w > 1 || c.h > 1 || !c.hidden)).toEqual([]);
  });

  it('the blocks made stacking contexts for paint (isolation) are the section blocks without a figure and the formulas, never a figure’s ancestor or an equation box', async () => {
    const { page, context } = await open(width);
    const r = await page.evaluate(() => {
      const isolated = (el: Element) => getComputedStyle(el).isolation === 'isolate';
      const describe = (el: Element) => `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}`;
      const blocks = [...document.querySelectorAll('.chapter section > *')];
      // A stacking context round a figure would have put the page-wide canvas of the renderer before the draw thread
      // (z-index 1, at the root) over its labels. Figures now draw into canvases of their own, so the rule is kept
      // only as the layout these tests measured; whether isolating their blocks too would save paint is not measured.
      const figureAncestors = [...document.querySelectorAll('tg-figure')].flatMap((f) => {
        const out: string[] = [];
        for (let el = f.parentElement; el && el !== document.documentElement; el = el.parentElement) {
          const s = getComputedStyle(el);
          if (s.isolation === 'isolate' || s.zIndex !== 'auto' || s.transform !== 'none' || s.opacity !== '1' || s.filter !== 'none' || s.contain !== 'none') out.push(`${describe(el)} holding ${f.getAttribute('name')}`);
        }
        return out;
      });
      return {
        blocks: blocks.length,
        isolatedBlocks: blocks.filter(isolated).length,
        figureBlocks: blocks.filter((b) => b.querySelector('tg-figure')).length,
        // the rule's blocks: every section block that is neither an equation nor holds a figure
        missed: blocks.filter((b) => !b.matches('.equation') && !b.querySelector('tg-figure') && !isolated(b)).map(describe),
        figureAncestors,
        equations: [...document.querySelectorAll('.equation, .eq-body')].filter(isolated).map(describe),
        formulas: [...document.querySelectorAll('.equation .katex-display')].filter((el) => !isolated(el)).length,
        captions: [...document.querySelectorAll('.chapter figure > figcaption')].filter((el) => !isolated(el)).length,
      };
    });
    await context.close();
    expect(r.figureAncestors).toEqual([]);
    expect(r.equations, 'equation boxes isolated (their scroller would be composited)').toEqual([]);
    expect(r.figureBlocks).toBe(13);
    expect(r.missed, 'section blocks left without isolation').toEqual([]);
    expect(r.isolatedBlocks).toBeGreaterThan(150);
    expect(r.formulas, 'formulas left without isolation').toBe(0);
    expect(r.captions, 'figure captions left without isolation').toBe(0);
  });

  it('asks the GPU process to filter nothing beneath or on any box (no backdrop-filter or filter, the contents menu open too)', async () => {
    // A backdrop blur (the top bar had one) is redone for every frame drawn: in software GL it cost Lighthouse
    // desktop 7–14 points and a drag on this page about 10 % of its main-thread time (src/app/chapter.css, .topbar).
    const { page, context } = await open(width);
    const filtered = () => page.evaluate(() => [...document.querySelectorAll('*')].flatMap((el) => [null, '::before', '::after'].map((pseudo) => {
      const s = getComputedStyle(el, pseudo);
      return s.backdropFilter !== 'none' || s.filter !== 'none' ? `${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : ''}${pseudo ?? ''}: ${s.backdropFilter} ${s.filter}` : '';
    })).filter(Boolean));
    const closed = await filtered();
    const menu = page.locator('.toc-menu summary');
    if (await menu.isVisible()) await menu.click();
    const open_ = await filtered();
    await context.close();
    expect(closed).toEqual([]);
    expect(open_).toEqual([]);
  });

  it('has the contents (sidebar when wide, a menu when narrow) and marks the section being read', async () => {
    const { page, context } = await open(width);
    const side = page.locator('.toc-side');
    const menu = page.locator('.toc-menu');
    if (width >= 1440) {
      expect(await side.isVisible()).toBe(true);
      expect(await menu.isVisible()).toBe(false);
      expect(await side.locator('a[href^="#sec-"]').count()).toBe(6);
    } else {
      expect(await side.isVisible()).toBe(false);
      await menu.locator('summary').click();
      expect(await menu.locator('a[href="#sec-6.4"]').isVisible()).toBe(true);
      await menu.locator('a[href="#sec-6.4"]').click();
      expect(await menu.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
    }
    await page.evaluate(() => document.getElementById('sec-6.4')!.scrollIntoView());
    await page.waitForFunction(() => document.querySelector('.toc a[aria-current][href="#sec-6.4"]') !== null, undefined, { timeout: 20_000 });
    const current = await page.evaluate(() => [...document.querySelectorAll('.toc a[aria-current]')].map((a) => a.getAttribute('href')));
    expect(current).toContain('#sec-6.4');
    expect(current).not.toContain('#sec-6.3');
    await context.close();
  });

  it('keeps cumulative layout shift at 0.00 over a full scroll (the page shell alone, figures left as stills)', async () => {
    const context = await browser().newContext({ viewport: { width, height: width < 600 ? 720 : 900 } });
    // Leave <tg-figure> undefined: what remains is this page's own layout, which must not shift at all.
    await context.addInitScript(() => {
      const define = customElements.define.bind(customElements);
      customElements.define = (name: string, ctor: CustomElementConstructor, options?: ElementDefinitionOptions) => (name === 'tg-figure' ? undefined : define(name, ctor, options));
    });
    const { page, errors } = await open(width, { context });
    await page.waitForTimeout(300);
    await scrollThrough(page, 150);
    await page.waitForTimeout(500);
    const shifts = await page.evaluate(() => (window as unknown as { __shifts: Array<{ value: number; sources: string[]; t: number }> }).__shifts);
    const cls = shifts.reduce((s, e) => s + e.value, 0);
    console.log(`[layout] ${width}px, shell only: CLS ${cls.toFixed(4)} over ${shifts.length} shift(s) ${JSON.stringify(shifts.slice(0, 6))}`);
    expect(cls).toBe(0);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keeps cumulative layout shift at 0.00 over a full scroll (with the live figures)', async () => {
    const { page, context, errors } = await open(width);
    await page.waitForTimeout(300);
    await scrollThrough(page, 150);
    await page.waitForTimeout(500);
    const shifts = await page.evaluate(() => (window as unknown as { __shifts: Array<{ value: number; sources: string[]; t: number }> }).__shifts);
    const cls = shifts.reduce((s, e) => s + e.value, 0);
    console.log(`[layout] ${width}px: CLS ${cls.toFixed(4)} over ${shifts.length} shift(s) ${JSON.stringify(shifts.slice(0, 6))}`);
    expect(Number(cls.toFixed(2))).toBe(0);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('passes axe (WCAG 2 A/AA and best practice; contrast in both themes)', async () => {
    const context = await browser().newContext({ viewport: { width, height: 900 }, bypassCSP: true });
    const { page } = await open(width, { context });
    // KaTeX's visual boxes are aria-hidden, in the text colour, and most of the DOM: emptied so axe takes seconds.
    await page.evaluate(() => document.querySelectorAll('.katex-html').forEach((n) => n.replaceChildren()));
    await page.evaluate(AXE);
    // The whole rule set in the light theme; the dark theme changes only colours, so contrast alone there.
    for (const [theme, options] of [
      ['light', { runOnly: ['wcag2a', 'wcag2aa', 'wcag21aa', 'best-practice'] }],
      ['dark', { runOnly: ['color-contrast'] }],
    ] as const) {
      await page.evaluate((t) => document.documentElement.setAttribute('data-theme', t), theme);
      const result = await page.evaluate(
        (opts) =>
          (window as unknown as { axe: { run: (ctx: unknown, opts: unknown) => Promise<{ violations: Array<{ id: string; impact: string; nodes: Array<{ target: string[]; failureSummary?: string }> }> }> } }).axe.run(
            { exclude: [['tg-figure']] }, // the figure element is tested with the figures
            opts,
          ),
        options,
      );
      const found = result.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => `${n.target.join(' ')} — ${n.failureSummary ?? ''}`).join(' | ')}`);
      expect(found, `${theme} theme`).toEqual([]);
    }
    await context.close();
  }, 300_000);

  it('takes screenshots in light and dark', async () => {
    for (const theme of ['light', 'dark'] as const) {
      const { page, context } = await open(width, { colorScheme: theme });
      await page.evaluate(() => document.fonts.ready);
      const tag = `chapter-${width}-${theme}`;
      await shoot(page, `${tag}-top`);
      await shoot(page, `${tag}-figure`, '#fig-scale');
      await shoot(page, `${tag}-howto`, 'aside.howto[data-figure="frame"]');
      await shoot(page, `${tag}-erratum`, 'aside.erratum[data-equation="6.35"]');
      await shoot(page, `${tag}-arbitrary`, '[id="sec-6.6"]');
      await context.close();
    }
  });
});

describe('theme', () => {
  it('follows the system when nothing is chosen, and tells the figures', async () => {
    const { page, context } = await open(1024, { colorScheme: 'dark' });
    const state = await page.evaluate(() => ({
      attr: document.documentElement.getAttribute('data-theme'),
      bg: getComputedStyle(document.body).backgroundColor,
      figures: [...document.querySelectorAll('tg-figure')].map((f) => f.getAttribute('theme')),
      pressed: document.querySelector('.theme-toggle')!.getAttribute('aria-pressed'),
    }));
    expect(state.attr).toBeNull();
    expect(state.bg).toBe('rgb(21, 23, 26)');
    expect(new Set(state.figures)).toEqual(new Set(['dark']));
    expect(state.pressed).toBe('true');
    await context.close();
  });

  it('toggles, is remembered across reloads, and is applied before the first paint', async () => {
    const { page, context } = await open(1024);
    expect(await page.evaluate(() => document.documentElement.getAttribute('data-theme'))).toBeNull();
    await page.click('.theme-toggle');
    const after = await page.evaluate(() => ({
      attr: document.documentElement.getAttribute('data-theme'),
      stored: localStorage.getItem('tg-theme'),
      figures: [...new Set([...document.querySelectorAll('tg-figure')].map((f) => f.getAttribute('theme')))],
      pressed: document.querySelector('.theme-toggle')!.getAttribute('aria-pressed'),
    }));
    expect(after).toEqual({ attr: 'dark', stored: 'dark', figures: ['dark'], pressed: 'true' });
    await page.reload({ waitUntil: 'load' });
    const reloaded = await page.evaluate(() => ({
      attr: document.documentElement.getAttribute('data-theme'),
      firstFrame: (window as unknown as { __firstFrameTheme?: string | null }).__firstFrameTheme,
      bg: getComputedStyle(document.body).backgroundColor,
    }));
    expect(reloaded).toEqual({ attr: 'dark', firstFrame: 'dark', bg: 'rgb(21, 23, 26)' });
    await page.click('.theme-toggle');
    expect(await page.evaluate(() => [document.documentElement.getAttribute('data-theme'), localStorage.getItem('tg-theme')])).toEqual(['light', 'light']);
    await context.close();
  });
});

describe('step cards and try-links', () => {
  type Fig = HTMLElement & { state?: Record<string, unknown> };

  it('a step button sets the figure’s step and is marked pressed', async () => {
    const { page, context, errors } = await open(1440);
    const card = page.locator('aside.howto[data-figure="frame"]');
    await card.scrollIntoViewIfNeeded();
    expect(await card.locator('button.step').first().isEnabled()).toBe(true);
    await card.locator('button.step[data-step="2"]').click();
    expect(await card.locator('button.step[data-step="2"]').getAttribute('aria-pressed')).toBe('true');
    expect(await card.locator('button.step[data-step="1"]').getAttribute('aria-pressed')).toBe('false');
    expect(await card.locator('li.step-item').nth(1).getAttribute('aria-current')).toBe('step');
    await page.waitForFunction(() => customElements.get('tg-figure') !== undefined);
    await page.waitForFunction(() => (document.querySelector('tg-figure[name="frame"]') as Fig).state?.step === 2);
    // Keyboard: Tab to step 3 and press Enter.
    await card.locator('button.step[data-step="3"]').focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => (document.querySelector('tg-figure[name="frame"]') as Fig).state?.step === 3);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('a try-link sets the figure’s state from its hash, scrolls to it and focuses it', async () => {
    const { page, context, errors } = await open(1024);
    const link = page.locator('a.try[data-figure="scale"]').first();
    const href = await link.getAttribute('href');
    await link.scrollIntoViewIfNeeded();
    await link.click();
    await page.waitForFunction(() => customElements.get('tg-figure') !== undefined);
    const wanted = Object.fromEntries(new URLSearchParams(href!.slice(1)));
    await page.waitForFunction(
      (w) => {
        const s = (document.querySelector('tg-figure[name="scale"]') as Fig).state;
        return !!s && String(s.scale) === w.scale && s.order === w.order;
      },
      wanted,
    );
    await page.waitForTimeout(600); // the smooth scroll
    const after = await page.evaluate(() => {
      const fig = document.querySelector('tg-figure[name="scale"]')!;
      const r = fig.getBoundingClientRect();
      return { focused: document.activeElement === fig, visible: r.top < innerHeight && r.bottom > 0, hash: location.hash };
    });
    expect(after).toEqual({ focused: true, visible: true, hash: '' });
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('print', () => {
  it('prints the text and each figure’s still with its caption, without the contents or controls', async () => {
    const { page, context } = await open(1024);
    await page.emulateMedia({ media: 'print' });
    const printed = await page.evaluate(() => ({
      topbar: getComputedStyle(document.querySelector('.topbar')!).display,
      toc: getComputedStyle(document.querySelector('.toc-side')!).display,
      still: getComputedStyle(document.querySelector('tg-figure .tg-still')!).display,
      caption: getComputedStyle(document.querySelector('figure.figure figcaption')!).display,
      float: getComputedStyle(document.querySelector('figure.figure')!).float,
    }));
    expect(printed).toEqual({ topbar: 'none', toc: 'none', still: 'block', caption: 'block', float: 'none' });
    await shoot(page, 'chapter-print-figure', '#fig-scale');
    await context.close();
  });
});

describe('budgets (the built files)', () => {
  const html = readFileSync(resolve(DIST, 'index.html'), 'utf8');
  const linked = (rel: string) => [...html.matchAll(new RegExp(`<link rel="${rel}"[^>]*href="\\./([^"]+)"`, 'g'))].map((m) => m[1]);
  const gz = (file: string) => gzipSync(readFileSync(resolve(DIST, file))).length;

  it('the page is sent as ASCII (src/content/ascii-html.ts), and the browser reads θ, ⟨, − and ’ back', async () => {
    expect(html).not.toMatch(/[^\x00-\x7F]/u);
    expect(html).toContain('<meta charset="utf-8">');
    const { page, context, errors } = await open(1024);
    const read = await page.evaluate(() => ({
      text: document.body.textContent!,
      description: document.querySelector('meta[name="description"]')!.getAttribute('content')!,
      math: [...document.querySelectorAll('.katex-mathml')].map((m) => m.textContent).join(''),
    }));
    for (const c of ['θ', '⟨', '−', '×', '\u200b']) expect(read.text, c).toContain(c);
    expect(read.text).not.toMatch(/&#x|&amp;#/);
    expect(read.description).toContain('Cayley’s formula');
    expect(read.math, 'what screen readers read of the formulas').toContain('θ');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('HTML + CSS of the page ≤ 100 KB gzip', () => {
    const css = linked('stylesheet');
    expect(css.length).toBeGreaterThan(0);
    const total = gzipSync(html).length + css.reduce((s, f) => s + gz(f), 0);
    console.log(`[budget] HTML + CSS: ${(total / 1024).toFixed(1)} KB gzip`);
    expect(total).toBeLessThanOrEqual(100 * 1024);
  });

  it('the entry script with the <tg-figure> definition ≤ 60 KB gzip, and no KaTeX script', () => {
    const entry = [...html.matchAll(/<script type="module"[^>]*src="\.\/([^"]+)"/g)].map((m) => m[1]);
    const files = [...entry, ...linked('modulepreload')];
    const total = files.reduce((s, f) => s + gz(f), 0);
    console.log(`[budget] entry JS (${files.join(', ')}): ${(total / 1024).toFixed(1)} KB gzip`);
    expect(total).toBeLessThanOrEqual(60 * 1024);
    for (const f of readdirSync(resolve(DIST, 'assets')).filter((f) => f.endsWith('.js'))) {
      expect(readFileSync(resolve(DIST, 'assets', f), 'utf8'), f).not.toMatch(/renderToString|KaTeX parse error/);
    }
  });

  it('ships KaTeX fonts as woff2 only, and preloads just the two first-screen faces', () => {
    const assets = readdirSync(resolve(DIST, 'assets'));
    expect(assets.filter((f) => /\.(woff|ttf)$/.test(f))).toEqual([]);
    expect(assets.filter((f) => f.endsWith('.woff2')).length).toBeGreaterThan(10);
    const preloads = [...html.matchAll(/<link rel="preload" href="\.\/assets\/([^"]+)" as="font" type="font\/woff2" crossorigin>/g)].map((m) => m[1].replace(/-[\w-]{8}\.woff2$/, ''));
    expect(preloads).toEqual(['KaTeX_Main-Regular', 'KaTeX_Math-Italic']);
  });

  it('loads nothing from another origin, and runs no inline script', () => {
    expect(html).not.toMatch(/(src|href)="(https?:)?\/\//);
    expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/);
    expect(html).toContain(`<meta http-equiv="Content-Security-Policy" content="default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:">`);
  });

  it('cuts the HTML parse with one empty script, between top-level blocks only (src/content/parser-yields.ts)', async () => {
    const uses = [...html.matchAll(/<script src="\.\/(assets\/yield-[\w-]+\.js)"><\/script>/g)];
    expect(uses.length, 'yield points').toBeGreaterThan(20);
    expect(new Set(uses.map((m) => m[1])).size, 'one file').toBe(1);
    expect(readFileSync(resolve(DIST, uses[0]![1]!), 'utf8').trim()).toMatch(/^\/\/[^\n]*$/); // a comment, nothing to run
    expect(uses[0]!.index, 'none in the first screen').toBeGreaterThan(html.indexOf('<main'));
    const { page, context, errors } = await open(1024);
    const where = await page.evaluate(() => [...document.querySelectorAll('script[src*="/yield-"]')].map((s) => `${s.parentElement!.tagName.toLowerCase()}.${s.parentElement!.className}`));
    expect(where.length).toBe(uses.length);
    for (const w of where) expect(w, 'a yield point is a child of a section or of the chapter').toMatch(/^(section|article\.chapter)\./);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('load order', () => {
  it('the figures upgrade in a task after the page script’s first run (src/app/main.ts), all 13 of them, without an error', async () => {
    // Dark: the theme the page script gives the figures before they upgrade must be the one they show.
    const context = await browser().newContext({ viewport: { width: 412, height: 823 }, colorScheme: 'dark' });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
    page.on('console', (m) => (m.type() === 'error' ? errors.push(m.text()) : undefined));
    await page.addInitScript(() => {
      const w = window as unknown as { __atDCL: { defined: boolean; themed: number } };
      // Module scripts run before DOMContentLoaded, in the same task: the page script has run by now, and has
      // already told the (not yet upgraded) figures the theme.
      document.addEventListener('DOMContentLoaded', () => {
        w.__atDCL = { defined: customElements.get('tg-figure') !== undefined, themed: document.querySelectorAll('tg-figure[theme]').length };
      });
    });
    await gotoPage(page, url);
    await page.waitForFunction(() => customElements.get('tg-figure') !== undefined);
    await page.evaluate(() => new Promise((r) => queueMicrotask(() => r(null)))); // the figures' theme batch
    const seen = await page.evaluate(() => ({
      atDCL: (window as unknown as { __atDCL: unknown }).__atDCL,
      figures: document.querySelectorAll('tg-figure').length,
      upgraded: [...document.querySelectorAll('tg-figure')].filter((f) => f.shadowRoot !== null && 'setState' in f).length,
      themed: [...document.querySelectorAll('tg-figure')].map((f) => f.shadowRoot?.querySelector('.fig')?.getAttribute('data-theme')),
    }));
    expect(seen.atDCL).toEqual({ defined: false, themed: 13 });
    expect(seen.figures).toBe(13);
    expect(seen.upgraded).toBe(13);
    expect(seen.themed).toEqual(Array(13).fill('dark'));
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('the first screen', () => {
  it('at 412 px its text (outside the formulas) is set in at most five system-font styles: each size, weight or style more is a font lookup the first layout waits for', async () => {
    // On Linux each lookup is a synchronous call from the sandboxed renderer to the browser process (FontCache::
    // GetFontPlatformData, GetWebFontRenderStyleForStrike): 1–9 ms each, on a browser that is busy loading the page.
    // There were six (the skip link at weight 600, the brand at 15 px); with the skip link at the weight of <strong>
    // and the brand at the text's size, the chapter's first layout asked for 6 strikes and 3 faces instead of 8 and 4.
    const context = await browser().newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true });
    const page = await context.newPage();
    await gotoPage(page, url);
    const styles = await page.evaluate(() => {
      const seen = new Map<string, string>();
      const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const el = n.parentElement;
        // A closed <details> lays out nothing but its summary; the formulas are set in KaTeX's own web faces.
        if (!n.textContent?.trim() || !el || el.closest('.katex, details:not([open]) > :not(summary)')) continue;
        const r = el.getBoundingClientRect();
        if (!r.width || r.top > innerHeight) continue;
        const cs = getComputedStyle(el);
        const key = `${cs.fontFamily.split(',')[0]} ${cs.fontSize} ${cs.fontWeight} ${cs.fontStyle}`;
        if (!seen.has(key)) seen.set(key, `${el.tagName.toLowerCase()}${el.className ? `.${String(el.className).split(' ')[0]}` : ''}`);
      }
      return [...seen].map(([k, v]) => `${k} (${v})`);
    });
    expect(styles.length, styles.join('; ')).toBeLessThanOrEqual(5);
    await context.close();
  });

  it('at 412 px draws no CSS image (each is decoded in the first layout; an SVG one is a document of its own), and its link marks are text that adds nothing to the links’ names', async () => {
    // The heading and equation links' chain icon was an SVG mask: making its SVG document took 4–8 ms of the first
    // layout here. The first layout at 412 px: a median of 46 against 59 ms without it (8 interleaved loads each).
    const context = await browser().newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true });
    const page = await context.newPage();
    await gotoPage(page, url);
    const seen = await page.evaluate(() => {
      const images: string[] = [];
      for (const el of document.querySelectorAll('body *')) {
        if (el.closest('details:not([open]) > :not(summary)') || !el.getClientRects().length || el.getBoundingClientRect().top > innerHeight) continue;
        for (const pseudo of [null, '::before', '::after']) {
          const cs = getComputedStyle(el, pseudo);
          for (const prop of ['background-image', 'mask-image', '-webkit-mask-image', 'list-style-image', 'border-image-source', 'content']) {
            const value = cs.getPropertyValue(prop);
            if (/url\(/.test(value)) images.push(`${el.tagName.toLowerCase()}.${String(el.className).split(' ')[0]}${pseudo ?? ''} ${prop}`);
          }
        }
      }
      const a = document.querySelector('.equation .anchor')!;
      return { images, mark: getComputedStyle(a, '::before').content, label: a.getAttribute('aria-label') };
    });
    expect(seen.images).toEqual([]);
    expect(seen.mark).toMatch(/^"#"/);
    const cdp = await context.newCDPSession(page);
    const { root } = await cdp.send('DOM.getDocument', { depth: 0 });
    const { nodes } = await cdp.send('Accessibility.queryAXTree', { nodeId: root.nodeId, accessibleName: seen.label!, role: 'link' });
    expect(nodes.length, `a link named “${seen.label}”`).toBeGreaterThan(0);
    await context.close();
  });
});

describe('KaTeX’s stylesheet without the rules for markup the chapter lacks (src/content/css-prune.ts)', () => {
  it('changes nothing: with KaTeX’s whole stylesheet put in front of the page’s, every element has the same box and the formulas the same font, colour and borders', async () => {
    // Put in front, the whole stylesheet's rules lose to the same rules kept later in the page's own: what it adds
    // is only the rules left out, and those must match nothing.
    const whole = readFileSync(resolve(import.meta.dirname, '../../node_modules/katex/dist/katex.min.css'), 'utf8').replace(/@font-face\{[^}]*\}/g, '');
    const { page, context } = await open(1024);
    const result = await page.evaluate(async (css) => {
      await document.fonts.ready;
      const all = [...document.body.querySelectorAll('*')];
      const math = new Set(document.querySelectorAll('.katex *'));
      const look = () => all.map((el) => {
        const r = el.getBoundingClientRect();
        const box = `${r.x.toFixed(2)},${r.y.toFixed(2)},${r.width.toFixed(2)},${r.height.toFixed(2)}`;
        if (!math.has(el)) return box;
        const cs = getComputedStyle(el);
        return `${box} ${cs.font} ${cs.color} ${cs.borderTop} ${cs.borderBottom} ${cs.borderLeft} ${cs.borderRight} ${cs.display} ${cs.position}`;
      });
      const ours = look();
      const rules = [...document.styleSheets].reduce((n, s) => n + s.cssRules.length, 0);
      const front = document.createElement('style');
      front.textContent = css;
      document.head.prepend(front);
      const theirs = look();
      const added = front.sheet!.cssRules.length;
      front.remove();
      const changed = all.flatMap((el, i) => (ours[i] !== theirs[i] ? [`${el.tagName.toLowerCase()}.${String(el.className).split(' ')[0]}: ${ours[i]} → ${theirs[i]}`] : []));
      return { elements: all.length, math: math.size, rules, added, changed: changed.slice(0, 5), changedCount: changed.length };
    }, whole);
    await context.close();
    expect(result.elements).toBeGreaterThan(30_000);
    expect(result.math).toBeGreaterThan(25_000);
    expect(result.added, 'KaTeX’s whole stylesheet').toBeGreaterThan(200);
    expect(result.changed, `${result.changedCount} elements changed`).toEqual([]);
  });
});

describe('the formulas’ hidden MathML copies', () => {
  it('are set in KaTeX’s faces as written: the accessibility tree reads their letters as written (no mathematical italic code points), and no other font draws them', async () => {
    const { page, context, errors } = await open(1024);
    const cdp = await context.newCDPSession(page);
    const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: Array<{ nodeId: string; ignored: boolean; role?: { value: string }; name?: { value: string }; childIds?: string[] }> };
    const byId = new Map(nodes.map((n) => [n.nodeId, n]));
    const texts: string[] = [];
    const walk = (id: string) => {
      const n = byId.get(id);
      if (!n) return;
      if (!n.ignored && n.role?.value === 'StaticText' && n.name?.value) texts.push(n.name.value);
      for (const c of n.childIds ?? []) walk(c);
    };
    for (const n of nodes) if (!n.ignored && n.role?.value === 'MathMLMath') walk(n.nodeId);
    const all = texts.join('');
    expect(texts.length).toBeGreaterThan(3000);
    expect(all).toContain('θ');
    expect(all.match(/[\u{1D400}-\u{1D7FF}]/gu) ?? [], 'mathematical alphanumeric code points in what screen readers read').toEqual([]);
    // Which fonts draw the first formulas' MathML copies (what the browser looked up for them).
    await cdp.send('DOM.enable');
    await cdp.send('CSS.enable');
    const { root } = (await cdp.send('DOM.getDocument', { depth: 0 })) as { root: { nodeId: number } };
    const { nodeIds } = (await cdp.send('DOM.querySelectorAll', { nodeId: root.nodeId, selector: '.katex-mathml mi, .katex-mathml mn, .katex-mathml mo' })) as { nodeIds: number[] };
    const glyphs = new Map<string, number>();
    for (const nodeId of nodeIds.slice(0, 300)) {
      const { fonts } = (await cdp.send('CSS.getPlatformFontsForNode', { nodeId })) as { fonts: Array<{ familyName: string; glyphCount: number }> };
      for (const f of fonts) glyphs.set(f.familyName, (glyphs.get(f.familyName) ?? 0) + f.glyphCount);
    }
    const total = [...glyphs.values()].reduce((a, b) => a + b, 0);
    const katex = [...glyphs].filter(([f]) => f.startsWith('KaTeX_')).reduce((a, [, n]) => a + n, 0);
    console.log(`[mathml] glyphs of the first 300 MathML tokens by font: ${JSON.stringify(Object.fromEntries(glyphs))}`);
    expect(total).toBeGreaterThan(250);
    expect(katex / total, 'share drawn in KaTeX’s faces').toBeGreaterThanOrEqual(0.99);
    expect(errors).toEqual([]);
    await context.close();
  });
});
