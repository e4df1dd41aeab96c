// The real chapter (chapters/*.md): every equation once and in order, six sections, unique anchors, no KaTeX error,
// references that resolve, known figures, errata and step cards, and enough prose. Fails loudly if chapters/ is empty.
import { beforeAll, describe, expect, it } from 'vitest';
import { resolve } from 'node:path';
import { renderChapter, type Chapter } from '../../src/content/render.ts';
import { FIGURE_NAMES } from '../../src/embed/figure-names.ts';

const CHAPTERS = resolve(import.meta.dirname, '../../chapters');
const EQUATIONS = Array.from({ length: 64 }, (_, i) => `6.${i + 1}`);
const SECTIONS = Array.from({ length: 6 }, (_, i) => `6.${i + 1}`);

let chapter: Chapter;
let ids: string[];

beforeAll(() => {
  chapter = renderChapter(CHAPTERS);
  if (chapter.files.length === 0) throw new Error(`no chapter files in ${CHAPTERS}: the chapter tests need chapters/*.md`);
  ids = [...chapter.html.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]);
});

describe('the chapter builds', () => {
  it('with no errors (numbering, references, directives, figure states)', () => {
    expect(chapter.errors).toEqual([]);
  });

  it('with no KaTeX error in the output', () => {
    expect(chapter.html).not.toContain('katex-error');
    expect(chapter.errors.filter((e) => e.includes('KaTeX'))).toEqual([]);
  });
});

describe('equations (6.1)–(6.64)', () => {
  it('are numbered 6.1 … 6.64, each once, in order', () => {
    expect(chapter.equations.map((e) => e.number)).toEqual(EQUATIONS);
  });

  it('each has one anchor id="eq-6.N" with a visible number and a link icon, in document order', () => {
    const positions = EQUATIONS.map((n) => {
      const hits = [...chapter.html.matchAll(new RegExp(`<div class="equation" id="eq-${n.replace('.', '\\.')}">`, 'g'))];
      expect(hits, `eq-${n}`).toHaveLength(1);
      const at = hits[0].index ?? -1;
      const block = chapter.html.slice(at, chapter.html.indexOf('</div></div>', at) + 200);
      expect(block).toContain(`<span class="eq-number">(${n})</span>`);
      expect(block).toContain(`<a class="anchor" href="#eq-${n}" aria-label="Link to equation ${n}">`);
      expect(block).toContain('class="katex"');
      return at;
    });
    expect(positions).toEqual([...positions].sort((a, b) => a - b));
  });
});

describe('sections and anchors', () => {
  it('has the six sections 6.1 … 6.6 as <section id="sec-6.N"> with a link icon', () => {
    expect(chapter.sections.map((s) => s.number)).toEqual(SECTIONS);
    for (const n of SECTIONS) {
      expect(chapter.html.match(new RegExp(`<section id="sec-${n.replace('.', '\\.')}">`, 'g')), `sec-${n}`).toHaveLength(1);
      expect(chapter.html).toContain(`<a class="anchor" href="#sec-${n}" aria-label="Link to section ${n}">`);
    }
    expect(chapter.toc.map((t) => t.id)).toEqual(SECTIONS.map((n) => `sec-${n}`));
  });

  it('has unique ids', () => {
    const dupes = ids.filter((id, i) => ids.indexOf(id) !== i);
    expect(dupes).toEqual([]);
  });

  it('resolves every in-page link and reference to an id on the page', () => {
    const targets = new Set(ids);
    const hrefs = [...chapter.html.matchAll(/href="#([^"]*)"/g)].map((m) => m[1]).filter((h) => !h.startsWith('figure='));
    expect(hrefs.filter((h) => !targets.has(decodeURIComponent(h)))).toEqual([]);
    expect(chapter.html).not.toMatch(/@(eq|sec)-\d/); // every @eq-/@sec- reference was turned into a link
  });

  it('has exactly one title', () => {
    expect(chapter.html.match(/<h1\b/g)).toHaveLength(1);
    expect(chapter.title).toMatch(/^Chapter 6: 3-D Transformational Geometry$/);
  });
});

describe('figures, errata and step cards', () => {
  it('names only known figures, and places every one of them once', () => {
    const names = [...chapter.html.matchAll(/<tg-figure name="([^"]+)">/g)].map((m) => m[1]);
    expect(names.filter((n) => !(FIGURE_NAMES as readonly string[]).includes(n))).toEqual([]);
    expect([...names].sort()).toEqual([...FIGURE_NAMES].sort());
  });

  it('gives every figure a still picture, light and dark, with its caption as alt text, and a caption', () => {
    for (const f of chapter.figures) {
      const at = chapter.html.indexOf(`<figure class="figure" id="fig-${f.name}">`);
      expect(at, f.name).toBeGreaterThanOrEqual(0);
      const html = chapter.html.slice(at, chapter.html.indexOf('</figure>', at));
      expect(html).toMatch(new RegExp(`<img class="tg-still" src="stills/chapter/${f.name}\\.png" alt="[^"]{12,}" width="800" height="600" loading="lazy" decoding="async">`));
      expect(html).toMatch(new RegExp(`<img class="tg-still-dark" src="stills/chapter/${f.name}-dark\\.png" alt="[^"]{12,}" width="800" height="600" loading="lazy" decoding="async">`));
      expect(html).toContain('<figcaption>');
      expect(f.caption.length).toBeGreaterThan(12);
    }
  });

  it('has errata boxes that each name an equation of the chapter', () => {
    const errata = [...chapter.html.matchAll(/<aside class="erratum" data-equation="([^"]+)" aria-label="Erratum for equation \1">/g)].map((m) => m[1]);
    expect(errata.length).toBeGreaterThan(0);
    for (const n of errata) expect(EQUATIONS).toContain(n);
  });

  it('has the source’s three how-to cards as step cards driving a placed figure', () => {
    const cards = [...chapter.html.matchAll(/<aside class="howto" data-figure="([^"]+)"[^>]*>([\s\S]*?)<\/aside>/g)];
    expect(cards.length).toBe(3);
    for (const [, figure, body] of cards) {
      expect(chapter.figures.map((f) => f.name)).toContain(figure);
      const items = body.match(/<li class="step-item">/g) ?? [];
      const buttons = [...body.matchAll(/<button type="button" class="step" data-step="(\d+)"/g)].map((m) => Number(m[1]));
      expect(items.length).toBeGreaterThan(1);
      expect(buttons).toEqual(items.map((_, i) => i + 1));
    }
  });

  it('marks every #figure= link as a try-link for a placed figure', () => {
    const links = [...chapter.html.matchAll(/<a href="#figure=([^"&]+)[^"]*"([^>]*)>/g)];
    expect(links.length).toBeGreaterThan(0);
    for (const [, figure, attrs] of links) {
      expect(attrs).toContain('class="try"');
      expect(attrs).toContain(`data-figure="${figure}"`);
      expect(chapter.figures.map((f) => f.name)).toContain(figure);
    }
  });
});

describe('prose', () => {
  it('has at least 3,000 words of prose (math and code left out)', () => {
    expect(chapter.words).toBeGreaterThanOrEqual(3000);
  });
});
