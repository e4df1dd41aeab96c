// Two shared IntersectionObservers for all figures: "near" (within one viewport) builds scenes, "visible" animates.
type Callback = (near: boolean, visible: boolean) => void;

interface Entry {
  cb: Callback;
  near: boolean;
  visible: boolean;
}

const entries = new WeakMap<Element, Entry>();
let nearObserver: IntersectionObserver | null = null;
let visibleObserver: IntersectionObserver | null = null;

function observers(): [IntersectionObserver, IntersectionObserver] {
  nearObserver ??= new IntersectionObserver(
    (list) => {
      for (const e of list) {
        const entry = entries.get(e.target);
        if (!entry) continue;
        entry.near = e.isIntersecting;
        entry.cb(entry.near, entry.visible);
      }
    },
    { rootMargin: '100% 0px 100% 0px' },
  );
  visibleObserver ??= new IntersectionObserver((list) => {
    for (const e of list) {
      const entry = entries.get(e.target);
      if (!entry) continue;
      entry.visible = e.isIntersecting;
      entry.cb(entry.near, entry.visible);
    }
  });
  return [nearObserver, visibleObserver];
}

export function observeProximity(el: Element, cb: Callback): void {
  if (typeof IntersectionObserver !== 'function') {
    cb(true, true); // very old browsers: treat everything as near
    return;
  }
  entries.set(el, { cb, near: false, visible: false });
  const [n, v] = observers();
  n.observe(el);
  v.observe(el);
}

export function unobserveProximity(el: Element): void {
  entries.delete(el);
  nearObserver?.unobserve(el);
  visibleObserver?.unobserve(el);
}
