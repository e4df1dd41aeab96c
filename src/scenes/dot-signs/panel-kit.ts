// Panel pieces shared by the three vector figures (dot-signs, dot-shadow, cross): DOM only, no three.
import { fmt, h, liveText } from '../../embed/dom.ts';
import type { Vec3 } from '../../math/index.ts';

/** Styles for the vector panels (the shadow root keeps them inside this figure; names are prefixed `vx-`). */
const CSS = `
.vx-eqs { display: flex; flex-wrap: wrap; gap: 0.45rem; align-items: stretch; margin: 0.3rem 0; }
.vx-box { border: 1px solid var(--border); border-radius: 6px; padding: 0.3em 0.6em; display: flex; flex-direction: column;
  justify-content: center; gap: 0.15em; min-width: 0; }
.vx-box.vx-wide { flex: 1 1 17em; }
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
@container fig (max-width: 559px) {
  .vx-box.vx-wide { flex-basis: 100%; }
}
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

/** A ✓ / ✗ mark. */
export function mark(): { el: HTMLElement; set(ok: boolean): void } {
  const t = liveText('yes');
  let last: boolean | null = null;
  return {
    el: t.el,
    set(ok) {
      if (ok === last) return;
      last = ok;
      t.set(ok ? '✓' : '✗');
      t.el.className = ok ? 'yes' : 'no';
    },
  };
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

/** A plain button. */
export function button(text: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = h('button', { type: 'button', title }, text);
  b.addEventListener('click', onClick);
  return b;
}
