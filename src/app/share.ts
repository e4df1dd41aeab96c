// The Share control: a "Share" button beside each figure's caption opens one dialog with the figure's current state as
// a link to the chapter, an iframe snippet and a script-tag snippet, each with Copy. All URLs are absolute and derived
// from where the page is served (any sub-path). The state is serialized by src/embed/hash.ts and the element's own
// field formatter; every string goes in through textContent / value / setAttribute, never innerHTML.
import { h } from '../embed/dom.ts';
import { formatHash } from '../embed/hash.ts';
import { formatField, type AnyState, type Schema } from '../embed/schema.ts';

interface ShareableFigure extends HTMLElement {
  readonly state: AnyState;
  readonly schemaInfo: Schema | null;
}

export interface ShareSnippets {
  link: string;
  iframe: string;
  script: string;
}

/** Attribute-value text for HTML we hand to people (their editor pastes it as-is). */
const attr = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The absolute URL of the folder the chapter is served from (ends in '/'): https://host/course/book/ */
export function siteBase(href = location.href): string {
  return new URL('./', href).href;
}

/** The three things the dialog offers, for one figure's schema and state, on a site whose folder is `base`. */
export function shareSnippets(schema: Schema, state: AnyState, base: string, page = base): ShareSnippets {
  const hash = formatHash(schema, state);
  const pageUrl = new URL(page);
  pageUrl.search = '';
  pageUrl.hash = hash;
  const title = `Interactive figure: ${schema.title}`;
  const iframeSrc = new URL(`embed.html#${hash}`, base).href;
  const iframe =
    `<iframe src="${attr(iframeSrc)}" title="${attr(title)}" width="100%" height="620" style="border:0" ` +
    `loading="lazy" allow="clipboard-write"></iframe>`;
  // The element's attributes: only the fields that differ from the figure's defaults, as the element writes them.
  let attrs = ` name="${attr(schema.name)}"`;
  for (const [key, f] of Object.entries(schema.fields)) {
    if (sameValue(state[key], schema.defaults[key])) continue;
    attrs += ` ${key}="${attr(formatField(f, state[key]))}"`;
  }
  const script = `<script type="module" src="${attr(new URL('embed/tg-embed.js', base).href)}"></script>\n<tg-figure${attrs}></tg-figure>`;
  return { link: pageUrl.href, iframe, script };
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) < 1e-9);
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) < 1e-9;
  return a === b;
}

// ── the dialog ─────────────────────────────────────────────────────────────────────────────────────────────────

interface Field {
  control: HTMLInputElement | HTMLTextAreaElement;
}

let dialog: HTMLDialogElement | null = null;
let titleEl: HTMLElement;
let statusEl: HTMLElement;
let fields: Record<keyof ShareSnippets, Field>;
let opener: HTMLElement | null = null;
let statusTimer = 0;

function announce(text: string): void {
  clearTimeout(statusTimer);
  // Cleared first so the same words ("Copied") are announced again on a second copy.
  statusEl.textContent = '';
  statusTimer = window.setTimeout(() => {
    statusEl.textContent = text;
    statusTimer = window.setTimeout(() => (statusEl.textContent = ''), 5000);
  }, 60);
}

/** navigator.clipboard first; when it is missing or refused, select the text and use the old copy command. */
async function copy(control: HTMLInputElement | HTMLTextAreaElement, label: string): Promise<void> {
  const text = control.value;
  try {
    if (!navigator.clipboard?.writeText) throw new Error('no async clipboard');
    await navigator.clipboard.writeText(text);
    announce(`Copied the ${label}.`);
    return;
  } catch {
    // fall through to the selection fallback
  }
  control.focus();
  control.select();
  let ok = false;
  try {
    ok = document.execCommand('copy');
  } catch {
    ok = false;
  }
  announce(ok ? `Copied the ${label}.` : `Could not copy automatically: the ${label} is selected, press Ctrl+C (or ⌘C) to copy it.`);
}

function buildField(key: keyof ShareSnippets, label: string, help: string, multiline: boolean): HTMLElement {
  const id = `share-${key}`;
  const control = multiline
    ? h('textarea', { id, class: 'share-code', readonly: true, rows: key === 'script' ? 4 : 5, spellcheck: 'false', 'aria-describedby': `${id}-help` })
    : h('input', { id, class: 'share-code', type: 'text', readonly: true, spellcheck: 'false', 'aria-describedby': `${id}-help` });
  control.addEventListener('focus', () => control.select());
  const button = h('button', { type: 'button', class: 'share-copy' }, 'Copy');
  button.setAttribute('aria-label', `Copy the ${label.toLowerCase()}`);
  button.addEventListener('click', () => void copy(control, label.toLowerCase()));
  fields[key] = { control };
  return h(
    'div',
    { class: 'share-field' },
    h('label', { for: id, class: 'share-label' }, label),
    h('p', { id: `${id}-help`, class: 'share-help' }, help),
    h('div', { class: 'share-row' }, control, button),
  );
}

function ensureDialog(): HTMLDialogElement {
  if (dialog) return dialog;
  fields = {} as Record<keyof ShareSnippets, Field>;
  titleEl = h('h2', { id: 'share-title', class: 'share-title' });
  statusEl = h('p', { class: 'share-status', role: 'status', 'aria-live': 'polite', 'aria-atomic': 'true' });
  const close = h('button', { type: 'button', class: 'share-close' }, 'Close');
  const body = h(
    'div',
    { class: 'share-body' },
    h('div', { class: 'share-head' }, titleEl, close),
    h('p', { class: 'share-intro' }, 'Each of these opens the figure as it is now. Paste the link anywhere; paste a snippet into a course page’s HTML.'),
    buildField('link', 'Link', 'The chapter, scrolled to this figure, with its current state.', false),
    buildField('iframe', 'Embed code (iframe)', 'For pages that allow only iframes (Canvas, Moodle, most LMS pages). It reports its height to the page (tg:resize, and lti.frameResize for Canvas).', true),
    buildField('script', 'Embed code (script tag)', 'For pages that allow scripts: all figures on the page share one 3-D renderer. theme="light", "dark" or "auto" (the default) sets the colours.', true),
    statusEl,
  );
  dialog = h('dialog', { class: 'share-dialog', 'aria-labelledby': 'share-title' }, body);
  close.addEventListener('click', () => dialog!.close());
  // A click on the backdrop (outside the body box) closes it too.
  dialog.addEventListener('click', (e) => {
    if (e.target === dialog) dialog!.close();
  });
  dialog.addEventListener('close', () => {
    statusEl.textContent = '';
    const back = opener;
    opener = null;
    if (back?.isConnected) back.focus();
  });
  document.body.append(dialog);
  return dialog;
}

/** Opens the dialog for one figure, filled with its state right now. */
export function openShare(figure: ShareableFigure, from: HTMLElement | null = null): void {
  const schema = figure.schemaInfo;
  if (!schema) return;
  const d = ensureDialog();
  const s = shareSnippets(schema, figure.state, siteBase(), location.href);
  titleEl.textContent = `Share “${schema.title}”`;
  fields.link.control.value = s.link;
  fields.iframe.control.value = s.iframe;
  fields.script.control.value = s.script;
  opener = from;
  if (!d.open) d.showModal();
  fields.link.control.focus();
}

/** Adds a Share button to every figure's caption on the chapter page. */
export function initShare(): void {
  if (typeof HTMLDialogElement !== 'function') return; // very old browsers: no dialog, no button
  for (const fig of document.querySelectorAll<HTMLElement>('figure.figure')) {
    const el = fig.querySelector<ShareableFigure>('tg-figure[name]');
    const caption = fig.querySelector('figcaption');
    if (!el || !caption || caption.querySelector('.share-open')) continue;
    const button = h('button', { type: 'button', class: 'share-open', 'aria-haspopup': 'dialog' }, 'Share');
    // "Share" first, so the spoken name starts with the visible word.
    button.setAttribute('aria-label', `Share this figure (${el.getAttribute('name')})`);
    button.addEventListener('click', () => {
      if ('schemaInfo' in el) openShare(el, button);
      else customElements.whenDefined('tg-figure').then(() => openShare(el, button), () => {});
    });
    caption.prepend(button);
  }
  // Once the element is defined, the buttons name their figure by title.
  customElements.whenDefined('tg-figure').then(() => {
    for (const b of document.querySelectorAll<HTMLButtonElement>('figure.figure .share-open')) {
      const title = b.closest('figure')?.querySelector<ShareableFigure>('tg-figure')?.schemaInfo?.title;
      if (title) b.setAttribute('aria-label', `Share this figure: ${title}`);
    }
  }, () => {});
}
