// The chapter's KaTeX faces, asked for right after the first paint rather than when laid-out text first needs each
// one: the slices (reveal-boot.js) reach the first use of Size3 or AMS seconds in, and every face arriving then
// restyled and re-laid out all that was shown so far. Not before the first paint: those bytes would compete with
// what it needs. FACES is filled in by the build from src/content/katex-faces.ts: [family, weight, style] triples.
(function (w, d) {
  var FACES = /*tg:faces*/ [];
  var asked = false;
  function ask() {
    if (asked) return;
    asked = true;
    try {
      d.fonts.forEach(function (f) {
        var family = f.family.replace(/^["']|["']$/g, '');
        var weight = f.weight === 'normal' ? '400' : f.weight === 'bold' ? '700' : String(f.weight);
        for (var i = 0; i < FACES.length; i++) {
          if (FACES[i][0] === family && FACES[i][1] === weight && FACES[i][2] === f.style) {
            f.load().catch(function () {}); // a face that fails shows in the fallback font, as it would anyway
          }
        }
      });
    } catch (e) {} // no CSS Font Loading API: the faces load when used
  }
  var P = w.PerformanceObserver;
  if (P && P.supportedEntryTypes && P.supportedEntryTypes.indexOf('paint') >= 0) {
    new P(function (list) {
      if (list.getEntriesByName('first-contentful-paint').length) setTimeout(ask, 0);
    }).observe({ type: 'paint', buffered: true });
  } else {
    // No paint timing: once everything the page asked for has loaded.
    w.addEventListener('load', function () {
      setTimeout(ask, 0);
    });
  }
})(window, document);
