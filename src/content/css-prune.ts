// Build time: KaTeX's stylesheet without the rules for markup the chapter does not have. The chapter's formulas are
// all rendered here (no KaTeX runs in the browser), so a style rule whose every selector needs a class that no
// element of the page carries can match nothing, now or later. Of KaTeX's 230 style rules the chapter's markup can
// match 54: the rest (sizes, accents, arrays, \cancel, \boxed … it never uses) were parsed by every reader's
// browser and held in its rule set while it styled the chapter's 34,000 elements. The page's stylesheet, which
// blocks the first paint, went from 37.7 to 21.7 KB (7.7 to 5.6 KB gzip). The style passes of the load did not get
// measurably shorter (a rule for a class no element has is never tried against an element), so the gain is bytes.
//
// Only for a stylesheet written for static markup: the page's own CSS names classes its scripts add (tg-later, js,
// data-…), which no built HTML carries.

/** Every class name on an element of `html`. */
export function classesIn(html: string): Set<string> {
  const out = new Set<string>();
  for (const m of html.matchAll(/(?<=\s)class\s*=\s*(?:"([^"]*)"|'([^']*)'|([^\s"'=<>`]+))/g)) {
    for (const c of (m[1] ?? m[2] ?? m[3] ?? '').split(/\s+/)) if (c) out.add(c);
  }
  return out;
}

/** The class names a selector needs an element (or its ancestors) to carry; a class inside :not(…) needs nothing. */
function neededClasses(selector: string): string[] {
  let s = selector;
  // :not(…) holds no parentheses of its own in the stylesheets this is for; strip innermost first all the same.
  for (let prev = ''; prev !== s; ) {
    prev = s;
    s = s.replace(/:not\([^()]*\)/g, '');
  }
  return [...s.matchAll(/\.(-?[_a-zA-Z][\w-]*)/g)].map((m) => m[1]!);
}

/** Splits a selector list at its top-level commas. */
function selectorsOf(list: string): string[] {
  const out: string[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < list.length; i++) {
    const ch = list[i];
    if (ch === '(' || ch === '[') depth++;
    else if (ch === ')' || ch === ']') depth--;
    else if (ch === ',' && depth === 0) {
      out.push(list.slice(start, i));
      start = i + 1;
    }
  }
  out.push(list.slice(start));
  return out.map((s) => s.trim()).filter(Boolean);
}

export interface Pruned {
  css: string;
  /** Style rules kept whole or in part, and dropped whole. */
  kept: number;
  dropped: number;
}

/** The index just past the quoted string that starts at `css[i]` (a backslash escapes the next character). */
function skipString(css: string, i: number): number {
  const quote = css[i];
  for (let k = i + 1; k < css.length; k++) {
    if (css[k] === '\\') k++;
    else if (css[k] === quote) return k + 1;
  }
  throw new Error(`pruneRules: a string that never ends, at offset ${i}`);
}

/**
 * `css` without its style rules that need a class not in `classes`: a rule loses each selector of its list that
 * does, and goes when none is left. At-rules (@font-face, @media, …) are kept as they are. Throws on a stylesheet
 * it cannot read (an unbalanced brace, a string that never ends) rather than guess.
 */
export function pruneRules(css: string, classes: ReadonlySet<string>): Pruned {
  css = css.replace(/\/\*[\s\S]*?\*\//g, ''); // comments (a minified stylesheet has none)
  let out = '';
  let kept = 0;
  let dropped = 0;
  let i = 0;
  while (i < css.length) {
    const open = css.indexOf('{', i);
    if (open < 0) {
      out += css.slice(i);
      break;
    }
    // The block's end: its matching brace (an at-rule may nest blocks; strings may hold braces).
    let depth = 0;
    let close = open;
    while (close < css.length) {
      const ch = css[close];
      if (ch === '"' || ch === "'") {
        close = skipString(css, close);
        continue;
      }
      if (ch === '{') depth++;
      else if (ch === '}' && --depth === 0) break;
      close++;
    }
    if (close >= css.length) throw new Error(`pruneRules: no closing brace for the block at offset ${open}`);
    const prelude = css.slice(i, open);
    const block = css.slice(open, close + 1);
    i = close + 1;
    if (prelude.trim().startsWith('@')) {
      out += prelude + block;
      continue;
    }
    const living = selectorsOf(prelude).filter((sel) => neededClasses(sel).every((c) => classes.has(c)));
    if (living.length === 0) {
      dropped++;
      continue;
    }
    kept++;
    out += living.join(',') + block;
  }
  return { css: out, kept, dropped };
}
