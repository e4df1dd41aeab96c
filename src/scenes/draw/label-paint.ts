// A figure's labels and drag ring in canvas 2-D, drawn to look as the labels did when they were elements (the CSS
// quoted below was their `.label` rule) and as the `.handle` ring does (src/embed/styles.ts). The page measures with
// it (to lay the labels out) and the draw thread paints with it, so both sides agree on every box. Pure: no DOM,
// works on an OffscreenCanvas in a worker.
import type { LabelRun, LabelStyle, RingDraw } from './protocol.ts';

type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

/** A label's box apart from its text: padding (`.label { padding: 1px 3px }`) and the pitch of its lines. */
export type LabelShape = Pick<LabelStyle, 'padX' | 'padY' | 'lineHeight'>;

const PAD_X = 3;
const PAD_Y = 1;
/** `.label { border-radius: 3px }` and `.label.lit { outline: 2px solid }`. */
const RADIUS = 3;
const OUTLINE = 2;
/** `.label sub { font-size: 0.7em }` (it overrode the UA's `font-size: smaller`). */
export const SUB_SCALE = 0.7;
const DEFAULT_SIZE = 15;

/** The size token of a font shorthand and its line height (`15px`, `10.5px/1`, `14px/18px`): before it are the
 *  style, variant and weight, after it the family. */
const SIZE_RE = /(^|\s)(\d*\.?\d+)px(?:\s*\/\s*(\S+))?(?=\s|$)/;

/** The px size of a CSS font shorthand, e.g. 15 for `italic 700 15px/1 Georgia, serif`. */
export function labelFontSize(font: string): number {
  const m = SIZE_RE.exec(font);
  const px = m ? Number(m[2]) : NaN;
  return px > 0 ? px : DEFAULT_SIZE;
}

/** The line height a font shorthand asks for, in px: `/1.2` (× the size) or `/18px`; its size when it names none
 *  (the `.label` rule's `/1`: a label's inline boxes are their font size tall). */
function fontLineHeight(font: string, size: number): number {
  const lh = SIZE_RE.exec(font)?.[3];
  if (!lh) return size;
  const px = /^(\d*\.?\d+)px$/.exec(lh);
  const n = px ? Number(px[1]) : /^\d*\.?\d+$/.test(lh) ? Number(lh) * size : NaN;
  return n > 0 ? n : size;
}

/** `font` at `size` px, without its line height (canvas ignores it; the boxes are computed here), and upright when
 *  `upright` (`.label b { font-style: normal }`: the weight is kept). */
function restyle(font: string, size: number, upright: boolean): string {
  const m = SIZE_RE.exec(font);
  if (!m) return font;
  let head = font.slice(0, m.index + m[1]!.length);
  if (upright) head = head.replace(/(^|\s)(italic|oblique)(?=\s|$)/g, '$1');
  return `${head.trim()} ${size}px${font.slice(m.index + m[0].length)}`.trim();
}

interface FontMetrics {
  ascent: number;
  descent: number;
}

// Keyed by font (and font + text): the same strings come back every frame, and a font's metrics never change.
// Bounded so that an endless stream of different numbers (a label showing a value) cannot grow them for ever.
const widths = new Map<string, number>();
const metrics = new Map<string, FontMetrics>();
const CACHE_MAX = 2000;

function fontMetrics(ctx: Ctx2D, font: string): FontMetrics {
  let m = metrics.get(font);
  if (!m) {
    ctx.font = font;
    const t = ctx.measureText('');
    m = { ascent: t.fontBoundingBoxAscent, descent: t.fontBoundingBoxDescent };
    if (metrics.size >= CACHE_MAX) metrics.clear();
    metrics.set(font, m);
  }
  return m;
}

function textWidth(ctx: Ctx2D, font: string, text: string): number {
  const key = `${font}\n${text}`;
  let w = widths.get(key);
  if (w === undefined) {
    ctx.font = font;
    w = ctx.measureText(text).width;
    if (widths.size >= CACHE_MAX) widths.clear();
    widths.set(key, w);
  }
  return w;
}

/** One run placed: its canvas font, where its baseline starts from the box's top-left corner, its colour if its own. */
interface Placed {
  font: string;
  text: string;
  x: number;
  y: number;
  color: string | undefined;
}

interface Layout {
  width: number;
  height: number;
  runs: Placed[];
}

/**
 * The label's layout as CSS does it: each inline box (the line's strut, in the label's font, and each run's element)
 * is its line height tall and split round its baseline by the half-leading rule, A' = A + ⌊(height − (A + D)) / 2⌋; a
 * sub run sits `vertical-align: sub` lower, by the label's size / 5 + 1 (Blink's rule). A line box spans its boxes,
 * so a subscript can make a label taller than its size + 2. Lines are `lineHeight` apart and centred.
 */
function layout(ctx: Ctx2D, runs: LabelRun[], font: string, shape: LabelShape): Layout {
  const size = labelFontSize(font);
  const padX = shape.padX ?? PAD_X, padY = shape.padY ?? PAD_Y;
  const pitch = shape.lineHeight ?? size;
  // A line height given in px is inherited as px; the font's own (a number) is each box's size times it.
  const lineHeightOf = (s: number) => shape.lineHeight ?? fontLineHeight(font, s);
  const box = (f: string, s: number, lh: number, shift: number) => {
    const m = fontMetrics(ctx, f);
    // Blink floors the leading above the text to a whole pixel (CalculateLeadingSpace); the rest goes below.
    const a = m.ascent + Math.floor((lh - (m.ascent + m.descent)) / 2);
    top = Math.min(top, baseline + shift - a);
    bottom = Math.max(bottom, baseline + shift + lh - a);
  };
  const strut = restyle(font, size, false);
  let top = Infinity, bottom = -Infinity, baseline = 0, x = 0;
  box(strut, size, lineHeightOf(size), 0);
  const placed: Placed[] = [];
  const lines: { first: number; width: number }[] = [{ first: 0, width: 0 }];
  for (const run of runs) {
    if (run.newline && placed.length) {
      lines[lines.length - 1]!.width = x;
      lines.push({ first: placed.length, width: 0 });
      baseline += pitch;
      x = 0;
      box(strut, size, lineHeightOf(size), 0);
    }
    const shift = run.sub ? size / 5 + 1 : 0;
    let f: string, s: number, lh: number;
    if (run.font) {
      s = labelFontSize(run.font);
      f = restyle(run.font, s, false); // its own font, as given
      lh = fontLineHeight(run.font, s);
    } else {
      s = run.sub ? size * SUB_SCALE : size;
      f = restyle(font, s, !!run.bold);
      lh = lineHeightOf(s);
    }
    box(f, s, lh, shift);
    x += run.gap ?? 0;
    placed.push({ font: f, text: run.text, x, y: baseline + shift, color: run.color });
    x += textWidth(ctx, f, run.text);
  }
  lines[lines.length - 1]!.width = x;
  const inner = Math.max(...lines.map((l) => l.width));
  // Centre each line; then measure from the box's corner.
  for (let i = 0; i < lines.length; i++) {
    const end = i + 1 < lines.length ? lines[i + 1]!.first : placed.length;
    const dx = padX + (inner - lines[i]!.width) / 2;
    for (let j = lines[i]!.first; j < end; j++) placed[j]!.x += dx;
  }
  for (const p of placed) p.y += padY - top;
  return { width: inner + 2 * padX, height: bottom - top + 2 * padY, runs: placed };
}

/** The label's box in CSS px, as the DOM `.label` would be. */
export function measureLabel(ctx: Ctx2D, runs: LabelRun[], font: string, shape: LabelShape = {}): { width: number; height: number } {
  const l = layout(ctx, runs, font, shape);
  return { width: l.width, height: l.height };
}

/** Paints a label centred at (label.x, label.y), in CSS px (the caller's transform maps them to device pixels). */
export function paintLabel(ctx: Ctx2D, label: LabelStyle & { x: number; y: number }): void {
  const l = layout(ctx, label.runs, label.font, label);
  const left = label.x - l.width / 2, top = label.y - l.height / 2;
  if (label.backdrop) {
    ctx.beginPath();
    ctx.roundRect(left, top, l.width, l.height, RADIUS);
    ctx.fillStyle = label.backdrop;
    ctx.fill();
  }
  if (label.lit) {
    // An outline is drawn outside the border box and follows its corners: a 2 px stroke centred 1 px out.
    const o = OUTLINE / 2;
    ctx.beginPath();
    ctx.roundRect(left - o, top - o, l.width + OUTLINE, l.height + OUTLINE, RADIUS + o);
    ctx.strokeStyle = label.lit;
    ctx.lineWidth = OUTLINE;
    ctx.stroke();
  }
  ctx.textBaseline = 'alphabetic';
  ctx.textAlign = 'left';
  for (const r of l.runs) {
    ctx.font = r.font;
    ctx.fillStyle = r.color ?? label.color;
    ctx.fillText(r.text, left + r.x, top + r.y);
  }
}

/** The ring round a dragged handle: a circle stroke whose outer edge is at ring.radius (a CSS border's outer edge). */
export function paintRing(ctx: Ctx2D, ring: RingDraw): void {
  const r = ring.radius - ring.width / 2;
  if (!(r > 0) || !(ring.width > 0)) return;
  ctx.beginPath();
  ctx.arc(ring.x, ring.y, r, 0, 2 * Math.PI);
  ctx.strokeStyle = ring.color;
  ctx.lineWidth = ring.width;
  ctx.stroke();
}
