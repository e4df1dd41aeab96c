// Mounts one figure's three.js scene into its element: its canvas (drawn by the shared renderer's draw thread), the
// camera and its orbit, the labels' layout, the overlay (handle hit regions), dragging handles with pointer capture,
// and hover picking of arrows.
import { Mesh, PerspectiveCamera, Raycaster, Vector2, Vector3 } from 'three';
import { coarsePointer, freeReach, type FigureDefinition, type FigureScene, type HandleSpec, type SceneContext, type Source } from './contract.ts';
import type { AnyState, Vec3Value } from '../embed/schema.ts';
import { PALETTES, rgbBytes, type ThemeName } from '../embed/palette.ts';
import { HANDLE_PX, RING_INSET_PX } from '../embed/styles.ts';
import { unitize } from '../math/index.ts';
import { Kit } from './kit.ts';
import { keepInside, separateLabels, type Bounds, type LabelBox } from './label-layout.ts';
import { getSharedRenderer, type RenderView } from './renderer.ts';

/** What the element gives the scene (the element itself never imports three). */
export interface SceneHost {
  readonly stage: HTMLElement;
  readonly overlay: HTMLElement;
  readonly tools: HTMLElement;
  readonly theme: ThemeName;
  getState(): AnyState;
  setState(partial: Record<string, unknown>, source?: Source): boolean;
  highlight(key: string | null): void;
  /** The WebGL context was lost: show the still. */
  lost(): void;
  /** No WebGL context can be made: show the still and say why. */
  failed(reason: string): void;
  /** It is back: build again. */
  restored(): void;
  /** The draw thread has put the view's first picture on its canvas: the view can take the still's place. */
  drawn(): void;
}

export interface MountedScene {
  update(state: AnyState, derived: unknown): void;
  highlight(key: string | null): void;
  handlePosition(id: string): { x: number; y: number } | null;
  /** The labels drawn in the last frame, boxes in client coordinates (CSS px). */
  labelBoxes(): DrawnLabel[];
  /** Takes the scene down. With `keepPicture` its canvas stays, showing its last picture, until the function returned
   *  is called (a figure rebuilt in another theme: the new view's canvas goes over it, and is empty until its first
   *  picture); otherwise it goes at once and the function does nothing. */
  dispose(keepPicture?: boolean): () => void;
}

export interface DrawnLabel { text: string; left: number; top: number; width: number; height: number; lit: boolean }

const DEG = Math.PI / 180;
const SNAP = 3 * DEG; // drags within 3° of a handle's snap direction land exactly on it

interface HandleRuntime {
  spec: HandleSpec;
  el: HTMLElement;
  knob: Mesh;
  world: Vector3;
  /** Where it is on the stage this frame (CSS px), and where it was last written. */
  x: number;
  y: number;
  lastX: number;
  lastY: number;
}

// Scratch values (module-private; reused on every pointer move so a drag allocates no three objects).
const _ndc = new Vector2();
const _v1 = new Vector3();
const _v2 = new Vector3();
const _v3 = new Vector3();
const _raycaster = new Raycaster();

export function mountScene(def: FigureDefinition, host: SceneHost): MountedScene | { error: string } {
  const shared = getSharedRenderer();
  if ('error' in shared) return shared;
  if (shared.lost) return { error: 'the graphics context is being restored.' };

  const palette = PALETTES[host.theme];
  const kit = new Kit(palette, host.overlay);
  // The view's canvas: under the overlay (handles, tools), over the still; the draw thread draws into it.
  const canvas = document.createElement('canvas');
  canvas.setAttribute('aria-hidden', 'true');
  canvas.className = 'view';
  host.stage.insertBefore(canvas, host.overlay);
  let view: RenderView | null = null;
  const requestRender = () => shared.request(view ?? undefined);
  const ctx: SceneContext<AnyState> = {
    kit,
    theme: host.theme,
    palette,
    getState: host.getState,
    setState: (p, source = 'pointer') => host.setState(p as Record<string, unknown>, source),
    highlight: host.highlight,
    requestRender,
  };
  const fs: FigureScene<AnyState, unknown> = def.scene(ctx);
  const camera = fs.camera ?? kit.camera();

  // ── the orbit (camera placement only; figure transforms come from src/math) ─────────────────────────────
  const orbit = { az: 35 * DEG, el: 20 * DEG, dist: 6.2 };
  const TARGET_Y = 0.15; // look slightly above the origin: the axes reach higher (labels) than the sphere reaches low
  const placeCamera = () => {
    const c = Math.cos(orbit.el);
    camera.position.set(orbit.dist * c * Math.sin(orbit.az), TARGET_Y + orbit.dist * Math.sin(orbit.el), orbit.dist * c * Math.cos(orbit.az));
    camera.up.set(0, 1, 0);
    camera.lookAt(0, TARGET_Y, 0);
    camera.updateMatrixWorld();
  };
  placeCamera();
  let width = 0;
  let height = 0;
  const setAspect = (w: number, h: number) => {
    if (w === width && h === height) return;
    width = w;
    height = h;
    camera.aspect = w / h;
    // Keep the unit sphere and the axes in view in tall and wide boxes alike.
    camera.fov = w >= h ? 30 : 2 * Math.atan(Math.tan(15 * DEG) * (h / w)) / DEG;
    camera.updateProjectionMatrix();
  };

  // ── handles ─────────────────────────────────────────────────────────────────────────────────────────────
  const handles: HandleRuntime[] = (def.handles ?? []).map((spec) => {
    const el = document.createElement('div');
    el.className = 'handle';
    el.dataset.handle = spec.id;
    el.tabIndex = 0;
    el.setAttribute('role', 'application');
    el.setAttribute('aria-roledescription', 'draggable handle');
    el.setAttribute('aria-label', `${spec.label}: drag it, or use the arrow keys to turn it (Shift for fine steps)${spec.kind === 'free' ? ', Page Up and Page Down to lengthen and shorten it' : ''}`);
    host.overlay.append(el);
    // Its ring comes and goes with focus: the labels then move off it or back (syncOverlay).
    el.addEventListener('focus', () => requestRender());
    el.addEventListener('blur', () => requestRender());
    const knob = kit.dot('accent', 0.05);
    fs.scene.add(knob);
    return { spec, el, knob, world: new Vector3(), x: 0, y: 0, lastX: NaN, lastY: NaN };
  });

  const handleWorld = (h: HandleRuntime, state: AnyState) => {
    const v = state[h.spec.field] as Vec3Value;
    if (h.spec.kind === 'sphere') {
      const u = unitize(v);
      const r = h.spec.radius ?? 1;
      h.world.set(u[0] * r, u[1] * r, u[2] * r);
    } else {
      h.world.set(v[0], v[1], v[2]);
      const cap = freeReach(h.spec);
      if (h.spec.shortenBeyondRadius && h.world.length() > cap) h.world.setLength(cap);
    }
    h.knob.matrix.makeTranslation(h.world.x, h.world.y, h.world.z); // a position only, no figure matrix
    h.knob.matrixWorldNeedsUpdate = true;
  };

  const project = (world: Vector3, out: Vector3, w: number, h: number) => {
    out.copy(world).project(camera);
    const inFront = out.z < 1;
    out.set(((out.x + 1) / 2) * w, ((1 - out.y) / 2) * h, out.z);
    return inFront;
  };

  // The labels' boxes on the screen, kept apart (separateLabels); made once, rewritten each frame. The ring drawn
  // round a focused or dragged handle (.handle::after in src/embed/styles.ts) comes first, so the labels keep off
  // it too: the axis's own label sits that close to its tip.
  const RING = HANDLE_PX - 2 * RING_INSET_PX;
  const bounds: Bounds = { w: 0, h: 0, margin: 2 }; // the stage; a label keeps 2 px inside its edges
  const boxes: LabelBox[] = [];
  const fronts: boolean[] = [];
  const box = (i: number) => (boxes[i] ??= { x: 0, y: 0, w: 0, h: 0 });
  /** Each handle's knob on a stage of w × h CSS px (its x, y). */
  const projectHandles = (w: number, h: number) => {
    for (const hd of handles) {
      project(hd.world, _v1, w, h);
      hd.x = _v1.x;
      hd.y = _v1.y;
    }
  };
  const syncOverlay = (w: number, h: number) => {
    const labels = kit.labels;
    for (const l of labels) l.measure(w);
    projectHandles(w, h);
    let k = 0;
    for (const hd of handles) {
      if (hd === dragged() || hd.el.matches(':focus-visible')) {
        const b = box(k++);
        b.x = hd.x;
        b.y = hd.y;
        b.w = b.h = RING;
      }
    }
    for (let i = 0; i < labels.length; i++) {
      const l = labels[i]!;
      const b = box(k + i);
      fronts[i] = project(l.world, _v1, w, h);
      b.x = _v1.x;
      b.y = _v1.y;
      b.w = l.visible && fronts[i] ? l.width : 0;
      b.h = l.height;
    }
    bounds.w = w;
    bounds.h = h;
    keepInside(boxes, k, k + labels.length, bounds);
    separateLabels(boxes, k + labels.length, undefined, bounds);
    for (let i = 0; i < labels.length; i++) labels[i]!.place(boxes[k + i]!.x, boxes[k + i]!.y, fronts[i]!);
    moveHandleElements();
  };
  // A handle being dragged keeps its element where the drag began (the pointer is captured; moving the element
  // would change the page on every move): the draw thread draws its ring at the knob instead.
  const moveHandleElements = () => {
    for (const hd of handles) {
      if (hd === dragged()) continue;
      if (Math.abs(hd.x - hd.lastX) < 0.25 && Math.abs(hd.y - hd.lastY) < 0.25) continue;
      hd.lastX = hd.x;
      hd.lastY = hd.y;
      hd.el.style.transform = `translate(${hd.x.toFixed(1)}px, ${hd.y.toFixed(1)}px)`;
    }
  };
  // Until the first frame, update() puts the handles' elements on their knobs itself: that frame waits for the
  // stage's first size and visibility callbacks and a frame (70–400 ms after mounting here, under load), and in
  // between a press, a tap or a focus ring would otherwise land at the stage's corner (measured: CI's drag test
  // once pressed there and orbited instead).
  let framesPlaceHandles = false;
  const placeHandlesBeforeFirstFrame = () => {
    if (framesPlaceHandles || !handles.length) return;
    const r = host.stage.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return;
    setAspect(r.width, r.height);
    projectHandles(r.width, r.height);
    moveHandleElements();
  };

  const ring = { radius: RING / 2, width: 3, color: palette.accent };
  view = {
    stage: host.stage,
    canvas,
    background: rgbBytes(palette.stage).map((c) => c / 255) as [number, number, number],
    scene: fs.scene,
    camera,
    beforeRender(w, h) {
      setAspect(w, h);
      syncOverlay(w, h);
      framesPlaceHandles = true;
    },
    overlay(labels, rings) {
      for (const l of kit.labels) {
        const d = l.draw();
        if (d) labels.push(d);
      }
      const hd = dragged();
      if (hd) rings.push({ x: hd.x, y: hd.y, ...ring });
    },
    lost() {
      shared.whenRestored(host.restored);
      host.lost();
    },
    failed(reason) {
      host.failed(reason);
    },
    drawn() {
      host.drawn();
    },
  };

  // ── pointer input ──────────────────────────────────────────────────────────────────────────────────────
  let drag: { kind: 'handle'; h: HandleRuntime; id: number; rect: DOMRect } | { kind: 'orbit'; id: number; x: number; y: number } | null = null;
  let hoverKey: string | null = null;
  const dragged = () => (drag?.kind === 'handle' ? drag.h : null);
  const coarse = coarsePointer();
  let orbitOn = false;
  let orbitButton: HTMLButtonElement | null = null;
  if (coarse) {
    // Touch: one finger scrolls the page unless the reader turns orbiting on (the handles always take their drag).
    orbitButton = document.createElement('button');
    orbitButton.type = 'button';
    orbitButton.textContent = 'Turn view';
    orbitButton.setAttribute('aria-pressed', 'false');
    orbitButton.addEventListener('click', () => {
      orbitOn = !orbitOn;
      orbitButton!.setAttribute('aria-pressed', String(orbitOn));
      host.stage.classList.toggle('orbit-on', orbitOn);
    });
    host.tools.append(orbitButton);
  }

  const setNdc = (clientX: number, clientY: number, rect: DOMRect) => {
    _ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -(((clientY - rect.top) / rect.height) * 2 - 1));
    setAspect(rect.width, rect.height);
    _raycaster.setFromCamera(_ndc, camera);
  };

  /** Sphere drag: the ray ∩ sphere point nearer the current tip, else the silhouette point nearest the ray. */
  const sphereTarget = (h: HandleRuntime, out: Vector3): Vector3 => {
    const r = h.spec.radius ?? 1;
    const o = _raycaster.ray.origin;
    const d = _raycaster.ray.direction;
    const b = o.dot(d);
    const c = o.lengthSq() - r * r;
    const disc = b * b - c;
    if (disc >= 0) {
      const sq = Math.sqrt(disc);
      _v2.copy(d).multiplyScalar(-b - sq).add(o);
      _v3.copy(d).multiplyScalar(-b + sq).add(o);
      return out.copy(_v2.distanceToSquared(h.world) <= _v3.distanceToSquared(h.world) ? _v2 : _v3).divideScalar(r);
    }
    // Silhouette: S·C = r², |S| = r, in the plane of the camera, the origin and the ray.
    const cl = o.length();
    _v2.copy(o).divideScalar(cl); // ĉ
    _v3.copy(d).multiplyScalar(-b).add(o); // the ray's point nearest the origin
    _v3.addScaledVector(_v2, -_v3.dot(_v2)).normalize(); // ŵ ⟂ ĉ toward the ray
    const a = (r * r) / cl;
    const s = Math.sqrt(Math.max(0, r * r - a * a));
    return out.copy(_v2).multiplyScalar(a).addScaledVector(_v3, s).divideScalar(r);
  };

  /** Free drag: the camera-facing plane through the current tip. */
  const freeTarget = (h: HandleRuntime, out: Vector3): Vector3 | null => {
    camera.getWorldDirection(_v2);
    const denom = _v2.dot(_raycaster.ray.direction);
    if (Math.abs(denom) < 1e-6) return null;
    const t = _v2.dot(_v3.copy(h.world).sub(_raycaster.ray.origin)) / denom;
    out.copy(_raycaster.ray.direction).multiplyScalar(t).add(_raycaster.ray.origin);
    const cap = freeReach(h.spec);
    if (out.length() > cap) out.setLength(cap);
    return out;
  };

  const dragTo = (h: HandleRuntime, clientX: number, clientY: number, rect: DOMRect) => {
    setNdc(clientX, clientY, rect);
    const p = h.spec.kind === 'sphere' ? sphereTarget(h, _v1) : freeTarget(h, _v1);
    if (!p) return;
    let x = p.x, y = p.y, z = p.z;
    if (h.spec.kind === 'sphere') {
      for (const s of h.spec.snapTo ?? []) {
        const cos = (x * s[0] + y * s[1] + z * s[2]) / Math.hypot(s[0], s[1], s[2]);
        if (cos > Math.cos(SNAP)) [x, y, z] = s;
      }
    }
    host.setState({ [h.spec.field]: [x, y, z] }, 'pointer');
  };

  const pickArrow = (px: number, py: number): string | null => {
    let best: string | null = null;
    let bestD = 9; // px
    for (const a of kit.arrows) {
      if (!a.key || !a.object.visible) continue;
      project(a.from, _v2, width, height);
      project(a.tip, _v3, width, height);
      const dx = _v3.x - _v2.x, dy = _v3.y - _v2.y;
      const l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - _v2.x) * dx + (py - _v2.y) * dy) / l2)) : 0;
      const d = Math.hypot(px - (_v2.x + t * dx), py - (_v2.y + t * dy));
      if (d < bestD) {
        bestD = d;
        best = a.key;
      }
    }
    return best;
  };

  const onPointerDown = (e: PointerEvent) => {
    if (drag || e.button !== 0) return;
    const target = e.composedPath()[0] as HTMLElement;
    const id = target?.dataset?.handle;
    const h = id ? handles.find((x) => x.spec.id === id) : undefined;
    if (h) {
      e.preventDefault();
      h.el.setPointerCapture(e.pointerId);
      h.el.classList.add('dragging');
      h.el.focus({ preventScroll: true });
      drag = { kind: 'handle', h, id: e.pointerId, rect: host.stage.getBoundingClientRect() };
      requestRender(); // the ring
      return;
    }
    // A tool button (Turn view) is pressed, not dragged. Anything else on the stage turns the view: its picture, the
    // overlay, or the still, which is on top until the first frame is drawn.
    if (host.tools.contains(target)) return;
    if (e.pointerType === 'mouse' || orbitOn) {
      host.stage.setPointerCapture(e.pointerId);
      drag = { kind: 'orbit', id: e.pointerId, x: e.clientX, y: e.clientY };
    }
  };

  const onPointerMove = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) {
      if (drag.kind === 'handle') dragTo(drag.h, e.clientX, e.clientY, drag.rect);
      else {
        orbit.az -= (e.clientX - drag.x) * 0.008;
        orbit.el = Math.max(-85 * DEG, Math.min(85 * DEG, orbit.el + (e.clientY - drag.y) * 0.008));
        drag.x = e.clientX;
        drag.y = e.clientY;
        placeCamera();
        requestRender();
      }
      return;
    }
    if (e.pointerType !== 'mouse' || e.buttons !== 0 || !width) return;
    const rect = host.stage.getBoundingClientRect();
    const key = pickArrow(e.clientX - rect.left, e.clientY - rect.top);
    if (key !== hoverKey) {
      hoverKey = key;
      host.highlight(key);
    }
  };

  const endDrag = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.id) return;
    const wasHandle = drag.kind === 'handle';
    if (drag.kind === 'handle') drag.h.el.classList.remove('dragging');
    drag = null;
    if (wasHandle) requestRender(); // its element goes to the knob, and the drawn ring goes
  };

  const onPointerLeave = () => {
    if (hoverKey !== null && !drag) {
      hoverKey = null;
      host.highlight(null);
    }
  };

  const stage = host.stage;
  stage.addEventListener('pointerdown', onPointerDown);
  stage.addEventListener('pointermove', onPointerMove);
  stage.addEventListener('pointerup', endDrag);
  stage.addEventListener('pointercancel', endDrag);
  stage.addEventListener('lostpointercapture', endDrag);
  stage.addEventListener('pointerleave', onPointerLeave);

  shared.add(view);
  const theView = view;

  return {
    update(state, derived) {
      fs.update(state, derived);
      for (const h of handles) handleWorld(h, state);
      placeHandlesBeforeFirstFrame();
      requestRender();
    },
    highlight(key) {
      kit.highlight(key);
      fs.highlight?.(key);
      requestRender();
    },
    labelBoxes() {
      const rect = stage.getBoundingClientRect();
      const out: DrawnLabel[] = [];
      for (const l of kit.labels) {
        const b = l.box();
        if (b) out.push({ ...b, left: rect.left + b.left, top: rect.top + b.top });
      }
      return out;
    },
    handlePosition(id) {
      const h = handles.find((x) => x.spec.id === id);
      if (!h) return null;
      const rect = stage.getBoundingClientRect();
      setAspect(rect.width, rect.height);
      project(h.world, _v1, rect.width, rect.height);
      return { x: rect.left + _v1.x, y: rect.top + _v1.y };
    },
    dispose(keepPicture = false) {
      const dropView = shared.remove(theView, keepPicture);
      const release = () => {
        dropView(); // does nothing the second time
        canvas.remove();
      };
      if (!keepPicture) release();
      stage.removeEventListener('pointerdown', onPointerDown);
      stage.removeEventListener('pointermove', onPointerMove);
      stage.removeEventListener('pointerup', endDrag);
      stage.removeEventListener('pointercancel', endDrag);
      stage.removeEventListener('lostpointercapture', endDrag);
      stage.removeEventListener('pointerleave', onPointerLeave);
      for (const h of handles) h.el.remove();
      orbitButton?.remove();
      stage.classList.remove('orbit-on');
      fs.dispose?.();
      kit.dispose();
      return release;
    },
  };
}
