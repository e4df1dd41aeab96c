// embed.html: one figure, full-bleed, from the hash (#figure=arbitrary-axis&axis=1,1,0&angle=30); talks to its parent
// by postMessage: posts tg:resize (and Canvas's lti.frameResize) and tg:state, accepts tg:set-state, ignores the rest.
import { defineTgFigure } from './define.ts';
import type { TgFigure } from './element.ts';
import { FIGURE_NAMES } from './figure-names.ts';
import { parseHash } from './hash.ts';

defineTgFigure();

const root = document.getElementById('figure-root') ?? document.body;
let figure: TgFigure | null = null;
let figureName: string | null = null;

function post(message: unknown): void {
  if (window.parent === window) return;
  try {
    window.parent.postMessage(message, '*'); // framing is the point: any course site may embed us; we send no secrets
  } catch {
    /* a detached parent */
  }
}

function showPageError(text: string): void {
  let p = document.querySelector<HTMLElement>('.embed-error');
  if (!p) {
    p = document.createElement('p');
    p.className = 'embed-error';
    p.setAttribute('role', 'alert');
    root.before(p);
  }
  p.textContent = text; // text only, never markup from the hash
}

function mount(name: string, theme: string | null): TgFigure {
  const el = document.createElement('tg-figure');
  el.setAttribute('name', name);
  if (theme) el.setAttribute('theme', theme);
  el.addEventListener('change', (e) => {
    post({ type: 'tg:state', figure: name, state: (e as CustomEvent).detail });
  });
  root.replaceChildren(el);
  return el;
}

function applyHash(): void {
  const parsed = parseHash(location.hash);
  const theme = /(?:^|[#&])theme=(light|dark|auto)(?:&|$)/.exec(location.hash)?.[1] ?? null;
  const partial = { ...parsed.partial };
  delete partial.theme;
  const name = parsed.figure ?? (figureName ?? 'arbitrary-axis');
  if (!parsed.ok) showPageError(`${parsed.message} Showing ${parsed.figure ? 'the default state' : `the “${name}” figure`} instead. Figures: ${FIGURE_NAMES.join(', ')}.`);
  else document.querySelector('.embed-error')?.remove();
  if (!figure || name !== figureName) {
    figure = mount(name, theme);
    figureName = name;
    document.title = `${figure.schemaInfo?.title ?? name} — 3-D Transformational Geometry`;
  } else if (theme) figure.setAttribute('theme', theme);
  if (parsed.ok || parsed.figure) {
    // Field by field, so one hostile value is refused (with the figure's visible message) and the rest still apply.
    const refused: [string, string][] = [];
    for (const [key, value] of Object.entries(partial)) if (!figure.setState({ [key]: value })) refused.push([key, value]);
    // A later good field clears the figure's message; ask again for the refused ones so their message is what shows.
    if (refused.length) figure.setState(Object.fromEntries(refused));
  }
}

addEventListener('hashchange', applyHash);
applyHash();

// This page always shows a figure at once, so fetch and evaluate three.js and the scene runtime now, alongside the
// figure's own module, rather than after it (the element imports the same chunk when it mounts the 3-D view).
if ((figure as TgFigure | null)?.built) void import('../scenes/runtime.ts').catch(() => {}); // (set by applyHash)

// Height → parent (our own protocol and Canvas LMS's), whenever the document's size changes. The content's height, not
// scrollHeight (which is never less than the frame's own height, so a frame could grow but never shrink).
let lastHeight = 0;
new ResizeObserver(() => {
  const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
  if (height === lastHeight) return;
  lastHeight = height;
  post({ type: 'tg:resize', height });
  post({ subject: 'lti.frameResize', height });
}).observe(document.documentElement);

// Messages from the parent: only { type: 'tg:set-state', state: {…} } is understood; anything else is ignored.
addEventListener('message', (event: MessageEvent) => {
  if (event.source !== window.parent || window.parent === window) return; // only the page that frames us
  const data: unknown = event.data;
  if (!data || typeof data !== 'object' || (data as { type?: unknown }).type !== 'tg:set-state') return;
  const state = (data as { state?: unknown }).state;
  if (!figure) return;
  const ok = figure.setState(state);
  if (!ok) post({ type: 'tg:state-refused', figure: figureName, state: figure.state });
});
