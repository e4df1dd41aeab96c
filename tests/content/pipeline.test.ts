// The content pipeline on small fixtures: what it renders, and that each kind of mistake fails with file and line.
import { describe, expect, it } from 'vitest';
import { relative, resolve } from 'node:path';
import { renderChapter, renderSources, renderToc } from '../../src/content/render.ts';
import { bootSource, woff2Only } from '../../src/content/vite-plugin.ts';
import { CHAPTER_FACES, faceDescriptors, FIRST_SCREEN_FACES } from '../../src/content/katex-faces.ts';
import { readFileSync } from 'node:fs';
import { texToPlain } from '../../src/content/math.ts';

const fixture = (name: string) => resolve(import.meta.dirname, 'fixtures', name);
const shown = (name: string, file: string) => relative(process.cwd(), resolve(fixture(name), file));
const one = (src: string) => renderSources([{ name: 'ch.md', src: `# Chapter 6: T\n\n${src}` }]);
// Line numbers below count the two title lines that `one` adds.

describe('a correct chapter (fixtures/good)', () => {
  const c = renderChapter(fixture('good'));

  it('builds without errors, concatenating files in name order', () => {
    expect(c.errors).toEqual([]);
    expect(c.files.map((f) => f.split('/').at(-1))).toEqual(['01-intro.md', '02-first.md']);
    expect(c.equations.map((e) => e.number)).toEqual(['6.1', '6.2']);
  });

  it('numbers equations with an id, a visible number and a link icon', () => {
    expect(c.html).toMatch(/<div class="equation" id="eq-6\.1"><div class="eq-body"><span class="katex-display"><span class="katex">/);
    expect(c.html).toContain('<span class="eq-number">(6.1)</span><a class="anchor" href="#eq-6.1" aria-label="Link to equation 6.1"></a></div>');
    expect(c.html).toMatch(/<div class="equation unnumbered"><div class="eq-body">/);
  });

  it('typesets with HTML and MathML, and no KaTeX script or TeX annotation', () => {
    expect(c.html).toContain('<span class="katex-mathml"><math xmlns="http://www.w3.org/1998/Math/MathML"');
    expect(c.html).toContain('<span class="katex-html" aria-hidden="true">');
    expect(c.html).not.toContain('<annotation');
    expect(c.html).not.toContain('<script');
  });

  it('resolves references, forward ones too', () => {
    expect(c.html).toContain('a forward reference to <a class="xref" href="#eq-6.2">(6.2)</a> and <a class="xref" href="#sec-6.1">Section 6.1</a>.');
    expect(c.html).toContain('cites <a class="xref" href="#eq-6.1">(6.1)</a>');
  });

  it('wraps sections, with a link icon on each heading', () => {
    expect(c.html).toContain('<section id="sec-6.1">\n<h2><span class="sec-number">6.1</span> First Section <a class="anchor" href="#sec-6.1" aria-label="Link to section 6.1"></a></h2>');
    expect(c.html).toContain('<h3 id="a-subsection">A subsection <a class="anchor" href="#a-subsection"');
    expect(c.html.trimEnd().endsWith('</section>')).toBe(true);
    expect(c.toc).toEqual([
      { id: 'sec-6.1', number: '6.1', title: 'First Section', titleHtml: 'First Section', children: [{ id: 'a-subsection', title: 'A subsection', titleHtml: 'A subsection', children: [] }] },
    ]);
    expect(renderToc(c.toc)).toBe('<ol class="toc-list"><li><a href="#sec-6.1"><span class="toc-number">6.1</span> First Section</a><ol><li><a href="#a-subsection">A subsection</a></li></ol></li></ol>');
  });

  it('renders a figure with its still picture (caption as plain alt text) and its caption', () => {
    expect(c.html).toContain(
      '<figure class="figure" id="fig-frame"><tg-figure name="frame"><img class="tg-still" src="stills/chapter/frame.png" alt="The frame ⟨ t, u, v ⟩ built from v." width="800" height="600" loading="lazy" decoding="async"><img class="tg-still-dark" src="stills/chapter/frame-dark.png" alt="The frame ⟨ t, u, v ⟩ built from v." width="800" height="600" loading="lazy" decoding="async"></tg-figure><figcaption>',
    );
    expect(c.figures).toEqual([{ name: 'frame', id: 'fig-frame', file: shown('good', '02-first.md'), line: 15, caption: 'The frame ⟨ t, u, v ⟩ built from v.' }]);
  });

  it('renders an erratum box', () => {
    expect(c.html).toContain('<aside class="erratum" data-equation="6.2" aria-label="Erratum for equation 6.2">\n<p class="aside-label">Erratum to <a href="#eq-6.2">(6.2)</a></p>\n<p>The printed book had a different matrix.</p>\n</aside>');
  });

  it('turns a how-to card’s numbered items into step buttons', () => {
    expect(c.html).toContain('<aside class="howto" data-figure="frame" aria-labelledby="how-to-build-a-frame">');
    for (const k of [1, 2, 3]) {
      expect(c.html).toContain(`<li class="step-item"><button type="button" class="step" data-step="${k}" aria-pressed="false" aria-describedby="step-frame-${k}" disabled>`);
    }
    expect(c.html).not.toContain('data-step="4"');
  });

  it('marks #figure= links as try-links', () => {
    expect(c.html).toContain('<a href="#figure=frame&amp;axis=1,1,1" class="try" data-figure="frame">a state</a>');
  });

  it('counts words of prose, not of math', () => {
    expect(c.words).toBeGreaterThan(30);
    expect(one('$a + b + c + d + e$').words).toBe(3); // "Chapter 6: T", the title's words only
  });
});

describe('mistakes fail the build with file and line', () => {
  it('a reference to a missing equation', () => {
    const c = renderChapter(fixture('bad-ref'));
    expect(c.errors).toEqual([`${shown('bad-ref', '01.md')}:8: @eq-6.9 refers to equation 6.9, which the chapter does not have`]);
  });

  it('a duplicated equation number, naming both places', () => {
    const c = renderChapter(fixture('dup-eq'));
    expect(c.errors).toEqual([`${shown('dup-eq', '02.md')}:5: equation (6.1) is numbered twice (first at ${shown('dup-eq', '01.md')}:5)`]);
  });

  it('an unknown figure', () => {
    const c = renderChapter(fixture('unknown-figure'));
    expect(c.errors).toHaveLength(1);
    expect(c.errors[0]).toMatch(new RegExp(`^${shown('unknown-figure', '01.md')}:5: unknown figure "teapot" \\(known: scale, `));
  });

  it('a KaTeX error, at the line of the bad TeX', () => {
    const c = renderChapter(fixture('katex-error'));
    expect(c.errors).toEqual([`${shown('katex-error', '01.md')}:7: KaTeX: Undefined control sequence: \\notacommand`]);
    expect(c.html).toContain('class="katex-error"');
  });

  it('a KaTeX error inline, on a later line of a paragraph', () => {
    expect(one('First line,\nsecond line $\\frac{a}{$ here.').errors).toEqual([expect.stringMatching(/^ch\.md:4: KaTeX: /)]);
  });

  it('a missing or out-of-order equation number', () => {
    expect(one('$$\na\n$$ {#eq-6.1}\n\n$$\nb\n$$ {#eq-6.3}').errors).toEqual(['ch.md:9: equation (6.3) comes after (6.1): (6.2) missing']);
    expect(one('$$\na\n$$ {#eq-6.2}').errors).toEqual(['ch.md:5: equation (6.2) comes after (6.0): (6.1) missing']);
    expect(one('$$\na\n$$ {#eq-6.1}\n\n$$\nb\n$$ {#eq-6.2}\n\n$$\nc\n$$ {#eq-6.1}').errors).toEqual(['ch.md:13: equation (6.1) is numbered twice (first at ch.md:5)']);
  });

  it('a reference to a missing section, and a malformed reference', () => {
    expect(one('See @sec-6.4.').errors).toEqual(['ch.md:3: @sec-6.4 refers to section 6.4, which the chapter does not have']);
    expect(one('See @eq-six.').errors).toEqual(['ch.md:3: malformed reference "@eq-six.": write @eq-6.N or @sec-6.N']);
  });

  it('sections out of order, and a ## heading without a number', () => {
    expect(one('## 6.2 B').errors).toEqual(['ch.md:3: section 6.2 is out of order: expected 6.1']);
    expect(one('## Summary').errors).toEqual([expect.stringMatching(/^ch\.md:3: a ## heading must read "## 6\.N Title"/)]);
  });

  it('a bad equation label, unclosed math, unmatched $', () => {
    expect(one('$$\na\n$$ {#eq:6.1}').errors).toEqual(['ch.md:5: bad equation label {#eq:6.1}: write {#eq-6.N}']);
    expect(one('$$\na = b').errors).toEqual(['ch.md:3: display math opened with $$ is never closed']);
    expect(one('It costs $5.').errors).toEqual(['ch.md:3: unmatched $ (write \\$ for a dollar sign)']);
    expect(one('It costs \\$5.').errors).toEqual([]);
    expect(one('$$\nx \\tag{1}\n$$').errors).toEqual([expect.stringMatching(/^ch\.md:4: no \\tag or \\label/)]);
  });

  it('directives: unknown kind, unclosed, unknown erratum equation, howto without steps or figure', () => {
    expect(one('::: note\nx\n:::').errors).toEqual(['ch.md:3: unknown directive "::: note" (known: figure, erratum, howto)']);
    expect(one('::: figure frame\nA caption that never ends.').errors).toEqual(['ch.md:3: ::: figure is never closed (a line ::: must end it)']);
    expect(one('::: erratum 6.7\nWrong.\n:::').errors).toEqual(['ch.md:3: ::: erratum 6.7: the chapter has no equation (6.7)']);
    expect(one('::: figure frame\nCaption.\n:::\n\n::: howto frame\nNo list.\n:::').errors).toEqual(['ch.md:7: ::: howto needs a numbered list of steps (1. … 2. …)']);
    expect(one('::: howto frame\n1. a\n2. b\n:::').errors).toEqual(['ch.md:3: ::: howto frame: that figure is not placed in the chapter (add "::: figure frame")']);
    expect(one('::: figure cayley\nC.\n:::\n\n::: howto cayley\n1. a\n:::').errors).toEqual(['ch.md:7: ::: howto cayley: that figure has no steps']);
    expect(one('::: figure frame\nCaption.\n:::\n\n::: howto frame\n1. a\n2. b\n3. c\n4. d\n5. e\n:::').errors).toEqual(['ch.md:7: ::: howto frame lists 5 steps; the figure has 4']);
  });

  it('a figure placed twice, or without a caption', () => {
    expect(one('::: figure frame\nA.\n:::\n\n::: figure frame\nB.\n:::').errors).toEqual(['ch.md:7: figure "frame" is placed twice (first at ch.md:3)']);
    expect(one('::: figure frame\n:::').errors).toEqual(['ch.md:3: figure "frame" needs a caption']);
  });

  it('try-links to a figure not on the page, or with a state the figure refuses', () => {
    expect(one('[x](#figure=frame&axis=1,1,1)').errors).toEqual(['ch.md:3: a #figure= link names "frame", which is not placed in the chapter']);
    const placed = '::: figure frame\nF.\n:::\n\n';
    expect(one(`${placed}[x](#figure=frame&axis=1,1,1)`).errors).toEqual([]);
    expect(one(`${placed}[x](#figure=frame&axis=0,0,0)`).errors).toEqual([expect.stringMatching(/^ch\.md:7: #figure=frame: axis must not be the zero vector/)]);
    expect(one(`${placed}[x](#figure=frame&colour=red)`).errors).toEqual([expect.stringMatching(/^ch\.md:7: #figure=frame: frame has no field/)]);
  });

  it('links to anchors that do not exist', () => {
    expect(one('[see](#nowhere)').errors).toEqual(['ch.md:3: a link to #nowhere, which is not on the page']);
  });

  it('no chapter files at all', () => {
    expect(renderChapter(fixture('does-not-exist')).errors).toEqual(['no chapter files (*.md) found']);
  });
});

describe('math details', () => {
  it('leaves a lone $ alone when escaped, and reads $…$ by pandoc’s rules', () => {
    const c = one('Pay \\$3 and see $x$.');
    expect(c.errors).toEqual([]);
    expect(c.html.match(/class="katex"/g)).toHaveLength(1);
    expect(c.html).toContain('Pay $3 and see');
    expect(one('Not $ y$.').errors).toEqual(Array(2).fill('ch.md:3: unmatched $ (write \\$ for a dollar sign)'));
    expect(one('Both $a$ and $b_{1}$.').html.match(/class="katex"/g)).toHaveLength(2);
  });

  it('does not double the parentheses of "(@eq-6.1)"', () => {
    const c = one('$$\na\n$$ {#eq-6.1}\n\nBy (@eq-6.1), and (@eq-6.1 again).');
    expect(c.html).toContain('By (<a class="xref" href="#eq-6.1">6.1</a>), and (<a class="xref" href="#eq-6.1">(6.1)</a> again).');
  });

  it('does not nest a reference link inside a link', () => {
    const c = one('$$\na\n$$ {#eq-6.1}\n\n[about @eq-6.1](#eq-6.1)');
    expect(c.errors).toEqual([]);
    expect(c.html).toContain('<a href="#eq-6.1">about (6.1)</a>');
  });

  it('turns TeX into plain words for alt text', () => {
    expect(texToPlain('R(\\theta, \\mathbf{v})^T')).toBe('R(θ, v)ᵀ');
    expect(texToPlain('\\|\\mathbf{a}\\| \\cos \\theta')).toBe('‖a‖ cos θ');
  });
});

describe('KaTeX CSS', () => {
  it('keeps only the woff2 source of each face', () => {
    const css = '@font-face{font-family:KaTeX_AMS;src:url(fonts/KaTeX_AMS-Regular.woff2) format("woff2"),url(fonts/KaTeX_AMS-Regular.woff) format("woff"),url(fonts/KaTeX_AMS-Regular.ttf) format("truetype")}';
    expect(woff2Only(css)).toBe('@font-face{font-family:KaTeX_AMS;src:url(fonts/KaTeX_AMS-Regular.woff2) format("woff2")}');
  });
});

describe('the chapter\'s KaTeX faces (src/content/katex-faces.ts)', () => {
  // KaTeX's own stylesheet is the oracle: each face's @font-face names its file, family, weight and style.
  const css = readFileSync(resolve(import.meta.dirname, '../../node_modules/katex/dist/katex.css'), 'utf8');
  const declared = new Map<string, [string, string, string]>();
  for (const m of css.matchAll(/@font-face\s*{([^}]*)}/g)) {
    const body = m[1]!;
    const file = /url\(fonts\/(KaTeX_[\w-]+)\.woff2\)/.exec(body)?.[1];
    const prop = (name: string) => new RegExp(`${name}:\\s*([^;]+);?`).exec(body)?.[1]?.trim().replace(/^["']|["']$/g, '');
    const weight = prop('font-weight')!;
    // CSS Fonts: the keywords normal and bold are the weights 400 and 700 (FontFace.weight reports the number).
    if (file) declared.set(file, [prop('font-family')!, ({ normal: '400', bold: '700' } as Record<string, string>)[weight] ?? weight, prop('font-style')!]);
  }

  it('names faces KaTeX has, with the descriptors its stylesheet gives them', () => {
    expect(declared.size).toBeGreaterThan(15);
    for (const face of CHAPTER_FACES) expect(faceDescriptors(face), face).toEqual(declared.get(face));
    for (const face of FIRST_SCREEN_FACES) expect(CHAPTER_FACES as readonly string[]).toContain(face);
  });

  it('maps every KaTeX face name, and refuses what is not one', () => {
    for (const [face, d] of declared) expect(faceDescriptors(face), face).toEqual(d);
    for (const bad of ['KaTeX_Main', 'Main-Bold', 'KaTeX_Main-Heavy', '']) expect(() => faceDescriptors(bad)).toThrow(/not a KaTeX face name/);
  });

  it('fills them into the boot script, once, as [family, weight, style]', () => {
    const boot = bootSource();
    expect(boot).not.toContain('/*tg:faces*/');
    expect(boot).toContain(`var FACES = ${JSON.stringify(CHAPTER_FACES.map(faceDescriptors))};`);
    expect(boot).toContain('["KaTeX_Size3","400","normal"]');
  });
});
