// The draw thread's core: the page's one WebGL2 context, the figure canvases it copies into, and the messages of
// src/scenes/draw/protocol.ts. It runs in a worker (worker.ts) or, when no worker can, in the page (port.ts); so it
// is given its ways out (post), of making a canvas and of waiting for the next frame rather than finding them itself.
//
// One GL canvas serves every view: each is drawn with its labels and drag ring (sprites.ts), then handed to the
// view's own canvas whole (transferToImageBitmap into a 'bitmaprenderer' canvas: no copy). Where the GL canvas cannot
// do that (in the page, an HTMLCanvasElement), each view is drawn into its bottom-left corner and copied into the
// view's 2-D canvas. Frames are coalesced: only the latest of each view is drawn, once, at the next `schedule`d moment.
import { GLRenderer } from './gl.ts';
import { SpriteLayer } from './sprites.ts';
import { unpackFrame } from './pack.ts';
import { LabelStyleTable } from './label-styles.ts';
import { drawPixelRatio, isSoftwareRenderer, Pace, SETTLE_MS } from './pace.ts';
import { NO_WEBGL, startFailure, type FromDraw, type GeometryData, type PackedView, type ToDraw, type ViewFrame } from './protocol.ts';

const CONTEXT: WebGLContextAttributes = {
  antialias: true, alpha: true, premultipliedAlpha: true, depth: true, powerPreference: 'low-power',
};

type AnyCanvas = OffscreenCanvas | HTMLCanvasElement;
type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

interface View {
  canvas: AnyCanvas;
  /** A 'bitmaprenderer' context when the GL canvas can hand over its picture, else a '2d' one. */
  bitmap: ImageBitmapRenderingContext | null;
  ctx: Ctx2D | null;
  /** It has had a picture (the page is told once: 'drawn'). */
  shown: boolean;
}

export class DrawCore {
  private readonly canvas: AnyCanvas;
  private readonly gl: WebGL2RenderingContext | null = null;
  private readonly renderer: GLRenderer | null = null;
  private readonly sprites: SpriteLayer | null = null;
  /** Whether the GL canvas can hand over its picture (an OffscreenCanvas). */
  private readonly handsOver: boolean;
  /** Kept from the start: while the context is lost getExtension answers null, and restoreContext needs it. */
  private readonly loseExt: WEBGL_lose_context | null = null;
  private readonly views = new Map<number, View>();
  /** The latest frame of each view not drawn yet. */
  private readonly pending = new Map<number, ViewFrame>();
  /** Whether the GL is a software rasterizer (pace.ts: moving views are then drawn with fewer pixels). */
  private readonly software: boolean = false;
  private readonly pace = new Pace();
  /** The label styles the page has sent (frames name them by number). */
  private readonly labelStyles = new LabelStyleTable();
  /** Views whose pending frame is part of a stream (a drag, Play). */
  private readonly moving = new Set<number>();
  /** Each view's last frame, and the timer that draws it again sharp once a view drawn with fewer pixels stops. */
  private readonly last = new Map<number, ViewFrame>();
  private readonly settleTimers = new Map<number, ReturnType<typeof setTimeout>>();
  private scheduled = false;
  private isLost = false;
  /** The GL canvas's size: grown to the largest view drawn, never shrunk (resizing reallocates its buffers). */
  private glWidth = 1;
  private glHeight = 1;
  private created = 0;
  private lost = 0;
  private frames = 0;
  private lastMs = 0;
  private lastPixelRatio = 0;
  /** The last error a message or a draw met: kept for a debugger, never logged (the page tests fail on any warning). */
  lastError: unknown = null;

  constructor(
    private readonly post: (msg: FromDraw, transfer?: Transferable[]) => void,
    makeCanvas: () => AnyCanvas,
    private readonly schedule: (cb: () => void) => void,
  ) {
    this.canvas = makeCanvas();
    this.handsOver = typeof (this.canvas as OffscreenCanvas).transferToImageBitmap === 'function';
    const target = this.canvas as EventTarget;
    target.addEventListener('webglcontextlost', this.onLost, false);
    target.addEventListener('webglcontextrestored', this.onRestored, false);
    let gl: WebGL2RenderingContext | null = null;
    try {
      // Both canvases answer 'webgl2' with a WebGL2RenderingContext; the cast only merges their overloads.
      gl = (this.canvas as HTMLCanvasElement).getContext('webgl2', CONTEXT);
    } catch (error) {
      this.lastError = error;
    }
    if (!gl) {
      post({ type: 'failed', reason: NO_WEBGL });
      return;
    }
    this.created++;
    this.gl = gl;
    this.loseExt = gl.getExtension('WEBGL_lose_context');
    this.software = isSoftwareRenderer(rendererName(gl));
    try {
      this.renderer = new GLRenderer(gl);
      this.sprites = new SpriteLayer(gl, makeCanvas);
    } catch (error) {
      this.lastError = error;
      post({ type: 'failed', reason: startFailure(error) });
      return;
    }
    post({ type: 'ready' });
  }

  /** One message from the page. Never throws: a message it cannot use is dropped. */
  handle(msg: ToDraw): void {
    try {
      switch (msg.type) {
        case 'view': this.addView(msg.id, msg.canvas); break;
        case 'drop-view':
          if (!msg.keepPicture) this.views.delete(msg.id);
          this.pending.delete(msg.id);
          this.last.delete(msg.id);
          this.moving.delete(msg.id);
          this.pace.forget(msg.id);
          clearTimeout(this.settleTimers.get(msg.id));
          this.settleTimers.delete(msg.id);
          break;
        case 'frame':
          this.labelStyles.learn(msg.styles, msg.resetStyles);
          this.frame(msg.geometries, msg.drop, msg.views);
          break;
        case 'lose':
          if (this.gl && !this.gl.isContextLost()) this.loseExt?.loseContext();
          break;
        case 'restore':
          // Only when lost: restoreContext on a live context is a GL error, and a console warning with it.
          if (this.gl?.isContextLost()) this.loseExt?.restoreContext();
          break;
        case 'stats':
          this.post({
            type: 'stats', created: this.created, lost: this.lost, frames: this.frames, lastMs: this.lastMs,
            software: this.software, lastPixelRatio: this.lastPixelRatio,
          });
          break;
      }
    } catch (error) {
      this.lastError = error;
    }
  }

  private addView(id: number, canvas: AnyCanvas): void {
    if (this.handsOver) {
      const bitmap = (canvas as HTMLCanvasElement).getContext('bitmaprenderer');
      if (bitmap) this.views.set(id, { canvas, bitmap, ctx: null, shown: false });
      return;
    }
    const ctx = (canvas as HTMLCanvasElement).getContext('2d', { alpha: true }) as Ctx2D | null;
    if (ctx) this.views.set(id, { canvas, bitmap: null, ctx, shown: false });
  }

  private frame(geometries: GeometryData[], drop: number[], views: PackedView[]): void {
    const r = this.renderer;
    if (!r) return;
    // Geometries at once, even while lost: the renderer keeps their arrays, and a restore uploads them all.
    for (const g of geometries) r.setGeometry(g);
    for (const id of drop) r.dropGeometry(id);
    const now = performance.now();
    for (const v of views) {
      const { data, labels, ...rest } = v;
      const f = unpackFrame(data, { ...rest, labels: this.labelStyles.labels(labels) });
      if (!f) continue;
      this.pending.set(v.id, f);
      this.last.set(v.id, f);
      if (this.pace.frame(v.id, now)) this.moving.add(v.id);
      else this.moving.delete(v.id);
    }
    this.request();
  }

  /** Draws view `id`'s last frame again at its own pixel ratio SETTLE_MS after its last frame (pace.ts). */
  private settleLater(id: number): void {
    clearTimeout(this.settleTimers.get(id));
    this.settleTimers.set(id, setTimeout(() => {
      this.settleTimers.delete(id);
      const f = this.last.get(id);
      if (!f || this.pending.has(id)) return; // gone, or a newer frame is on its way (it will settle in turn)
      this.pace.forget(id);
      this.moving.delete(id);
      this.pending.set(id, f);
      this.request();
    }, SETTLE_MS));
  }

  private request(): void {
    if (this.scheduled || this.isLost || !this.pending.size) return;
    this.scheduled = true;
    this.schedule(this.draw);
  }

  private readonly draw = (): void => {
    this.scheduled = false;
    const gl = this.gl, r = this.renderer;
    if (!gl || !r || this.isLost || gl.isContextLost()) return; // kept pending until restored
    const started = performance.now();
    try {
      this.drawPending(r, this.sprites!);
    } catch (error) {
      this.lastError = error;
    }
    this.lastMs = performance.now() - started;
  };

  private drawPending(r: GLRenderer, sprites: SpriteLayer): void {
    if (!this.handsOver) {
      // Size the GL canvas once for all of them: each new size clears it and reallocates its buffers.
      let needW = this.glWidth, needH = this.glHeight;
      for (const f of this.pending.values()) {
        if (!this.views.has(f.id)) continue;
        needW = Math.max(needW, Math.round(f.width * f.pixelRatio));
        needH = Math.max(needH, Math.round(f.height * f.pixelRatio));
      }
      this.resize(needW, needH);
    }
    let drew = 0;
    let first: number[] | null = null;
    for (const f of this.pending.values()) {
      const view = this.views.get(f.id);
      if (!view) continue; // its canvas is gone (or never came): nothing to draw into
      const pr = drawPixelRatio(f.width, f.height, f.pixelRatio, this.software, this.moving.has(f.id));
      if (pr < f.pixelRatio) this.settleLater(f.id);
      const bw = Math.round(f.width * pr), bh = Math.round(f.height * pr);
      if (bw < 1 || bh < 1) continue;
      this.lastPixelRatio = pr;
      if (view.bitmap) this.resize(bw, bh); // the picture handed over is the whole canvas
      r.render(f, bw, bh);
      sprites.draw(f.labels, f.rings, pr, bw, bh);
      r.forget();
      if (view.bitmap) view.bitmap.transferFromImageBitmap((this.canvas as OffscreenCanvas).transferToImageBitmap());
      else if (view.ctx) {
        if (view.canvas.width !== bw) view.canvas.width = bw;
        if (view.canvas.height !== bh) view.canvas.height = bh;
        view.ctx.clearRect(0, 0, bw, bh);
        // GL's bottom-left corner is the bottom rows of the canvas's image.
        view.ctx.drawImage(this.canvas, 0, this.glHeight - bh, bw, bh, 0, 0, bw, bh);
      }
      drew++;
      if (!view.shown) (first ??= []).push(f.id);
      view.shown = true;
    }
    this.pending.clear();
    if (drew) this.frames++;
    if (first) this.post({ type: 'drawn', ids: first });
  }

  private resize(w: number, h: number): void {
    if (w === this.glWidth && h === this.glHeight) return;
    this.canvas.width = this.glWidth = w;
    this.canvas.height = this.glHeight = h;
  }

  private readonly onLost = (event: Event): void => {
    event.preventDefault(); // says we will take it back when restored (without it, it never is)
    this.isLost = true;
    this.lost++;
    this.post({ type: 'lost' });
  };

  private readonly onRestored = (): void => {
    this.isLost = false;
    try {
      this.renderer?.init();
      this.sprites?.init();
    } catch (error) {
      this.lastError = error;
    }
    this.post({ type: 'restored' });
    this.request();
  };
}

/** The GL's renderer string: the unmasked one where the browser gives it (WEBGL_debug_renderer_info), else RENDERER. */
function rendererName(gl: WebGL2RenderingContext): string {
  try {
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
  } catch {
    return '';
  }
}
