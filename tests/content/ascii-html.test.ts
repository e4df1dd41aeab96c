// The chapter page is sent as ASCII (src/content/ascii-html.ts): every other character outside raw text becomes a
// numeric character reference, and the document the browser reads is the same.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { asciiHtml } from '../../src/content/ascii-html.ts';

/** Numeric references read back as the HTML parser reads them (written here, not taken from the module). */
const decode = (s: string) => s.replace(/&#x([0-9A-Fa-f]+);/g, (_m, h: string) => String.fromCodePoint(parseInt(h, 16)));
const NON_ASCII = /[^\x00-\x7F]/u;

describe('asciiHtml', () => {
  it('writes each non-ASCII character of text and attributes as one reference, astral ones too', () => {
    expect(asciiHtml('θ')).toBe('&#x3B8;');
    expect(asciiHtml('a\u200bb')).toBe('a&#x200B;b');
    expect(asciiHtml('𝐱')).toBe('&#x1D431;'); // one code point, not its two UTF-16 halves
    expect(asciiHtml('<p title="Cayley’s formula">4×4</p>')).toBe('<p title="Cayley&#x2019;s formula">4&#xD7;4</p>');
    expect(asciiHtml('<title>Figure — 6</title>')).toBe('<title>Figure &#x2014; 6</title>'); // <title> decodes references
    expect(asciiHtml('plain &amp; <b>ASCII</b>')).toBe('plain &amp; <b>ASCII</b>');
    expect(asciiHtml('')).toBe('');
  });

  it('leaves raw text and comments as written (a reference there would not be decoded)', () => {
    const raw = ['<script>const s = "θ";</script>', '<STYLE media="print">a::after { content: "→" }</STYLE >', '<!-- ⟨t, u, v⟩ -->', '<noscript>θ</noscript>'];
    for (const r of raw) expect(asciiHtml(`θ${r}θ`)).toBe(`&#x3B8;${r}&#x3B8;`);
    // left open, a raw-text element or a comment runs to the end of the document, as the parser reads it
    expect(asciiHtml('θ<script>"θ"')).toBe('&#x3B8;<script>"θ"');
    expect(asciiHtml('θ<!-- θ')).toBe('&#x3B8;<!-- θ');
    // a tag whose name only begins like one is not raw text
    expect(asciiHtml('<scripts>θ</scripts>')).toBe('<scripts>&#x3B8;</scripts>');
  });

  it('gives a document that reads back the same and is ASCII outside raw text (property)', () => {
    const text = fc.string({ unit: fc.constantFrom('a', ' ', '<', '>', '&', '"', 'é', 'θ', '\u200b', '−', '𝐱', '\n'), maxLength: 30 });
    const raw = fc.tuple(fc.constantFrom('script', 'style', 'xmp'), fc.string({ unit: fc.constantFrom('x', ' ', 'θ', '→', '𝐱'), maxLength: 10 }))
      .map(([tag, body]) => `<${tag}>${body}</${tag}>`);
    const comment = fc.string({ unit: fc.constantFrom('x', ' ', 'θ', '⋅'), maxLength: 10 }).map((b) => `<!--${b}-->`);
    const segment = fc.oneof({ arbitrary: text, weight: 3 }, raw, comment);
    fc.assert(fc.property(fc.array(segment, { maxLength: 12 }), (segments) => {
      const html = segments.join('');
      const out = asciiHtml(html);
      expect(decode(out)).toBe(html);
      let rest = out;
      for (const s of segments) if (s.startsWith('<!--') || /^<(script|style|xmp)>/.test(s)) {
        expect(out).toContain(s);
        rest = rest.replace(s, '');
      }
      expect(rest).not.toMatch(NON_ASCII);
    }));
  });

  it('refuses what is not a string', () => {
    expect(() => asciiHtml(undefined as unknown as string)).toThrow(TypeError);
    expect(() => asciiHtml(42 as unknown as string)).toThrow(/string of HTML/);
  });
});
