// Wide equations scroll inside their own box; one that overflows becomes a focusable, labelled region for keyboards.
export function initEquations(): void {
  const boxes = document.querySelectorAll<HTMLElement>('.eq-body');
  const labels = new Map<HTMLElement, string>();
  let unnumbered = 0;
  for (const box of boxes) {
    const number = box.closest('.equation')?.querySelector('.eq-number')?.textContent?.replace(/[()]/g, '');
    labels.set(box, number ? `Equation ${number}, scrolls sideways` : `Unnumbered equation ${++unnumbered}, scrolls sideways`);
  }
  const mark = (box: HTMLElement) => {
    const overflows = box.scrollWidth > box.clientWidth + 1;
    if (overflows === box.hasAttribute('tabindex')) return;
    if (overflows) {
      box.tabIndex = 0;
      box.setAttribute('role', 'region');
      box.setAttribute('aria-label', labels.get(box) ?? 'Equation, scrolls sideways');
    } else {
      box.removeAttribute('tabindex');
      box.removeAttribute('role');
      box.removeAttribute('aria-label');
    }
  };
  const ro = new ResizeObserver((entries) => {
    for (const e of entries) mark(e.target as HTMLElement);
  });
  for (const box of boxes) ro.observe(box);
}
