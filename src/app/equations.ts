// Wide equations scroll inside their own box; one that overflows becomes a focusable, labelled region for keyboards.
export function initEquations(): void {
  const boxes = document.querySelectorAll<HTMLElement>('.eq-body');
  const mark = (box: HTMLElement) => {
    const overflows = box.scrollWidth > box.clientWidth + 1;
    if (overflows === box.hasAttribute('tabindex')) return;
    if (overflows) {
      const number = box.closest('.equation')?.querySelector('.eq-number')?.textContent;
      box.tabIndex = 0;
      box.setAttribute('role', 'region');
      box.setAttribute('aria-label', `${number ? `Equation ${number.replace(/[()]/g, '')}` : 'Equation'}, scrolls sideways`);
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
