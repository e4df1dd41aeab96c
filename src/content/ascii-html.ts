// The chapter page is sent as ASCII: every other character outside raw text is written as a numeric character
// reference (θ as &#x3B8;). The browser reads the same document.
//
// Why: Chromium decodes a page's bytes into the strings its parser reads, and (as we read its UTF-8 codec) a chunk
// stays 8-bit text only while every character fits in one byte; a θ, a − or a zero-width space makes the chunk 16-bit
// text, on a slower path. The chapter is 1.3 MB of HTML with 2,236 non-ASCII characters (KaTeX's zero-width spaces,
// −, ∥, ×, θ…) spread all through it. Measured: 48 ms of decoding a load here, against 17 as ASCII (medians of 4
// interleaved traces at 412 px, 2026-12-22), in the task that finishes loading the body. The page grows by 0.8 %
// (0.1 % gzip).
//
// Raw text is left alone (in <script>, <style> and the like a reference is not decoded), and so are comments.

/** Elements whose content the HTML parser takes as raw text: a character reference there is not decoded. (Those of
 * <title> and <textarea> are, so they are written as references like any other text.) */
const RAW_TEXT = ['script', 'style', 'xmp', 'iframe', 'noembed', 'noframes', 'noscript'];

/** A comment or a raw-text element (one left open runs to the end, as the parser reads it). */
const RAW = new RegExp(`<!--[\\s\\S]*?(?:-->|$)|<(${RAW_TEXT.join('|')})\\b[^>]*>[\\s\\S]*?(?:</\\1\\s*>|$)`, 'gi');

/** `html` with every non-ASCII character outside raw text and comments written as `&#xHEX;` (one per code point). */
export function asciiHtml(html: string): string {
  if (typeof html !== 'string') throw new TypeError(`asciiHtml: expected a string of HTML, got ${typeof html}`);
  let out = '';
  let from = 0;
  for (const m of html.matchAll(RAW)) {
    out += escapeNonAscii(html.slice(from, m.index)) + m[0];
    from = m.index + m[0].length;
  }
  return out + escapeNonAscii(html.slice(from));
}

function escapeNonAscii(text: string): string {
  return text.replace(/[^\x00-\x7F]/gu, (c) => `&#x${c.codePointAt(0)!.toString(16).toUpperCase()};`);
}
