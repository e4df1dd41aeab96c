// The draw thread: a module worker around DrawCore (src/scenes/draw/core.ts), which does everything. Typed with the
// project's DOM lib (the webworker lib would clash with it): in a dedicated worker postMessage, onmessage and
// requestAnimationFrame are the worker's own, with the same shapes.
import { DrawCore } from './core.ts';
import type { ToDraw } from './protocol.ts';

const core = new DrawCore(
  (m, t) => postMessage(m, { transfer: t ?? [] }),
  () => new OffscreenCanvas(1, 1),
  // A worker's requestAnimationFrame follows the display (Chromium has it where OffscreenCanvas is); else next task.
  (cb) => (typeof requestAnimationFrame === 'function' ? requestAnimationFrame(() => cb()) : setTimeout(cb, 0)),
);

onmessage = (e: MessageEvent<ToDraw>) => core.handle(e.data);
