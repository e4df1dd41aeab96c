// Embedding (issue 5) in a real Chromium: a course page on ANOTHER origin embeds two figures by script tag and one by
// iframe; the iframe's postMessage protocol; hostile hashes and messages; the CSP; the sub-path; the script's size;
// the chapter's Share dialog (snippets that work when pasted, copy, focus) and screenshots of it and of the host page.
import { mkdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Browser, BrowserContext, BrowserContextOptions, Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it, vi } from 'vitest';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';
import { SCHEMAS } from '../../src/scenes/schemas.ts';
import { COUNT_WEBGL_CONTEXTS, drawStats, gotoPage, timeLimit } from './harness.ts';
import { useBrowser } from './use-browser.ts';

const SHOTS = resolve(import.meta.dirname, 'screenshots');
// Waits for the page are generous (the machine may be busy with other work); what is timed is timed explicitly.
vi.setConfig({ expect: { poll: { timeout: 20_000, interval: 50 } } });
const DEFAULT_AXIS = SCHEMAS['arbitrary-axis'].defaults;

interface Fig extends HTMLElement {
  state: Record<string, unknown>;
  status: string;
  ready: Promise<void>;
  schemaInfo: { name: string; title: string } | null;
  setState(p: unknown): boolean;
  handlePosition(id: string): { x: number; y: number } | null;
}

interface HostMessage {
  t: number;
  origin: string;
  fromFrame: boolean;
  data: unknown;
}

/** Before any page script, in every frame (with COUNT_WEBGL_CONTEXTS): CSP violations, and a trap for alert/eval-ish runs. */
const INIT = () => {
  const w = window as unknown as { __csp: string[]; __pwned?: unknown };
  w.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => w.__csp.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
};

interface Watched {
  context: BrowserContext;
  page: Page;
  /** console errors/warnings, uncaught errors, failed requests and HTTP errors, CSP reports in the console. */
  problems: string[];
  /** alert/confirm/prompt dialogs opened by page script (must stay empty). */
  dialogs: string[];
  /** Every URL requested, in order. */
  requests: string[];
  close(): Promise<void>;
}

/**
 * A fresh context with INIT in every frame. `corsFor` (the site's origin) makes the site's responses to the host page
 * carry `Access-Control-Allow-Origin: *`, as GitHub Pages and most static hosts send: a module script from another
 * origin is fetched with CORS, so a site that serves tg-embed.js must allow it (the README says so).
 */
async function watch(browser: Browser, options: BrowserContextOptions & { corsFor?: string } = {}): Promise<Watched> {
  const { corsFor, ...contextOptions } = options;
  const context = await browser.newContext({ viewport: { width: 1000, height: 900 }, ...contextOptions });
  await context.addInitScript(COUNT_WEBGL_CONTEXTS);
  await context.addInitScript(INIT);
  const page = await context.newPage();
  if (corsFor) {
    await context.route(
      (u) => u.href.startsWith(corsFor),
      async (route) => {
        if (route.request().frame().parentFrame() !== null) return route.fallback(); // the iframe is same-origin to it
        try {
          const response = await route.fetch();
          await route.fulfill({ response, headers: { ...response.headers(), 'access-control-allow-origin': '*' } });
        } catch {
          // the page or context closed while the request was in flight
        }
      },
    );
  }
  const problems: string[] = [];
  const dialogs: string[] = [];
  const requests: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`console.${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  page.on('dialog', (d) => {
    dialogs.push(`${d.type()}: ${d.message()}`);
    void d.dismiss();
  });
  page.on('request', (r) => requests.push(r.url()));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  const close = async () => {
    await context.unrouteAll({ behavior: 'ignoreErrors' });
    await context.close();
  };
  return { context, page, problems, dialogs, requests, close };
}

async function cspReports(page: Page): Promise<string[]> {
  const all: string[] = [];
  for (const f of page.frames()) all.push(...(await f.evaluate(() => (window as unknown as { __csp?: string[] }).__csp ?? []).catch(() => [])));
  return all;
}

async function settled(frame: Page | Frame, selector: string, timeout = 60_000): Promise<string> {
  await frame.waitForFunction(
    (sel) => {
      const s = (document.querySelector(sel) as Fig | null)?.status;
      return s === 'live' || s === 'still' || s === 'error';
    },
    selector,
    { timeout },
  );
  return frame.evaluate((sel) => (document.querySelector(sel) as Fig).status, selector);
}

/** Share of the element's 3-D view pixels that differ clearly from its background (decoded in a scratch page). */
async function inkShare(browser: Browser, png: Buffer): Promise<number> {
  const scratch = await browser.newPage();
  try {
    return await scratch.evaluate(async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.naturalWidth;
      c.height = img.naturalHeight;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      const [r0, g0, b0] = [d[(2 * c.width + 2) * 4], d[(2 * c.width + 2) * 4 + 1], d[(2 * c.width + 2) * 4 + 2]];
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - r0) + Math.abs(d[i + 1] - g0) + Math.abs(d[i + 2] - b0) > 60) ink++;
      return ink / (d.length / 4);
    }, png.toString('base64'));
  } finally {
    await scratch.close();
  }
}

/** The 3-D view (stage) of the element `selector` in `frame`, as a screenshot clip of the page. */
async function stageShot(page: Page, frame: Page | Frame, selector: string): Promise<Buffer> {
  await frame.evaluate((sel) => document.querySelector(sel)!.scrollIntoView({ block: 'start' }), selector);
  await page.waitForTimeout(400);
  const box = await frame.evaluate((sel) => {
    const r = (document.querySelector(sel) as Fig).shadowRoot!.querySelector('.stage')!.getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width, height: r.height };
  }, selector);
  let dx = 0;
  let dy = 0;
  if (frame !== page) {
    const fb = (await (await (frame as Frame).frameElement()).boundingBox())!;
    dx = fb.x;
    dy = fb.y;
  }
  return page.screenshot({ clip: { x: box.x + dx + 4, y: box.y + dy + 4, width: box.width - 8, height: Math.min(box.height, 880 - box.y - dy) - 8 } });
}

const messages = (page: Page) => page.evaluate(() => (window as unknown as { __host: { messages: HostMessage[] } }).__host.messages);
const frameOf = async (page: Page) => (await (await page.waitForSelector('iframe.tg')).contentFrame())!;

const browser = useBrowser();
let siteUrl: string;
let hostUrl: string;
let siteOrigin: string;

beforeAll(() => {
  mkdirSync(SHOTS, { recursive: true });
  siteUrl = inject('siteUrl');
  hostUrl = inject('hostUrl');
  siteOrigin = new URL(siteUrl).origin;
  expect(new URL(hostUrl).origin).not.toBe(siteOrigin);
});

describe('a course page on another origin: two figures by script tag, one by iframe', () => {
  let w: Watched;
  let page: Page;

  beforeAll(async () => {
    w = await watch(browser(), { corsFor: siteOrigin });
    page = w.page;
    await page.goto(`${hostUrl}host.html?site=${encodeURIComponent(siteUrl)}`, { waitUntil: 'load' });
  });
  afterAll(async () => {
    await w?.close();
  });

  it('all three render: the two script-tag figures and the iframe figure are live and draw pixels', async () => {
    for (const sel of ['#script-a', '#script-b']) {
      await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
      expect(await settled(page, sel), sel).toBe('live');
      await page.evaluate((s) => (document.querySelector(s) as Fig).ready, sel);
      const ink = await inkShare(browser(), await stageShot(page, page, sel));
      expect(ink, `${sel}: share of drawn pixels`).toBeGreaterThan(0.03);
    }
    const frame = await frameOf(page);
    await page.evaluate(() => document.querySelector('iframe.tg')!.scrollIntoView({ block: 'start' }));
    expect(await settled(frame, 'tg-figure')).toBe('live');
    expect(await inkShare(browser(), await stageShot(page, frame, 'tg-figure'))).toBeGreaterThan(0.03);
    // The attributes and the hash set the state.
    const a = await page.evaluate(() => (document.querySelector('#script-a') as Fig).state);
    expect(a.axis).toEqual([1, 1, 0]);
    expect(a.angle as number).toBeCloseTo(Math.PI / 6, 12);
    const f = await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state);
    expect(f.axis).toEqual([1, 1, 0]);
    expect(f.angle as number).toBeCloseTo(Math.PI / 6, 12);
    expect(w.problems.join('\n')).toBe('');
    expect(w.dialogs).toEqual([]);
  });

  it('the host page has ONE WebGL context for its two script figures (each figure has its own canvas)', async () => {
    // A script from another origin cannot start a worker: the draw code then runs in the page, so the one context
    // is on the main thread (where the init script counts it too).
    const main = await page.evaluate(() => (window as unknown as { __gl: { created: number } }).__gl.created);
    const inWorker = await page.evaluate(() => (window as unknown as { __tgRenderer: { inWorker: boolean } }).__tgRenderer.inWorker);
    const draw = await drawStats(page);
    expect(draw.created).toBe(1);
    expect(main).toBe(inWorker ? 0 : 1);
    expect(await page.evaluate(() => document.querySelectorAll('canvas').length)).toBe(0);
    // A figure's scene (and its canvas) is there while the figure is near the viewport: one canvas per live figure.
    const figs = await page.evaluate(() => [...document.querySelectorAll('tg-figure')].map((f) => [(f as HTMLElement & { status: string }).status === 'live' ? 1 : 0, f.shadowRoot!.querySelectorAll('canvas').length]));
    expect(figs.map(([, c]) => c)).toEqual(figs.map(([live]) => live));
    expect(figs.some(([live]) => live), 'a figure is live').toBe(true);
  });

  it('theme: "dark" on one figure; "auto" (no attribute) follows the host page’s colour scheme', async () => {
    const theme = (sel: string) => page.evaluate((s) => (document.querySelector(s) as Fig).shadowRoot!.querySelector('.fig')!.getAttribute('data-theme'), sel);
    expect(await theme('#script-b')).toBe('dark');
    expect(await theme('#script-a')).toBe('light');
    await page.evaluate(() => (document.documentElement.style.colorScheme = 'dark'));
    await expect.poll(() => theme('#script-a')).toBe('dark');
    expect(await theme('#script-b')).toBe('dark');
    await page.evaluate(() => (document.documentElement.style.colorScheme = 'light'));
    await expect.poll(() => theme('#script-a')).toBe('light');
    expect((await drawStats(page)).created).toBe(1);
  });

  it('the iframe posts tg:resize and lti.frameResize on load and when its size changes; the host follows it', async () => {
    // On screen: Chromium does not lay out a cross-origin frame that is off screen (no resize is seen there until it
    // comes near; then it is, and the host follows). The test before this one scrolled to it; alone, it must too.
    await page.evaluate(() => document.querySelector('iframe.tg')!.scrollIntoView({ block: 'start' }));
    const frame = await frameOf(page);
    const resizes = async () => (await messages(page)).filter((m) => m.fromFrame && (m.data as { type?: string }).type === 'tg:resize');
    await expect.poll(async () => (await resizes()).length).toBeGreaterThan(0);
    const all = await messages(page);
    const first = (await resizes())[0].data as { height: number };
    expect(first.height).toBeGreaterThan(300);
    const lti = all.filter((m) => m.fromFrame && (m.data as { subject?: string }).subject === 'lti.frameResize').map((m) => (m.data as { height: number }).height);
    expect(lti).toContain(first.height);
    for (const m of all.filter((x) => x.fromFrame)) expect(m.origin).toBe(siteOrigin);
    // The host set the frame's height from the message: the frame shows all of its content, no inner scrollbar.
    await expect
      .poll(async () => frame.evaluate(() => document.documentElement.getBoundingClientRect().height - innerHeight))
      .toBeLessThanOrEqual(1);
    // Narrower frame → shorter 4:3 view → a new, smaller height (a frame can shrink, not only grow).
    const before = (await resizes()).length;
    const last = ((await resizes()).at(-1)!.data as { height: number }).height;
    await page.evaluate(() => ((document.querySelector('iframe.tg') as HTMLIFrameElement).style.width = '420px'));
    await expect.poll(async () => (await resizes()).length).toBeGreaterThan(before);
    const now = ((await resizes()).at(-1)!.data as { height: number }).height;
    expect(now).not.toBe(last);
    await expect.poll(async () => frame.evaluate(() => document.documentElement.getBoundingClientRect().height - innerHeight)).toBeLessThanOrEqual(1);
    await page.evaluate(() => ((document.querySelector('iframe.tg') as HTMLIFrameElement).style.width = ''));
  });

  it('tg:state arrives on every change; a tg:set-state round trip works', async () => {
    const frame = await frameOf(page);
    const initial = (await messages(page)).filter((m) => m.fromFrame && (m.data as { type?: string }).type === 'tg:state');
    expect(initial.length).toBeGreaterThan(0);
    expect((initial.at(-1)!.data as { figure: string }).figure).toBe('arbitrary-axis');
    // A change inside the frame (its own slider) → tg:state.
    const count = initial.length;
    await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({ angle: '-45deg' }));
    await expect.poll(async () => (await messages(page)).filter((m) => m.fromFrame && (m.data as { type?: string }).type === 'tg:state').length).toBe(count + 1);
    // The host asks for a state; the frame applies it and reports it back.
    const sent = { axis: [0, 0, 2], angle: 0.5, step: 2 };
    const t0 = await page.evaluate(
      ([state, origin]) => {
        const t = performance.now();
        (document.querySelector('iframe.tg') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'tg:set-state', state }, origin as string);
        return t;
      },
      [sent, siteOrigin] as const,
    );
    await expect
      .poll(async () => (await messages(page)).filter((m) => m.t > t0 && m.fromFrame && (m.data as { type?: string }).type === 'tg:state').length)
      .toBeGreaterThan(0);
    const reply = (await messages(page)).filter((m) => m.t > t0 && (m.data as { type?: string }).type === 'tg:state').at(-1)!.data as {
      figure: string;
      state: Record<string, unknown>;
    };
    expect(reply.figure).toBe('arbitrary-axis');
    expect(reply.state).toMatchObject({ axis: [0, 0, 2], angle: 0.5, step: 2, playing: false });
    expect(await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state)).toEqual(reply.state);
    // What the host received can be sent back as is (radians, arrays): the same state again.
    await page.evaluate(([state, origin]) => (document.querySelector('iframe.tg') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'tg:set-state', state }, origin as string), [
      { ...reply.state, angle: 0.25 },
      siteOrigin,
    ] as const);
    await expect.poll(() => frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state.angle)).toBe(0.25);
    expect(w.problems.join('\n')).toBe('');
  });

  it('malformed messages are ignored; a tg:set-state with a bad state is refused visibly and the last good state stays', async () => {
    const frame = await frameOf(page);
    const good = await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state);
    const post = (msg: unknown) =>
      page.evaluate(
        ([m, origin]) => {
          const parse = (x: unknown): unknown => (x && typeof x === 'object' && '__json' in x ? JSON.parse((x as { __json: string }).__json) : x);
          const data = m && typeof m === 'object' && 'state' in m ? { ...(m as object), state: parse((m as { state: unknown }).state) } : m;
          (document.querySelector('iframe.tg') as HTMLIFrameElement).contentWindow!.postMessage(data, origin as string);
        },
        [msg, siteOrigin] as const,
      );
    const strip = () =>
      frame.evaluate(() => {
        const s = (document.querySelector('tg-figure') as Fig).shadowRoot!.querySelector('.strip') as HTMLElement;
        const box = s.getBoundingClientRect();
        return { role: s.getAttribute('role'), text: s.textContent ?? '', visible: box.height > 10 && getComputedStyle(s).visibility === 'visible' };
      });
    const stateMessagesSince = async (t: number) => (await messages(page)).filter((m) => m.t > t && m.fromFrame && (m.data as { type?: string }).type === 'tg:state');

    // 1. Not our shape at all: nothing happens, nothing is said.
    const t1 = await page.evaluate(() => performance.now());
    const junk: unknown[] = [
      'tg:set-state',
      '{"type":"tg:set-state","state":{"axis":[1,0,0]}}',
      42,
      null,
      true,
      [],
      ['tg:set-state', { axis: [1, 0, 0] }],
      {},
      { type: 'TG:SET-STATE', state: { axis: [1, 0, 0] } },
      { type: 'tg:set-state-now', state: { axis: [1, 0, 0] } },
      { type: 'tg:state', figure: 'arbitrary-axis', state: { axis: [1, 0, 0] } },
      { subject: 'lti.frameResize', height: 10 },
      { state: { axis: [1, 0, 0] } },
      { type: ['tg:set-state'], state: { axis: [1, 0, 0] } },
      'x'.repeat(2_000_000),
      { type: 'x'.repeat(100_000) },
    ];
    for (const m of junk) await post(m);
    // From a window that is not the frame's parent (a sibling frame on the host page): ignored as well.
    await page.evaluate(() => {
      const sib = document.createElement('iframe');
      sib.srcdoc =
        "<script>parent.document.querySelector('iframe.tg').contentWindow.postMessage({ type: 'tg:set-state', state: { axis: [1, 0, 0] } }, '*');" +
        "parent.__host.siblingPosted = true;<\/script>";
      document.body.append(sib);
      return new Promise((done) => sib.addEventListener('load', done, { once: true }));
    });
    expect(await page.evaluate(() => (window as unknown as { __host: { siblingPosted?: boolean } }).__host.siblingPosted)).toBe(true);
    await page.waitForTimeout(400);
    expect(await stateMessagesSince(t1)).toEqual([]);
    expect(await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state)).toEqual(good);
    expect((await strip()).role).not.toBe('alert');

    // 2. Our shape, a bad state: refused with a visible message; the last good state stays; no tg:state.
    const t2 = await page.evaluate(() => performance.now());
    const bad: unknown[] = [
      { axis: [0, 0, 0] },
      { axis: 'NaN' },
      { axis: [1, Number.NaN, 0] },
      { axis: '<img src=x onerror=alert(1)>' },
      { angle: '<script>alert(1)</script>' },
      { axis: 'x'.repeat(100_000) },
      { nope: 1 },
      { constructor: { prototype: { polluted: 1 } } },
      { __json: '{"__proto__": {"polluted": 1}}' }, // an own "__proto__" key, made in the page (JSON.parse), not here
      'junk',
      [1, 2, 3],
      null,
      undefined,
    ];
    for (const state of bad) {
      await post({ type: 'tg:set-state', state });
      await expect.poll(async () => (await strip()).role, { message: String(JSON.stringify(state)).slice(0, 60) }).toBe('alert');
      const s = await strip();
      expect(s.visible).toBe(true);
      expect(s.text).toMatch(/Refused|Could not/);
      expect(await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state)).toEqual(good);
      // Clear the message with a good state equal to the current one, so the next refusal is seen afresh.
      await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).setState({}));
    }
    const refusedMessages = (await messages(page)).filter((m) => m.t > t2 && (m.data as { type?: string }).type === 'tg:state-refused');
    expect(refusedMessages.length).toBe(bad.length);
    expect(await frame.evaluate(() => ({} as Record<string, unknown>).polluted ?? (Object.prototype as Record<string, unknown>).polluted ?? null)).toBeNull();
    expect(w.dialogs).toEqual([]);
    expect(await frame.evaluate(() => document.querySelectorAll('img:not(.tg-still)').length)).toBe(0);
    expect(await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).shadowRoot!.querySelectorAll('img:not(.own-still), script').length)).toBe(0);
    expect(w.problems.join('\n')).toBe('');
  });

  it('screenshot of the host page (for people to look at)', async () => {
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(400);
    await page.screenshot({ path: resolve(SHOTS, 'embed-host-1000.png') });
    await page.evaluate(() => document.querySelector('#slot-frame')!.scrollIntoView({ block: 'start' }));
    await page.waitForTimeout(400);
    await page.screenshot({ path: resolve(SHOTS, 'embed-host-1000-iframe.png') });
  });
});

describe('a careless host stylesheet does not reach inside the figures', () => {
  it('"* { color: red !important; font-size: 40px … }", "canvas { display: none !important }" and friends change nothing inside; on a transformed body and in a scrolling box the figures still draw', async () => {
    const w = await watch(browser(), { corsFor: siteOrigin });
    try {
      const { page } = w;
      await page.goto(`${hostUrl}host.html?hostile=1&noframe=1&site=${encodeURIComponent(siteUrl)}`, { waitUntil: 'load' });
      expect(await page.evaluate(() => getComputedStyle(document.querySelector('body > p')!).fontSize)).toBe('40px'); // the sheet is on
      expect(await page.evaluate(() => getComputedStyle(document.body).transform)).not.toBe('none');
      const box = await page.evaluate(() => { const b = document.querySelector('#slot-script-2')!; return { overflow: getComputedStyle(b).overflowY, scrolls: b.scrollHeight > b.clientHeight + 50 }; });
      expect(box, 'the second figure is in a scrolling box').toEqual({ overflow: 'auto', scrolls: true });
      for (const sel of ['#script-a', '#script-b']) {
        await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'start' }), sel);
        expect(await settled(page, sel), sel).toBe('live');
        const looks = await page.evaluate((s) => {
          const root = (document.querySelector(s) as Fig).shadowRoot!;
          const cs = (q: string) => getComputedStyle(root.querySelector(q) as Element);
          return {
            figFont: cs('.fig').fontSize,
            family: cs('.fig').fontFamily,
            letterSpacing: cs('.strip .msg').letterSpacing,
            stripPad: cs('.strip').paddingLeft,
            color: cs('.panel').color,
            panel: cs('.panel').display,
            buttonBg: cs('button').backgroundColor,
            buttonTransform: cs('button').textTransform,
            buttonWidth: (root.querySelector('button') as HTMLElement).getBoundingClientRect().width,
          };
        }, sel);
        expect(looks.figFont).toBe('15px');
        expect(looks.family).toMatch(/^system-ui/);
        expect(looks.letterSpacing).toBe('normal');
        expect(looks.stripPad).toBe('12px');
        expect(looks.color).not.toBe('rgb(255, 0, 0)');
        expect(looks.panel).not.toBe('none');
        expect(looks.buttonBg).not.toBe('rgb(255, 255, 0)');
        expect(looks.buttonTransform).toBe('none');
        expect(looks.buttonWidth).toBeLessThan(300);
        expect(await inkShare(browser(), await stageShot(page, page, sel)), sel).toBeGreaterThan(0.03);
      }
      // And nothing of the figure's styles reaches out: the host's own text keeps the host's look.
      expect(await page.evaluate(() => getComputedStyle(document.querySelector('body > p')!).fontSize)).toBe('40px');
      expect(await page.evaluate(() => getComputedStyle(document.querySelector('body > p')!).color)).toBe('rgb(255, 0, 0)');
      await page.screenshot({ path: resolve(SHOTS, 'embed-host-hostile-css.png') });
      expect(w.problems.join('\n')).toBe('');
    } finally {
      await w.close();
    }
  });
});

describe('hostile hash values on the iframe page', () => {
  const XSS = '<img src=x onerror=alert(1)>';
  const junk = Array.from({ length: 10 * 1024 }, (_, i) => '%<>"\'&=#;:/\\{}[]()*+,!?ÿ€𝛉\u0000AZaz09'[(i * 7919) % 30]).join('');
  const cases: Array<[string, string]> = [
    ['axis=0,0,0', 'figure=arbitrary-axis&axis=0,0,0'],
    ['axis=NaN', 'figure=arbitrary-axis&axis=NaN'],
    ['axis=NaN,NaN,NaN', 'figure=arbitrary-axis&axis=NaN,NaN,NaN'],
    ['axis=1e999,0,0', 'figure=arbitrary-axis&axis=1e999,0,0'],
    ['axis=<img …> (raw)', `figure=arbitrary-axis&axis=${XSS}`],
    ['axis=<img …> (encoded)', `figure=arbitrary-axis&axis=${encodeURIComponent(XSS)}`],
    ['angle=<script>', `figure=arbitrary-axis&angle=${encodeURIComponent('<script>alert(1)</script>')}`],
    ['figure=<img …>', `figure=${encodeURIComponent(XSS)}&axis=1,1,0`],
    ['unknown figure', 'figure=no-such-figure&axis=1,1,0'],
    ['no figure', 'axis=1,1,0'],
    ['__proto__ field', 'figure=arbitrary-axis&__proto__=1'],
    ['bad field name', `figure=arbitrary-axis&${encodeURIComponent('<b>')}=1`],
    ['bad percent-encoding', 'figure=arbitrary-axis&axis=%E0%A4%A'],
    ['10 kB of junk', junk],
    ['10 kB of junk after a good figure', `figure=arbitrary-axis&${junk}`],
  ];

  it('each gives a visible message and the default state, with no uncaught error, no dialog, no script run', async () => {
    const w = await watch(browser(), { viewport: { width: 760, height: 1000 } });
    try {
      const { page } = w;
      for (const [label, hash] of cases) {
        await page.goto('about:blank');
        const response = await page.goto(`${siteUrl}embed.html#${hash}`, { waitUntil: 'load' });
        expect(response!.status(), label).toBe(200);
        expect(await settled(page, 'tg-figure'), label).toBe('live');
        const r = await page.evaluate(() => {
          const el = document.querySelector('tg-figure') as Fig;
          const visible = (e: Element | null) => {
            if (!e) return false;
            const b = e.getBoundingClientRect();
            return b.height > 10 && b.width > 10 && getComputedStyle(e).visibility === 'visible' && (e.textContent ?? '').trim().length > 10;
          };
          const pageMsg = document.querySelector('.embed-error');
          const strip = el.shadowRoot!.querySelector('.strip');
          return {
            name: el.getAttribute('name'),
            state: el.state,
            pageMessage: visible(pageMsg) ? pageMsg!.textContent : null,
            figureMessage: strip?.getAttribute('role') === 'alert' && visible(strip) ? strip!.textContent : null,
            stray: document.querySelectorAll('img:not(.tg-still), script:not([src])').length + el.shadowRoot!.querySelectorAll('img:not(.own-still), script').length,
            pwned: (window as unknown as { __pwned?: unknown }).__pwned ?? null,
          };
        });
        expect(r.name, label).toBe('arbitrary-axis');
        expect(r.state, label).toEqual(DEFAULT_AXIS);
        expect(r.pageMessage ?? r.figureMessage, `${label}: a visible message`).toBeTruthy();
        expect(r.stray, label).toBe(0);
        expect(r.pwned, label).toBeNull();
        expect(await cspReports(page), label).toEqual([]);
      }
      expect(w.dialogs).toEqual([]);
      expect(w.problems.join('\n')).toBe('');
    } finally {
      await w.close();
    }
  }, 300_000);

  it('a message from a refused field stays visible even when a later field in the hash is good', async () => {
    const w = await watch(browser(), { viewport: { width: 760, height: 1000 } });
    try {
      await w.page.goto(`${siteUrl}embed.html#figure=arbitrary-axis&axis=0,0,0&angle=30`, { waitUntil: 'load' });
      await settled(w.page, 'tg-figure');
      const r = await w.page.evaluate(() => {
        const el = document.querySelector('tg-figure') as Fig;
        const strip = el.shadowRoot!.querySelector('.strip')!;
        return { role: strip.getAttribute('role'), text: strip.textContent, axis: el.state.axis, angle: el.state.angle };
      });
      expect(r.role).toBe('alert');
      expect(r.text).toMatch(/axis/);
      expect(r.axis).toEqual(DEFAULT_AXIS.axis);
      expect(r.angle as number).toBeCloseTo(Math.PI / 6, 12);
      expect(w.problems.join('\n')).toBe('');
    } finally {
      await w.close();
    }
  });
});

describe('an iframe figure answers a drag quickly', () => {
  /** One cold load: a fresh context and host page with only the iframe; ms from setting its src to the tg:state of a drag. */
  async function once(): Promise<{ ms: number; live: number; problems: string[] }> {
    const w = await watch(browser(), { corsFor: siteOrigin });
    try {
      const { page } = w;
      await page.goto(`${hostUrl}host.html?noframe=1&noscript=1&site=${encodeURIComponent(siteUrl)}`, { waitUntil: 'load' });
      const t0 = await page.evaluate(() => (window as unknown as { __host: { addFrame(h: string): number } }).__host.addFrame('figure=arbitrary-axis'));
      const box = await page.$eval('iframe.tg', (el) => ({ x: el.getBoundingClientRect().left, y: el.getBoundingClientRect().top })); // border 0
      const frame = await frameOf(page);
      // Wait inside the frame (no round trip per poll) for the handle to be on screen; retry across the navigation.
      let p: { x: number; y: number; at: number } | null = null;
      for (let tries = 0; !p && tries < 50; tries++) {
        try {
          const handle = await frame.waitForFunction(
            () => {
              const q = (document.querySelector('tg-figure') as Fig | null)?.handlePosition?.('axis');
              return q ? { ...q, at: performance.timeOrigin + performance.now() } : null;
            },
            null,
            { polling: 10, timeout: 30_000 },
          );
          p = (await handle.jsonValue()) as { x: number; y: number; at: number };
        } catch (error) {
          if (!/context|navigat|detached/i.test(String(error))) throw error;
        }
      }
      expect(p).not.toBeNull();
      const x = box.x + p!.x;
      const y = box.y + p!.y;
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 4; i++) await page.mouse.move(x + i * 8, y + i * 4);
      await page.mouse.up();
      await expect
        .poll(async () => (await messages(page)).filter((m) => m.fromFrame && (m.data as { type?: string }).type === 'tg:state').length)
        .toBeGreaterThan(0);
      const first = (await messages(page)).find((m) => m.fromFrame && (m.data as { type?: string }).type === 'tg:state')!;
      expect((first.data as { state: { axis: number[] } }).state.axis).not.toEqual(DEFAULT_AXIS.axis);
      const hostOrigin = await page.evaluate(() => performance.timeOrigin);
      return { ms: first.t - t0, live: p!.at - hostOrigin - t0, problems: w.problems };
    } finally {
      await w.close();
    }
  }

  it('within 1.5 s of the iframe starting to load (cold: a fresh browser context each time; best of three)', async () => {
    const runs: Array<{ ms: number; live: number }> = [];
    for (let i = 0; i < 3; i++) {
      const r = await once();
      expect(r.problems.join('\n')).toBe('');
      runs.push(r);
      if (r.ms < 1500) break; // one run under budget is the answer; more runs only when the machine was busy
    }
    console.log(`[embed] iframe: src set → handle on screen / → tg:state after a drag: ${runs.map((r) => `${r.live.toFixed(0)} / ${r.ms.toFixed(0)} ms`).join('; ')}`);
    const answer = timeLimit(1500, 3);
    expect(Math.min(...runs.map((r) => r.ms)), `iframe answers a drag (ms), limit ${answer.why}`).toBeLessThan(answer.limit);
  }, 300_000);
});

describe('the chapter and the embed page under the CSP, loading nothing from another origin', () => {
  for (const [label, path] of [
    ['chapter', ''],
    ['embed page', 'embed.html#figure=arbitrary-axis&axis=1,1,0&angle=30'],
  ] as const) {
    it(`${label}: CSP and COOP headers sent, no violation, no console problem, every request same-origin`, async () => {
      const w = await watch(browser());
      try {
        const response = await gotoPage(w.page, `${siteUrl}${path}`);
        expect(response!.headers()['content-security-policy']).toMatch(/default-src 'self'/);
        expect(response!.headers()['cross-origin-opener-policy']).toBe('same-origin');
        const sel = label === 'chapter' ? 'tg-figure[name="arbitrary-axis"]' : 'tg-figure';
        await w.page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
        expect(await settled(w.page, sel)).toBe('live');
        await w.page.waitForTimeout(300);
        expect(await cspReports(w.page)).toEqual([]);
        expect(w.problems.join('\n')).toBe('');
        const foreign = w.requests.filter((u) => !u.startsWith(new URL(siteUrl).origin) && !/^(data|blob):/.test(u));
        expect(foreign).toEqual([]);
      } finally {
        await w.close();
      }
    });
  }
});

describe('the site served under a sub-path (/course/book/)', () => {
  it('chapter, embed page and script-tag embed: figures mount, no 404, every request stays under the sub-path', async () => {
    const sub = inject('subPathUrl');
    expect(new URL(sub).pathname).toBe('/course/book/');
    for (const [label, url, sel] of [
      ['chapter', sub, 'tg-figure[name="arbitrary-axis"]'],
      ['chapter (index.html)', `${sub}index.html#figure=frame&axis=0,1,0`, 'tg-figure[name="frame"]'],
      ['embed page', `${sub}embed.html#figure=frame`, 'tg-figure'],
    ] as const) {
      const w = await watch(browser());
      try {
        await gotoPage(w.page, url);
        // A #figure= link scrolls to its figure by itself (smoothly; another scroll now would fight it).
        if (!url.includes('#figure=')) await w.page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
        expect(await settled(w.page, sel), label).toBe('live');
        await w.page.waitForTimeout(200);
        expect(w.problems.join('\n'), label).toBe('');
        const outside = w.requests.filter((u) => !u.startsWith(sub) && !/^(data|blob):/.test(u));
        expect(outside, label).toEqual([]);
        expect(await cspReports(w.page), label).toEqual([]);
      } finally {
        await w.close();
      }
    }
    // A course page on another origin, with the script from the sub-path.
    const w = await watch(browser(), { corsFor: new URL(sub).origin });
    try {
      await w.page.goto(`${hostUrl}host.html?noframe=1&site=${encodeURIComponent(sub)}`, { waitUntil: 'load' });
      expect(await settled(w.page, '#script-a')).toBe('live');
      const siteRequests = w.requests.filter((u) => u.startsWith(new URL(sub).origin));
      expect(siteRequests.length).toBeGreaterThan(2);
      expect(siteRequests.filter((u) => !u.startsWith(sub))).toEqual([]);
      expect(w.problems.join('\n')).toBe('');
    } finally {
      await w.close();
    }
  }, 300_000);
});

describe('embed/tg-embed.js size', () => {
  it('≤ 30 KB gzip with everything it loads before three.js (three and each figure load later, on demand)', async () => {
    const seen = new Map<string, number>();
    const visit = async (url: string) => {
      if (seen.has(url)) return;
      const res = await fetch(url);
      expect(res.status, url).toBe(200);
      const text = await res.text();
      seen.set(url, gzipSync(text, { level: 9 }).length);
      expect(text.includes('WebGLRenderer'), `${url} must not contain three.js`).toBe(false);
      // Static imports only (`import"…"`, `import{…}from"…"`, `export{…}from"…"`), never `import(…)`.
      for (const m of text.matchAll(/(?:^|[;\s}])(?:import|export)\s*(?:[\w$*{}\s,]+?\s*from\s*)?["']([^"']+\.js)["']/g)) await visit(new URL(m[1], url).href);
    };
    await visit(`${siteUrl}embed/tg-embed.js`);
    const total = [...seen.values()].reduce((a, b) => a + b, 0);
    console.log(`[embed] tg-embed.js static graph: ${[...seen].map(([u, n]) => `${new URL(u).pathname} ${(n / 1024).toFixed(1)} KB`).join(', ')}; total ${(total / 1024).toFixed(1)} KB gzip`);
    expect(seen.size).toBeGreaterThanOrEqual(1);
    expect(total).toBeLessThanOrEqual(30 * 1024);
  });
});

describe('the Share dialog on the chapter page', () => {
  let w: Watched;
  let page: Page;
  const sel = 'tg-figure[name="arbitrary-axis"]';
  const button = `figure:has(> ${sel}) figcaption button.share-open`;

  beforeAll(async () => {
    w = await watch(browser(), { viewport: { width: 1440, height: 900 }, permissions: ['clipboard-read', 'clipboard-write'] });
    page = w.page;
    await gotoPage(page, siteUrl);
  });
  afterAll(async () => {
    await w?.close();
  });

  it('every figure has one Share button beside its caption, named for its figure', async () => {
    const r = await page.evaluate(() =>
      [...document.querySelectorAll('figure.figure')].map((f) => ({
        name: f.querySelector('tg-figure')?.getAttribute('name'),
        buttons: f.querySelectorAll('figcaption > button.share-open').length,
        label: f.querySelector('button.share-open')?.getAttribute('aria-label'),
        text: f.querySelector('button.share-open')?.textContent,
      })),
    );
    expect(r.map((x) => x.name).sort()).toEqual([...FIGURE_NAMES].sort());
    for (const x of r) {
      expect(x.buttons, x.name!).toBe(1);
      expect(x.text).toBe('Share');
      expect(x.label).toMatch(/^Share this figure: /);
    }
  });

  it('opens a modal dialog with the link, the iframe snippet and the script snippet of the current state', async () => {
    await page.evaluate((s) => (document.querySelector(s) as Fig).setState({ axis: '1 1 0', angle: '30deg' }), sel);
    await page.click(button);
    const r = await page.evaluate(() => {
      const d = document.querySelector('dialog.share-dialog') as HTMLDialogElement;
      return {
        open: d.open,
        modal: d.matches(':modal'),
        label: document.getElementById(d.getAttribute('aria-labelledby')!)?.textContent,
        focusInside: d.contains(document.activeElement),
        focused: document.activeElement?.id,
        link: (document.getElementById('share-link') as HTMLInputElement).value,
        iframe: (document.getElementById('share-iframe') as HTMLTextAreaElement).value,
        script: (document.getElementById('share-script') as HTMLTextAreaElement).value,
        labels: [...d.querySelectorAll('label')].map((l) => `${l.textContent} → ${l.htmlFor}`),
      };
    });
    expect(r.open).toBe(true);
    expect(r.modal).toBe(true);
    expect(r.label).toBe('Share “Rotation about an arbitrary axis”');
    expect(r.focusInside).toBe(true);
    expect(r.focused).toBe('share-link');
    expect(r.labels).toEqual(['Link → share-link', 'Embed code (iframe) → share-iframe', 'Embed code (script tag) → share-script']);
    expect(r.link).toBe(`${siteUrl}#figure=arbitrary-axis&axis=1,1,0&angle=30&step=0&playing=false`);
    expect(r.iframe).toBe(
      `<iframe src="${siteUrl}embed.html#figure=arbitrary-axis&amp;axis=1,1,0&amp;angle=30&amp;step=0&amp;playing=false" ` +
        `title="Interactive figure: Rotation about an arbitrary axis" width="100%" height="620" style="border:0" loading="lazy" allow="clipboard-write"></iframe>`,
    );
    expect(r.script).toBe(`<script type="module" src="${siteUrl}embed/tg-embed.js"></script>\n<tg-figure name="arbitrary-axis" axis="1 1 0" angle="30deg"></tg-figure>`);
  });

  it('focus stays in the dialog (the page behind is inert)', async () => {
    for (let i = 0; i < 9; i++) {
      await page.keyboard.press('Tab');
      const where = await page.evaluate(() => {
        const a = document.activeElement;
        return !a || a === document.body || !!a.closest('dialog.share-dialog');
      });
      expect(where, `after ${i + 1} Tab(s)`).toBe(true);
    }
    const outside = await page.evaluate(() => {
      const t = document.querySelector('.theme-toggle') as HTMLElement;
      t.focus();
      return document.activeElement === t;
    });
    expect(outside).toBe(false);
  });

  it('Copy puts the text on the clipboard and says "Copied" in a live region; the fallback works without the API', async () => {
    for (const key of ['link', 'iframe', 'script']) {
      await page.click(`.share-field:has(#share-${key}) button.share-copy`);
      await expect.poll(() => page.evaluate(() => document.querySelector('.share-status')!.textContent)).toMatch(/^Copied the /);
      const [clip, value] = await page.evaluate(async (k) => [await navigator.clipboard.readText(), (document.getElementById(`share-${k}`) as HTMLInputElement).value], key);
      expect(clip).toBe(value);
    }
    const live = await page.evaluate(() => {
      const s = document.querySelector('.share-status')!;
      return [s.getAttribute('role'), s.getAttribute('aria-live')];
    });
    expect(live).toEqual(['status', 'polite']);
    // No async clipboard (an insecure page, an old browser, a refusal): select the text and copy the old way.
    await page.evaluate(() => {
      Object.defineProperty(navigator.clipboard, 'writeText', { configurable: true, value: () => Promise.reject(new Error('denied')) });
      document.querySelector('.share-status')!.textContent = '';
    });
    await page.click('.share-field:has(#share-iframe) button.share-copy');
    await expect.poll(() => page.evaluate(() => document.querySelector('.share-status')!.textContent)).toMatch(/^(Copied the|Could not copy automatically)/);
    const after = await page.evaluate(async () => {
      const ta = document.getElementById('share-iframe') as HTMLTextAreaElement;
      return { status: document.querySelector('.share-status')!.textContent, clip: await navigator.clipboard.readText(), value: ta.value, selected: ta.selectionEnd - ta.selectionStart };
    });
    if (/^Copied/.test(after.status!)) expect(after.clip).toBe(after.value);
    else expect(after.selected).toBe(after.value.length);
  });

  it('the open dialog passes axe (WCAG 2.1 A and AA), light and dark', async () => {
    const AXE = readFileSync(resolve(import.meta.dirname, '../../node_modules/axe-core/axe.min.js'), 'utf8');
    for (const colorScheme of ['light', 'dark'] as const) {
      await page.emulateMedia({ colorScheme });
      await page.evaluate(AXE);
      const lines = await page.evaluate(async () => {
        const api = (window as unknown as { axe: { run(ctx: unknown, o: unknown): Promise<{ violations: Array<{ id: string; nodes: Array<{ target: unknown[]; failureSummary?: string }> }> }> } }).axe;
        const r = await api.run(document.querySelector('dialog.share-dialog'), { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] }, resultTypes: ['violations'] });
        return r.violations.flatMap((v) => v.nodes.map((n) => `${v.id} ${JSON.stringify(n.target)} ${(n.failureSummary ?? '').replace(/\s+/g, ' ').slice(0, 200)}`));
      });
      expect(lines, colorScheme).toEqual([]);
    }
    await page.emulateMedia({ colorScheme: 'light' });
  });

  it('Escape closes it and focus returns to the Share button', async () => {
    await page.keyboard.press('Escape');
    const r = await page.evaluate(() => ({
      open: (document.querySelector('dialog.share-dialog') as HTMLDialogElement).open,
      focus: document.activeElement?.className,
      figure: document.activeElement?.closest('figure')?.querySelector('tg-figure')?.getAttribute('name'),
    }));
    expect(r).toEqual({ open: false, focus: 'share-open', figure: 'arbitrary-axis' });
    // The Close button does the same.
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => (document.querySelector('dialog.share-dialog') as HTMLDialogElement).open)).toBe(true);
    await page.click('dialog.share-dialog .share-close');
    expect(await page.evaluate(() => [(document.querySelector('dialog.share-dialog') as HTMLDialogElement).open, document.activeElement?.className])).toEqual([false, 'share-open']);
    expect(w.problems.join('\n')).toBe('');
  });

  it('the link opens the chapter at that figure, with that state', async () => {
    const link = await page.evaluate(() => (document.getElementById('share-link') as HTMLInputElement).value);
    const v = await watch(browser(), { viewport: { width: 1440, height: 900 } });
    try {
      await gotoPage(v.page, link);
      await expect.poll(() => v.page.evaluate((s) => (document.querySelector(s) as Fig).state?.axis, sel)).toEqual([1, 1, 0]);
      expect(await v.page.evaluate((s) => (document.querySelector(s) as Fig).state.angle as number, sel)).toBeCloseTo(Math.PI / 6, 12);
      await expect
        .poll(() =>
          v.page.evaluate((s) => {
            const r = document.querySelector(s)!.getBoundingClientRect();
            return r.top < innerHeight && r.bottom > 0;
          }, sel),
        )
        .toBe(true);
      expect(await settled(v.page, sel)).toBe('live');
      expect(v.problems.join('\n')).toBe('');
    } finally {
      await v.close();
    }
  });

  it('both snippets, pasted into a course page on another origin, show the figure in that state', async () => {
    const [iframe, script] = await page.evaluate(() => [
      (document.getElementById('share-iframe') as HTMLTextAreaElement).value,
      (document.getElementById('share-script') as HTMLTextAreaElement).value,
    ]);
    const v = await watch(browser(), { corsFor: siteOrigin });
    try {
      await v.page.goto(`${hostUrl}paste.html`, { waitUntil: 'load' });
      // What a CMS does with pasted HTML: parse it and put it in the page (scripts in a contextual fragment run).
      await v.page.evaluate((html) => document.querySelector('main')!.append(document.createRange().createContextualFragment(html)), `${script}\n${iframe}`);
      expect(await settled(v.page, 'tg-figure')).toBe('live');
      const s = await v.page.evaluate(() => (document.querySelector('tg-figure') as Fig).state);
      expect(s.axis).toEqual([1, 1, 0]);
      expect(s.angle as number).toBeCloseTo(Math.PI / 6, 12);
      const frame = (await (await v.page.waitForSelector('iframe'))!.contentFrame())!;
      await v.page.evaluate(() => document.querySelector('iframe')!.scrollIntoView());
      expect(await settled(frame, 'tg-figure')).toBe('live');
      const f = await frame.evaluate(() => (document.querySelector('tg-figure') as Fig).state);
      expect(f.axis).toEqual([1, 1, 0]);
      expect(f.angle as number).toBeCloseTo(Math.PI / 6, 12);
      expect(await frame.evaluate(() => document.title)).toBe('Rotation about an arbitrary axis — 3-D Transformational Geometry');
      expect(v.problems.join('\n')).toBe('');
    } finally {
      await v.close();
    }
  });

  for (const colorScheme of ['light', 'dark'] as const) {
    for (const width of [1440, 320]) {
      it(`screenshot of the dialog at ${width} px, ${colorScheme} (for people to look at); it fits the screen`, async () => {
        const v = await watch(browser(), { viewport: { width, height: width < 600 ? 720 : 900 }, colorScheme });
        try {
          await gotoPage(v.page, siteUrl);
          await v.page.evaluate((s) => (document.querySelector(s) as Fig).setState({ axis: '1 1 0', angle: '30deg' }), sel);
          await v.page.evaluate((b) => document.querySelector(b)!.scrollIntoView({ block: 'center' }), button);
          await v.page.waitForTimeout(300);
          await v.page.screenshot({ path: resolve(SHOTS, `share-button-${width}-${colorScheme}.png`) });
          await v.page.click(button);
          await v.page.waitForTimeout(200);
          const fits = await v.page.evaluate(() => {
            const r = document.querySelector('dialog.share-dialog')!.getBoundingClientRect();
            return r.left >= 0 && r.right <= innerWidth && r.top >= 0 && r.bottom <= innerHeight && document.documentElement.scrollWidth <= innerWidth;
          });
          expect(fits).toBe(true);
          await v.page.screenshot({ path: resolve(SHOTS, `share-dialog-${width}-${colorScheme}.png`) });
          expect(v.problems.join('\n')).toBe('');
        } finally {
          await v.close();
        }
      }, 240_000);
    }
  }
});
