// The page's ONE WebGLRenderer: a fixed, click-through canvas; each visible figure is drawn into its own scissor
// rectangle (three.js manual, "multiple scenes"), on demand, with one requestAnimationFrame for all requests.
//
// The canvas covers the visible figures' stages, not the whole viewport (`canvasBox`): every frame of a WebGL canvas
// resolves its antialiased buffer and composites all of it again, so its cost follows its area, and in software GL
// (SwiftShader, a machine without a GPU) that is the main thread's cost of a drag too: the GPU process takes both
// cores. The box is the union of the visible stages whole, so it keeps its size while the page scrolls (a figure's
// stage does not change size) and only moves (a transform, no layout); past the viewport's size it is the viewport.
import { WebGLRenderer, type Camera, type Scene } from 'three';

export interface RenderView {
  /** The element whose box the view fills. */
  readonly stage: HTMLElement;
  readonly scene: Scene;
  readonly camera: Camera;
  /** Called each frame the view is drawn, with its CSS size, before rendering (update the camera, the overlay). */
  beforeRender(width: number, height: number): void;
  /** Context lost: stop drawing, show the still (and ask whenRestored() to be told when it is back). */
  lost(): void;
}

class SharedRenderer {
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGLRenderer;
  private readonly views = new Set<RenderView>();
  private readonly restoreWaiters = new Set<() => void>();
  private raf = 0;
  private isLost = false;
  /** The drawing buffer's size in device pixels and the canvas's place in the viewport (CSS px). */
  private bufferWidth = 0;
  private bufferHeight = 0;
  private left = NaN;
  private top = NaN;
  private cssWidth = 0;
  private cssHeight = 0;
  private drewLastFrame = false;
  private readonly visible: RenderView[] = [];
  private readonly rects: DOMRect[] = [];
  /** Frames drawn (tests and benches read it). */
  frames = 0;

  constructor() {
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-hidden', 'true');
    canvas.dataset.tgRenderer = '';
    const s = canvas.style;
    s.position = 'fixed';
    s.left = '0';
    s.top = '0';
    s.width = '0';
    s.height = '0';
    s.pointerEvents = 'none';
    s.zIndex = '1';
    s.display = 'block';
    s.margin = '0';
    s.padding = '0';
    s.border = '0';
    s.background = 'transparent';
    this.canvas = canvas;
    // Throws when WebGL is unavailable; getSharedRenderer() turns that into a reason. Its main-thread cost is kept as the
    // performance measure 'tg:webgl-start' (read by the page tests and the bench; see src/embed/gpu-warmup.ts).
    const started = performance.now();
    this.gl = new WebGLRenderer({ canvas, antialias: true, alpha: true, powerPreference: 'low-power' });
    try {
      performance.measure('tg:webgl-start', { start: started, end: performance.now() });
    } catch {
      // a browser without User Timing Level 3: nothing to record
    }
    this.gl.setPixelRatio(1); // sizes and rectangles are given in device pixels (canvasBox)
    this.gl.setClearColor(0x000000, 0);
    this.gl.autoClear = false;
    document.body.append(canvas);
    canvas.addEventListener('webglcontextlost', this.onLost, false);
    canvas.addEventListener('webglcontextrestored', this.onRestored, false);
    addEventListener('scroll', this.request, { passive: true, capture: true });
    addEventListener('resize', this.request, { passive: true });
    new ResizeObserver(this.request).observe(document.documentElement);
  }

  add(view: RenderView): void {
    this.views.add(view);
    this.request();
  }

  remove(view: RenderView): void {
    this.views.delete(view);
    this.request(); // clear its rectangle
  }

  /** Calls `cb` once, when a lost context comes back. */
  whenRestored(cb: () => void): void {
    this.restoreWaiters.add(cb);
  }

  get lost(): boolean {
    return this.isLost;
  }

  /** Coalesces every request (state changes, scroll, resize, camera moves) into one frame. */
  readonly request = (): void => {
    if (!this.raf) this.raf = requestAnimationFrame(this.frame);
  };

  private readonly frame = (): void => {
    this.raf = 0;
    if (this.isLost) return;
    const gl = this.gl;
    const root = document.documentElement;
    const vw = root.clientWidth;
    const vh = root.clientHeight;
    const pr = Math.min(window.devicePixelRatio || 1, 2);
    // Read every rectangle before any view writes to the DOM (labels, handles): one style/layout pass, not one per view.
    let n = 0;
    for (const view of this.views) {
      const r = view.stage.getBoundingClientRect();
      if (r.width < 1 || r.height < 1 || r.bottom <= 0 || r.top >= vh || r.right <= 0 || r.left >= vw) continue;
      this.visible[n] = view;
      this.rects[n++] = r;
    }
    if (n) {
      const box = canvasBox(this.rects, n, vw, vh, pr);
      this.place(box, pr);
      // The drawing buffer is not preserved (the browser clears it after each composite), so every visible view is
      // drawn every frame; each view clears only its own scissor rectangle (a full-canvas clear is wasted work).
      gl.setScissorTest(true);
      for (let i = 0; i < n; i++) {
        const view = this.visible[i]!, r = this.rects[i]!;
        const x = (r.left - box.left) * pr;
        const y = (box.top + box.height - r.bottom) * pr;
        gl.setViewport(x, y, r.width * pr, r.height * pr);
        gl.setScissor(x, y, r.width * pr, r.height * pr);
        view.beforeRender(r.width, r.height);
        gl.clear(true, true, false);
        gl.render(view.scene, view.camera);
      }
      gl.setScissorTest(false);
    } else if (this.drewLastFrame) {
      // A frame that draws nothing leaves the last image on screen: present an empty one once (figures scrolled away).
      gl.clear(true, true, false);
    }
    this.drewLastFrame = n > 0;
    this.visible.length = this.rects.length = 0;
    this.frames++;
  };

  /** Sizes the drawing buffer and moves the canvas to `box`, writing only what changed. */
  private place(box: CanvasBox, pr: number): void {
    const bw = Math.round(box.width * pr), bh = Math.round(box.height * pr);
    if (bw !== this.bufferWidth || bh !== this.bufferHeight) {
      this.bufferWidth = bw;
      this.bufferHeight = bh;
      this.gl.setSize(bw, bh, false);
    }
    const s = this.canvas.style;
    if (box.width !== this.cssWidth || box.height !== this.cssHeight) {
      this.cssWidth = box.width;
      this.cssHeight = box.height;
      s.width = `${box.width}px`;
      s.height = `${box.height}px`;
    }
    if (box.left !== this.left || box.top !== this.top) {
      this.left = box.left;
      this.top = box.top;
      s.transform = `translate(${box.left}px, ${box.top}px)`;
    }
  }

  private readonly onLost = (event: Event): void => {
    event.preventDefault(); // tells the browser we will handle restoration (three does this too)
    this.isLost = true;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    for (const view of [...this.views]) view.lost();
  };

  private readonly onRestored = (): void => {
    this.isLost = false;
    this.bufferWidth = this.bufferHeight = 0; // force setSize
    const waiters = [...this.restoreWaiters];
    this.restoreWaiters.clear();
    for (const cb of waiters) cb();
    this.request();
  };
}

export interface CanvasBox { left: number; top: number; width: number; height: number }

/**
 * Where the shared canvas goes for the first `n` of `rects` (the visible stages, in viewport CSS px): their union,
 * whole, its corner on the device-pixel grid (`pr` device pixels per CSS px) and its size one device pixel over the
 * union's, rounded up. The size depends on the union's size only, so it stays the same while the page scrolls, by
 * any amount, fractions of a pixel included (a new size reallocates the drawing buffers). When that box is wider or
 * taller than the viewport (`vw` × `vh`), or there is no rectangle, the box is the viewport.
 */
export function canvasBox(rects: readonly { left: number; top: number; right: number; bottom: number }[], n: number,
  vw: number, vh: number, pr: number): CanvasBox {
  let l = Infinity, t = Infinity, r = -Infinity, b = -Infinity;
  for (let i = 0; i < n; i++) {
    const q = rects[i]!;
    l = Math.min(l, q.left);
    t = Math.min(t, q.top);
    r = Math.max(r, q.right);
    b = Math.max(b, q.bottom);
  }
  const width = (Math.ceil((r - l) * pr) + 1) / pr, height = (Math.ceil((b - t) * pr) + 1) / pr;
  if (!(n > 0) || width > vw || height > vh) return { left: 0, top: 0, width: vw, height: vh };
  return { left: Math.floor(l * pr) / pr, top: Math.floor(t * pr) / pr, width, height };
}

let shared: SharedRenderer | null = null;
let failure: string | null = null;

/** The page's renderer, created on first use; or the reason there can be none. */
export function getSharedRenderer(): SharedRenderer | { error: string } {
  if (shared) return shared;
  if (failure) return { error: failure };
  try {
    shared = new SharedRenderer();
    (globalThis as { __tgRenderer?: SharedRenderer }).__tgRenderer = shared;
    return shared;
  } catch (error) {
    failure = /webgl/i.test(String(error))
      ? 'this browser could not start WebGL (it may be turned off, or the graphics driver is blocked).'
      : `the 3-D renderer failed to start (${String((error as Error)?.message ?? error).slice(0, 100)}).`;
    return { error: failure };
  }
}

export type { SharedRenderer };
