// How many pixels the draw thread draws a view with. On a graphics card: every pixel, at the device pixel ratio
// (capped at 2 by the page). On a software rasterizer (no usable GPU: SwiftShader, llvmpipe, Microsoft's Basic Render
// Driver) every pixel costs CPU time, on the same cores as the page. Measured on this project's 2-core test machine:
// the embed page's 1278 × 959 view dragged at 57–82 ms a frame, and the page's main thread took 4.5 ms a move,
// against 22 ms a frame and 2.7 ms a move for a 638 × 479 view. So while a view is moving (a stream of frames: a
// drag, Play) it is drawn with at most MOVING_PIXELS pixels and scaled up by the browser, and once it stops, it is
// drawn again sharp (with MOVING_PIXELS: 45 ms a frame for that view, the main thread 6.1 against 6.9 ms a move).

/** The most pixels a moving view is drawn with on a software rasterizer (about 640 × 480). */
export const MOVING_PIXELS = 320_000;
/** A view is moving when this many of its frames came within MOVING_WINDOW_MS … */
export const MOVING_FRAMES = 3;
export const MOVING_WINDOW_MS = 250;
/** … and is drawn again sharp this long after its last frame. */
export const SETTLE_MS = 150;

/** Whether a WebGL renderer string names a software rasterizer. */
export function isSoftwareRenderer(renderer: string): boolean {
  return /swiftshader|llvmpipe|softpipe|software|basic render/i.test(renderer);
}

/**
 * The pixel ratio to draw a view of `width` × `height` CSS px with: `pixelRatio` itself, unless the rasterizer is
 * software and the view is moving, when it is lowered so the view has at most MOVING_PIXELS pixels.
 */
export function drawPixelRatio(width: number, height: number, pixelRatio: number, software: boolean, moving: boolean): number {
  if (!software || !moving) return pixelRatio;
  const area = width * height;
  if (!(area > 0)) return pixelRatio;
  return Math.min(pixelRatio, Math.sqrt(MOVING_PIXELS / area));
}

/** Tells, view by view, whether its frames come as a stream: the last MOVING_FRAMES frame times of each view. */
export class Pace {
  private readonly times = new Map<number, number[]>();

  /** Notes a frame of view `id` at `now` (ms) and answers whether the view is moving. */
  frame(id: number, now: number): boolean {
    let t = this.times.get(id);
    if (!t) this.times.set(id, (t = []));
    t.push(now);
    if (t.length > MOVING_FRAMES) t.shift();
    return t.length === MOVING_FRAMES && now - t[0] <= MOVING_WINDOW_MS;
  }

  /** Forgets a view's frames: it has stopped (drawn sharp) or is gone. */
  forget(id: number): void {
    this.times.delete(id);
  }
}
