// src/content/css-prune.ts: KaTeX's stylesheet without the rules the chapter's markup cannot match. That nothing on
// the page changes is checked in Chromium (chapter-layout.test.ts › KaTeX's stylesheet …); here, the pruning itself.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { classesIn, pruneRules } from '../../src/content/css-prune.ts';
import { renderChapter, renderToc } from '../../src/content/render.ts';

const has = (...names: string[]) => new Set(names);

describe('classesIn', () => {
  it('reads double-quoted, single-quoted and bare class attributes, any whitespace between names', () => {
    expect([...classesIn(`<b class="a  b\tc"></b><i class='d'></i><u class=e></u><p data-class="no"></p>`)].sort()).toEqual(['a', 'b', 'c', 'd', 'e']);
  });
});

describe('pruneRules', () => {
  it('keeps a rule whose classes the markup has and drops one that needs a class it lacks', () => {
    const r = pruneRules('.katex .mord{color:red}.katex .cancel-pad{padding:0 .2em}', has('katex', 'mord'));
    expect(r).toEqual({ css: '.katex .mord{color:red}', kept: 1, dropped: 1 });
  });

  it('keeps only the selectors of a list that can match', () => {
    expect(pruneRules('.a .x,.a .y , .a .z{margin:0}', has('a', 'y')).css).toBe('.a .y{margin:0}');
  });

  it('does not count a class inside :not(…): the selector matches without it', () => {
    expect(pruneRules('.katex .accent-body:not(.accent-full){width:0}', has('katex', 'accent-body')).css).toBe('.katex .accent-body:not(.accent-full){width:0}');
    expect(pruneRules('.katex .accent-body:not(.accent-full){width:0}', has('katex')).dropped).toBe(1);
  });

  it('keeps rules without classes, and at-rules whole', () => {
    const css = '@font-face{font-family:K;src:url(k.woff2)}math{display:block}@media print{.gone{color:red}}';
    expect(pruneRules(css, has())).toEqual({ css, kept: 1, dropped: 0 });
  });

  it('reads braces inside strings as text, and throws on a stylesheet it cannot read', () => {
    expect(pruneRules('.a::before{content:"{"}.b{content:\'}\'}', has('a')).css).toBe('.a::before{content:"{"}');
    expect(() => pruneRules('.a{color:red', has('a'))).toThrow(/no closing brace/);
    expect(() => pruneRules('.a{content:"x}', has('a'))).toThrow(/never ends/);
  });

  it('on KaTeX’s stylesheet and this chapter: every rule is kept or dropped, and what is kept names only classes the chapter has', () => {
    const css = readFileSync(resolve(import.meta.dirname, '../../node_modules/katex/dist/katex.min.css'), 'utf8');
    const c = renderChapter(resolve(import.meta.dirname, '../../chapters'));
    const classes = classesIn(c.html + renderToc(c.toc));
    const r = pruneRules(css, classes);
    // The rule count from another reading: blocks at the top level, less the at-rules (KaTeX's has no nesting).
    const blocks = css.split('}').filter((b) => b.includes('{'));
    const styleRules = blocks.filter((b) => !b.trim().startsWith('@')).length;
    expect(r.kept + r.dropped).toBe(styleRules);
    expect(r.dropped, 'most of KaTeX’s rules are for markup this chapter does not use').toBeGreaterThan(100);
    expect(r.css.match(/@font-face/g)?.length).toBe(css.match(/@font-face/g)?.length);
    for (const b of r.css.split('}').filter((x) => x.includes('{') && !x.trim().startsWith('@'))) {
      const selectors = b.slice(0, b.indexOf('{'));
      for (const m of selectors.replace(/:not\([^)]*\)/g, '').matchAll(/\.(-?[_a-zA-Z][\w-]*)/g)) expect(classes.has(m[1]!), `${m[1]} in ${selectors}`).toBe(true);
    }
  });
});
