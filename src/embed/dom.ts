// Tiny DOM helpers for figure panels: build elements from data without innerHTML, plus the standard controls.
import { baselineMark, PaintedBox, registerPaintable } from './painted-text.ts';

type Attrs = Record<string, string | number | boolean | null | undefined>;
type Child = Node | string | null | undefined | false;

/** h('span', { class: 'x' }, 'text', other) — attributes are set with setAttribute, text with text nodes. */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === null || v === undefined || v === false) continue;
    el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

/** Math-ish text: `mathText('R(θ, v)ᵀ')` in italic serif; letters in `bold` are upright bold (vectors). */
export function math(text: string, bold: readonly string[] = []): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const part of text.split(/(\b[a-z]\b)/)) {
    if (bold.includes(part)) el.append(h('b', {}, part));
    else el.append(part);
  }
  return el;
}

export interface SliderOptions {
  label: Node | string;
  min: number;
  max: number;
  step: number;
  value: number;
  /** Text shown beside the slider and used as aria-valuetext. */
  format: (x: number) => string;
  onInput: (x: number) => void;
}

export interface Slider {
  el: HTMLElement;
  input: HTMLInputElement;
  set(x: number): void;
}

/** A labelled range input with a fixed-width readout (no layout shift as the value changes). */
export function slider(o: SliderOptions): Slider {
  const input = h('input', { type: 'range', min: o.min, max: o.max, step: o.step, value: o.value });
  const out = h('output', { class: 'readout' }, o.format(o.value));
  const el = h('label', { class: 'slider' }, h('span', { class: 'slider-label' }, o.label), input, out);
  let last = o.value;
  input.addEventListener('input', () => o.onInput(Number(input.value)));
  const set = (x: number) => {
    if (x === last) return;
    last = x;
    const text = o.format(x);
    if (Number(input.value) !== x) input.value = String(x);
    if (out.textContent !== text) out.textContent = text;
    input.setAttribute('aria-valuetext', text);
  };
  input.setAttribute('aria-valuetext', o.format(o.value));
  return { el, input, set };
}

/** A slider for an angle kept in radians, shown and stepped in whole degrees from −180° to 180°. */
export interface DegreeSlider {
  el: HTMLElement;
  input: HTMLInputElement;
  /** Shows `rad` (rounded to a whole degree); writes nothing when that degree is already shown. */
  set(rad: number): void;
}

/** `degreeSlider('θ', state.angle, (angle) => ctx.setState({ angle }))`; a string label is set in italic serif. */
export function degreeSlider(label: Node | string, rad: number, onInput: (rad: number) => void): DegreeSlider {
  const toDeg = (r: number) => Math.round((r * 180) / Math.PI);
  const s = slider({
    label: typeof label === 'string' ? h('span', { class: 'm' }, label) : label,
    min: -180,
    max: 180,
    step: 1,
    value: toDeg(rad),
    format: (x) => `${fmt(x, 0)}°`,
    onInput: (x) => onInput((x * Math.PI) / 180),
  });
  return { el: s.el, input: s.input, set: (r) => s.set(toDeg(r)) };
}

export interface Toggle {
  el: HTMLButtonElement;
  set(on: boolean): void;
}

/** A button with aria-pressed; its text swaps between the two labels (both reserved so its width is fixed). */
export function toggle(offText: string, onText: string, onChange: (on: boolean) => void): Toggle {
  const el = h('button', { type: 'button', class: 'toggle', 'aria-pressed': 'false', 'data-off': offText, 'data-on': onText }, offText);
  let on = false;
  el.addEventListener('click', () => onChange(!on));
  return {
    el,
    set(v) {
      if (v === on) return;
      on = v;
      el.setAttribute('aria-pressed', String(v));
      el.textContent = v ? onText : offText;
    },
  };
}

export interface Segmented<V extends string | number> {
  el: HTMLElement;
  set(v: V): void;
}

/** A row of radio-like buttons (a step chooser, an axis chooser). */
export function segmented<V extends string | number>(label: string, options: readonly { value: V; text: Node | string; title?: string }[], onChange: (v: V) => void): Segmented<V> {
  const el = h('div', { class: 'segmented', role: 'radiogroup', 'aria-label': label });
  const buttons = options.map((o) => {
    const b = h('button', { type: 'button', role: 'radio', 'aria-checked': 'false', title: o.title }, o.text);
    b.addEventListener('click', () => onChange(o.value));
    b.addEventListener('keydown', (e) => {
      const i = options.indexOf(o);
      const j = e.key === 'ArrowRight' || e.key === 'ArrowDown' ? i + 1 : e.key === 'ArrowLeft' || e.key === 'ArrowUp' ? i - 1 : -2;
      if (j === -2) return;
      e.preventDefault();
      e.stopPropagation();
      const k = (j + options.length) % options.length;
      onChange(options[k].value);
      buttons[k].focus();
    });
    el.append(b);
    return b;
  });
  let current: V | undefined;
  return {
    el,
    set(v) {
      if (v === current) return;
      current = v;
      options.forEach((o, i) => {
        const on = o.value === v;
        buttons[i].setAttribute('aria-checked', String(on));
        buttons[i].tabIndex = on ? 0 : -1;
      });
    },
  };
}

/**
 * A text span written only when its text changes. Give `width` (CSS, e.g. '6em') for a number that changes while
 * dragging: it then becomes a fixed-size, strictly contained box, so writing it re-lays out nothing else.
 */
export function liveText(cls = '', width?: string): { el: HTMLElement; set(text: string): void } {
  const text = document.createTextNode('');
  const el = h('span', { class: width ? `${cls} fixed` : cls }, text);
  let last = '';
  // A fixed-width text can be painted while its figure streams (painted-text.ts).
  const mark = width ? baselineMark() : null;
  if (mark) el.append(mark);
  const write = () => {
    if (text.parentNode !== el) el.replaceChildren(...(mark ? [text, mark] : [text])); // someone wrote el.textContent directly
    if (text.nodeValue !== last) text.nodeValue = last;
  };
  const painter = mark ? new PaintedBox(el, () => [el], mark) : null;
  if (width) el.style.width = width;
  if (painter) {
    registerPaintable(el, { beginPaint: () => painter.begin([last]), endPaint: () => painter.end(write) });
  }
  return {
    el,
    set(t) {
      if (t === last) return;
      last = t;
      if (painter?.painting) painter.draw([t], [0]);
      else write();
    },
  };
}

/** A check: its parts with one space between each (.check is inline text, not a flex row). */
export function check(...parts: Child[]): HTMLElement {
  const el = h('span', { class: 'check' });
  let first = true;
  for (const p of parts) {
    if (p === null || p === undefined || p === false) continue;
    if (!first) el.append(' ');
    el.append(p);
    first = false;
  }
  return el;
}

/** A live ✓ / ✗ mark (class `yes` or `no`); `null` blanks it. Writes the DOM only when the verdict changes. */
export function liveMark(): { el: HTMLElement; set(ok: boolean | null): void } {
  const t = liveText('yes');
  let last: boolean | null | undefined;
  return {
    el: t.el,
    set(ok) {
      if (ok === last) return;
      last = ok;
      t.set(ok === null ? '' : ok ? '✓' : '✗');
      t.el.className = ok === false ? 'no' : 'yes';
    },
  };
}

/** Fixed-width number text: sign always reserved, U+2212 minus, no "−0.00". */
export function fmt(x: number, digits = 2): string {
  let s = x.toFixed(digits);
  if (Number(s) === 0) s = (0).toFixed(digits);
  return s.startsWith('-') ? `−${s.slice(1)}` : s;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** A small number as a reader wants it: "0", "0.25", or "2.2 × 10⁻¹⁶" below 0.005 (two significant digits, so a
 * rounding error shows as what it is). toExponential does the rounding: 9.96 × 10⁻¹¹ is "1.0 × 10⁻¹⁰", not "10.0 × 10⁻¹¹". */
export function fmtSmall(x: number): string {
  if (x === 0) return '0';
  if (!Number.isFinite(x) || Math.abs(x) >= 5e-3) return fmt(x);
  const [mantissa, exponent] = Math.abs(x).toExponential(1).split('e') as [string, string];
  const power = [...exponent.slice(1)].map((c) => SUPERSCRIPT[Number(c)]).join('');
  return `${x < 0 ? '−' : ''}${mantissa} × 10⁻${power}`;
}

/** Degrees text for an angle in radians: "60°". */
export function fmtDeg(rad: number, digits = 0): string {
  return `${fmt((rad * 180) / Math.PI, digits)}°`;
}
