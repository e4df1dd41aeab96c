// The drag budget's peer, measured in the same browser in the same run: the least any live WebGL figure does on a
// pointermove — one antialiased canvas the size of the figure's stage, cleared in the next animation frame — and
// nothing else. On this 2-core machine with software GL that alone costs more main-thread time per move than the
// issue's 2 ms (every frame of a WebGL canvas is a commit and a SwiftShader composite that competes for the CPUs),
// so the page tests hold the figure to a ratio against this peer, and TG_STRICT_TIMING=1 to the 2 ms itself.
import type { Browser, CDPSession, Page } from 'playwright-core';

export interface DragCost {
  /** CDP Performance.getMetrics TaskDuration delta ÷ moves, in ms. */
  taskMsPerMove: number;
  /** ThreadTime delta ÷ moves (the main thread's CPU time), in ms. */
  cpuMsPerMove: number;
  /** Wall time per awaited move, in ms. */
  wallMsPerMove: number;
}

export interface Box { x: number; y: number; width: number; height: number }

type MetricName = 'TaskDuration' | 'ThreadTime' | 'Timestamp';

async function metrics(cdp: CDPSession): Promise<Record<MetricName, number>> {
  const { metrics: list } = (await cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  const get = (n: MetricName) => list.find((m) => m.name === n)?.value ?? NaN;
  return { TaskDuration: get('TaskDuration'), ThreadTime: get('ThreadTime'), Timestamp: get('Timestamp') };
}

/** Runs `moves()` between two metric samples and divides by `n`. */
export async function measureMoves(cdp: CDPSession, n: number, moves: () => Promise<void>): Promise<DragCost> {
  const before = await metrics(cdp);
  await moves();
  const after = await metrics(cdp);
  const per = (k: MetricName) => ((after[k] - before[k]) * 1000) / n;
  return { taskMsPerMove: per('TaskDuration'), cpuMsPerMove: per('ThreadTime'), wallMsPerMove: per('Timestamp') };
}

const PEER_HTML = (box: Box) => `<!doctype html><html><body style="margin:0">
<canvas id="c" style="position:absolute;left:${box.x}px;top:${box.y}px;width:${box.width}px;height:${box.height}px;touch-action:none"></canvas>
<script>
const c = document.getElementById('c');
c.width = ${Math.round(box.width)}; c.height = ${Math.round(box.height)};
const gl = c.getContext('webgl2', { antialias: true, alpha: true });
let raf = 0, frames = 0;
c.addEventListener('pointerdown', (e) => c.setPointerCapture(e.pointerId));
c.addEventListener('pointermove', (e) => {
  if (raf) return;
  raf = requestAnimationFrame(() => { raf = 0; frames++; gl.clearColor(e.clientX % 1, 0.5, 0.5, 1); gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT); });
});
window.__peerFrames = () => frames;
</script></body></html>`;

/**
 * The peer's cost for the same drag: `path(i)` gives the i-th pointer position (1-based); moves 1..warm are not
 * counted, warm+1..warm+n are. Opens and closes its own page in `browser` with the given viewport.
 */
export async function peerDragCost(browser: Browser, viewport: { width: number; height: number }, box: Box,
  path: (i: number) => [number, number], n = 300, warm = 20): Promise<DragCost> {
  const context = await browser.newContext({ viewport });
  try {
    const page: Page = await context.newPage();
    await page.setContent(PEER_HTML(box));
    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
    await page.mouse.move(...path(1));
    await page.mouse.down();
    for (let i = 2; i <= warm; i++) await page.mouse.move(...path(i));
    const cost = await measureMoves(cdp, n, async () => {
      for (let i = warm + 1; i <= warm + n; i++) await page.mouse.move(...path(i));
    });
    const frames = await page.evaluate(() => (window as unknown as { __peerFrames(): number }).__peerFrames());
    if (frames < n / 2) throw new Error(`the peer drew only ${frames} frames for ${n + warm} moves`);
    await page.mouse.up();
    return cost;
  } finally {
    await context.close();
  }
}

/** How many times the peer's main-thread time per move a figure may take before `npm test` calls it a regression. */
export const PEER_RATIO = 4;

/** The limit for a figure's main-thread ms per move: the budget itself with TG_STRICT_TIMING=1, else PEER_RATIO × the peer. */
export function peerLimit(budget: number, peer: DragCost): { limit: number; why: string } {
  const peerText = `the peer (one canvas cleared per move) took ${peer.taskMsPerMove.toFixed(2)} ms/move in this run`;
  return process.env.TG_STRICT_TIMING === '1'
    ? { limit: budget, why: `the budget ${budget} ms (TG_STRICT_TIMING=1; ${peerText})` }
    : { limit: PEER_RATIO * peer.taskMsPerMove, why: `${PEER_RATIO} × the peer; ${peerText}; TG_STRICT_TIMING=1 checks the budget ${budget} ms itself` };
}
