// Soak on embed.html#figure=arbitrary-axis: 10,000 random setState calls (valid and invalid mixed), 1,000 random
// postMessages, hostile hashes, and 5,000 drag moves of the axis handle — no uncaught error, no console error, the JS
// heap flat (after 5,000 moves within 2 MB of after the first 500), and the frame still orthonormal to 2e-15, read both
// from the page's own live numbers and recomputed here with src/math from the final state. Plus the drag
// budget: main-thread time per pointermove ≤ 2 ms (CDP TaskDuration over a 300-move drag ÷ 300) and no task over 50 ms.
import { cpus, loadavg } from 'node:os';
import type { CDPSession, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { determinant4, frameMatrix, multiply, orthonormalFrame, transpose4, type Mat4, type Vec3 } from '../../src/math/index.ts';
import { openPage, timeLimit, type WatchedPage } from './harness.ts';
import { dragAgainstPeer, describeAttempts } from './drag-cost.ts';
import { useBrowser } from './use-browser.ts';

const MB = 1024 * 1024;
const VIEWPORT = { width: 800, height: 1000 };
interface Fig extends HTMLElement {
  state: { axis: Vec3; angle: number; step: number; playing: boolean };
  status: string;
  setState(p: unknown): boolean;
  handlePosition(id: string): { x: number; y: number } | null;
}

const browser = useBrowser({ args: ['--enable-precise-memory-info'] });
let w: WatchedPage;
let page: Page;
let cdp: CDPSession;
let url: string;

beforeAll(async () => {
  url = `${inject('siteUrl')}embed.html#figure=arbitrary-axis`;
  w = await openPage(browser(), url, { viewport: VIEWPORT });
  page = w.page;
  page.on('dialog', (d) => {
    w.problems.push(`dialog: ${d.message()}`);
    void d.dismiss();
  });
  cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.waitForFunction(() => (document.querySelector('tg-figure') as unknown as Fig | null)?.status === 'live', null, { timeout: 30_000 });
});
afterAll(async () => {
  await w?.close();
});

async function heapAfterGc(): Promise<number> {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number };
  return usedSize;
}

/** max |RᵀR − I| and |det R − 1| for R = [t u v] of the axis, recomputed with src/math. */
function frameError(axis: Vec3): { orth: number; det: number; R: Mat4 } {
  const f = orthonormalFrame(axis);
  const R = frameMatrix(f.t, f.u, f.v);
  const RtR = multiply(transpose4(R), R);
  let orth = 0;
  for (let i = 0; i < 16; i++) orth = Math.max(orth, Math.abs(RtR[i]! - (i % 5 === 0 ? 1 : 0)));
  return { orth, det: Math.abs(determinant4(R) - 1), R };
}

/** What the panel shows: the R cells, max |RᵀR − I| (e.g. “5.6 × 10⁻¹⁷”), det R, and the ✓ marks. */
async function shownChecks(): Promise<{ cells: number[]; orthText: string; detText: string; ticks: number }> {
  return page.evaluate(() => {
    const root = document.querySelector('tg-figure')!.shadowRoot!;
    const table = root.querySelector('table[aria-label="R, columns t, u, v"]');
    const cells = table ? [...table.querySelectorAll('td')].map((td) => Number(td.textContent!.replace('\u2212', '-'))) : [];
    const checks = [...root.querySelectorAll('.check')];
    const orth = checks.find((c) => /R.*ᵀ.*R.*=.*I/.test(c.textContent ?? ''));
    const det = checks.find((c) => /det/.test(c.textContent ?? ''));
    return {
      cells,
      orthText: orth?.querySelector('.cell')?.textContent ?? '',
      detText: det?.querySelector('.cell')?.textContent ?? '',
      ticks: root.querySelectorAll('.check .yes').length,
    };
  });
}

const SUP: Record<string, string> = { '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9', '⁻': '-' };
/** “5.6 × 10⁻¹⁷” → 5.6e-17; “0” → 0. */
function parseSci(text: string): number {
  const t = text.trim();
  if (/^0(\.0+)?$/.test(t)) return 0;
  const m = /^([\d.]+)\s*×\s*10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/.exec(t);
  if (!m) return NaN;
  return Number(`${m[1]}e${[...m[2]!].map((c) => SUP[c]).join('')}`);
}

async function expectFrameOrthonormal(where: string): Promise<void> {
  const s = await page.evaluate(() => (document.querySelector('tg-figure') as unknown as Fig).state);
  expect(Math.abs(Math.hypot(...s.axis) - 1), `${where}: |axis| = 1`).toBeLessThan(1e-12);
  const e = frameError(s.axis);
  expect(e.orth, `${where}: max |RᵀR − I| from src/math`).toBeLessThanOrEqual(2e-15);
  expect(e.det, `${where}: |det R − 1| from src/math`).toBeLessThanOrEqual(2e-15);
  await page.waitForTimeout(300); // the panel follows a drag 5 times a second and always ends on the last state
  const shown = await shownChecks();
  expect(shown.cells).toHaveLength(16);
  shown.cells.forEach((c, i) => expect(Math.abs(c - e.R[i]!), `${where}: R cell ${i} shown`).toBeLessThanOrEqual(0.005 + 1e-9));
  const orthShown = parseSci(shown.orthText);
  expect(orthShown, `${where}: the page's max |RᵀR − I| “${shown.orthText}”`).toBeLessThanOrEqual(2e-15);
  expect(Number(shown.detText), `${where}: the page's det R “${shown.detText}”`).toBeCloseTo(1, 6);
  expect(shown.ticks, `${where}: RᵀR = I ✓ and det R = 1 ✓`).toBeGreaterThanOrEqual(2);
}

/** A smooth path of `n` pointer moves around the handle (a Lissajous figure starting at p). */
function pathPoint(p: { x: number; y: number }, i: number): [number, number] {
  return [p.x + 70 * Math.sin((2 * Math.PI * i) / 240), p.y + 45 * Math.sin((2 * Math.PI * i) / 170)];
}

describe('soak: embed.html#figure=arbitrary-axis', () => {
  it('10,000 random setState calls (valid and invalid): never a throw, always a finite, in-range state; bad values refused visibly', async () => {
    const totals = { calls: 0, accepted: 0, refused: 0, threw: 0, bad: [] as string[] };
    for (let batch = 0; batch < 10; batch++) {
      const r = await page.evaluate((seed) => {
        let s = seed >>> 0;
        const rnd = () => {
          s = (s + 0x6d2b79f5) >>> 0;
          let t = s;
          t = Math.imul(t ^ (t >>> 15), t | 1);
          t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
          return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
        };
        const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(rnd() * xs.length)]!;
        const num = () => pick([() => rnd() * 4 - 2, () => (rnd() - 0.5) * 1e6, () => (rnd() - 0.5) * 1e-300, () => 0, () => Math.round(rnd() * 6 - 3)])();
        const BAD = [NaN, Infinity, -Infinity, '', 'NaN', 'one two three', '1,1', '0 0 0', [0, 0, 0], [1, NaN, 0], [1, 2], [1, 2, 3, 4], {}, null, undefined, true, '<img src=x onerror=alert(1)>', 'x'.repeat(10_240), '1e309deg', Symbol.iterator.toString(), [1, '2', 3], () => 1];
        const good = (): Record<string, unknown> => {
          const p: Record<string, unknown> = {};
          const r = rnd();
          if (r < 0.6) p.axis = pick([() => [num(), num(), num()], () => `${num()} ${num()} ${num()}`, () => `${num()},${num()},${num()}`, () => [0, 1, 0], () => [0, -1, 0], () => new Float64Array([num(), 1, num()])])();
          if (r > 0.3) p.angle = pick([() => (rnd() - 0.5) * 20, () => `${Math.round(rnd() * 720 - 360)}deg`, () => `${(rnd() * 6 - 3).toFixed(3)}rad`, () => String(Math.round(rnd() * 360 - 180))])();
          if (rnd() < 0.2) p.step = pick([0, 1, 2, 3, '2', 7, -1, 2.6]);
          if (rnd() < 0.05) p.playing = pick([false, 'false', 'off', true, 'on']);
          return p;
        };
        const bad = (): unknown => pick([() => ({ axis: pick(BAD) }), () => ({ angle: pick(BAD) }), () => ({ step: pick(BAD) }), () => ({ nope: 1 }), () => ({ ...good(), axis: pick(BAD) }), () => pick(BAD), () => ({ __proto__: { axis: [1, 0, 0] } }), () => ({ axis: [1, 0, 0], constructor: 1 })])();
        const el = document.querySelector('tg-figure') as unknown as Fig;
        const out = { calls: 0, accepted: 0, refused: 0, threw: 0, bad: [] as string[], alertShown: 0 };
        const PI = Math.PI;
        for (let i = 0; i < 1000; i++) {
          const partial = rnd() < 0.55 ? good() : bad();
          let ok = false;
          try {
            ok = el.setState(partial);
          } catch (e) {
            out.threw++;
            out.bad.push(`threw ${String(e)}`);
          }
          out.calls++;
          if (ok) out.accepted++;
          else {
            out.refused++;
            const strip = el.shadowRoot!.querySelector('.strip')!;
            if (strip.getAttribute('role') === 'alert' && (strip.textContent ?? '').length > 0) out.alertShown++;
          }
          const st = el.state;
          const a = st.axis;
          const problem =
            !Array.isArray(a) || a.length !== 3 || !a.every(Number.isFinite) || Math.hypot(...a) === 0 ? `axis ${JSON.stringify(a)}`
            : !Number.isFinite(st.angle) || st.angle < -PI || st.angle > PI ? `angle ${st.angle}`
            : !Number.isInteger(st.step) || st.step < 0 || st.step > 3 ? `step ${st.step}`
            : typeof st.playing !== 'boolean' ? `playing ${String(st.playing)}`
            : null;
          if (problem && out.bad.length < 5) out.bad.push(`${problem} after ${String(JSON.stringify(partial)).slice(0, 80)}`);
        }
        const injected = document.querySelectorAll('img[src="x"]').length + el.shadowRoot!.querySelectorAll('img[src="x"]').length;
        if (injected) out.bad.push(`${injected} injected <img src=x>`);
        return out;
      }, 1234 + batch * 7919);
      totals.calls += r.calls;
      totals.accepted += r.accepted;
      totals.refused += r.refused;
      totals.threw += r.threw;
      totals.bad.push(...r.bad);
      expect(r.alertShown, 'every refusal shows its message').toBe(r.refused);
    }
    console.log(`[soak] setState: ${totals.calls} calls, ${totals.accepted} accepted, ${totals.refused} refused`);
    expect(totals.calls).toBe(10_000);
    expect(totals.threw).toBe(0);
    expect(totals.bad).toEqual([]);
    expect(totals.accepted).toBeGreaterThan(2000);
    expect(totals.refused).toBeGreaterThan(2000);
    await page.evaluate(() => (document.querySelector('tg-figure') as unknown as Fig).setState({ playing: false, step: 0, axis: [-0.48, 0.6, 0.64], angle: 1 }));
    await expectFrameOrthonormal('after 10,000 setState calls');
    expect(w.problems).toEqual([]);
  }, 120_000);

  it('1,000 random postMessages: only tg:set-state acts, nothing throws, the state stays finite', async () => {
    const r = await page.evaluate(async () => {
      let s = 99;
      const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
      const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(rnd() * xs.length)]!;
      const values = [NaN, 'NaN', [0, 0, 0], '1 1 0', [1, 1, 0], '30deg', 2, '<img src=x onerror=alert(1)>', null, {}, 'x'.repeat(10_000), [1e308, 1e308, 1e308], -0];
      for (let i = 0; i < 1000; i++) {
        const msg = pick([
          () => ({ type: 'tg:set-state', state: { [pick(['axis', 'angle', 'step', 'playing', 'nope', '__proto__'])]: pick(values) } }),
          () => ({ type: 'tg:set-state', state: pick(values) }),
          () => ({ type: 'tg:set-state' }),
          () => ({ type: pick(['tg:state', 'tg:resize', 'TG:SET-STATE', '']), state: { axis: [0, 0, 1] } }),
          () => pick(values),
          () => JSON.stringify({ type: 'tg:set-state', state: { axis: [0, 0, 1] } }),
        ])();
        postMessage(msg, '*');
      }
      await new Promise((done) => setTimeout(done, 500)); // messages are delivered as tasks
      const st = (document.querySelector('tg-figure') as unknown as Fig).state;
      return { axis: st.axis, angle: st.angle, injected: document.querySelectorAll('img[src="x"]').length };
    });
    expect(r.axis.every(Number.isFinite) && Math.hypot(...r.axis) > 0).toBe(true);
    expect(Number.isFinite(r.angle)).toBe(true);
    expect(r.injected).toBe(0);
    expect(w.problems).toEqual([]);
  }, 60_000);

  it('hostile hashes: markup stays text, 10 kB of junk is refused with a message, no dialog, no error', async () => {
    await page.goto('about:blank');
    await page.goto(`${url}&axis=<img src=x onerror=alert(1)>&angle=<svg onload=alert(2)>`);
    await page.waitForFunction(() => !!(document.querySelector('tg-figure') as unknown as Fig | null)?.state);
    await page.waitForTimeout(300);
    const r1 = await page.evaluate(() => {
      const el = document.querySelector('tg-figure') as unknown as Fig;
      const strip = el.shadowRoot!.querySelector('.strip')!;
      return { strip: strip.textContent ?? '', role: strip.getAttribute('role'), injected: document.querySelectorAll('img[src="x"], svg').length + el.shadowRoot!.querySelectorAll('img[src="x"], svg').length, axis: el.state.axis };
    });
    expect(r1.role).toBe('alert');
    expect(r1.strip).toMatch(/Refused/);
    expect(r1.injected).toBe(0);
    expect(r1.axis).toEqual([-0.48, 0.6, 0.64]);
    await page.evaluate(() => (location.hash = `figure=arbitrary-axis&axis=${'%ZZ'.repeat(3500)}`));
    await page.waitForTimeout(300);
    const msg = await page.evaluate(() => document.querySelector('.embed-error')?.textContent ?? '');
    expect(msg).toMatch(/too long/);
    expect(w.problems).toEqual([]);
    await page.goto('about:blank');
    await page.goto(url);
    await page.waitForFunction(() => (document.querySelector('tg-figure') as unknown as Fig | null)?.status === 'live', null, { timeout: 30_000 });
  }, 60_000);

  it('dragging the axis: ≤ 2 ms of main-thread time per pointermove over 300 moves, no task over 50 ms', async () => {
    // Real input (CDP Input.dispatchMouseEvent, each move awaited; drag-cost.ts's rawMouse), as the budget defines it.
    await page.waitForTimeout(300);
    const axis0 = await page.evaluate(() => (document.querySelector('tg-figure') as unknown as Fig).state.axis);
    const longTask = timeLimit(50);
    const { best, all } = await dragAgainstPeer({ page, cdp, browser: browser(), viewport: VIEWPORT, path: pathPoint, budget: 2, longTaskLimit: longTask.limit });
    const d = best.figure;
    console.log(
      `[soak] drag, 300 moves: ${describeAttempts(all)}. The attempt used: main thread ${d.taskMsPerMove.toFixed(2)} ms/move (CDP TaskDuration ÷ 300; CPU ${d.cpuMsPerMove.toFixed(2)} ms, script ${d.scriptMsPerMove.toFixed(2)} ms, layout ${d.layoutMsPerMove.toFixed(2)} ms, style ${d.styleMsPerMove.toFixed(2)} ms), ` +
        `input handler median ${d.handlerMedian.toFixed(2)} ms / p95 ${d.handlerP95.toFixed(2)} ms over ${d.moves} pointermoves; wall ${d.wallMsPerMove.toFixed(0)} ms/move; load average ${loadavg()[0]!.toFixed(1)} on ${cpus().length} CPUs`,
    );
    const axis1 = await page.evaluate(() => (document.querySelector('tg-figure') as unknown as Fig).state.axis);
    expect(axis1, 'the drag moved the axis').not.toEqual(axis0);
    expect(d.moves).toBeGreaterThanOrEqual(300);
    await expectFrameOrthonormal('after the drags');
    expect(d.handlerMedian, 'input handler, median per pointermove (ms)').toBeLessThanOrEqual(2);
    expect(d.taskMsPerMove, `main-thread ms per pointermove (TaskDuration ÷ 300), limit ${best.limit.why}`).toBeLessThanOrEqual(best.limit.limit);
    expect(d.longest, `longest task during the drag (ms), limit ${longTask.why}`).toBeLessThanOrEqual(longTask.limit);
  }, 300_000);

  it('5,000 drag moves: heap after 5,000 within 2 MB of after the first 500; the frame still orthonormal', async () => {
    // The drag is real (page.mouse presses on the handle and lets go, and every 50th move is a real page.mouse.move);
    // the moves between are pointermove events with the same pointer id dispatched on the captured handle, so the
    // very same handlers run 5,000 times without waiting for a SwiftShader frame per move (frames still draw: the
    // test yields to one every 50 moves).
    await page.waitForTimeout(200);
    const p = (await page.evaluate(() => (document.querySelector('tg-figure') as unknown as Fig).handlePosition('axis')))!;
    expect(p).not.toBeNull();
    await page.evaluate(() => {
      const g = window as unknown as { __pid: number };
      addEventListener('pointerdown', (e) => (g.__pid = e.pointerId), { capture: true, once: true });
    });
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    expect(await page.evaluate(() => !!document.querySelector('tg-figure')!.shadowRoot!.querySelector('.handle.dragging')), 'the drag started on the handle').toBe(true);
    let heap500 = 0;
    const axes = new Set<string>();
    const t0 = Date.now();
    for (let start = 1; start <= 5000; start += 250) {
      const r = await page.evaluate(
        async ([from, px, py]) => {
          const el = document.querySelector('tg-figure') as unknown as Fig;
          const handle = el.shadowRoot!.querySelector('.handle') as HTMLElement;
          const pointerId = (window as unknown as { __pid: number }).__pid;
          for (let i = from; i < from + 250; i++) {
            if (i % 50 === 0) {
              await new Promise((done) => requestAnimationFrame(() => done(null)));
              continue; // every 50th move is a real one, sent from the test after this batch
            }
            const x = px + 70 * Math.sin((2 * Math.PI * i) / 240);
            const y = py + 45 * Math.sin((2 * Math.PI * i) / 170);
            handle.dispatchEvent(new PointerEvent('pointermove', { pointerId, pointerType: 'mouse', isPrimary: true, buttons: 1, clientX: x, clientY: y, bubbles: true, composed: true, cancelable: true }));
          }
          return { axis: el.state.axis, dragging: !!handle.classList.contains('dragging') };
        },
        [start, p.x, p.y] as const,
      );
      expect(r.dragging, `still dragging at move ${start + 249}`).toBe(true);
      axes.add(JSON.stringify(r.axis));
      for (let i = start; i < start + 250; i++) if (i % 50 === 0) await page.mouse.move(...pathPoint(p, i));
      if (start + 249 === 500) heap500 = await heapAfterGc();
    }
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const heap5000 = await heapAfterGc();
    await page.mouse.up();
    const memory = await page.evaluate(() => (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory?.usedJSHeapSize ?? 0);
    console.log(`[soak] 5,000 drag moves in ${((Date.now() - t0) / 1000).toFixed(1)} s: JS heap ${(heap500 / MB).toFixed(2)} MB after 500 → ${(heap5000 / MB).toFixed(2)} MB after 5,000 (Δ ${((heap5000 - heap500) / MB).toFixed(3)} MB; performance.memory ${(memory / MB).toFixed(2)} MB)`);
    expect(axes.size, 'the drag kept moving the axis').toBeGreaterThan(10);
    expect(heap500).toBeGreaterThan(0);
    expect(Math.abs(heap5000 - heap500)).toBeLessThanOrEqual(2 * MB);
    await expectFrameOrthonormal('after 5,000 drag moves');
    expect(w.problems).toEqual([]);
  }, 180_000);
});
