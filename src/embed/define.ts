// Registers <tg-figure>: tiny, three-free (three.js and each figure's scene load later, when needed). Every figure
// already in the page upgrades in this one call. The embeds call it as they load (tg-embed.ts, iframe-page.ts); the
// chapter page calls it a task after its own script's first run (src/app/main.ts).
import { TgFigure } from './element.ts';

export { TgFigure };

export function defineTgFigure(): void {
  if (typeof customElements !== 'undefined' && !customElements.get('tg-figure')) {
    customElements.define('tg-figure', TgFigure);
  }
}

declare global {
  interface HTMLElementTagNameMap {
    'tg-figure': TgFigure;
  }
}
