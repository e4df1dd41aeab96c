// The page's one renderer. Its WebGL context lives on a draw thread (a worker, src/scenes/draw/worker.ts); each
// figure has its own canvas in its stage, handed to that thread, and each frame the page flattens the figure's
// three.js scene into draw items (src/scenes/draw/flatten.ts) and posts them. So the page's main thread never waits on
// WebGL, and nothing in the page changes while a handle is dragged: the picture, the labels and the drag ring are all
// drawn by the draw thread (measured: the drag's main-thread cost was 7–8 ms a move with the scene drawn here and the
// labels as moving elements; README, "What the drag budget leaves room for here").
//
// Drawing happens on demand (a figure asks, per view), one requestAnimationFrame for all (sending from the input
// event itself, in a microtask, cost more: 3.4–3.9 against 2.3–2.7 ms a move). A figure scrolled out of
// view is drawn when it comes back (its canvas scrolls with the page: scrolling draws nothing). Where no worker can
// run (a script-tag embed on another origin, a CSP without workers, no OffscreenCanvas), the same draw code runs in
// the page (src/scenes/draw/core.ts, called directly).
import type { Camera, Scene } from 'three';
import { Flattener } from './draw/flatten.ts';
import { startDrawThread } from './draw/port.ts';
import { packFrame } from './draw/pack.ts';
import { LabelStyleNames } from './draw/label-styles.ts';
import { NO_WEBGL, type DrawStats, type FromDraw, type LabelPlacement, type PackedView, type RingDraw, type ToDraw } from './draw/protocol.ts';

export interface RenderView {
  /** The element whose box the view fills, and the canvas in it that shows the view (given to the draw thread). */
  readonly stage: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** The stage's colour, sRGB 0–1: the view's picture is opaque, this colour where the scene draws nothing. */
  readonly background: [number, number, number];
  readonly scene: Scene;
  readonly camera: Camera;
  /** Called each frame the view is drawn, with its CSS size, before flattening (update the camera, the overlay). */
  beforeRender(width: number, height: number): void;
  /** The labels and rings to draw over the picture this frame (after beforeRender). A label that looks the same as
   *  in the last frame keeps its style object (the draw thread is sent each style once: draw/label-styles.ts). */
  overlay(labels: LabelPlacement[], rings: RingDraw[]): void;
  /** Called once, when the draw thread has put the view's first picture on its canvas (until then it is empty). */
  drawn(): void;
  /** Context lost: stop drawing, show the still (and ask whenRestored() to be told when it is back). */
  lost(): void;
  /** No context can be made at all: show the still and say why. */
  failed(reason: string): void;
}

interface ViewState {
  id: number;
  dirty: boolean;
  visible: boolean;
  /** The draw thread said it has drawn its first picture. */
  drawn: boolean;
  width: number;
  height: number;
  observer: ResizeObserver;
}

class SharedRenderer {
  private readonly views = new Map<RenderView, ViewState>();
  private readonly restoreWaiters = new Set<() => void>();
  private readonly flattener = new Flattener();
  private readonly labelStyles = new LabelStyleNames();
  private readonly statsWaiters: ((s: DrawStats) => void)[] = [];
  private readonly visibility: IntersectionObserver;
  private readonly port = startDrawThread();
  private raf = 0;
  private nextView = 1;
  private isLost = false;
  failure: string | null = null;
  /** Frames posted (tests and benches read it). */
  frames = 0;

  constructor() {
    this.visibility = new IntersectionObserver((entries) => {
      let any = false;
      for (const e of entries) {
        for (const [view, st] of this.views) {
          if (view.stage !== e.target) continue;
          st.visible = e.isIntersecting;
          any ||= st.visible && st.dirty;
        }
      }
      if (any) this.schedule();
    });
    this.port.listen((msg) => this.onMessage(msg));
  }

  private post(msg: ToDraw, transfer: Transferable[] = []): void {
    this.port.post(msg, transfer);
  }

  private onMessage(msg: FromDraw): void {
    if (msg.type === 'failed') this.fail(msg.reason || NO_WEBGL);
    else if (msg.type === 'lost') {
      this.isLost = true;
      if (this.raf) cancelAnimationFrame(this.raf);
      this.raf = 0;
      for (const view of [...this.views.keys()]) view.lost();
    } else if (msg.type === 'restored') {
      this.isLost = false;
      const waiters = [...this.restoreWaiters];
      this.restoreWaiters.clear();
      for (const cb of waiters) cb();
      this.request();
    } else if (msg.type === 'drawn') {
      for (const [view, st] of this.views) {
        if (st.drawn || !msg.ids.includes(st.id)) continue;
        st.drawn = true;
        view.drawn();
      }
    } else if (msg.type === 'stats') {
      const { type: _, ...stats } = msg;
      for (const cb of this.statsWaiters.splice(0)) cb(stats);
    }
  }

  private fail(reason: string): void {
    this.failure = reason;
    failure = reason;
    for (const view of [...this.views.keys()]) view.failed(reason);
  }

  add(view: RenderView): void {
    if (this.failure) {
      const reason = this.failure;
      queueMicrotask(() => view.failed(reason));
      return;
    }
    const id = this.nextView++;
    const observer = new ResizeObserver((entries) => {
      const r = entries[entries.length - 1]!.contentRect;
      if (r.width === st.width && r.height === st.height) return;
      st.width = r.width;
      st.height = r.height;
      this.request(view);
    });
    const st: ViewState = { id, dirty: true, visible: false, drawn: false, width: 0, height: 0, observer };
    this.views.set(view, st);
    const canvas = view.canvas;
    if (this.port.inWorker) {
      const off = canvas.transferControlToOffscreen();
      this.post({ type: 'view', id, canvas: off }, [off]);
    } else this.post({ type: 'view', id, canvas });
    observer.observe(view.stage);
    this.visibility.observe(view.stage);
  }

  /** Forgets `view`. With `keepPicture` its canvas keeps its last picture (it is drawn no more) until the function
   *  returned is called; otherwise that function does nothing. */
  remove(view: RenderView, keepPicture = false): () => void {
    const st = this.views.get(view);
    if (!st) return () => {};
    this.views.delete(view);
    st.observer.disconnect();
    this.visibility.unobserve(view.stage);
    this.post({ type: 'drop-view', id: st.id, keepPicture });
    this.schedule(); // the next frame tells the draw thread which of its geometries went with the view
    if (!keepPicture) return () => {};
    let kept = true;
    return () => {
      if (kept) this.post({ type: 'drop-view', id: st.id });
      kept = false;
    };
  }

  /** Calls `cb` once, when a lost context comes back. */
  whenRestored(cb: () => void): void {
    this.restoreWaiters.add(cb);
  }

  get lost(): boolean {
    return this.isLost;
  }

  /** Asks for `view` to be drawn (all views when none is given) in the next frame; requests are coalesced. */
  readonly request = (view?: RenderView): void => {
    if (view) {
      const st = this.views.get(view);
      if (st) st.dirty = true;
    } else for (const st of this.views.values()) st.dirty = true;
    this.schedule();
  };

  private schedule(): void {
    if (!this.raf && !this.isLost && !this.failure) this.raf = requestAnimationFrame(this.frame);
  }

  private readonly frame = (): void => {
    this.raf = 0;
    if (this.isLost || this.failure) return;
    const pr = Math.min(window.devicePixelRatio || 1, 2);
    const frames: PackedView[] = [];
    const transfer: Transferable[] = [];
    this.labelStyles.startFrame();
    for (const [view, st] of this.views) {
      if (!st.dirty || !st.visible || st.width < 1 || st.height < 1) continue;
      st.dirty = false;
      view.beforeRender(st.width, st.height);
      const flat = this.flattener.flatten(view.scene, view.camera);
      const labels: LabelPlacement[] = [], rings: RingDraw[] = [];
      view.overlay(labels, rings);
      const data = packFrame(flat);
      frames.push({ id: st.id, width: st.width, height: st.height, pixelRatio: pr, background: view.background, data, labels: this.labelStyles.place(labels), rings });
      transfer.push(data.buffer);
    }
    const { geometries, drop } = this.flattener.take();
    if (!frames.length && !geometries.length && !drop.length) return;
    this.post({ type: 'frame', geometries, drop, ...this.labelStyles.take(), views: frames }, transfer);
    if (frames.length) this.frames++;
  };

  /** Whether the draw thread is a worker (false: the draw code runs in the page, whose main thread then holds the
   *  context; a script-tag embed on another origin, say). */
  get inWorker(): boolean {
    return this.port.inWorker;
  }

  /** Tests and benches: what the draw thread has done. */
  stats(): Promise<DrawStats> {
    return new Promise((resolve) => {
      this.statsWaiters.push(resolve);
      this.post({ type: 'stats' });
    });
  }

  /** Tests: lose the WebGL context (WEBGL_lose_context), and restore it. */
  loseContext(): void {
    this.post({ type: 'lose' });
  }

  restoreContext(): void {
    this.post({ type: 'restore' });
  }
}

let shared: SharedRenderer | null = null;
let failure: string | null = null;

/** The page's renderer, created on first use; or the reason there can be none. */
export function getSharedRenderer(): SharedRenderer | { error: string } {
  if (failure) return { error: failure };
  if (shared) return shared;
  shared = new SharedRenderer();
  (globalThis as { __tgRenderer?: SharedRenderer }).__tgRenderer = shared;
  // The draw thread may have said already that it has no WebGL (its early messages are heard in the constructor).
  return failure ? { error: failure } : shared;
}

export type { SharedRenderer };
