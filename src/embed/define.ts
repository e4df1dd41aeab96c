// The entry that registers <tg-figure>: tiny, three-free. three.js and each figure's scene load later, when needed.
import { TgFigure } from './element.ts';

export { TgFigure };

if (typeof customElements !== 'undefined' && !customElements.get('tg-figure')) {
  customElements.define('tg-figure', TgFigure);
}

declare global {
  interface HTMLElementTagNameMap {
    'tg-figure': TgFigure;
  }
}
