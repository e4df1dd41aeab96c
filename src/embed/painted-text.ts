// While a figure's numbers stream (a drag, Play), its fixed-size number boxes (a live matrix's grid, a fixed-width
// live text) are painted into a canvas laid over each box instead of written into the DOM; when the stream ends the
// DOM gets the last texts and the canvas is hidden again, in the same task, so the picture never changes at the swap.
//
// Why: on the chapter page any change of the DOM costs the browser a repaint, a layerization and a commit of the
// whole document, whatever the change (its 34,000 elements around the figure). Measured on the chapter's
// arbitrary-axis drag in interleaved runs (2026-12-22): 2.6–3.6 ms of main-thread time a move with the panel written
// 5 times a second; 1.8–2.3 with no panel written at all; a median of 3.2 against 3.5 when only the four small texts
// beside the matrices were still written (they alone cost nearly all of it). A canvas's new pixels are no change of
// the document: the browser composites them without repainting it. With this module: 2.01 ms against 2.95.
//
// The DOM stays what assistive technology, find-in-page and copying read; during a stream it keeps the numbers of the
// stream's start or last rest (a drag is a gesture of seconds, and the live region says the state in words once it
// rests). With forced colours (the reader's own palette) nothing is painted: the DOM is written as always.

/** A box whose texts can be painted while its figure streams. */
export interface Paintable {
  /** Starts painting: the box's canvas shows its current texts and its DOM text is hidden. False: it cannot (not
   * displayed, forced colours, no 2-D canvas), and the DOM is written as usual. */
  beginPaint(): boolean;
  /** Writes the latest texts into the DOM and shows it again. */
  endPaint(): void;
}

const registry = new WeakMap<Element, Paintable>();
/** The attribute that marks a paintable box (found by `paintablesIn`). */
const MARK = 'data-paint';

/** Makes `box` findable by `paintablesIn`. */
export function registerPaintable(box: HTMLElement, p: Paintable): void {
  box.setAttribute(MARK, '');
  registry.set(box, p);
}

/** The paintable boxes under `root`, in document order. */
export function paintablesIn(root: ParentNode): Paintable[] {
  const out: Paintable[] = [];
  for (const el of root.querySelectorAll(`[${MARK}]`)) {
    const p = registry.get(el);
    if (p) out.push(p);
  }
  return out;
}

const forcedColors = typeof matchMedia === 'function' ? matchMedia('(forced-colors: active)') : null;

interface Slot {
  /** The slot's box in the canvas (its pixels, from the canvas's top left corner): what is cleared and clipped to. */
  x: number;
  y: number;
  w: number;
  h: number;
  /** Where the text is anchored (its alignment's edge or centre) and its baseline, in the canvas's pixels. */
  tx: number;
  ty: number;
  align: CanvasTextAlign;
  /** The slot's font at the canvas's pixel size. */
  font: string;
}

/**
 * The canvas over one box and where each of its texts goes. `slots()` gives the elements that hold the box's texts
 * (each one line of text, as CSS lays it out: its font, alignment, padding and line height are read from it).
 *
 * The canvas has one pixel per device pixel, on the grid the browser snaps the box to, and the texts are drawn where
 * the browser draws them: at the font's size in device pixels, on the baseline the browser reports for the first slot
 * (tests/browser/painted-text.test.ts: at 1, 1.5 and 2 device pixels a px every glyph is where the DOM draws it; a
 * canvas antialiases a glyph's edges a little differently).
 */
export class PaintedBox {
  private canvas: HTMLCanvasElement | null = null;
  private ctx: CanvasRenderingContext2D | null = null;
  private slots: Slot[] = [];
  private colorFrom: HTMLElement | null = null;
  painting = false;

  /**
   * `slotEls`: the elements that hold the box's texts, each one line (the same font, line height and baseline offset
   * as the first). `mark`: an empty inline-block on the first slot's baseline (`baselineMark()`), where the browser
   * itself says the baseline is: no formula of ascents, leading and rounding has to agree with its layout.
   */
  constructor(private readonly box: HTMLElement, private readonly slotEls: () => readonly HTMLElement[], private readonly mark: HTMLElement) {}

  /** Measures the box, draws `texts` (one per slot) and hides the DOM text. False when it cannot paint. */
  begin(texts: readonly string[]): boolean {
    if (this.painting) return true;
    if (forcedColors?.matches) return false;
    const els = this.slotEls();
    const outer = this.box.getBoundingClientRect();
    if (!els.length || !(outer.width > 0 && outer.height > 0)) return false;
    if (!this.canvas) {
      const canvas = document.createElement('canvas');
      canvas.className = 'paint-canvas';
      canvas.setAttribute('aria-hidden', 'true');
      this.ctx = canvas.getContext('2d');
      if (!this.ctx) return false;
      this.canvas = canvas;
    }
    if (this.canvas.parentNode !== this.box) this.box.append(this.canvas); // someone rewrote the box's children
    const ctx = this.ctx!;
    const dpr = globalThis.devicePixelRatio > 0 ? globalThis.devicePixelRatio : 1;
    // The box as the browser snaps it to device pixels (a canvas is drawn on whole pixels).
    const grid = { dpr, x: Math.round(outer.left * dpr), y: Math.round(outer.top * dpr) };
    const cw = Math.max(1, Math.round(outer.right * dpr) - grid.x), ch = Math.max(1, Math.round(outer.bottom * dpr) - grid.y);
    if (this.canvas.width !== cw) this.canvas.width = cw;
    if (this.canvas.height !== ch) this.canvas.height = ch;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.textBaseline = 'alphabetic';
    ctx.clearRect(0, 0, cw, ch);
    const look = lookOf(els[0]!, this.mark, dpr);
    this.slots = els.map((el) => slotOf(el.getBoundingClientRect(), look, grid));
    this.colorFrom = els[0]!;
    this.painting = true;
    this.draw(texts, texts.map((_, i) => i));
    this.box.classList.add('painted');
    return true;
  }

  /** Paints the texts of the slots `changed` (indices into `texts`). */
  draw(texts: readonly string[], changed: readonly number[]): void {
    const ctx = this.ctx;
    if (!this.painting || !ctx || !changed.length) return;
    ctx.fillStyle = getComputedStyle(this.colorFrom!).color; // a dimmed matrix, a theme: whatever CSS says now
    for (const i of changed) {
      const s = this.slots[i];
      if (!s) continue;
      ctx.clearRect(s.x, s.y, s.w, s.h);
      const t = texts[i];
      if (!t) continue;
      ctx.save();
      ctx.beginPath();
      ctx.rect(s.x, s.y, s.w, s.h); // as the slot's overflow: hidden
      ctx.clip();
      ctx.font = s.font;
      ctx.textAlign = s.align;
      ctx.fillText(t, s.tx, s.ty);
      ctx.restore();
    }
  }

  /** Ends painting: `writeDom` puts the last texts into the DOM, which is then shown again, in the same task (so
   * the picture never changes at the swap). Nothing happens when the box is not painting. */
  end(writeDom: () => void): void {
    if (!this.painting) return;
    writeDom();
    this.painting = false;
    this.box.classList.remove('painted');
  }
}

/** What the slots share, read once from the first: padding, alignment, font (at device size) and baseline. */
interface Look {
  padLeft: number;
  padRight: number;
  align: CanvasTextAlign;
  font: string;
  /** CSS px below a slot's top. */
  baseline: number;
}

function lookOf(el: HTMLElement, mark: HTMLElement, dpr: number): Look {
  const cs = getComputedStyle(el);
  const px = (v: string) => parseFloat(v) || 0;
  const rtl = cs.direction === 'rtl';
  const a = cs.textAlign;
  return {
    padLeft: px(cs.borderLeftWidth) + px(cs.paddingLeft),
    padRight: px(cs.borderRightWidth) + px(cs.paddingRight),
    align: a === 'center' ? 'center' : a === 'right' || (a === 'end' && !rtl) || (a === 'start' && rtl) ? 'right' : 'left',
    font: `${cs.fontStyle} ${cs.fontWeight} ${px(cs.fontSize) * dpr}px ${cs.fontFamily}`,
    baseline: mark.getBoundingClientRect().top - el.getBoundingClientRect().top,
  };
}

/** Where CSS puts the line of text in a slot with box `r` and look `look`, in the pixels of a canvas whose top left
 * corner is `grid`'s. */
function slotOf(r: DOMRect, look: Look, grid: { dpr: number; x: number; y: number }): Slot {
  const { dpr } = grid;
  const X = (css: number) => css * dpr - grid.x, Y = (css: number) => css * dpr - grid.y;
  const left = X(r.left + look.padLeft), right = X(r.right - look.padRight);
  return {
    x: X(r.left), y: Y(r.top), w: r.width * dpr, h: r.height * dpr,
    tx: look.align === 'center' ? (left + right) / 2 : look.align === 'right' ? right : left,
    ty: Y(r.top + look.baseline),
    align: look.align,
    font: look.font,
  };
}

/** An empty inline-block that sits on its line's baseline (class `baseline`, see styles.ts): put it in a slot. */
export function baselineMark(): HTMLElement {
  const el = document.createElement('span');
  el.className = 'baseline';
  el.setAttribute('aria-hidden', 'true');
  return el;
}
