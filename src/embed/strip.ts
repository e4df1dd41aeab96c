// The message strip under a figure's 3-D view: its hint, a notice (why there is no 3-D view) or an alert (a refused
// state). It is two lines high whatever it says, so nothing below the figure moves when a message comes or goes.
// A message longer than two lines (on a phone a hint takes three or four, a refusal three) gets a "more" button at
// the strip's end: pressed, the strip opens to show all of it (the reader asked, so what moves is theirs to move),
// and "less" closes it. A new message closes it again. Screen readers get the whole text either way: the clamp is
// only visual, and the button sits outside the live region, so it is never announced with the message.
import { h } from './dom.ts';

export type StripKind = 'hint' | 'notice' | 'alert';

export class MessageStrip {
  /** The box: the strip and its button. */
  readonly el: HTMLElement;
  /** The live region (role status, or alert while an alert shows). */
  readonly strip: HTMLElement;
  private readonly msg: HTMLElement;
  private readonly more: HTMLButtonElement;
  private readonly resize: ResizeObserver | null;
  private checkQueued = 0;
  private shown: StripKind = 'hint';

  constructor() {
    this.msg = h('span', { class: 'msg' });
    this.strip = h('div', { class: 'strip', role: 'status' }, this.msg);
    this.more = h('button', { type: 'button', class: 'more', 'aria-expanded': 'false', hidden: true }, 'more');
    this.more.addEventListener('click', () => this.setOpen(!this.isOpen));
    this.el = h('div', { class: 'strip-box' }, this.strip, this.more);
    // A new width can make the message fit, or stop fitting.
    this.resize = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.check()) : null;
    this.resize?.observe(this.el);
  }

  /** Shows a message of a kind ('' for none); an alert is a role="alert" region, anything else role="status". */
  show(text: string, kind: StripKind): void {
    this.shown = kind;
    this.strip.className = kind === 'hint' ? 'strip' : `strip ${kind}`;
    this.strip.setAttribute('role', kind === 'alert' ? 'alert' : 'status');
    if (this.msg.textContent !== text) this.msg.textContent = text;
    this.strip.title = text;
    this.setOpen(false);
    this.queueCheck();
  }

  /** What it shows now (kept, not read back from the DOM: every change of state, each pointer move of a drag, asks). */
  get kind(): StripKind {
    return this.shown;
  }

  get isOpen(): boolean {
    return this.el.classList.contains('open');
  }

  private setOpen(open: boolean): void {
    if (open === this.isOpen) return;
    this.el.classList.toggle('open', open);
    this.more.setAttribute('aria-expanded', String(open));
    this.more.textContent = open ? 'less' : 'more';
  }

  /** After the next layout (no layout forced now): whether the message overflows its two lines. */
  private queueCheck(): void {
    if (this.checkQueued || typeof requestAnimationFrame !== 'function') return;
    this.checkQueued = requestAnimationFrame(() => {
      this.checkQueued = 0;
      this.check();
    });
  }

  /** Shows the button when the message does not fit (measured closed, with the button's room kept). */
  private check(): void {
    if (this.isOpen) return; // open, it shows everything, and "less" stays
    const text = this.msg.textContent ?? '';
    const over = text !== '' && this.msg.scrollHeight > this.msg.clientHeight + 1;
    if (over !== !this.more.hidden) {
      this.more.hidden = !over;
      this.el.classList.toggle('overflows', over);
    }
  }
}
