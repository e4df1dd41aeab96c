// Accessibility of the built pages in Chromium: axe-core (WCAG 2.0/2.1 A and AA rules) reports 0 violations on the
// chapter (every figure mounted, so their panels are in the page) and on the embed page, in the light and the dark
// theme — reached by the system setting (emulated prefers-color-scheme), by the page's own theme toggle, and by the
// embed's `&theme=dark` — including the figure's transient states (a dimmed step, a lit column, a refusal, the ±y
// special case). And the pages reflow: at 320 px and at 200 % zoom (a 640 px CSS viewport at device scale 2, i.e. a
// 1280 px window zoomed to 200 %) there is no sideways scroll and every control can be reached, seen and hit.
import { resolve } from 'node:path';
import type { BrowserContextOptions, Page } from 'playwright-core';
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { openPage, type WatchedPage } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const AXE_PATH = resolve(import.meta.dirname, '../../node_modules/axe-core/axe.min.js');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const FIG = 'tg-figure[name="arbitrary-axis"]';

interface AxeNode { target: unknown[]; failureSummary?: string; html: string }
interface AxeViolation { id: string; impact: string | null; help: string; helpUrl: string; nodes: AxeNode[] }
interface Fig extends HTMLElement {
  state: Record<string, unknown>;
  status: string;
  setState(p: unknown): boolean;
}

const browser = useBrowser();
let site: string;

beforeAll(() => {
  site = inject('siteUrl');
});

/** The pages send a CSP that forbids injected scripts; the test context bypasses it to load axe (only here). */
async function open(url: string, options: BrowserContextOptions = {}): Promise<WatchedPage> {
  return openPage(browser(), url, { bypassCSP: true, ...options });
}

/** Runs axe on the whole document (open shadow roots included) and returns its violations. */
async function axe(page: Page, extra: Record<string, unknown> = {}): Promise<AxeViolation[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ path: AXE_PATH });
  return page.evaluate(
    async ([tags, more]) => {
      const api = (window as unknown as { axe: { run(ctx: unknown, o: unknown): Promise<{ violations: AxeViolation[] }> } }).axe;
      const r = await api.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'], ...more });
      return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, helpUrl: v.helpUrl, nodes: v.nodes.map((n) => ({ target: n.target, failureSummary: n.failureSummary, html: n.html.slice(0, 160) })) }));
    },
    [TAGS, extra] as const,
  );
}

/** One line per node: the rule, its impact, the node's target (shadow hosts joined by ›) and what to fix. */
function violationLines(vs: AxeViolation[]): string[] {
  return vs.flatMap((v) =>
    v.nodes.slice(0, 15).map((n) => {
      const target = n.target.map((t) => (Array.isArray(t) ? t.join(' › ') : String(t))).join(' ');
      return `${v.id} (${v.impact}) ${target} — ${(n.failureSummary ?? v.help).replace(/\s+/g, ' ').slice(0, 260)}`;
    }).concat(v.nodes.length > 15 ? [`${v.id}: … ${v.nodes.length - 15} more node(s)`] : []),
  );
}

async function expectNoViolations(page: Page, what: string, extra: Record<string, unknown> = {}): Promise<void> {
  const lines = violationLines(await axe(page, extra));
  if (lines.length) console.log(`[a11y] ${what}: violations\n  ${lines.join('\n  ')}`);
  expect(lines, what).toEqual([]);
}

/** Brings every figure near the viewport in turn and waits until it settles (live, or its still when not built). */
async function mountEveryFigure(page: Page): Promise<Record<string, string>> {
  const names = await page.evaluate(() => [...document.querySelectorAll('tg-figure')].map((f) => f.getAttribute('name')!));
  const statuses: Record<string, string> = {};
  for (const name of names) {
    const sel = `tg-figure[name="${name}"]`;
    await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
    await page.waitForFunction((s) => {
      const f = document.querySelector(s) as Fig & { built: boolean };
      return f.status === 'live' || f.status === 'error' || (f.status === 'still' && !f.built);
    }, sel, { timeout: 30_000 });
    statuses[name] = await page.evaluate((s) => (document.querySelector(s) as Fig).status, sel);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForTimeout(300);
  return statuses;
}

/** The theme the page and each figure actually show (root data-theme / computed background, figure wrap data-theme). */
async function shownThemes(page: Page): Promise<{ page: 'light' | 'dark'; figures: string[] }> {
  return page.evaluate(() => {
    const rgb = (c: string) => (c.match(/[\d.]+/g) ?? ['255', '255', '255']).slice(0, 3).map(Number);
    const [r, g, b] = rgb(getComputedStyle(document.body).backgroundColor);
    const bg = getComputedStyle(document.body).backgroundColor;
    const transparent = /rgba\(0, 0, 0, 0\)|transparent/.test(bg);
    const [R, G, B] = transparent ? rgb(getComputedStyle(document.documentElement).backgroundColor) : [r!, g!, b!];
    const dark = 0.2126 * R! + 0.7152 * G! + 0.0722 * B! < 128;
    return {
      page: dark ? 'dark' : 'light',
      figures: [...document.querySelectorAll('tg-figure')].map((f) => (f.shadowRoot?.querySelector('.fig') as HTMLElement | null)?.dataset.theme ?? '?'),
    };
  });
}

describe('axe, the chapter page (WCAG 2.1 A/AA, every figure mounted)', () => {
  it('light (system light), then dark by the page’s theme toggle', async () => {
    const w = await open(site, { colorScheme: 'light' });
    const statuses = await mountEveryFigure(w.page);
    console.log('[a11y] chapter figures:', JSON.stringify(statuses));
    expect(await shownThemes(w.page)).toEqual({ page: 'light', figures: Object.keys(statuses).map(() => 'light') });
    await expectNoViolations(w.page, 'chapter, light');

    // The reader's own choice: the toggle in the top bar (focused and pressed from the keyboard).
    await w.page.focus('.theme-toggle');
    await w.page.keyboard.press('Enter');
    await w.page.waitForTimeout(400);
    expect(await w.page.getAttribute('.theme-toggle', 'aria-pressed')).toBe('true');
    expect(await shownThemes(w.page)).toEqual({ page: 'dark', figures: Object.keys(statuses).map(() => 'dark') });
    // The whole rule set runs in the system-dark test below; a theme changes colours only, so here the colour rules.
    await expectNoViolations(w.page, 'chapter, dark by the toggle', { runOnly: { type: 'rule', values: ['color-contrast', 'link-in-text-block'] } });
    expect(w.problems).toEqual([]);
    await w.close();
  }, 400_000);

  it('dark (system dark)', async () => {
    const w = await open(site, { colorScheme: 'dark' });
    const statuses = await mountEveryFigure(w.page);
    expect(await shownThemes(w.page)).toEqual({ page: 'dark', figures: Object.keys(statuses).map(() => 'dark') });
    await expectNoViolations(w.page, 'chapter, system dark');
    expect(w.problems).toEqual([]);
    await w.close();
  }, 300_000);
});

describe('axe, the embed page (embed.html#figure=arbitrary-axis)', () => {
  /** The figure's transient looks, each checked: a dimmed matrix, a lit column, a refusal message, the ±y badge. */
  async function everyLook(page: Page, what: string): Promise<void> {
    await expectNoViolations(page, `${what}: default state`);
    for (const step of [1, 2]) {
      await page.evaluate((s) => (document.querySelector('tg-figure') as Fig).setState({ step: s }), step);
      await page.waitForTimeout(150);
      expect(await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll('.dim').length)).toBeGreaterThan(0);
      await expectNoViolations(page, `${what}: step ${step} (matrices not yet reached are dimmed)`);
    }
    await page.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({ step: 0 }));
    // Hover a column of R: the column and the t arrow light up.
    await page.hover('td[data-ck="t"]');
    await page.waitForTimeout(150);
    expect(await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelectorAll('td.lit').length)).toBeGreaterThan(0);
    await expectNoViolations(page, `${what}: a column of R lit by hover`);
    await page.mouse.move(1, 1);
    // A refused state shows its message in the warning colour.
    await page.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({ axis: [0, 0, 0] }));
    expect(await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.strip')!.getAttribute('role'))).toBe('alert');
    await expectNoViolations(page, `${what}: a refusal message`);
    // The ±y special case lights its badge.
    await page.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({ axis: [0, 1, 0] }));
    await page.waitForTimeout(150);
    expect(await page.evaluate(() => document.querySelector('tg-figure')!.shadowRoot!.querySelector('.badge.on'))).not.toBeNull();
    await expectNoViolations(page, `${what}: the +y special case`);
  }

  async function openEmbed(hash: string, options: BrowserContextOptions): Promise<WatchedPage> {
    const w = await open(`${site}embed.html#${hash}`, { viewport: { width: 800, height: 1000 }, ...options });
    await w.page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live', null, { timeout: 30_000 });
    await w.page.waitForTimeout(300);
    return w;
  }

  it('light (system light), in each of the figure’s looks', async () => {
    const w = await openEmbed('figure=arbitrary-axis', { colorScheme: 'light' });
    expect((await shownThemes(w.page)).figures).toEqual(['light']);
    await everyLook(w.page, 'embed, light');
    expect(w.problems).toEqual([]);
    await w.close();
  }, 180_000);

  it('dark by &theme=dark (with the system light), in each of the figure’s looks', async () => {
    const w = await openEmbed('figure=arbitrary-axis&theme=dark', { colorScheme: 'light' });
    expect((await shownThemes(w.page)).figures).toEqual(['dark']);
    await everyLook(w.page, 'embed, &theme=dark');
    expect(w.problems).toEqual([]);
    await w.close();
  }, 180_000);

  it('dark (system dark, no theme in the link)', async () => {
    const w = await openEmbed('figure=arbitrary-axis', { colorScheme: 'dark' });
    expect(await shownThemes(w.page)).toEqual({ page: 'dark', figures: ['dark'] });
    await expectNoViolations(w.page, 'embed, system dark');
    await w.page.hover('td[data-ck="u"]');
    await w.page.waitForTimeout(150);
    await expectNoViolations(w.page, 'embed, system dark, a column lit');
    expect(w.problems).toEqual([]);
    await w.close();
  }, 120_000);

  it('the check can fail: axe sees a violation planted inside the figure’s shadow root', async () => {
    // Guards against a harness that silently checks nothing (axe not loaded, shadow DOM not reached, wrong tags).
    const w = await openEmbed('figure=arbitrary-axis', { colorScheme: 'light' });
    await w.page.evaluate(() => {
      const root = document.querySelector('tg-figure')!.shadowRoot!;
      const b = document.createElement('button'); // no accessible name
      b.className = 'planted';
      const s = document.createElement('span');
      s.textContent = 'faint text';
      s.style.cssText = 'color:#ddd;background:#fff';
      root.querySelector('.controls')!.append(b, s);
    });
    const ids = (await axe(w.page)).map((v) => v.id);
    expect(ids).toContain('button-name');
    expect(ids).toContain('color-contrast');
    await w.close();
  }, 60_000);
});

// ── reflow: 320 px and 200 % zoom ───────────────────────────────────────────────────────────────────────────────

interface Reach { controls: number; problems: string[] }

/**
 * Every rendered control (links, buttons, inputs, summaries, tabindex ≥ 0, in the page and in the figures' shadow
 * roots): once focused (the browser scrolls it into view) its box is inside the viewport horizontally, and the point
 * at its centre hits it (nothing — the top bar, the canvas, a neighbour — covers it).
 */
async function controlsReachable(page: Page, within = ''): Promise<Reach> {
  return page.evaluate((scope) => {
    const SEL = 'a[href], button, input, select, textarea, summary, [tabindex]:not([tabindex="-1"])';
    const all: HTMLElement[] = [];
    const collect = (root: Document | ShadowRoot) => {
      for (const el of root.querySelectorAll<HTMLElement>(SEL)) all.push(el);
      for (const host of root.querySelectorAll('*')) if (host.shadowRoot) collect(host.shadowRoot);
    };
    collect(scope ? (document.querySelector(scope)!.getRootNode() as Document) : document);
    const inScope = (el: HTMLElement) => !scope || !!document.querySelector(scope)?.contains(el);
    const problems: string[] = [];
    let controls = 0;
    const vw = document.documentElement.clientWidth;
    const name = (el: HTMLElement) => `${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ? `.${el.className.split(' ')[0]}` : ''}${el.getAttribute('aria-label') ? `[${el.getAttribute('aria-label')!.slice(0, 30)}]` : ''} “${(el.textContent ?? '').trim().slice(0, 30)}”`;
    for (const el of all) {
      if (!inScope(el)) continue;
      if (el.closest('details:not([open]) > :not(summary)')) continue; // inside a closed menu: checked with it open
      if (el.getClientRects().length === 0 || getComputedStyle(el).visibility === 'hidden' || (el as HTMLInputElement).disabled) continue;
      controls++;
      el.focus({ preventScroll: true });
      el.scrollIntoView({ block: 'center', inline: 'nearest' });
      const r = el.getBoundingClientRect();
      if (r.width < 1 || r.height < 1) {
        problems.push(`${name(el)}: zero size`);
        continue;
      }
      if (r.left < -1 || r.right > vw + 1) {
        problems.push(`${name(el)}: off screen sideways (${Math.round(r.left)}…${Math.round(r.right)} of ${vw}) even when scrolled to`);
        continue;
      }
      // A link that wraps has one box per line: it is hit when the centre of any of its line boxes is.
      const composedContains = (outer: Element, inner: Node | null): boolean => {
        for (let n: Node | null = inner; n; n = (n as Element).assignedSlot ?? n.parentNode ?? ((n as ShadowRoot).host ?? null)) if (n === outer) return true;
        return false;
      };
      let hitsIt = false;
      let hit: Element | null = null;
      let offScreen = true;
      for (const box of [...el.getClientRects()].filter((b) => b.width >= 1 && b.height >= 1)) {
        const cx = box.left + box.width / 2;
        const cy = box.top + box.height / 2;
        if (cy < 0 || cy > innerHeight || cx < 0 || cx > vw) continue;
        offScreen = false;
        hit = document.elementFromPoint(cx, cy);
        while (hit?.shadowRoot) {
          const inner = hit.shadowRoot.elementFromPoint(cx, cy);
          if (!inner || inner === hit) break;
          hit = inner;
        }
        if (hit && (composedContains(el, hit) || !!(hit as HTMLElement).closest?.('label')?.contains(el))) {
          hitsIt = true;
          break;
        }
      }
      if (offScreen) {
        problems.push(`${name(el)}: off screen after scrolling to it (${Math.round(r.top)}…${Math.round(r.bottom)} of ${innerHeight})`);
        continue;
      }
      if (!hitsIt) problems.push(`${name(el)}: covered at its centre by ${hit ? name(hit as HTMLElement) : 'nothing'}`);
    }
    (document.activeElement as HTMLElement | null)?.blur();
    return { controls, problems };
  }, within);
}

async function sidewaysOverflow(page: Page): Promise<{ scrollWidth: number; clientWidth: number; widest: string[] }> {
  return page.evaluate(() => {
    const vw = document.documentElement.clientWidth;
    const widest: string[] = [];
    for (const el of document.body.querySelectorAll<HTMLElement>('*')) {
      const r = el.getBoundingClientRect();
      if (r.right > vw + 1 && getComputedStyle(el).position !== 'fixed') {
        let box = el.parentElement;
        let clipped = false;
        while (box) {
          const o = getComputedStyle(box).overflowX;
          if (o !== 'visible') {
            clipped = true;
            break;
          }
          box = box.parentElement;
        }
        if (!clipped && widest.length < 8) widest.push(`${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}.${String(el.className).split(' ')[0]} → ${Math.round(r.right)}px`);
      }
    }
    return { scrollWidth: document.documentElement.scrollWidth, clientWidth: vw, widest };
  });
}

const VIEWS = [
  { what: '320 px', options: { viewport: { width: 320, height: 640 }, deviceScaleFactor: 1 } },
  { what: '200 % zoom (640 CSS px at scale 2)', options: { viewport: { width: 640, height: 400 }, deviceScaleFactor: 2 } },
] as const;

describe('reflow: 320 px and 200 % zoom', () => {
  for (const view of VIEWS) {
    it(`chapter at ${view.what}: no sideways scroll, every control reachable and uncovered`, async () => {
      const w = await open(site, { ...view.options, colorScheme: 'light' });
      await mountEveryFigure(w.page);
      const over = await sidewaysOverflow(w.page);
      expect(over.scrollWidth, `sideways scroll: ${over.widest.join(', ')}`).toBeLessThanOrEqual(over.clientWidth);
      const reach = await controlsReachable(w.page);
      // The contents menu (a <details> in the top bar at these widths): open, its links are checked too.
      const menu = await w.page.evaluate(() => {
        const d = document.querySelector<HTMLDetailsElement>('details.toc-menu');
        if (!d || getComputedStyle(d).display === 'none') return false;
        d.open = true;
        return true;
      });
      const inMenu = menu ? await controlsReachable(w.page, 'details.toc-menu') : { controls: 0, problems: [] };
      console.log(`[a11y] chapter ${view.what}: ${reach.controls} controls checked, ${inMenu.controls} in the contents menu`);
      expect(reach.controls).toBeGreaterThan(50);
      expect([...reach.problems, ...inMenu.problems]).toEqual([]);
      expect(w.problems).toEqual([]);
      await w.close();
    }, 300_000);

    it(`embed at ${view.what}: no sideways scroll, every control reachable, axe clean`, async () => {
      const w = await open(`${site}embed.html#figure=arbitrary-axis`, { ...view.options, colorScheme: 'light' });
      await w.page.waitForFunction(() => (document.querySelector('tg-figure') as Fig | null)?.status === 'live', null, { timeout: 30_000 });
      await w.page.waitForTimeout(300);
      const over = await sidewaysOverflow(w.page);
      expect(over.scrollWidth, `sideways scroll: ${over.widest.join(', ')}`).toBeLessThanOrEqual(over.clientWidth);
      // From the keyboard (a fresh page): Tab walks every stop without leaving the screen sideways.
      const stops: string[] = [];
      for (let i = 0; i < 12; i++) {
        await w.page.keyboard.press('Tab');
        const s = await w.page.evaluate(() => {
          let a: Element | null = document.activeElement;
          while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
          if (!a || a === document.body) return null;
          const r = a.getBoundingClientRect();
          return { name: `${a.tagName.toLowerCase()}${(a as HTMLElement).dataset?.handle ? `[handle=${(a as HTMLElement).dataset.handle}]` : ''}`, left: r.left, right: r.right, vw: document.documentElement.clientWidth };
        });
        if (!s) break;
        stops.push(s.name);
        expect(s.left, s.name).toBeGreaterThanOrEqual(-1);
        expect(s.right, s.name).toBeLessThanOrEqual(s.vw + 1);
      }
      expect(stops).toContain('div[handle=axis]');
      expect(stops).toContain('input');
      const reach = await controlsReachable(w.page);
      expect(reach.controls).toBeGreaterThanOrEqual(5); // 3-D view, axis handle, θ slider, Play, a step
      expect(reach.problems).toEqual([]);
      await expectNoViolations(w.page, `embed at ${view.what}`);
      expect(w.problems).toEqual([]);
      await w.close();
    }, 120_000);
  }
});

describe('targets for fingers: a phone at 360 px', () => {
  it('every control of every figure is at least 24 × 24 CSS px (WCAG 2.2’s minimum target size), and no two overlap', async () => {
    const w = await open(site, { viewport: { width: 360, height: 740 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2, colorScheme: 'light' });
    try {
      const statuses = await mountEveryFigure(w.page);
      expect(Object.values(statuses).filter((s) => s === 'live').length, JSON.stringify(statuses)).toBe(13);
      const found = await w.page.evaluate(() => {
        const small: string[] = [];
        const overlaps: string[] = [];
        let controls = 0;
        for (const f of document.querySelectorAll('tg-figure')) {
          const name = f.getAttribute('name');
          const els = [...f.shadowRoot!.querySelectorAll<HTMLElement>('button, input, select, .handle')]
            .map((e) => ({ e, r: e.getBoundingClientRect() }))
            .filter(({ e, r }) => r.width > 0 && r.height > 0 && getComputedStyle(e).visibility !== 'hidden');
          controls += els.length;
          for (const { e, r } of els) {
            const what = `${name}: ${e.tagName.toLowerCase()} “${(e.getAttribute('aria-label') ?? e.textContent ?? '').trim().slice(0, 24)}”`;
            if (r.width < 24 || r.height < 24) small.push(`${what} ${r.width.toFixed(1)} × ${r.height.toFixed(1)}`);
          }
          // A segmented control's buttons share their 1 px border; a handle lies over the 3-D view, not over a control.
          for (let i = 0; i < els.length; i++) for (let j = i + 1; j < els.length; j++) {
            const a = els[i]!.r, b = els[j]!.r;
            const ox = Math.min(a.right, b.right) - Math.max(a.left, b.left), oy = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
            if (ox > 1.5 && oy > 1.5) overlaps.push(`${name}: ${els[i]!.e.tagName.toLowerCase()} and ${els[j]!.e.tagName.toLowerCase()} overlap ${ox.toFixed(1)} × ${oy.toFixed(1)}`);
          }
        }
        return { small, overlaps, controls };
      });
      console.log(`[a11y] phone 360 px: ${found.controls} figure controls checked`);
      expect(found.controls).toBeGreaterThan(60);
      expect(found.small).toEqual([]);
      expect(found.overlaps).toEqual([]);
      expect(w.problems).toEqual([]);
    } finally {
      await w.close();
    }
  }, 300_000);
});
