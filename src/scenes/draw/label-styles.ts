// Labels cross to the draw thread as three numbers each (x, y, and the number of their style), and each style once.
// A label's text, fonts and colours change seldom, its place every frame: sent whole, a frame's seven labels of the
// flagship (runs, fonts, colours) took the page 0.09–0.12 ms a frame to clone, against 0.02 ms as numbers (measured
// in its drag), and the draw thread then made a JSON key of each to find its texture.
//
// The page names a style by the object itself (a label keeps the same object while it looks the same: kit.ts), so
// naming costs a WeakMap lookup, not a comparison. After MAX_STYLES names the page starts over and tells the draw
// thread to forget all of them, so neither side's table grows without end.
import type { LabelDraw, LabelPlacement, LabelStyle, LabelStyleDef } from './protocol.ts';

/** Style numbers given out before both sides start over. */
export const MAX_STYLES = 512;

/** The page's side: a number for each style object, and the styles the draw thread has not been told. */
export class LabelStyleNames {
  private ids = new WeakMap<LabelStyle, number>();
  private next = 1;
  private fresh: LabelStyleDef[] = [];
  private reset = false;

  /** Writes `labels` as x, y and style number each, naming new styles (told in the next take()). */
  place(labels: readonly LabelPlacement[]): Float64Array {
    const out = new Float64Array(3 * labels.length);
    for (let i = 0; i < labels.length; i++) {
      const l = labels[i]!;
      out[3 * i] = l.x;
      out[3 * i + 1] = l.y;
      out[3 * i + 2] = this.name(l.style);
    }
    return out;
  }

  /** The styles named since the last take(), and whether the draw thread must forget those it had first. */
  take(): { styles: LabelStyleDef[]; resetStyles: boolean } {
    const out = { styles: this.fresh, resetStyles: this.reset };
    this.fresh = [];
    this.reset = false;
    return out;
  }

  /** Starts over before the next frame's labels are placed when MAX_STYLES have been given out. */
  startFrame(): void {
    if (this.next <= MAX_STYLES) return;
    this.ids = new WeakMap();
    this.next = 1;
    this.fresh = [];
    this.reset = true;
  }

  private name(style: LabelStyle): number {
    let id = this.ids.get(style);
    if (id === undefined) {
      id = this.next++;
      this.ids.set(style, id);
      this.fresh.push({ id, style });
    }
    return id;
  }
}

/** What a label's texture is made from, as a string (the draw thread's texture cache is keyed by it). */
export function styleKey(s: LabelStyle): string {
  return JSON.stringify([s.runs, s.font, s.color, s.backdrop, s.lit, s.padX, s.padY, s.lineHeight]);
}

/** The draw thread's side: the styles it has been told, and each frame's labels made whole again. */
export class LabelStyleTable {
  private readonly styles = new Map<number, LabelStyle & { key: string }>();

  learn(defs: readonly LabelStyleDef[], reset: boolean): void {
    if (reset) this.styles.clear();
    for (const d of defs) this.styles.set(d.id, { ...d.style, key: styleKey(d.style) });
  }

  /** Styles known (tests). */
  get size(): number {
    return this.styles.size;
  }

  /** The labels of `placed` (x, y, style number each), with their style's key; one whose style it was never told
   *  is left out. */
  labels(placed: Float64Array): LabelDraw[] {
    const out: LabelDraw[] = [];
    for (let i = 0; i + 2 < placed.length; i += 3) {
      const style = this.styles.get(placed[i + 2]!);
      if (style) out.push({ ...style, x: placed[i]!, y: placed[i + 1]! });
    }
    return out;
  }
}
