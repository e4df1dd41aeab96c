// Contents: marks the section (and subsection) being read with aria-current, and closes the narrow-screen menu on a choice.
export function initToc(): void {
  const links = [...document.querySelectorAll<HTMLAnchorElement>('.toc a[href^="#"]')];
  const ids = [...new Set(links.map((a) => decodeURIComponent(a.hash.slice(1))))];
  const targets = ids.map((id) => document.getElementById(id)).filter((el): el is HTMLElement => el !== null);
  if (targets.length === 0) return;
  const sections = targets.filter((el) => el.tagName === 'SECTION');
  const subsections = targets.filter((el) => el.tagName !== 'SECTION');
  let current = '';

  const update = () => {
    const line = innerHeight * 0.3;
    const above = (el: HTMLElement) => el.getBoundingClientRect().top <= line;
    const section = sections.filter(above).at(-1);
    const inSection = section ? subsections.filter((h) => section.contains(h) && above(h)).at(-1) : undefined;
    const active = [section?.id, inSection?.id].filter(Boolean) as string[];
    const key = active.join(' ');
    if (key === current) return;
    current = key;
    for (const a of links) {
      if (active.includes(decodeURIComponent(a.hash.slice(1)))) a.setAttribute('aria-current', 'location');
      else a.removeAttribute('aria-current');
    }
    keepVisible([...document.querySelectorAll<HTMLAnchorElement>('.toc-side a[aria-current]')].at(-1) ?? null);
  };

  const io = new IntersectionObserver(update, { rootMargin: '0px 0px -70% 0px' });
  for (const el of targets) io.observe(el); // its first callback (after the first layout) sets the current entry

  const menu = document.querySelector<HTMLDetailsElement>('.toc-menu');
  menu?.addEventListener('click', (e) => {
    if ((e.target as Element).closest('a')) menu.open = false;
  });
  addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && menu?.open) {
      menu.open = false;
      menu.querySelector('summary')?.focus();
    }
  });
}

/** Scrolls the sidebar (never the page) so the highlighted entry stays in sight. */
function keepVisible(a: HTMLElement | null): void {
  const side = a?.closest<HTMLElement>('.toc-side');
  if (!a || !side || side.scrollHeight <= side.clientHeight) return;
  const box = side.getBoundingClientRect();
  const r = a.getBoundingClientRect();
  if (r.top < box.top || r.bottom > box.bottom) side.scrollTop += r.top - box.top - side.clientHeight / 3;
}
