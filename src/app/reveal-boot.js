// The chapter's first layout, in slices. Before first paint (it is part of the blocking boot script, see
// src/content/vite-plugin.ts), this marks the page `tg-later`: chapter.css then leaves every block of every section,
// and the footer, out of the layout (display: none, screens only; print and no-JS readers get the whole page at
// once). From DOMContentLoaded on, the blocks come back in document order, a few at a time: each slice adds as many
// blocks as the last slice's time says fit in about SLICE_MS (counted in elements), lays them out, and yields. Laid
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
  var SLICE_MS = 8; // a slice is one task; under Lighthouse's 4× mobile CPU slowdown, 8 ms counts as 32, under 50
  var STEP_SCREENS = 10;
  var nav = w.performance && performance.getEntriesByType ? performance.getEntriesByType('navigation')[0] : null;
  var restores = nav && (nav.type === 'reload' || nav.type === 'back_forward');
  if (w.location.hash || restores || !w.Element || !Element.prototype.closest) return;
  root.classList.add('tg-later');

  var blocks = null;
  var chapter = null;
  var next = 0;
  var laidBottom = 0; // document y of the end of what is laid out
  var reserved = 0;
  var budget = 150; // elements per slice, adapted to take about SLICE_MS
  var done = false;

  function list() {
    if (!blocks) {
      chapter = d.querySelector('.chapter');
      blocks = Array.prototype.slice.call(d.querySelectorAll('.chapter > section > *'));
      var footer = d.querySelector('body > footer');
      if (footer) blocks.push(footer);
    }
    return blocks;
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
      while (next < b.length) b[next++].classList.add('tg-in');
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
      while (next < b.length && (next === first || n < budget)) n += 1 + b[next++].getElementsByTagName('*').length;
      for (var i = first; i < next; i++) b[i].classList.add('tg-in');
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
    if (laidBottom && w.scrollY + 1.5 * w.innerHeight > laidBottom) all(); // the reader is about to see the gap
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
