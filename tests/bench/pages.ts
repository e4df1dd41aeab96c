// `npm run bench:pages`: builds the site into a temporary folder, serves it (the build's Brotli copies, else gzip; CSP,
// COOP: as tests/browser/server.ts does), drives the system Chromium and prints ONE table against the budgets of
// issues #4 and #6:
//   - JS, CSS and font bytes, gzipped (the budgets' measure; the text files as the server would gzip them), for the
//     first screen (everything loaded before the first scroll) and in all (after scrolling through the whole
//     chapter), plus the entry script and the HTML; and the HTML and the JS as sent (Brotli);
//   - WebGL contexts created / lost over that scroll;
//   - cumulative layout shift over that scroll;
//   - dragging the `arbitrary-axis` handle on the chapter page, 300 real pointer moves, three times (BENCH_DRAG_RUNS),
//     each drag followed by its peer: the median drag's main-thread ms per move (CDP Performance.getMetrics
//     TaskDuration delta ÷ 300, and its CPU time, ThreadTime ÷ 300), with every drag's beside it, the median time of
//     one pointermove's handlers (performance.now around its dispatch), and the longest task of all the drags
//     (PerformanceObserver longtask); then, on the same moves in the same browser, the floors
//     (tests/browser/drag-cost.ts): what a page that only listens, moves one div, sets one text node, or has a worker
//     draw its canvas (and rewrite 48 numbers five times a second beside it) costs per move here;
//   - JS heap growth over 5,000 drag moves (CDP HeapProfiler.collectGarbage + Runtime.getHeapUsage, after the first
//     500 and after 5,000);
//   - Lighthouse 12 (performance, accessibility, best practices, SEO) with the desktop and the mobile (default) presets,
//     each the median of 3 runs, on a Chromium launched here with a remote-debugging port and left to choose its own
//     graphics (software compositing here: LH_FLAGS); then the same presets' performance on the embed page
//     (embed.html, what an iframe shows), for comparison (no budget), and on the floor: a page of a heading and one
//     sentence, the best any page can score on this machine, as it is and with the site's
//     Cross-Origin-Opener-Policy (a process of its own: dearer for a light page, cheaper for the chapter); and last,
//     mobile only, the chapter and the floor with COOP with SwiftShader taken for a GPU, as the page tests run.
// Then how it was run (Node, Chromium, CPU and load, flags, date).
//
// Environment: BENCH_DIST=dir   use an existing build instead of building;
//              BENCH_LH_RUNS=n  Lighthouse runs per preset (default 3; 0 skips Lighthouse);
//              BENCH_DRAG_RUNS=n  300-move drags of the flagship, each followed by its peer (default 3; the median drag is
//                               the row, every drag is listed beside it);
//              BENCH_STRICT=1   exit 1 when a budget is missed.
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser, type CDPSession, type Page } from 'playwright-core';
import { CHROMIUM_FLAGS, chromiumPath, COUNT_WEBGL_CONTEXTS, drawStats, gotoPage, launchChromium, scrollThrough } from '../browser/harness.ts';
import { COOP, startStaticServer } from '../browser/server.ts';
import { dragThenPeer, floorDragCost, PEER_RATIO, stageBox, twoFrames, type AxisDrag, type Floor } from '../browser/drag-cost.ts';

const ROOT = resolve(import.meta.dirname, '../..');
/** A whole number ≥ `least` from the environment variable `name`, else `fallback` when it is unset; anything else
 * stops the bench with the reason. */
function envCount(name: string, fallback: number, least: number): number {
  const raw = process.env[name];
  if (raw === undefined || raw === '') return fallback;
  const n = Number(raw);
  if (Number.isInteger(n) && n >= least) return n;
  console.error(`[bench:pages] ${name}=${JSON.stringify(raw)}: expected a whole number ≥ ${least}`);
  process.exit(2);
}
const LH_RUNS = envCount('BENCH_LH_RUNS', 3, 0);
const DRAG_RUNS = envCount('BENCH_DRAG_RUNS', 3, 1);
const VIEWPORT = { width: 1280, height: 800 };
const EXTRA_FLAGS = ['--enable-precise-memory-info'];
/** How Lighthouse's Chromium gets its graphics. `own`: the page tests' flags without `--use-angle=swiftshader`, so
 * Chromium chooses for itself, as it does on any machine without a GPU: it composites and rasters the page in software
 * and gives WebGL to SwiftShader (allowed by --enable-unsafe-swiftshader; chrome://gpu says "Compositing: Software
 * only", "WebGL: Software only"). `swiftshader`: the page tests' flags as they are, which make Chromium take SwiftShader
 * for a GPU and composite and raster every page through it ("Compositing: Hardware accelerated"): an emulated GPU on
 * the page's own two cores, which no reader's browser runs (a device with a GPU composites on it, one without
 * composites in software). There even a page of one sentence served with COOP missed 95 on mobile in two runs of
 * three (14 of 21 on 2026-12-24, 82–98): its new renderer waits on the emulated GPU for its first command buffer,
 * and the mobile simulation counts that wait four times. The budgets are read from `own`; `swiftshader` is printed
 * beside them. */
type LhGraphics = 'own' | 'swiftshader';
const LH_FLAGS: Record<LhGraphics, string[]> = {
  own: CHROMIUM_FLAGS.filter((f) => f !== '--use-angle=swiftshader'),
  swiftshader: [...CHROMIUM_FLAGS],
};
const FIG = 'tg-figure[name="arbitrary-axis"]';
const KB = 1024;
const MB = 1024 * 1024;
const started = new Date();
/** The least page Lighthouse can score (a heading and a sentence; no script, style, font or image): the machine's
 * floor for each preset, measured in the same run as the chapter; served as it is at FLOOR_PATH, and at
 * FLOOR_COOP_PATH with the Cross-Origin-Opener-Policy the site's pages are served with (see tests/browser/server.ts). */
const FLOOR_PATH = '__floor.html';
const FLOOR_COOP_PATH = '__floor-coop.html';
const FLOOR_PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><link rel="icon" href="data:,">
<title>Floor</title><meta name="description" content="The least page: a heading and one sentence."></head>
<body><main><h1>Floor</h1><p>A heading and one sentence, and nothing else: what any page costs this machine.</p></main></body></html>`;
const FLOORS: Floor[] = ['listen', 'moveDiv', 'setText', 'workerCanvas', 'workerPanel'];
const log = (...a: unknown[]) => console.error('[bench:pages]', ...a); // progress on stderr, the table on stdout

interface Fig extends HTMLElement {
  status: string;
  state: { axis: [number, number, number] };
  handlePosition(id: string): { x: number; y: number } | null;
}

// ── build and serve ─────────────────────────────────────────────────────────────────────────────────────────

function build(): { dir: string; temporary: boolean } {
  if (process.env.BENCH_DIST) return { dir: resolve(process.env.BENCH_DIST), temporary: false };
  const dir = mkdtempSync(join(tmpdir(), 'tg-bench-pages-'));
  const t0 = Date.now();
  // --bypass-lock: Vite 8 refuses a second concurrent build of the project; ours writes to its own folder.
  const run = spawnSync(process.execPath, [resolve(ROOT, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'error', '--bypass-lock', '--outDir', dir], { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] });
  if (run.status !== 0) throw new Error(`vite build failed (exit ${run.status})`);
  log(`built into ${dir} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  return { dir, temporary: true };
}

// ── page instrumentation (installed before any page script) ─────────────────────────────────────────────────

/** Cumulative layout shift, in window.__cls (the WebGL contexts are counted by COUNT_WEBGL_CONTEXTS). */
const INSTRUMENT = () => {
  const w = window as unknown as { __cls: number; __shifts: number };
  w.__cls = 0;
  w.__shifts = 0;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as (PerformanceEntry & { value: number; hadRecentInput: boolean })[]) {
      if (e.hadRecentInput) continue;
      w.__cls += e.value;
      w.__shifts++;
    }
  }).observe({ type: 'layout-shift', buffered: true });
};

type Kind = 'js' | 'css' | 'font' | 'html' | 'image' | 'other';
/** A response: its bytes gzipped (what the budgets count: text files gzipped at the server's level, the rest as they
 *  are), and the bytes as sent (Brotli for text files, since browsers accept it: tests/browser/server.ts). */
interface Loaded { url: string; kind: Kind; bytes: number; sent: number }

function kindOf(url: string, type: string): Kind {
  if (type === 'script' || /\.m?js(\?|$)/.test(url)) return 'js';
  if (type === 'stylesheet' || /\.css(\?|$)/.test(url)) return 'css';
  if (type === 'font' || /\.(woff2?|ttf|otf)(\?|$)/.test(url)) return 'font';
  if (type === 'document') return 'html';
  if (type === 'image') return 'image';
  return 'other';
}

const sum = (xs: Loaded[], k: Kind) => xs.filter((x) => x.kind === k).reduce((s, x) => s + x.bytes, 0);
const sent = (xs: Loaded[], k: Kind) => xs.filter((x) => x.kind === k).reduce((s, x) => s + x.sent, 0);

interface PageLoad {
  first: Loaded[];
  all: Loaded[];
  gl: { created: number; lost: number };
  cls: number;
  shifts: number;
  /** The draw thread's report (contexts it made and lost). */
  draw: { created: number; lost: number; frames: number };
  statuses: Record<string, string>;
}

/** Loads the chapter, records what the first screen fetched, scrolls through, records the rest, contexts and CLS. */
async function loadAndScroll(browser: Browser, url: string): Promise<PageLoad> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  await context.addInitScript(COUNT_WEBGL_CONTEXTS);
  await context.addInitScript(INSTRUMENT);
  const page = await context.newPage();
  const loaded: Loaded[] = [];
  const bodies: Promise<void>[] = [];
  page.on('response', (r) => {
    const len = Number(r.headers()['content-length'] ?? NaN);
    const entry: Loaded = { url: r.url(), kind: kindOf(r.url(), r.request().resourceType()), bytes: 0, sent: Number.isFinite(len) ? len : 0 };
    loaded.push(entry);
    const compressible = r.headers()['content-encoding'] !== undefined; // what the server compresses, by its own rule
    bodies.push(r.body().then((b) => void (entry.bytes = compressible ? gzipSync(b).length : b.length), () => void (entry.bytes = entry.sent)));
  });
  await gotoPage(page, url);
  await page.waitForLoadState('networkidle');
  await page.waitForTimeout(1500);
  const first = [...loaded];
  await scrollThrough(page, 250);
  // Every figure, one by one, so each has loaded (a quick scroll can pass one by before it is near long enough).
  const statuses: Record<string, string> = {};
  for (const name of await page.evaluate(() => [...document.querySelectorAll('tg-figure')].map((f) => f.getAttribute('name')!))) {
    const sel = `tg-figure[name="${name}"]`;
    await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), sel);
    await page.waitForFunction((s) => {
      const f = document.querySelector(s) as Fig & { built: boolean };
      return f.status === 'live' || f.status === 'error' || (f.status === 'still' && !f.built);
    }, sel, { timeout: 60_000 }).catch(() => undefined);
    statuses[name] = await page.evaluate((s) => (document.querySelector(s) as Fig).status, sel);
  }
  await page.waitForLoadState('networkidle');
  const r = await page.evaluate(() => {
    const w = window as unknown as { __gl: { created: number; lost: number }; __cls: number; __shifts: number };
    return { gl: w.__gl, cls: w.__cls, shifts: w.__shifts };
  });
  const draw = await drawStats(page);
  await Promise.all(bodies);
  await context.close();
  return { first, all: [...loaded], ...r, draw, statuses };
}

// ── the drag ────────────────────────────────────────────────────────────────────────────────────────────────

const pathPoint = (p: { x: number; y: number }, i: number): [number, number] => [p.x + 70 * Math.sin((2 * Math.PI * i) / 240), p.y + 45 * Math.sin((2 * Math.PI * i) / 170)];

interface Drag extends AxisDrag { peerMsPerMove: number }
interface Heap { after500: number; after5000: number; seconds: number }

async function openFlagship(browser: Browser, url: string): Promise<{ page: Page; cdp: CDPSession; close(): Promise<void>; errors: string[] }> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => (m.type() === 'error' ? errors.push(m.text()) : undefined));
  await gotoPage(page, url);
  await page.evaluate((s) => document.querySelector(s)!.scrollIntoView({ block: 'center' }), FIG);
  await page.waitForFunction((s) => (document.querySelector(s) as Fig | null)?.status === 'live', FIG, { timeout: 60_000 });
  await page.waitForTimeout(1000);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  return { page, cdp, errors, close: () => context.close() };
}

/** 300 real pointer moves (CDP Input.dispatchMouseEvent), each awaited, after 20 warm-up moves; then the peer, same moves. */
async function measureDrag(page: Page, cdp: CDPSession): Promise<Drag> {
  // The peer in the same run: one canvas of the stage's size and place, cleared on each of the same moves.
  const { figure, peer } = await dragThenPeer(page, cdp, page.context().browser()!, VIEWPORT, pathPoint, FIG);
  return { ...figure, peerMsPerMove: peer.taskMsPerMove };
}

/** The drag whose main-thread time per move is the median of `runs` (the lower middle one of an even number). */
function medianRun(runs: Drag[]): Drag {
  const sorted = [...runs].sort((a, b) => a.taskMsPerMove - b.taskMsPerMove);
  return sorted[Math.floor((sorted.length - 1) / 2)]!;
}

async function heapAfterGc(cdp: CDPSession): Promise<number> {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  return ((await cdp.send('Runtime.getHeapUsage')) as { usedSize: number }).usedSize;
}

/**
 * 5,000 drag moves: a real press on the handle, every 50th move a real page.mouse.move, the others pointermove events
 * with the same pointer id dispatched on the captured handle (the same handlers run, without waiting for a software-GL
 * frame per move; a frame is drawn every 50 moves).
 */
async function measureHeap(page: Page, cdp: CDPSession): Promise<Heap> {
  const p = (await page.evaluate((s) => (document.querySelector(s) as Fig).handlePosition('axis'), FIG))!;
  await page.evaluate(() => addEventListener('pointerdown', (e) => ((window as unknown as { __pid: number }).__pid = e.pointerId), { capture: true, once: true }));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  let after500 = 0;
  const t0 = Date.now();
  for (let start = 1; start <= 5000; start += 250) {
    const dragging = await page.evaluate(
      async ([sel, from, px, py]) => {
        const handle = document.querySelector(sel)!.shadowRoot!.querySelector('.handle') as HTMLElement;
        const pointerId = (window as unknown as { __pid: number }).__pid;
        for (let i = from; i < from + 250; i++) {
          if (i % 50 === 0) {
            await new Promise((done) => requestAnimationFrame(() => done(null)));
            continue;
          }
          const x = px + 70 * Math.sin((2 * Math.PI * i) / 240);
          const y = py + 45 * Math.sin((2 * Math.PI * i) / 170);
          handle.dispatchEvent(new PointerEvent('pointermove', { pointerId, pointerType: 'mouse', isPrimary: true, buttons: 1, clientX: x, clientY: y, bubbles: true, composed: true, cancelable: true }));
        }
        return handle.classList.contains('dragging');
      },
      [FIG, start, p.x, p.y] as const,
    );
    if (!dragging) throw new Error(`the drag stopped at move ${start}`);
    for (let i = start; i < start + 250; i++) if (i % 50 === 0) await page.mouse.move(...pathPoint(p, i));
    if (start + 249 === 500) after500 = await heapAfterGc(cdp);
  }
  await twoFrames(page);
  const after5000 = await heapAfterGc(cdp);
  await page.mouse.up();
  return { after500, after5000, seconds: (Date.now() - t0) / 1000 };
}

// ── Lighthouse ──────────────────────────────────────────────────────────────────────────────────────────────

const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'] as const;
type Category = (typeof CATEGORIES)[number];
interface LhRun { scores: Record<Category, number | null>; fcp: number; lcp: number; tbt: number; cls: number; si: number; misses: string[]; warnings: string[]; diagnostics: string }

/** Where the main-thread time went, from the run's own diagnostics (weight-0 audits). */
function diagnosticsOf(lhr: { audits: Record<string, { displayValue?: string; numericValue?: number; details?: unknown }> }): string {
  const items = (id: string) => ((lhr.audits[id]?.details as { items?: Record<string, unknown>[] } | undefined)?.items ?? []);
  const work = items('mainthread-work-breakdown').slice(0, 5).map((i) => `${String(i.groupLabel ?? i.group)} ${Math.round(Number(i.duration))} ms`).join(', ');
  const boot = items('bootup-time').slice(0, 3).map((i) => `${String(i.url).split('/').pop()} ${Math.round(Number(i.total))} ms`).join(', ');
  const tasks = items('long-tasks').slice(0, 4).map((i) => `${Math.round(Number(i.duration))} ms @${Math.round(Number(i.startTime))} (${String(i.url).split('/').pop() || 'page'})`).join(', ');
  return `main thread ${lhr.audits['mainthread-work-breakdown']?.displayValue ?? '?'}: ${work}; scripts: ${boot}; DOM ${lhr.audits['dom-size']?.displayValue ?? '?'}; longest tasks: ${tasks}`;
}

async function launchForLighthouse(graphics: LhGraphics): Promise<{ port: number; proc: ChildProcess; profile: string }> {
  const profile = mkdtempSync(join(tmpdir(), 'tg-bench-lh-'));
  const proc = spawn(chromiumPath(), ['--headless=new', '--remote-debugging-port=0', `--user-data-dir=${profile}`, ...LH_FLAGS[graphics], 'about:blank'], { stdio: ['ignore', 'ignore', 'pipe'], detached: true }); // its own process group: stopChromium ends its helpers too
  const port = await new Promise<number>((ok, fail) => {
    let buf = '';
    const timer = setTimeout(() => fail(new Error(`Chromium printed no DevTools port: ${buf.slice(0, 400)}`)), 30_000);
    proc.stderr!.on('data', (d: Buffer) => {
      buf += d.toString();
      const m = /DevTools listening on ws:\/\/[^:]+:(\d+)\//.exec(buf);
      if (m) {
        clearTimeout(timer);
        ok(Number(m[1]));
      }
    });
    proc.once('exit', (code) => fail(new Error(`Chromium exited (${code}) before listening: ${buf.slice(0, 400)}`)));
  });
  return { port, proc, profile };
}

/** Stops the Chromium we started (by its own handle) and waits until it has exited, so its profile can be removed. */
/** Ends Chromium and every helper process it started (its process group), then waits for the browser to exit. */
async function stopChromium(proc: ChildProcess): Promise<void> {
  const group = (signal: NodeJS.Signals) => {
    try {
      process.kill(-proc.pid!, signal);
    } catch {
      proc.kill(signal); // the group is gone already, or was never one
    }
  };
  if (proc.exitCode === null && proc.signalCode === null) {
    const exited = new Promise<void>((done) => proc.once('exit', () => done()));
    group('SIGTERM');
    const timer = setTimeout(() => group('SIGKILL'), 10_000);
    await exited;
    clearTimeout(timer);
  }
  group('SIGKILL'); // helpers that outlived the browser would keep writing into its profile
}

/** Removes a temporary profile; a folder a late writer keeps busy is left behind with a note, not a crash. */
async function removeProfile(dir: string, notes: string[]): Promise<void> {
  for (let attempt = 0; attempt < 5; attempt++) {
    try {
      rmSync(dir, { recursive: true, force: true, maxRetries: 3, retryDelay: 200 });
      return;
    } catch {
      await new Promise((done) => setTimeout(done, 1000));
    }
  }
  notes.push(`could not remove the temporary Chromium profile ${dir}`);
}

/** What chrome://gpu says of compositing, raster and WebGL in a Chromium launched as for Lighthouse (`graphics`): the
 * run's own record of which graphics its Lighthouse scores come from. */
async function graphicsStatus(graphics: LhGraphics, notes: string[]): Promise<string> {
  const chrome = await launchForLighthouse(graphics);
  try {
    const browser = await chromium.connectOverCDP(`http://127.0.0.1:${chrome.port}`);
    try {
      const page = await browser.contexts()[0]!.newPage();
      await page.goto('chrome://gpu');
      // The page fills in its report after loading: wait until the feature list is there, and take its text.
      const report = await page.waitForFunction(() => {
        const text = document.querySelector('info-view')?.shadowRoot?.textContent ?? '';
        return text.includes('Compositing:') && text;
      }, null, { timeout: 15_000 });
      const text = String(await report.jsonValue()).replace(/\s+/g, ' ');
      const item = (name: string) => new RegExp(`\\*\\s*${name}: ([^*]+)`).exec(text)?.[1]?.trim() ?? '?';
      return `Compositing: ${item('Compositing')}; Rasterization: ${item('Rasterization')}; WebGL: ${item('WebGL')}`;
    } finally {
      await browser.close();
    }
  } catch (error) {
    notes.push(`chrome://gpu could not be read (${graphics}): ${String((error as Error)?.message ?? error).slice(0, 200)}`);
    return '?';
  } finally {
    await stopChromium(chrome.proc);
    await removeProfile(chrome.profile, notes);
  }
}

async function lighthouseRuns(url: string, preset: 'desktop' | 'mobile', graphics: LhGraphics, runs: number, notes: string[]): Promise<LhRun[]> {
  const { default: lighthouse } = await import('lighthouse');
  const config = preset === 'desktop' ? (await import('lighthouse/core/config/desktop-config.js')).default : undefined;
  const out: LhRun[] = [];
  for (let i = 0; i < runs; i++) {
    const chrome = await launchForLighthouse(graphics); // a fresh browser per run: no warm caches or leftover state
    try {
      const t0 = Date.now();
      const result = await lighthouse(url, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: [...CATEGORIES] }, config);
      const lhr = result!.lhr;
      const num = (id: string) => Number(lhr.audits[id]?.numericValue ?? NaN);
      const misses: string[] = [];
      for (const c of CATEGORIES) {
        for (const ref of lhr.categories[c]?.auditRefs ?? []) {
          const a = lhr.audits[ref.id];
          if (a && ref.weight > 0 && a.score !== null && a.score < 1) misses.push(`${c}: ${ref.id} ${a.score}${a.displayValue ? ` (${a.displayValue})` : ''}`);
          if (a && ref.weight > 0 && a.scoreDisplayMode === 'error') misses.push(`${c}: ${ref.id} ERROR ${a.errorMessage ?? ''}`.slice(0, 200));
        }
      }
      out.push({
        scores: Object.fromEntries(CATEGORIES.map((c) => [c, lhr.categories[c]?.score ?? null])) as Record<Category, number | null>,
        fcp: num('first-contentful-paint'),
        lcp: num('largest-contentful-paint'),
        tbt: num('total-blocking-time'),
        cls: num('cumulative-layout-shift'),
        si: num('speed-index'),
        misses,
        warnings: (lhr.runWarnings ?? []).map(String),
        diagnostics: diagnosticsOf(lhr as unknown as Parameters<typeof diagnosticsOf>[0]),
      });
      log(`lighthouse ${preset} ${i + 1}/${runs} in ${((Date.now() - t0) / 1000).toFixed(0)} s: ${CATEGORIES.map((c) => `${c} ${fmtScore(out.at(-1)!.scores[c])}`).join(', ')}`);
    } catch (error) {
      notes.push(`Lighthouse ${preset} run ${i + 1} failed: ${String((error as Error)?.message ?? error).slice(0, 300)}`);
    } finally {
      await stopChromium(chrome.proc);
      await removeProfile(chrome.profile, notes);
    }
  }
  return out;
}

// ── printing ────────────────────────────────────────────────────────────────────────────────────────────────

const median = (xs: number[]) => {
  const s = xs.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (!s.length) return NaN;
  return s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
};
const fmtScore = (x: number | null | undefined) => (x === null || x === undefined || !Number.isFinite(x) ? 'n/a' : String(Math.round(x * 100)));
const kb = (b: number) => `${(b / KB).toFixed(1)} KB`;

interface Row { metric: string; value: string; budget: string; ok: boolean | null }

function table(rows: Row[]): string {
  const head = ['metric', 'measured', 'budget', ''];
  const cells = rows.map((r) => [r.metric, r.value, r.budget, r.ok === null ? '' : r.ok ? '✓' : '✗']);
  const widths = head.map((h, i) => Math.max(h.length, ...cells.map((c) => c[i]!.length)));
  const line = (c: string[]) => `| ${c.map((x, i) => x.padEnd(widths[i]!)).join(' | ')} |`;
  return [line(head), `|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`, ...cells.map(line)].join('\n');
}

function entryScriptBytes(dir: string): number {
  // index.html's module script and its modulepreloads: the entry as shipped (gzip, as the server sends it).
  const html = readFileSync(resolve(dir, 'index.html'), 'utf8');
  const files = [...html.matchAll(/<(?:script type="module"[^>]*src|link rel="modulepreload"[^>]*href)="\.\/([^"]+\.js)"/g)].map((m) => m[1]!);
  return files.reduce((s, f) => s + gzipSync(readFileSync(resolve(dir, f))).length, 0);
}

// ── main ────────────────────────────────────────────────────────────────────────────────────────────────────

async function main(): Promise<void> {
  const { dir, temporary } = build();
  const server = await startStaticServer({
    dir,
    extra: (req, res) => {
      const coop = req.url === `/${FLOOR_COOP_PATH}`;
      if (!coop && req.url !== `/${FLOOR_PATH}`) return false;
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', ...(coop ? { 'cross-origin-opener-policy': COOP } : {}) }).end(FLOOR_PAGE);
      return true;
    },
  });
  const url = server.url;
  const browser = await launchChromium({ args: EXTRA_FLAGS });
  const chromiumVersion = browser.version();
  const rows: Row[] = [];
  const notes: string[] = [];
  let failed = false;
  const add = (metric: string, value: string, budget: string, ok: boolean | null) => {
    rows.push({ metric, value, budget, ok });
    if (ok === false) failed = true;
    log(`${metric}: ${value}${budget ? ` (budget ${budget})` : ''}`);
  };
  /** Runs one part of the bench; a failure becomes a row and a note instead of losing the rest. */
  const part = async (what: string, run: () => Promise<void>) => {
    try {
      await run();
    } catch (error) {
      add(what, 'FAILED', '', false);
      notes.push(`${what} failed: ${String((error as Error)?.stack ?? error).slice(0, 600)}`);
    }
  };
  try {
    await part('page load and full scroll', async () => {
      log('loading the chapter and scrolling through it…');
      const load = await loadAndScroll(browser, url);
      const entry = entryScriptBytes(dir);
      add('entry script (module + modulepreloads), gzip', kb(entry), '≤ 60 KB', entry <= 60 * KB);
      add('JS, first screen, gzip', kb(sum(load.first, 'js')), '', null);
      add('JS, all (after a full scroll), gzip', kb(sum(load.all, 'js')), '≤ 250 KB', sum(load.all, 'js') <= 250 * KB);
      add('CSS, first screen / all, gzip', `${kb(sum(load.first, 'css'))} / ${kb(sum(load.all, 'css'))}`, '', null);
      add('fonts, first screen / all', `${kb(sum(load.first, 'font'))} / ${kb(sum(load.all, 'font'))} (${load.first.filter((x) => x.kind === 'font').length} / ${load.all.filter((x) => x.kind === 'font').length} files)`, '', null);
      add('HTML, gzip', kb(sum(load.first, 'html')), '', null);
      add('HTML / all JS, as sent (Brotli)', `${kb(sent(load.first, 'html'))} / ${kb(sent(load.all, 'js'))}`, '', null);
      add('images (stills), first screen / all', `${kb(sum(load.first, 'image'))} / ${kb(sum(load.all, 'image'))}`, '', null);
      const created = load.gl.created + load.draw.created, lost = load.gl.lost + load.draw.lost;
      add('WebGL contexts created / lost (full scroll; main thread + draw thread)', `${created} / ${lost} (main thread ${load.gl.created})`, '1 / 0', created === 1 && lost === 0);
      add('cumulative layout shift (full scroll)', `${load.cls.toFixed(4)} (${load.shifts} shifts)`, '0.00', Number(load.cls.toFixed(2)) === 0);
      notes.push(`figures after the scroll: ${Object.entries(load.statuses).map(([k, v]) => `${k} ${v}`).join(', ')}`);
    });

    await part('dragging the arbitrary-axis handle', async () => {
      log(`dragging the arbitrary-axis handle (${DRAG_RUNS} × 300 moves, each followed by the peer)…`);
      const f = await openFlagship(browser, url);
      const runs: Drag[] = [];
      for (let k = 0; k < DRAG_RUNS; k++) runs.push(await measureDrag(f.page, f.cdp));
      const drag = medianRun(runs);
      const list = (pick: (d: Drag) => number) => (runs.length > 1 ? `  [${runs.map((d) => pick(d).toFixed(2)).join(', ')}]` : '');
      const ratio = (d: Drag) => d.taskMsPerMove / d.peerMsPerMove;
      const longest = Math.max(...runs.map((d) => d.longest));
      const of = runs.length > 1 ? `, median of ${runs.length}` : '';
      add(`drag: main-thread ms per pointermove (TaskDuration ÷ 300${of})`, `${drag.taskMsPerMove.toFixed(2)}${list((d) => d.taskMsPerMove)}`, '≤ 2 ms', drag.taskMsPerMove <= 2);
      add('drag: the peer (one stage-sized canvas cleared per move), same run, after each drag', `${median(runs.map((d) => d.peerMsPerMove)).toFixed(2)} ms/move${list((d) => d.peerMsPerMove)}; the figure is ${median(runs.map(ratio)).toFixed(2)} × it${list(ratio)}`, `≤ ${PEER_RATIO} × in npm test`, runs.every((d) => ratio(d) <= PEER_RATIO));
      add('drag: pointermove handlers, median (p95) ms (the median drag)', `${drag.handlerMedian.toFixed(2)} (${drag.handlerP95.toFixed(2)})`, '≤ 2 ms', drag.handlerMedian <= 2);
      add('drag: main-thread CPU ms per move (ThreadTime ÷ 300)', `${drag.cpuMsPerMove.toFixed(2)}${list((d) => d.cpuMsPerMove)}`, '', null);
      add('drag: script / layout / style ms per move (the median drag)', `${drag.scriptMsPerMove.toFixed(2)} / ${drag.layoutMsPerMove.toFixed(2)} / ${drag.styleMsPerMove.toFixed(2)}`, '', null);
      add('drag: wall ms per awaited move (frame-bound)', drag.wallMsPerMove.toFixed(0), '', null);
      add(`drag: longest task${runs.length > 1 ? ` (in all ${runs.length} drags)` : ''}`, `${longest.toFixed(0)} ms`, '≤ 50 ms', longest <= 50);
      const box = await stageBox(f.page, FIG);
      const floors: string[] = [];
      for (const floor of FLOORS) floors.push((await floorDragCost(browser, VIEWPORT, box, floor, (i) => pathPoint(drag.start, i))).taskMsPerMove.toFixed(2));
      add('drag floors, same run (ms/move): only listen / move one div / set one text node / a canvas drawn in a worker / that and 48 numbers 5 times a second', floors.join(' / '), '', null);

      log('5,000 drag moves for the heap…');
      const heap = await measureHeap(f.page, f.cdp);
      const growth = heap.after5000 - heap.after500;
      add('JS heap growth, 500 → 5,000 drag moves', `${(growth / MB).toFixed(3)} MB (${(heap.after500 / MB).toFixed(2)} → ${(heap.after5000 / MB).toFixed(2)} MB)`, '≤ 2 MB', Math.abs(growth) <= 2 * MB);
      if (f.errors.length) notes.push(`page errors during the drag: ${f.errors.slice(0, 3).join(' | ')}`);
      await f.close();
    });
  } finally {
    await browser.close();
  }

  // The chapter carries the issue's budgets; the embed page (what an iframe shows) is measured for comparison.
  // Then, on mobile only, the chapter and the floor with COOP again with SwiftShader taken for a GPU (see LH_FLAGS).
  type LhTarget = { label: string; url: string; budgets: boolean; graphics: LhGraphics; presets: readonly ('desktop' | 'mobile')[] };
  const both = ['desktop', 'mobile'] as const;
  const lighthousePages: LhTarget[] = [
    { label: '', url, budgets: true, graphics: 'own', presets: both },
    { label: ', embed page', url: `${url}embed.html#figure=arbitrary-axis`, budgets: false, graphics: 'own', presets: both },
    { label: ', the floor (a two-element page)', url: `${url}${FLOOR_PATH}`, budgets: false, graphics: 'own', presets: both },
    { label: ', the floor with COOP', url: `${url}${FLOOR_COOP_PATH}`, budgets: false, graphics: 'own', presets: both },
    { label: ', SwiftShader as the GPU', url, budgets: false, graphics: 'swiftshader', presets: ['mobile'] },
    { label: ', the floor with COOP, SwiftShader as the GPU', url: `${url}${FLOOR_COOP_PATH}`, budgets: false, graphics: 'swiftshader', presets: ['mobile'] },
  ];
  const graphics: Partial<Record<LhGraphics, string>> = {};
  if (LH_RUNS > 0) {
    for (const g of ['own', 'swiftshader'] as const) graphics[g] = await graphicsStatus(g, notes);
    for (const target of lighthousePages) for (const preset of target.presets) {
      const name = `Lighthouse ${preset}${target.label}`;
      log(`${name}, ${LH_RUNS} run(s)…`);
      const runs = await lighthouseRuns(target.url, preset, target.graphics, LH_RUNS, notes);
      if (!runs.length) {
        add(name, 'FAILED (no run finished)', '', false);
        continue;
      }
      const med = Object.fromEntries(CATEGORIES.map((c) => [c, median(runs.map((r) => r.scores[c] ?? NaN))])) as Record<Category, number>;
      const want = (c: Category) => (preset === 'mobile' && c === 'performance' ? 0.95 : 1);
      for (const c of CATEGORIES) {
        if (!target.budgets && c !== 'performance') continue; // the embed page: its performance only
        const budget = !target.budgets || (preset === 'mobile' && c !== 'performance') ? '' : `${preset === 'mobile' ? '≥ 95' : '100'}`;
        add(`${name}: ${c} (median of ${runs.length})`, `${fmtScore(med[c])}  [${runs.map((r) => fmtScore(r.scores[c])).join(', ')}]`, budget, budget ? med[c] >= want(c) : null);
      }
      add(`${name}: FCP / LCP / TBT / SI (median)`, `${(median(runs.map((r) => r.fcp)) / 1000).toFixed(1)} s / ${(median(runs.map((r) => r.lcp)) / 1000).toFixed(1)} s / ${median(runs.map((r) => r.tbt)).toFixed(0)} ms / ${(median(runs.map((r) => r.si)) / 1000).toFixed(1)} s`, '', null);
      const misses = [...new Set(runs.flatMap((r) => r.misses.map((m) => m.replace(/ [\d.]+( \(.*\))?$/, ''))))];
      if (misses.length) notes.push(`${name}, audits below 1 in some run: ${misses.join('; ')}`);
      notes.push(`${name}, where the time went (last run): ${runs.at(-1)!.diagnostics}`);
      const warnings = [...new Set(runs.flatMap((r) => r.warnings))];
      if (warnings.length) notes.push(`${name} warnings: ${warnings.join(' | ').slice(0, 600)}`);
    }
  }
  await server.close();
  if (temporary) rmSync(dir, { recursive: true, force: true });

  const lhVersion = JSON.parse(readFileSync(resolve(ROOT, 'node_modules/lighthouse/package.json'), 'utf8')).version as string;
  console.log(table(rows));
  console.log('');
  for (const n of notes) console.log(`- ${n}`);
  console.log('');
  console.log('How it was run:');
  console.log(`- date: ${started.toISOString()} (took ${((Date.now() - started.getTime()) / 60000).toFixed(1)} min)`);
  console.log(`- node ${process.version}; Chromium ${chromiumVersion} at ${chromiumPath()}, headless; playwright-core; Lighthouse ${lhVersion}`);
  console.log(`- CPU: ${cpus()[0]?.model ?? '?'} × ${cpus().length}; load average ${loadavg().map((x) => x.toFixed(1)).join(' ')} (at the end)`);
  console.log(`- Chromium flags: ${[...CHROMIUM_FLAGS, ...EXTRA_FLAGS].join(' ')}; Lighthouse: --headless=new --remote-debugging-port=0 ${LH_FLAGS.own.join(' ')} (Chromium's own graphics: software compositing, WebGL in SwiftShader), and for the rows marked "SwiftShader as the GPU" ${LH_FLAGS.swiftshader.join(' ')}`);
  if (graphics.own) console.log(`- chrome://gpu in Lighthouse's Chromium: ${graphics.own}; with SwiftShader as the GPU: ${graphics.swiftshader}`);
  console.log(`- viewport ${VIEWPORT.width}×${VIEWPORT.height} at scale 1; site built by vite build (production), served by tests/browser/server.ts (Brotli copies from the build, else gzip; CSP, COOP)`);
  console.log(`- Lighthouse presets: desktop = lighthouse/core/config/desktop-config.js, mobile = the default config (simulated throttling); ${LH_RUNS} run(s) each, a fresh Chromium per run`);
  if (failed && process.env.BENCH_STRICT === '1') process.exitCode = 1;
}

main().catch((error: unknown) => {
  console.error(error);
  process.exit(1);
});
