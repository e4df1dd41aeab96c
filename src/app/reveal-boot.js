// The chapter's first layout, in slices. Before first paint (it is part of the blocking boot script, see
// src/content/vite-plugin.ts), this marks the page `tg-later`: chapter.css then leaves every block of every section,
// and the footer, out of the layout (display: none, screens only; print and no-JS readers get the whole page at
// once). From DOMContentLoaded on, the blocks come back in document order, a few at a time: each slice adds as many
// blocks as the last slice's time says fit in about SLICE_MS (counted in elements), lays them out, and yields.
// Once the first screen is filled, a block of more than SPLIT elements comes in parts (its formulas; a big formula's
// accessible MathML copy and each piece of its drawing, KaTeX's .base boxes), each part left out (`tg-wait`) until
// its slice: one block was up to 1,041 elements, 30–60 ms of style and layout in one slice here, 4× that in
// Lighthouse's mobile simulation. The parts appear below what the reader sees, so nothing visible moves. Laid
// out in one go, the chapter (34,000 elements, most of them KaTeX's) was tasks of up to 0.4 s on a desktop and
// seconds on a phone, while the page could neither scroll nor answer. In slices the first screen is drawn at once,
// the rest follows within seconds, and nothing moves (blocks only ever appear below what is laid out; the footer
// comes last).
//
// While the slices run, the chapter keeps a reserved height a few screens past what is laid out, raised in steps of
// STEP_SCREENS screens: with a height that changed at every slice, the GPU process (SwiftShader here) spent
// 3.3–4.5 s of CPU during the load instead of 1.5–2.1 s (measured, interleaved runs). A reader who scrolls to where
// nothing is laid out yet gets the rest at once.
//
// The whole page is laid out at once instead, before it is needed:
//   - when the page opens with a fragment (#sec-6.4, #eq-6.60, #figure=…) or is reloaded or revisited (the browser
//     restores the scroll position): then `tg-later` is never set;
//   - when the reader follows an in-page link, presses a button in the chapter, changes the fragment, searches the
//     page (Ctrl/⌘+F), presses End, scrolls past what is laid out, or prints.
// When everything is laid out, <html> gets `data-tg-laid-out` and document fires `tg:laid-out`. Anything that goes
// wrong here shows the whole page.
(function (w, d) {
  var root = d.documentElement;
  var SLICE_MS = 6; // a slice is one task; under Lighthouse's 4× mobile CPU slowdown, 6 ms counts as 24, under 50
  var SPLIT = 160; // elements: a bigger block comes in parts (past the first screen)
  var MATHML = 4; // a MathML element counts as this many others
  var MATH_NS = 'http://www.w3.org/1998/Math/MathML';
  var STEP_SCREENS = 10;
  var nav = w.performance && performance.getEntriesByType ? performance.getEntriesByType('navigation')[0] : null;
  var restores = nav && (nav.type === 'reload' || nav.type === 'back_forward');
  if (w.location.hash || restores || !w.Element || !Element.prototype.closest) return;
  root.classList.add('tg-later');

  var items = null; // what is to be shown, in document order: the blocks, and the parts (tg-wait) of a block in parts
  var chapter = null;
  var next = 0;
  var laidBottom = 0; // document y of the end of what is laid out
  var reserved = 0;
  var budget = 150; // elements per slice, adapted to take about SLICE_MS
  var done = false;

  function list() {
    if (!items) {
      chapter = d.querySelector('.chapter');
      items = Array.prototype.slice.call(d.querySelectorAll('.chapter > section > :not(script)'));
      var footer = d.querySelector('body > footer');
      if (footer) items.push(footer);
    }
    return items;
  }

  /** What showing e costs, in elements; a MathML element counts as MATHML (its layout is that much dearer here:
   *  one formula's 165-element MathML copy took 24 ms alone, its 800-element drawing 11 ms). */
  function size(e) {
    return 1 + e.getElementsByTagName('*').length + (MATHML - 1) * e.getElementsByTagNameNS(MATH_NS, '*').length;
  }

  /** The parts a big block comes in, in document order: each formula, and of a big formula its MathML copy and the
   *  pieces of its drawing. */
  function partsOf(block) {
    var out = [];
    var formulas = block.querySelectorAll('.katex');
    for (var i = 0; i < formulas.length; i++) {
      var f = formulas[i];
      if (size(f) <= SPLIT) {
        out.push(f);
        continue;
      }
      var pieces = f.querySelectorAll(':scope > .katex-mathml, :scope > .katex-html > .base');
      for (var j = 0; j < pieces.length; j++) out.push(pieces[j]);
    }
    return out;
  }

  /** Shows items[i]; returns its cost in elements (a block that comes in parts costs what is not in its parts). */
  function take(i, split) {
    var e = items[i];
    if (e.classList.contains('tg-wait')) {
      e.classList.remove('tg-wait');
      return size(e);
    }
    var n = size(e);
    if (split && n > SPLIT) {
      var parts = partsOf(e);
      for (var j = 0; j < parts.length; j++) {
        parts[j].classList.add('tg-wait'); // while the block is still left out: no style work yet
        n -= size(parts[j]);
        items.splice(i + 1 + j, 0, parts[j]);
      }
    }
    e.classList.add('tg-in');
    return n;
  }

  function finish() {
    if (done) return;
    done = true;
    if (chapter) chapter.style.minHeight = '';
    root.setAttribute('data-tg-laid-out', '');
    d.dispatchEvent(new Event('tg:laid-out'));
  }

  /** Lays out every block still left out, now (one long task: only when the reader needs the whole page). */
  function all() {
    if (done) return;
    try {
      var b = list();
      while (next < b.length) take(next++, false);
    } catch (e) {
      root.classList.remove('tg-later');
    }
    finish();
  }

  /** Keeps the chapter's height a few screens past what is laid out, changed only every STEP_SCREENS screens. */
  function reserve(last) {
    var y = w.scrollY;
    laidBottom = Math.max(laidBottom, last.getBoundingClientRect().bottom + y);
    var step = STEP_SCREENS * w.innerHeight;
    var top = chapter.getBoundingClientRect().top + y;
    var want = Math.ceil((laidBottom + 2 * w.innerHeight) / step) * step - top;
    if (want > reserved) {
      reserved = want;
      chapter.style.minHeight = want + 'px';
    }
  }

  function slice() {
    if (done) return;
    try {
      var b = list();
      var t0 = performance.now();
      var first = next;
      var n = 0;
      var filled = laidBottom > w.scrollY + w.innerHeight; // the first screen is shown whole, block by block
      while (next < b.length && (next === first || n < budget)) n += take(next++, filled);
      void b[next - 1].offsetHeight; // lay them out now, inside this slice's time: one layout per slice
      // The next slice's size, from this one's time (style and layout work goes with the number of elements).
      var ratio = SLICE_MS / Math.max(0.5, performance.now() - t0);
      budget = Math.max(20, Math.round(budget * Math.min(2, Math.max(0.5, ratio))));
      if (next < b.length) {
        if (chapter) reserve(b[next - 1]);
        return void setTimeout(slice, 0);
      }
    } catch (e) {
      root.classList.remove('tg-later');
    }
    finish();
  }

  function onClick(e) {
    var t = e.target;
    if (t && t.closest && (t.closest('a[href^="#"]') || t.closest('.chapter button'))) all();
  }
  function onKey(e) {
    var k = e.key;
    // Find in page (the browser's find bar opens after this).
    if ((e.ctrlKey || e.metaKey) && (k === 'f' || k === 'F' || k === 'g' || k === 'G')) all();
    if (k !== 'End' || e.defaultPrevented) return;
    var t = e.target;
    // Fields and figures have an End of their own.
    if (t && t.closest && t.closest('input, textarea, select, [contenteditable], tg-figure')) return;
    all();
    // The browser would scroll to the end it knew before this key (its scroll range is from the last frame).
    e.preventDefault();
    w.scrollTo(0, d.documentElement.scrollHeight);
  }
  function onScroll() {
    // The reader is about to see the gap: where nothing is laid out, or a block's parts still left out (they come in
    // document order, so all of them lie below the last part shown, at laidBottom).
    if (laidBottom && w.scrollY + 1.5 * w.innerHeight > laidBottom) all();
  }
  function onHash() {
    all();
    var target = null;
    try {
      target = d.getElementById(decodeURIComponent(w.location.hash.slice(1)));
    } catch (e) {} // a malformed fragment names nothing
    if (target) target.scrollIntoView();
  }

  w.addEventListener('click', onClick, true); // capture: before the link's own scroll, and before the page's handlers
  w.addEventListener('keydown', onKey, true);
  w.addEventListener('scroll', onScroll, { passive: true });
  w.addEventListener('hashchange', onHash);
  w.addEventListener('beforeprint', all);
  d.addEventListener('DOMContentLoaded', function () {
    setTimeout(slice, 0);
  });
  d.addEventListener('tg:laid-out', function () {
    w.removeEventListener('click', onClick, true);
    w.removeEventListener('keydown', onKey, true);
    w.removeEventListener('scroll', onScroll, { passive: true });
    w.removeEventListener('hashchange', onHash);
    w.removeEventListener('beforeprint', all);
  });
})(window, document);
