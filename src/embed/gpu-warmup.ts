// Starts WebGL in the GPU process from a worker, before the page makes its one context on the main thread.
//
// The first WebGL context a browser makes starts the graphics driver (here SwiftShader) in the GPU process, and the
// page's main thread waits for it inside getContext: 0.25–1.4 s of one task on this 2-core machine, on load for a
// page whose figure is in view (embed.html), or in the middle of a scroll on the chapter. Made in a worker first, that
// wait falls on the worker; the page's own getContext then takes 20–40 ms, and with three's setup 30–75 ms (measured:
// a page that times getContext cold and after a worker's context; the measures below; tests/browser/figures.test.ts).
// The first frame still waits ~250 ms for three's shaders: compiling a small program in the worker does not shorten
// it (tried), and SwiftShader has no KHR_parallel_shader_compile for three's compileAsync.
// The worker's context is released (WEBGL_lose_context) and the worker ends before the page creates its own, so the
// page never holds two. Purely an optimization: wherever a worker cannot run (a script-tag embed on another origin,
// a CSP without workers, no OffscreenCanvas WebGL), or it does not answer in time, the page goes on without it.

let warming: Promise<void> | null = null;

/** Resolves when the GPU process has started WebGL, or when that cannot be done off the main thread (never rejects). */
export function warmGpu(timeoutMs = 4000): Promise<void> {
  if (warming) return warming;
  warming = new Promise<void>((resolve) => {
    let worker: Worker | null = null;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const began = performance.now();
    // The measure 'tg:gpu-warmup' (detail: true when the worker made its context) is read by the bench.
    let finished = false;
    const done = (event?: Event) => {
      if (finished) return;
      finished = true;
      const made = (event as MessageEvent | undefined)?.data === true;
      try {
        performance.measure('tg:gpu-warmup', { start: began, end: performance.now(), detail: made });
      } catch {
        // a browser without User Timing Level 3: nothing to record
      }
      clearTimeout(timer);
      worker?.terminate();
      worker = null;
      resolve();
    };
    // A worker script must share the page's origin; this module's URL is where the worker file is.
    const sameOrigin = typeof location !== 'undefined' && new URL(import.meta.url).origin === location.origin;
    if (!sameOrigin || typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') return void done();
    timer = setTimeout(done, timeoutMs);
    try {
      worker = new Worker(new URL('./gpu-warmup.worker.ts', import.meta.url), { type: 'module', name: 'tg-gpu-warmup' });
      worker.addEventListener('message', done);
      worker.addEventListener('error', done);
      worker.addEventListener('messageerror', done);
    } catch {
      done(); // e.g. a CSP that allows no workers
    }
  });
  return warming;
}
