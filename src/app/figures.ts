// Step cards and try-links drive the figures: setState on the <tg-figure>, queued until the element is defined.
interface FigureElement extends HTMLElement {
  setState?: (partial: Record<string, unknown>) => unknown;
  readonly state?: Readonly<Record<string, unknown>>;
}

const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)');

function figureNamed(name: string | undefined): FigureElement | null {
  return name ? document.querySelector<FigureElement>(`tg-figure[name="${CSS.escape(name)}"]`) : null;
}

/** Runs `run` now if the element has upgraded, or once `tg-figure` is defined (calls keep their order). The chapter
 *  page defines it a task after this script's first run (src/app/main.ts). */
function onceUpgraded(el: FigureElement, run: () => void): void {
  if (typeof el.setState === 'function' || !('customElements' in window)) run();
  else customElements.whenDefined('tg-figure').then(run, () => {});
}

/** setState if the element has it (a browser without custom elements never upgrades it). */
function setFigureState(el: FigureElement, partial: Record<string, unknown>): void {
  if (typeof el.setState === 'function') el.setState(partial);
}

/** Scrolls the figure (with its caption) into view if less than half of it is on screen. */
function revealIfHidden(el: HTMLElement): void {
  const box = (el.closest('figure') ?? el).getBoundingClientRect();
  const top = document.querySelector('.topbar')?.getBoundingClientRect().bottom ?? 0;
  const visible = Math.max(0, Math.min(box.bottom, innerHeight) - Math.max(box.top, top));
  if (visible >= Math.min(box.height, innerHeight - top) / 2) return;
  el.scrollIntoView({ block: 'nearest', behavior: reducedMotion.matches ? 'auto' : 'smooth' });
}

function markStep(card: HTMLElement, k: number): void {
  for (const b of card.querySelectorAll<HTMLButtonElement>('button.step')) {
    const on = Number(b.dataset.step) === k;
    b.setAttribute('aria-pressed', String(on));
    const item = b.closest('li');
    item?.classList.toggle('current', on);
    if (on) item?.setAttribute('aria-current', 'step');
    else item?.removeAttribute('aria-current');
  }
}

function chooseStep(card: HTMLElement, k: number): void {
  markStep(card, k);
  const el = figureNamed(card.dataset.figure);
  if (!el) return;
  onceUpgraded(el, () => {
    setFigureState(el, { step: k });
    revealIfHidden(el);
  });
}

/** `figure=NAME&k=v…` → the figure's state, as strings (the element parses them exactly like attributes). */
function applyHash(hash: string, focus: boolean): boolean {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const el = figureNamed(params.get('figure') ?? undefined);
  if (!el) return false;
  params.delete('figure');
  const state = Object.fromEntries(params);
  // Scrolled to once upgraded: the element is taller then (its controls and numbers below the 3-D view), so a scroll
  // begun before would stop short of it.
  onceUpgraded(el, () => {
    setFigureState(el, state);
    el.scrollIntoView({ block: 'nearest', behavior: reducedMotion.matches ? 'auto' : 'smooth' });
    if (focus) {
      if (el.tabIndex < 0 && !el.hasAttribute('tabindex')) el.setAttribute('tabindex', '-1');
      el.focus({ preventScroll: true });
    }
  });
  return true;
}

export function initFigureLinks(): void {
  const cards = document.querySelectorAll<HTMLElement>('aside.howto[data-figure]');
  for (const card of cards) {
    for (const b of card.querySelectorAll<HTMLButtonElement>('button.step')) b.disabled = false;
    // Keep the card in step with the figure when its own controls change the step.
    const el = figureNamed(card.dataset.figure);
    // Only when the step changes: a drag sends a change on every move, and rewriting the card's attributes then
    // (even to the same values) is work for the page's style and accessibility on every frame.
    let marked: number | null = null;
    el?.addEventListener('change', (e) => {
      const step = el.state?.step;
      if (e.target !== el || typeof step !== 'number' || step === marked) return;
      marked = step;
      markStep(card, step);
    });
  }

  document.addEventListener('click', (e) => {
    if (e.defaultPrevented || e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey || e.altKey) return;
    const target = e.target as Element;
    const card = target.closest<HTMLElement>('aside.howto[data-figure]');
    if (card) {
      const button = target.closest<HTMLButtonElement>('button.step, button.step-all');
      // A click anywhere on a step's text chooses it too, unless it lands on a link or the reader is selecting text.
      const item = button ? null : target.closest('li.step-item');
      const chosen = button ?? (item && !target.closest('a') && !getSelection()?.toString() ? item.querySelector('button.step') : null);
      if (chosen) {
        chooseStep(card, Number((chosen as HTMLElement).dataset.step));
        return;
      }
    }
    const link = target.closest<HTMLAnchorElement>('a.try[href^="#figure="]');
    if (link && applyHash(link.getAttribute('href') ?? '', true)) e.preventDefault();
  });

  // A shared link to a figure state (#figure=…) opens with that state.
  if (location.hash.startsWith('#figure=')) applyHash(location.hash, false);
}
