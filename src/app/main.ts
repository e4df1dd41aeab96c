// The chapter page's script: theme, contents highlighting, equation scroll boxes, step cards and try-links.
import 'katex/dist/katex.min.css';
import './chapter.css';
import { initTheme } from './theme.ts';
import { initToc } from './toc.ts';
import { initEquations } from './equations.ts';
import { initFigureLinks } from './figures.ts';
import { initShare } from './share.ts';
// The <tg-figure> element comes with this entry, three-free; three.js and each figure's scene load later, when needed.
import { defineTgFigure } from '../embed/define.ts';

initTheme();
initToc();
initEquations();
initFigureLinks();
initShare();
// The figures upgrade in a task of their own, after this one: the 13 upgrades and the rest of this module's first
// run were one task of 25–28 ms in a trace of Lighthouse's mobile run (~110 ms at its 4× CPU slowdown, ~60 ms of
// blocking time). Nothing waits for it: step cards, try-links and the share button already wait for the element.
setTimeout(defineTgFigure, 0);
