// Before first paint (a blocking external script: the CSP forbids inline ones): the remembered theme, and a flag for JS-only UI.
(function (d) {
  try {
    var t = localStorage.getItem('tg-theme');
    if (t === 'light' || t === 'dark') d.setAttribute('data-theme', t);
  } catch (e) {}
  d.classList.add('js');
})(document.documentElement);
