// The page's ONE WebGLRenderer: a fixed, full-viewport, click-through canvas; each visible figure is drawn into its own
// scissor rectangle (three.js manual, "multiple scenes"), on demand, with one requestAnimationFrame for all requests.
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
  private width = 0;
  private height = 0;
  private pixelRatio = 0;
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
    s.width = '100%';
    s.height = '100%';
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
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    const pr = Math.min(window.devicePixelRatio || 1, 2);
    if (w !== this.width || h !== this.height || pr !== this.pixelRatio) {
      this.width = w;
      this.height = h;
      this.pixelRatio = pr;
      gl.setPixelRatio(pr);
      gl.setSize(w, h, false);
    }
    // The drawing buffer is not preserved (the browser clears it after each composite), so every visible view is
    // drawn every frame; each view clears only its own scissor rectangle (a full-canvas clear is wasted work).
    // Read every rectangle before any view writes to the DOM (labels, handles): one style/layout pass, not one per view.
    let n = 0;
    for (const view of this.views) {
      const r = view.stage.getBoundingClientRect();
      if (r.width < 1 || r.height < 1 || r.bottom <= 0 || r.top >= h || r.right <= 0 || r.left >= w) continue;
      this.visible[n] = view;
      this.rects[n++] = r;
    }
    gl.setScissorTest(true);
    for (let i = 0; i < n; i++) {
      const view = this.visible[i]!, r = this.rects[i]!;
      const bottom = h - r.bottom;
      gl.setViewport(r.left, bottom, r.width, r.height);
      gl.setScissor(r.left, bottom, r.width, r.height);
      view.beforeRender(r.width, r.height);
      gl.clear(true, true, false);
      gl.render(view.scene, view.camera);
    }
    const drew = n;
    this.visible.length = this.rects.length = 0;
    gl.setScissorTest(false);
    // A frame that draws nothing leaves the last image on screen: present an empty one once (figures scrolled away).
    if (!drew && this.drewLastFrame) gl.clear(true, true, false);
    this.drewLastFrame = drew > 0;
    this.frames++;
  };

  private readonly onLost = (event: Event): void => {
    event.preventDefault(); // tells the browser we will handle restoration (three does this too)
    this.isLost = true;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    for (const view of [...this.views]) view.lost();
  };

  private readonly onRestored = (): void => {
    this.isLost = false;
    this.width = this.height = 0; // force setSize
    const waiters = [...this.restoreWaiters];
    this.restoreWaiters.clear();
    for (const cb of waiters) cb();
    this.request();
  };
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
