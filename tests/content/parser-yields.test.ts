// The parser's yield points (src/content/parser-yields.ts): the renderer marks the boundaries between top-level
// blocks (never inside a block, never right after a heading), and placeYields keeps the first mark past YIELD_AFTER
// characters and then the first past every YIELD_EVERY, as a script, dropping the others and changing nothing else.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { placeYields, YIELD_AFTER, YIELD_EVERY, YIELD_MARK } from '../../src/content/parser-yields.ts';
import { renderSources } from '../../src/content/render.ts';

const SRC = './assets/yield-x.js';
const TAG = `<script src="${SRC}"></script>`;

/** Where, in `html` without its marks, each mark was (in order). */
function markOffsets(html: string): number[] {
  const parts = html.split(YIELD_MARK);
  const at: number[] = [];
  let n = 0;
  for (let i = 0; i < parts.length - 1; i++) at.push((n += parts[i].length));
  return at;
}

describe('placeYields', () => {
  it('keeps exactly the marks the rule names, as scripts, and changes nothing else', () => {
    const text = fc.string({ unit: fc.constantFrom('a', '<', '>', 'é', ' ', '\n'), maxLength: 60 });
    fc.assert(fc.property(fc.array(text, { maxLength: 40 }), fc.integer({ min: 1, max: 120 }), fc.integer({ min: 0, max: 200 }), (parts, every, after) => {
      const html = parts.join(YIELD_MARK);
      const out = placeYields(html, SRC, every, after);
      expect(out).not.toContain(YIELD_MARK);
      expect(out.split(TAG).join('')).toBe(parts.join(''));
      // where the scripts are, in the same coordinates (the text without marks or scripts)
      const kept = markOffsets(out.split(TAG).join(YIELD_MARK));
      const marks = markOffsets(html);
      let last = 0, first = true;
      const expected: number[] = [];
      for (const m of marks) {
        if (m - last >= (first ? after : every)) {
          expected.push(m);
          last = m;
          first = false;
        }
      }
      expect(kept).toEqual(expected);
    }));
  });

  it('by hand: marks at 10, 20, 30, 40 and 50 characters, every 15 after 25', () => {
    const html = ['x'.repeat(10), 'x'.repeat(10), 'x'.repeat(10), 'x'.repeat(10), 'x'.repeat(10), 'x'.repeat(10)].join(YIELD_MARK);
    const out = placeYields(html, SRC, 15, 25);
    // first at 30 (≥ 25 from the start), then at 50 (20 ≥ 15 from 30; 40 is only 10)
    expect(out).toBe(`${'x'.repeat(30)}${TAG}${'x'.repeat(20)}${TAG}${'x'.repeat(10)}`);
  });

  it('a page with no marks, or shorter than YIELD_AFTER, has no yield point', () => {
    expect(placeYields('<p>a</p>', SRC)).toBe('<p>a</p>');
    expect(placeYields(`<p>a</p>${YIELD_MARK}<p>b</p>`, SRC)).toBe('<p>a</p><p>b</p>');
  });

  it('refuses a spacing that is not a positive number, and an address that would need escaping', () => {
    for (const every of [0, -1, NaN]) expect(() => placeYields('', SRC, every)).toThrow(RangeError);
    expect(() => placeYields('', SRC, 10, NaN)).toThrow(RangeError);
    for (const src of ['"><img src=x>', 'a b.js', '']) expect(() => placeYields('', src)).toThrow(/not a plain path/);
  });

  it('the defaults: the first screen and more before the first, then a few thousand characters apart', () => {
    expect(YIELD_AFTER).toBeGreaterThanOrEqual(YIELD_EVERY);
    expect(YIELD_EVERY).toBeGreaterThanOrEqual(4_000);
  });
});

describe('the renderer’s marks', () => {
  const src = [
    '# Chapter 6: T', '', 'Intro one.', '', 'Intro two.', '',
    '## 6.1 First', '', 'A paragraph.', '', '$$', 'x = 1', '$$ {#eq-6.1}', '',
    '::: erratum 6.1', 'Inside one.', '', 'Inside two.', ':::', '',
    '- a', '- b', '', '### Sub', '', 'After the sub.', '',
  ].join('\n');
  const c = renderSources([{ name: 'ch.md', src }]);
  const html = c.html;

  it('renders without errors', () => {
    expect(c.errors).toEqual([]);
  });

  it('marks the boundaries between top-level blocks, and never right after a heading', () => {
    const pieces = html.split(YIELD_MARK);
    expect(pieces.length).toBeGreaterThan(4);
    for (const piece of pieces.slice(0, -1)) expect(piece.trimEnd(), piece.slice(-80)).not.toMatch(/<\/h[1-6]>$/);
  });

  it('never inside a block: each mark has every element before it closed, up to the section', () => {
    const open = (s: string, tag: string) => (s.match(new RegExp(`<${tag}\\b`, 'g'))?.length ?? 0) - (s.match(new RegExp(`</${tag}>`, 'g'))?.length ?? 0);
    const pieces = html.split(YIELD_MARK);
    let before = '';
    for (const piece of pieces.slice(0, -1)) {
      before += piece;
      for (const tag of ['p', 'div', 'ul', 'li', 'aside', 'figure', 'span', 'math']) expect(open(before, tag), `<${tag}> open at a mark after …${before.slice(-60)}`).toBe(0);
    }
  });
});
