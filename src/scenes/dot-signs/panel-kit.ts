// Panel pieces shared by the three vector figures (dot-signs, dot-shadow, cross): DOM only, no three.
import { fmt, h, liveText } from '../../embed/dom.ts';
import type { Vec3 } from '../../math/index.ts';

/** Styles for the vector panels (the shadow root keeps them inside this figure; names are prefixed `vx-`). */
const CSS = `
.vx-eqs { display: flex; flex-wrap: wrap; gap: 7.2px; align-items: stretch; margin: 4.8px 0; } /* px, not rem: rem is the HOST page's root size */
.vx-box { border: 1px solid var(--border); border-radius: 6px; padding: 0.3em 0.6em; display: flex; flex-direction: column;
  justify-content: center; gap: 0.15em; min-width: 0; }
.vx-box.vx-wide { flex: 1 1 13em; }
.vx-col { display: flex; flex-direction: column; gap: 7.2px; flex: 1 1 16em; min-width: 0; }
.vx-col > .vx-box { flex: 0 0 auto; }
.vx-t { white-space: nowrap; }
.vx-eqno { color: var(--muted); font-size: 0.78em; letter-spacing: 0.01em; }
.vx-line { font-variant-numeric: tabular-nums; }
.vx-num { display: inline-block; text-align: end; font-variant-numeric: tabular-nums; }
.vx-big { font-weight: 700; font-size: 1.08em; }
.vx-sign { display: inline-flex; flex-wrap: wrap; align-items: baseline; gap: 0 0.45em; font-weight: 700; padding: 0.15em 0.7em;
  border-radius: 1em; border: 2px solid currentColor; }
.vx-sign .vx-word { font-size: 1.1em; }
.vx-wrap { display: inline; white-space: normal; }
.vx-sign .vx-why { font-weight: 400; color: var(--fg); }
.vx-ok { color: var(--ok); } .vx-warn { color: var(--warn); } .vx-accent { color: var(--accent); } .vx-muted { color: var(--muted); }
.key-a { color: var(--a); } .key-b { color: var(--b); } .key-c { color: var(--c); } .key-ab { color: var(--c); } .key-p { color: var(--v); }
.vx-group { display: inline-flex; flex-wrap: wrap; gap: 0.3em; align-items: center; }
.vx-group > .vx-muted { font-size: 0.85em; margin-right: 0.1em; }
.vx-hint { color: var(--muted); font-size: 0.85em; }
button:disabled { opacity: 0.45; cursor: default; border-color: var(--border); }
.vx-table { display: inline-grid; column-gap: 0.4em; row-gap: 0.02em; align-items: baseline; font-variant-numeric: tabular-nums;
  justify-content: start; }
.vx-table .vx-h { font: italic 700 1em/1.3 Georgia, "Times New Roman", serif; text-align: end; white-space: nowrap; border-radius: 3px; padding: 0 0.15em; }
.vx-table .vx-h b { font-style: normal; }
.vx-table .vx-rl { color: var(--muted); font-style: italic; font-family: Georgia, serif; }
.vx-table .vx-c { text-align: end; min-width: 3.1em; border-radius: 3px; padding: 0 0.15em; }
.vx-table .vx-op { color: var(--muted); text-align: center; }
.vx-table .vx-foot { border-top: 1.5px solid var(--fg); padding-top: 0.1em; font-weight: 700; }
.vx-table .vx-footl { text-align: end; padding-top: 0.1em; }
.vx-table .lit { background: color-mix(in srgb, var(--highlight) 45%, transparent); }
.fig[data-theme="dark"] .vx-table .lit { background: color-mix(in srgb, var(--highlight) 18%, transparent); } /* AA for a, b, fg on it */
`;

export function styleElement(): HTMLStyleElement {
  return h('style', {}, CSS);
}

export const fmtVec = (v: Vec3, digits = 2): string => `(${fmt(v[0], digits)}, ${fmt(v[1], digits)}, ${fmt(v[2], digits)})`;

/** Math text: strings are italic serif, ['a'] is a bold vector name, ['a', 'key-a'] a coloured one; nodes go in as is. */
export function m(...parts: (string | Node | [string] | [string, string])[]): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const p of parts) {
    if (typeof p === 'string' || p instanceof Node) el.append(p);
    else el.append(h('b', p[1] ? { class: p[1] } : {}, p[0]));
  }
  return el;
}

/** A live number of fixed minimum width. */
export function num(width = 3.2): { el: HTMLElement; set(text: string): void } {
  const t = liveText('vx-num');
  t.el.style.minWidth = `${width}em`;
  return t;
}

/** A boxed equation: a small "(6.8) words" head over one or more lines. */
export function box(eqno: string, ...lines: Node[]): HTMLElement {
  return h('div', { class: 'vx-box' }, h('span', { class: 'vx-eqno' }, eqno), ...lines.map((l) => h('div', { class: 'vx-line' }, l)));
}

/** Sets an element's class to `base` + one colour class, only on change. */
export function classSetter(el: HTMLElement, base: string): (cls: string) => void {
  let last = '';
  return (cls) => {
    if (cls === last) return;
    last = cls;
    el.className = `${base} ${cls}`;
  };
}

/** Children kept on one line (an equation's term): lines break only between terms. */
export function t(...children: (Node | string)[]): HTMLElement {
  return h('span', { class: 'vx-t' }, ...children);
}

export interface TableColumn {
  /** A column of numbers, with its head (a vector's name) and hover key; or an operator column ('×', '='). */
  head?: Node | string;
  key?: string;
  op?: string;
}

/**
 * A small table of vectors by component: a row-label column (x, y, z), then the columns, optionally a footer cell
 * under the last column (e.g. the sum a · b). Built once; `set` writes only changed texts.
 */
export class VectorTable {
  readonly el: HTMLElement;
  private readonly cols: ({ set(text: string): void; el: HTMLElement }[] | null)[] = [];
  private readonly keyed: { key: string; els: HTMLElement[] }[] = [];
  private readonly foot: { set(text: string): void; el: HTMLElement } | null;

  constructor(label: string, columns: readonly TableColumn[], opts: { footLabel?: Node; onHover?: (key: string | null) => void } = {}) {
    const n = columns.length + 1;
    this.el = h('div', { class: 'vx-table', role: 'table', 'aria-label': label });
    this.el.style.gridTemplateColumns = `repeat(${n}, auto)`;
    // Rows are `display: contents` (the grid lays out their cells) so the table keeps its ARIA row structure.
    const row = () => {
      const r = h('div', { role: 'row' });
      r.style.display = 'contents';
      this.el.append(r);
      return r;
    };
    const headRow = row();
    const heads: HTMLElement[] = [h('span', { class: 'vx-h', role: 'columnheader' }, h('span', { class: 'sr-only' }, 'component'))];
    columns.forEach((c) => heads.push(h('span', c.op === undefined ? { class: 'vx-h', role: 'columnheader' } : { class: 'vx-h', 'aria-hidden': 'true' }, c.head ?? '')));
    headRow.append(...heads);
    const perCol: HTMLElement[][] = columns.map((_, i) => [heads[i + 1]]);
    columns.forEach((c) => this.cols.push(c.op === undefined ? [] : null));
    ['x', 'y', 'z'].forEach((axis) => {
      const r = row();
      r.append(h('span', { class: 'vx-rl', role: 'rowheader' }, axis));
      columns.forEach((c, i) => {
        if (c.op !== undefined) {
          r.append(h('span', { class: 'vx-op', 'aria-hidden': 'true' }, c.op));
          return;
        }
        const t = liveText('vx-c');
        t.el.setAttribute('role', 'cell');
        this.cols[i]!.push(t);
        perCol[i].push(t.el);
        r.append(t.el);
      });
    });
    if (opts.footLabel) {
      const lab = h('span', { class: 'vx-footl', role: 'rowheader' }, opts.footLabel);
      lab.style.gridColumn = `1 / ${n}`;
      const f = liveText('vx-c vx-foot');
      f.el.setAttribute('role', 'cell');
      row().append(lab, f.el);
      this.foot = f;
    } else this.foot = null;
    columns.forEach((c, i) => {
      if (c.key) this.keyed.push({ key: c.key, els: perCol[i] });
    });
    if (opts.onHover) {
      const hover = opts.onHover;
      for (const k of this.keyed) for (const el of k.els) el.addEventListener('pointerenter', () => hover(k.key));
      this.el.addEventListener('pointerleave', () => hover(null));
    }
  }

  /** Writes column `i` (counting number and operator columns alike) from a vector. */
  set(i: number, v: Vec3, digits = 2): void {
    const col = this.cols[i];
    if (!col) return;
    for (let r = 0; r < 3; r++) col[r].set(fmt(v[r], digits));
  }

  setFoot(text: string): void {
    this.foot?.set(text);
  }

  highlight(key: string | null): void {
    for (const k of this.keyed) for (const el of k.els) el.classList.toggle('lit', k.key === key);
  }
}

/** A plain button. */
export function button(text: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = h('button', { type: 'button', title }, text);
  b.addEventListener('click', onClick);
  return b;
}
