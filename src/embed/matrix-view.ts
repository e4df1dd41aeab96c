// A live matrix: a bracketed grid of fixed-width cells built once; updates write textContent only (no re-typesetting),
// or, while its figure streams (a drag, Play), paint the cells' texts over the grid (painted-text.ts).
import { fmt, h } from './dom.ts';
import { baselineMark, PaintedBox, registerPaintable, type Paintable } from './painted-text.ts';

export interface MatrixViewOptions {
  /** Caption before the matrix, e.g. a node reading "R(θ, v) =". */
  caption?: Node | string;
  /** Accessible name ("R of theta and v, 4 by 4"). */
  label: string;
  rows: number;
  cols: number;
  digits?: number;
  /** Cell width in em of the matrix font (default: the theme's, 3.3 wide / 3 narrow). A cell is wider than this when
   * the font needs it for `widest`. */
  cellWidth?: number;
  /** The widest number the matrix can show, e.g. "−100.00" (default: "−0.00" with `digits` decimals). */
  widest?: string;
  /** Column heads shown under the matrix (e.g. ['t', 'u', 'v', '']), and the key each column lights. */
  colKeys?: readonly (string | null)[];
  /** Text under each column (default: its key), e.g. ['y × v'] for the key 'yxv'. */
  colHeads?: readonly (string | null)[];
  rowKeys?: readonly (string | null)[];
  /** Called with a key when the pointer enters a keyed column/row, with null when it leaves. */
  onHover?: (key: string | null) => void;
}

/** How wide `text` is in widths of "0" (CSS ch), erring wide: a digit is one, the minus sign 1.35 (DejaVu Sans draws
 * it 1.32 times as wide as "0"; Arial, Roboto and Segoe UI about 1), a point 0.5, anything else 1.2. */
export function cellChars(text: string): number {
  let n = 0;
  for (const c of text) n += c >= '0' && c <= '9' ? 1 : c === '−' || c === '-' ? 1.35 : c === '.' ? 0.5 : 1.2;
  return Math.round(n * 100) / 100;
}

export class MatrixView implements Paintable {
  readonly el: HTMLElement;
  private readonly cells: HTMLTableCellElement[] = [];
  private readonly textNodes: Text[] = [];
  private readonly nums: HTMLElement[] = [];
  private readonly painter: PaintedBox;
  private readonly texts: string[] = [];
  private readonly digits: number;
  private readonly opts: MatrixViewOptions;
  private readonly heads: HTMLElement[] = [];
  private lit: string | null = null;

  constructor(opts: MatrixViewOptions) {
    this.opts = opts;
    this.digits = opts.digits ?? 2;
    const table = h('table', { 'aria-label': opts.label });
    const body = h('tbody');
    for (let r = 0; r < opts.rows; r++) {
      const tr = h('tr');
      for (let c = 0; c < opts.cols; c++) {
        const text = document.createTextNode('');
        const num = h('span', { class: 'num' }, text);
        const td = h('td', { 'data-r': r, 'data-c': c }, num);
        this.textNodes.push(text);
        this.nums.push(num);
        const ck = opts.colKeys?.[c];
        const rk = opts.rowKeys?.[r];
        if (ck) td.dataset.ck = ck;
        if (rk) td.dataset.rk = rk;
        tr.append(td);
        this.cells.push(td);
        this.texts.push('');
      }
      body.append(tr);
    }
    table.append(body);
    // The whole grid is one box of a size fixed by CSS (--rows × --cols cells) and strictly contained: writing its
    // numbers re-lays out that box only. One such box per matrix, not one per cell: what the browser spends on each
    // contained box it re-lays out grows with the page (about 0.35 ms each on the chapter page; 48 cells: 11–19 ms).
    const grid = h('span', { class: 'matrix' }, table);
    grid.style.setProperty('--rows', String(opts.rows));
    const sizeCells = (el: HTMLElement) => {
      el.style.setProperty('--cols', String(opts.cols));
      el.style.setProperty('--cell-ch', String(cellChars(opts.widest ?? `−${(0).toFixed(this.digits)}`)));
      if (opts.cellWidth) el.style.setProperty('--cell-w', `${opts.cellWidth}em`);
    };
    sizeCells(grid);
    const mark = baselineMark();
    this.nums[0]?.append(mark);
    this.painter = new PaintedBox(grid, () => this.nums, mark);
    registerPaintable(grid, this);
    const bracket = h('span', { class: 'bracket' }, grid);
    const stack = h('span', { class: 'matrix-stack' }, bracket);
    if (opts.colKeys?.some((k) => k)) {
      const heads = h('span', { class: 'matrix-heads', 'aria-hidden': 'true' });
      sizeCells(heads);
      for (let c = 0; c < opts.cols; c++) {
        const k = opts.colKeys[c];
        const text = opts.colHeads?.[c] ?? k;
        const th = h('span', k ? { 'data-ck': k, class: `head key-${k}` } : { class: 'head' }, text ? h('b', {}, text) : '');
        heads.append(th);
        this.heads.push(th);
      }
      stack.append(heads);
    }
    this.el = h('div', { class: 'matrix-wrap' }, opts.caption ? h('span', { class: 'matrix-caption' }, opts.caption) : null, stack);
    if (opts.onHover) {
      const hover = opts.onHover;
      stack.addEventListener('pointerover', (e) => {
        const cell = (e.target as Element).closest('td') as HTMLElement | null;
        const key = cell?.dataset.ck ?? cell?.dataset.rk ?? null;
        if (key !== this.lit) hover(key);
      });
      stack.addEventListener('pointerleave', () => hover(null));
    }
  }

  /** Writes the row-major values; only changed texts touch the DOM (or, while painted, the canvas). */
  update(values: ArrayLike<number>): void {
    const n = this.cells.length;
    const painting = this.painter.painting;
    let changed: number[] | null = null;
    for (let i = 0; i < n; i++) {
      const s = fmt(values[i], this.digits);
      if (s !== this.texts[i]) {
        this.texts[i] = s;
        if (painting) (changed ??= []).push(i);
        else this.textNodes[i].nodeValue = s;
      }
    }
    if (changed) this.painter.draw(this.texts, changed);
  }

  beginPaint(): boolean {
    return this.painter.begin(this.texts);
  }

  endPaint(): void {
    this.painter.end(() => {
      for (let i = 0; i < this.texts.length; i++) if (this.textNodes[i].nodeValue !== this.texts[i]) this.textNodes[i].nodeValue = this.texts[i];
    });
  }

  /** Lights the cells of one column or row key (a hover elsewhere, e.g. on an arrow in the 3-D view). */
  highlight(key: string | null): void {
    if (key === this.lit) return;
    this.lit = key;
    for (const c of this.cells) c.classList.toggle('lit', key !== null && (c.dataset.ck === key || c.dataset.rk === key));
    for (const th of this.heads) th.classList.toggle('lit', key !== null && th.dataset.ck === key);
  }

  /** Dims the whole matrix (a step not yet reached). */
  setDim(dim: boolean): void {
    this.el.classList.toggle('dim', dim);
  }
}
