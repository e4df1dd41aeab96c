// Points where the browser's HTML parser hands the main thread back. The chapter is 1.3 MB of HTML (34,000
// elements, most of them KaTeX's), and Chromium parses it in tasks of up to half a second of its own time budget:
// measured on this project's test machine under a 4× CPU slowdown, tasks of 500 and 296 ms, in which the page can
// neither scroll nor answer a tap (Lighthouse counts each ms past 50 as blocking). The parser stops at each
// parser-blocking script, so one empty script between two top-level blocks every so often cuts the parse: 32,000
// characters apart, into tasks of 50–60 ms there; YIELD_EVERY is half that. It is one small file, fetched once (the
// preload scanner asks for it with the page; each later use is served from memory), allowed by the CSP ('self'), and
// does nothing when run. Readers without scripts get the same page.
//
// The Markdown renderer (markdown.ts) leaves YIELD_MARK between top-level blocks (never right after a heading: the
// heading stays with what follows it, and CSS's `h1 + p` still matches); placeYields makes the first mark past
// YIELD_AFTER characters, and then one in every YIELD_EVERY, the script, and drops the rest.

/** Left by the renderer between two top-level blocks of the chapter. */
export const YIELD_MARK = '<!--tg:yield-->';

/** Characters of HTML between two yield points: about 7 ms of parsing on this machine, under 30 with a 4× slowdown. */
export const YIELD_EVERY = 16_000;

/** Characters of HTML before the first yield point: the chapter's first screen and more, parsed and drawn at once as
 *  before (a yield inside it would show the first screen in steps, and make its paint wait for the script). */
export const YIELD_AFTER = 48_000;

/** What the yield script holds (it is only ever fetched and run). */
export const YIELD_SOURCE = '// A point where the HTML parser yields to the page: see src/content/parser-yields.ts.\n';

/**
 * `html` with the first YIELD_MARK after `after` characters, and then the first after every `every` characters
 * (counted from the last yield point), made a `<script src>` of `src`; every other mark removed.
 */
export function placeYields(html: string, src: string, every = YIELD_EVERY, after = YIELD_AFTER): string {
  if (!(every > 0)) throw new RangeError(`placeYields: every must be a positive number of characters, not ${every}`);
  if (!(after >= 0)) throw new RangeError(`placeYields: after must be a number of characters, not ${after}`);
  if (!/^[\w./@:-]+$/.test(src)) throw new Error(`placeYields: the script's address ${JSON.stringify(src)} is not a plain path`);
  const tag = `<script src="${src}"></script>`;
  const parts = html.split(YIELD_MARK);
  let out = parts[0];
  let since = out.length;
  let first = true;
  for (let i = 1; i < parts.length; i++) {
    if (since >= (first ? after : every)) {
      first = false;
      out += tag;
      since = 0;
    }
    out += parts[i];
    since += parts[i].length;
  }
  return out;
}
