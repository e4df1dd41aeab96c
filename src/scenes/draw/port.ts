// The page's end of the draw thread: a worker when one can run here, else the same draw code in the page. Started as
// soon as a figure begins to load (src/embed/element.ts), before three.js and the figure's module arrive, so that the
// WebGL start-up (the graphics driver's, 0.25–1.4 s here in SwiftShader) happens on the worker meanwhile. No three.js
// in this module: the element imports it.
import { startFailure, type FromDraw, type ToDraw } from './protocol.ts';

export interface DrawPort {
  post(msg: ToDraw, transfer?: Transferable[]): void;
  /** Who hears the draw thread's messages (the renderer); messages before it listens are kept for it. */
  listen(cb: (msg: FromDraw) => void): void;
  /** True when the draw thread is a worker (canvases must then be transferred to it). */
  readonly inWorker: boolean;
}

let port: DrawPort | null = null;

/** The draw thread, started on first use. */
export function startDrawThread(): DrawPort {
  if (port) return port;
  let listener: ((msg: FromDraw) => void) | null = null;
  const early: FromDraw[] = [];
  const hear = (msg: FromDraw) => (listener ? listener(msg) : early.push(msg));
  const listen = (cb: (msg: FromDraw) => void) => {
    listener = cb;
    for (const m of early.splice(0)) cb(m);
  };
  // A worker script must share the page's origin; this module's URL is where the worker file is.
  const sameOrigin = typeof location !== 'undefined' && new URL(import.meta.url).origin === location.origin;
  if (sameOrigin && typeof Worker === 'function' && typeof OffscreenCanvas === 'function' && 'transferControlToOffscreen' in HTMLCanvasElement.prototype) {
    try {
      const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: 'tg-draw' });
      worker.addEventListener('message', (e: MessageEvent<FromDraw>) => hear(e.data));
      worker.addEventListener('error', (e) => {
        e.preventDefault();
        hear({ type: 'failed', reason: startFailure(e.message || 'its worker did not load') });
      });
      port = { post: (m, t) => worker.postMessage(m, t ?? []), listen, inWorker: true };
      return port;
    } catch {
      // e.g. a CSP that allows no workers: draw in the page
    }
  }
  const queue: [ToDraw, Transferable[] | undefined][] = [];
  let handle: ((m: ToDraw) => void) | null = null;
  port = { post: (m, t) => (handle ? handle(m) : queue.push([m, t])), listen, inWorker: false };
  import('./core.ts').then(({ DrawCore }) => {
    const core = new DrawCore((m) => queueMicrotask(() => hear(m)), () => document.createElement('canvas'), (cb) => cb());
    handle = (m) => core.handle(m);
    for (const [m] of queue.splice(0)) handle(m);
  }, (error: unknown) => hear({ type: 'failed', reason: startFailure(error) }));
  return port;
}
