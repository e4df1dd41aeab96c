// Wide equations scroll inside their own box; one that overflows becomes a focusable, labelled region for keyboards.
//
// Which boxes overflow changes only when their widths or their contents' do. While the chapter is laid out in slices
// (reveal-boot.js) the boxes appear one by one, so each is watched. Once it is all laid out a box's size follows the
// chapter's (its width, or its height as fonts arrive) or the viewport's (a media query), so the chapter, the window
// and the fonts are watched instead: the browser checks every watched box in every frame it draws, and the 71 boxes
// cost 65 µs of the main thread's 1.2 ms a frame while a figure was dragged (CDP trace,
// LocalFrameView::NotifyResizeObservers).
export function initEquations(): void {
  const boxes = [...document.querySelectorAll<HTMLElement>('.eq-body')];
  if (!boxes.length) return;
  const labels = new Map<HTMLElement, string>();
  let unnumbered = 0;
  for (const box of boxes) {
    const number = box.closest('.equation')?.querySelector('.eq-number')?.textContent?.replace(/[()]/g, '');
    labels.set(box, number ? `Equation ${number}, scrolls sideways` : `Unnumbered equation ${++unnumbered}, scrolls sideways`);
  }
  /** Marks each box as its overflow says: all sizes read first, then the attributes written (one layout). */
  const mark = (which: readonly HTMLElement[]) => {
    const overflows = which.map((box) => box.scrollWidth > box.clientWidth + 1);
    which.forEach((box, i) => {
      if (overflows[i] === box.hasAttribute('tabindex')) return;
      if (overflows[i]) {
        box.tabIndex = 0;
        box.setAttribute('role', 'region');
        box.setAttribute('aria-label', labels.get(box) ?? 'Equation, scrolls sideways');
      } else {
        box.removeAttribute('tabindex');
        box.removeAttribute('role');
        box.removeAttribute('aria-label');
      }
    });
  };
  const markAll = () => mark(boxes);

  const root = document.documentElement;
  const chapter = boxes[0]!.closest<HTMLElement>('.chapter') ?? document.body;
  const eachBox = new ResizeObserver((entries) => mark(entries.map((e) => e.target as HTMLElement)));
  const watchChapter = () => {
    eachBox.disconnect();
    new ResizeObserver(markAll).observe(chapter); // its first call, once laid out, marks every box
    let queued = 0;
    const later = () => {
      if (!queued) queued = requestAnimationFrame(() => ((queued = 0), markAll()));
    };
    addEventListener('resize', later);
    document.fonts?.addEventListener('loadingdone', later); // a face can widen a formula and leave its box's size
  };
  const laidOut = !root.classList.contains('tg-later') || root.hasAttribute('data-tg-laid-out');
  if (laidOut) return watchChapter();
  for (const box of boxes) eachBox.observe(box);
  document.addEventListener('tg:laid-out', watchChapter, { once: true });
}
