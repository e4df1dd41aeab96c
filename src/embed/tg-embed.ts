// The script-tag embed (dist/embed/tg-embed.js): <script type="module" src="…/embed/tg-embed.js"></script>, then
// <tg-figure name="arbitrary-axis" axis="1 1 0" angle="30deg"></tg-figure> anywhere. All figures on the host page share
// one WebGL context; three.js and each figure load from the same folder tree only when a figure nears the viewport.
import { defineTgFigure } from './define.ts';
export { TgFigure } from './element.ts';
export { parseHash, formatHash } from './hash.ts';

defineTgFigure();
