// The chapter page's script: theme, contents highlighting, equation scroll boxes, step cards and try-links.
import 'katex/dist/katex.min.css';
import './chapter.css';
import { initTheme } from './theme.ts';
import { initToc } from './toc.ts';
import { initEquations } from './equations.ts';
import { initFigureLinks } from './figures.ts';
import { initShare } from './share.ts';

// The <tg-figure> element (src/embed/define.ts, owned by the figure code). A glob, so the page still builds
// while that file does not exist; eager, so the element and its stylesheet come with this entry.
import.meta.glob('../embed/define.ts', { eager: true });

initTheme();
initToc();
initEquations();
initFigureLinks();
initShare();
