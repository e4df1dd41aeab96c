// <tg-figure name="…">: one figure's element — state, validation, layout, stills, keyboard, live region. No three here:
// three.js and the figure's own module are separate chunks, loaded when the figure nears the viewport.
import { coarsePointer, freeReach, type FigureDefinition, type FigurePanel, type HandleSpec, type Source } from '../scenes/contract.ts';
import type { MountedScene, SceneHost } from '../scenes/runtime.ts';
import { ALL_FIELD_NAMES, SCHEMAS } from '../scenes/schemas.ts';
import { isFigureName } from './figure-names.ts';
import { h } from './dom.ts';
import { MessageStrip } from './strip.ts';
import type { ThemeName } from './palette.ts';
import { applyPartial, formatField, parseField, quote, type AnyState, type Schema, type Vec3Value } from './schema.ts';
import { STYLES } from './styles.ts';
import { observeProximity, unobserveProximity } from './proximity.ts';
import { paintablesIn, type Paintable } from './painted-text.ts';
import { startDrawThread } from '../scenes/draw/port.ts';

type FigureModule = { default: FigureDefinition };
const FIGURE_MODULES = import.meta.glob<FigureModule>('../scenes/*/figure.ts');
const loadRuntime = () => import('../scenes/runtime.ts');

export type FigureStatus = 'waiting' | 'loading' | 'live' | 'still' | 'error';

const reducedMotion = () => typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
const darkQuery = typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: dark)') : null;

const DEG = Math.PI / 180;
/** How often a stream of changes (a drag, Play) refreshes the panel's numbers: 5 a second. */
const PANEL_MS = 200;
/** A stream has ended (its numbers go back into the DOM, painted-text.ts) once no change has come for this long (less
 * than the live region's wait after a drag, so what it says and what the DOM holds agree) … */
const STREAM_REST_MS = 500;
/** … or, for Play, which never rests, this often: what assistive technology reads is never older. */
const STREAM_SYNC_MS = 1000;
/** How long after the draw thread says a view has its first picture the still under it is hidden (for assistive
 *  technology as well) and a theme change's old view taken away: the picture itself reaches the screen by another
 *  path, a few frames later under load. The picture is opaque, so until then it simply covers them. */
const COVER_MS = 600;

const themeQueue = new Set<TgFigure>();

/**
 * Resolves the themes of every figure that asked in this task together, in a microtask (before the next paint):
 * every read of the host's color-scheme first, then every write. A read per figure between writes would force a
 * style recalculation of the whole host page per figure (13 on the chapter page).
 */
function scheduleTheme(el: TgFigure): void {
  if (!themeQueue.size) {
    queueMicrotask(() => {
      const batch = [...themeQueue].filter((f) => f.isConnected);
      themeQueue.clear();
      const inputs = batch.map((f) => f.readThemeInput());
      batch.forEach((f, i) => f.applyTheme(inputs[i]!));
    });
  }
  themeQueue.add(el);
}

export class TgFigure extends HTMLElement {
  static get observedAttributes(): string[] {
    return ['name', 'theme', ...ALL_FIELD_NAMES];
  }

  private readonly shadow: ShadowRoot;
  private readonly wrap: HTMLElement;
  private readonly stage: HTMLElement;
  private readonly overlay: HTMLElement;
  private readonly tools: HTMLElement;
  private readonly strip = new MessageStrip();
  private readonly controlsEl: HTMLElement;
  private readonly panelEl: HTMLElement;
  private readonly below: HTMLElement;
  private readonly live: HTMLElement;

  private schema: Schema | null = null;
  private current: AnyState = Object.freeze({});
  private def: FigureDefinition | null = null;
  private derived: unknown = null;
  private panel: FigurePanel<AnyState, unknown> | null = null;
  private panelAt = -Infinity;
  private panelTimer = 0;
  /** The panel's boxes painted during the current stream (null: none is, the DOM shows the numbers). */
  private painted: Paintable[] | null = null;
  private paintedAt = 0;
  private streamAt = 0;
  private restTimer = 0;
  private mounted: MountedScene | null = null;
  /** True while a theme change rebuilds the scene (its still is not fetched for that moment). */
  private remounting = false;
  /** The view a theme change took down, still showing its last picture under the new one until that has drawn. */
  private releaseStale: (() => void) | null = null;
  private coverTimer = 0;
  /** The mounted view has had its first picture. */
  private viewDrawn = false;
  private loading: Promise<void> | null = null;
  private near = false;
  private visible = false;
  private connected = false;
  private reflecting = false;
  private themeName: ThemeName = 'light';
  private statusValue: FigureStatus = 'waiting';
  private readyResolve: (() => void) | null = null;
  private readyPromise: Promise<void>;
  private readonly pendingAttrs = new Map<string, string>();
  private alertTimer = 0;
  private noticeText = '';
  private hintText = '';
  private liveTimer = 0;
  private reflectTimer = 0;
  private playRaf = 0;
  private playLast = 0;
  private lit: string | null = null;
  /** Per handle, the direction the keys last gave it (the azimuth at a pole, the whole direction of a zero vector). */
  private directionMemory = new Map<string, { az: number; el: number }>();
  private themeObserver: MutationObserver | null = null;

  constructor() {
    super();
    this.readyPromise = new Promise((r) => (this.readyResolve = r));
    this.shadow = this.attachShadow({ mode: 'open' });
    this.overlay = h('div', { class: 'overlay', part: 'overlay' });
    this.tools = h('div', { class: 'tools' });
    this.stage = h('div', { class: 'stage', part: 'stage', role: 'group', tabindex: '0' },
      h('div', { class: 'still' }, h('slot')), this.overlay, this.tools);
    this.controlsEl = h('div', { class: 'controls', part: 'controls' });
    this.panelEl = h('div', { class: 'panel', part: 'panel' });
    this.live = h('div', { class: 'sr-only', 'aria-live': 'polite', 'aria-atomic': 'true' });
    this.below = h('div', { class: 'below' }, this.controlsEl, this.panelEl);
    this.wrap = h('div', { class: 'fig', part: 'figure', 'data-theme': 'light' }, this.stage, this.strip.el, this.below, this.live);
    this.shadow.append(h('style', {}, STYLES), this.wrap); // first: a figure's own <style> may refine it
    this.wrap.addEventListener('keydown', (e) => this.onKey(e));
    // A drag's last numbers show the moment it ends, not up to PANEL_MS later.
    for (const type of ['pointerup', 'pointercancel'] as const) this.stage.addEventListener(type, this.flushPanel);
  }

  // ── public API ────────────────────────────────────────────────────────────────────────────────────────────

  /** The current state, frozen (angles in radians, vectors as [x, y, z]). */
  get state(): AnyState {
    return this.current;
  }

  /**
   * 'waiting' (not near the viewport yet) | 'loading' | 'live' (3-D view built: it takes drags and keys; its still
   * shows until the view's first picture) | 'still' (picture + numbers) | 'error'.
   */
  get status(): FigureStatus {
    return this.statusValue;
  }

  /** Resolves once the figure shows either its live view or its still picture with numbers. */
  get ready(): Promise<void> {
    return this.readyPromise;
  }

  /** True when the figure has an interactive module (false: it shows its still picture only, and says so). */
  get built(): boolean {
    return !!this.schema && `../scenes/${this.schema.name}/figure.ts` in FIGURE_MODULES;
  }

  /** The figure's schema (field kinds, defaults, layout), or null for an unknown name. */
  get schemaInfo(): Schema | null {
    return this.schema;
  }

  /**
   * Validated partial update. Values may be typed (radians, [x, y, z]) or strings as in attributes and hashes
   * ("1 1 0", "1,1,0", "30deg", "0.5rad", "30" = degrees). A bad value is refused with a visible message; the last
   * good state stays. Never throws.
   */
  setState(partial: unknown): boolean {
    try {
      return this.apply(partial, 'api');
    } catch (error) {
      this.showAlert(`Could not apply that state (${String((error as Error)?.message ?? error).slice(0, 120)}).`);
      return false;
    }
  }

  /** Client coordinates of a draggable handle's centre ('axis', …), or null when the 3-D view is not live. */
  handlePosition(id: string): { x: number; y: number } | null {
    return this.mounted?.handlePosition(id) ?? null;
  }

  /** The labels drawn over the 3-D view in its last frame (text, box in client CSS px, lit): for tests and for
   *  course tools that check what a figure shows. Empty when the view is not live. */
  labelBoxes(): { text: string; left: number; top: number; width: number; height: number; lit: boolean }[] {
    return this.mounted?.labelBoxes() ?? [];
  }

  // ── custom element lifecycle ─────────────────────────────────────────────────────────────────────────────

  connectedCallback(): void {
    this.connected = true;
    if (!this.schema) this.init();
    scheduleTheme(this);
    darkQuery?.addEventListener('change', this.onThemeChange);
    this.themeObserver ??= new MutationObserver(this.onThemeChange);
    this.themeObserver.observe(document.documentElement, { attributes: true, attributeFilter: ['class', 'style', 'data-theme'] });
    if (this.schema) observeProximity(this, (near, visible) => this.onProximity(near, visible));
  }

  disconnectedCallback(): void {
    this.connected = false;
    unobserveProximity(this);
    darkQuery?.removeEventListener('change', this.onThemeChange);
    this.themeObserver?.disconnect();
    this.stopPlaying();
    clearTimeout(this.panelTimer);
    this.panelTimer = 0;
    this.endStream();
    this.unmountScene();
    this.near = this.visible = false;
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (name === 'name') {
      if (this.schema && value !== this.schema.name) this.showAlert('A figure cannot change its name once shown; ignoring the new name.');
      return;
    }
    if (name === 'theme') {
      if (this.schema) scheduleTheme(this);
      return;
    }
    if (this.reflecting || value === null) return;
    if (!this.schema) {
      this.pendingAttrs.set(name, value);
      return;
    }
    if (!(name in this.schema.fields)) return;
    this.apply({ [name]: value }, 'attribute');
  }

  // ── state ────────────────────────────────────────────────────────────────────────────────────────────────

  private init(): void {
    const name = this.getAttribute('name');
    if (!isFigureName(name)) {
      this.setStatus('error');
      this.setNotice(`Unknown figure ${quote(name ?? '')}: nothing to show.`);
      return;
    }
    const schema = SCHEMAS[name];
    this.schema = schema;
    this.stage.style.setProperty('--aspect', schema.layout.aspect);
    this.below.style.setProperty('--reserve', schema.layout.reserve);
    this.below.style.setProperty('--reserve-narrow', schema.layout.reserveNarrow);
    this.stage.setAttribute('aria-label', `${schema.title}: 3-D view`);
    this.addOwnStill(schema);
    this.current = schema.defaults;
    // Attributes, one at a time, so one bad value does not lose the others.
    const problems: string[] = [];
    for (const key of Object.keys(schema.fields)) {
      const text = this.getAttribute(key);
      if (text === null) continue;
      const r = applyPartial(schema, this.current, { [key]: text });
      if (r.ok) this.current = r.value;
      else problems.push(r.message);
    }
    this.pendingAttrs.clear();
    if (this.current.playing === true && reducedMotion()) {
      this.current = Object.freeze({ ...this.current, playing: false });
      this.setHint('Autoplay is off because your system asks for reduced motion; press Play to start it.');
    }
    if (problems.length) this.showAlert(`Refused ${problems.join('; ')}. Showing the default instead.`);
  }

  /**
   * Pages that put no `<img class="tg-still">` inside the element (script-tag embeds) get the figure's still from
   * the site's stills/ folder, found next to this script (assets/ and embed/ are both one level below the site).
   */
  private addOwnStill(schema: Schema): void {
    if (this.querySelector(':scope > img.tg-still')) return;
    // No src yet: applyTheme (a microtask after connecting) gives it the still of the figure's theme.
    const img = h('img', { class: 'own-still', alt: `${schema.title} (a still picture of the figure)`, decoding: 'async' });
    img.addEventListener('error', () => img.remove(), { once: true });
    // A theme change while a still is loading waits for it (changing src would abort the fetch): then the latest.
    img.addEventListener('load', () => {
      const want = img.dataset.want;
      if (want && img.getAttribute('src') !== want) img.setAttribute('src', want);
    });
    this.stage.querySelector('.still')!.append(img);
  }

  /** The element's own still (pages without an `<img class="tg-still">`): NAME.png, or NAME-dark.png in the dark theme. */
  private showOwnStill(theme: ThemeName): void {
    const img = this.stage.querySelector<HTMLImageElement>('.own-still');
    if (!img || !this.schema) return;
    const file = `${this.schema.name}${theme === 'dark' ? '-dark' : ''}.png`;
    // Not `new URL(template, import.meta.url)` written out: Vite would turn that into an asset glob over src/stills.
    const here = import.meta.url;
    const src = import.meta.env.DEV ? `/stills/${file}` : new URL(`../stills/${file}`, here).href;
    img.dataset.want = src;
    if (img.getAttribute('src') === src || (img.hasAttribute('src') && !img.complete)) return; // in flight: on load
    img.setAttribute('src', src);
  }

  /** The one path every change takes: validate, derive, update the panel and the scene, tell listeners. */
  private apply(partial: unknown, source: Source): boolean {
    const schema = this.schema;
    if (!schema) {
      this.showAlert('This figure has no valid name, so it has no state to set.');
      return false;
    }
    const r = applyPartial(schema, this.current, partial);
    if (!r.ok) {
      this.showAlert(`Refused: ${r.message}. Kept the last good state.`);
      return false;
    }
    const next = r.value;
    if (this.def) {
      let derived: unknown;
      try {
        derived = this.def.derive(next);
      } catch (error) {
        this.showAlert(`Refused: ${(error as Error).message}. Kept the last good state.`);
        return false;
      }
      this.current = next;
      this.derived = derived;
      this.render(source);
    } else {
      this.current = next;
    }
    if (source !== 'init') this.clearAlert();
    if ('playing' in next) this.syncPlaying();
    this.dispatchEvent(new CustomEvent('change', { detail: next }));
    this.scheduleAnnounce(source);
    if (source !== 'attribute') this.scheduleReflect();
    return true;
  }

  /**
   * The scene follows every change at once. The panel's numbers follow a stream of changes (a drag, Play) at most
   * PANEL_MS apart, and always end on the last state: digits that change faster cannot be read, and each refresh is
   * a layout and a paint of the panel in the frame the reader is dragging in. During a stream the fixed-size number
   * boxes are painted rather than written (painted-text.ts). Any other change ends the stream and refreshes now.
   */
  private render(source: Source = 'api'): void {
    this.mounted?.update(this.current, this.derived);
    if (!this.panel) return;
    const now = performance.now();
    if (source === 'pointer' || source === 'tick') {
      this.noteStream(now, source);
      if (now - this.panelAt < PANEL_MS) {
        if (!this.panelTimer) this.panelTimer = window.setTimeout(this.refreshPanel, PANEL_MS - (now - this.panelAt));
        return;
      }
    } else {
      this.endStream();
    }
    this.refreshPanel();
  }

  /** A change of a stream: paint the panel's boxes from now on, until the stream rests (STREAM_REST_MS). */
  private noteStream(now: number, source: Source): void {
    this.streamAt = now;
    if (source === 'tick' && this.painted && now - this.paintedAt >= STREAM_SYNC_MS) this.endStream(); // the DOM catches up
    if (!this.painted) {
      this.painted = paintablesIn(this.below).filter((p) => p.beginPaint());
      this.paintedAt = now;
    }
    if (!this.restTimer) this.restTimer = window.setTimeout(this.rest, STREAM_REST_MS);
  }

  private readonly rest = (): void => {
    this.restTimer = 0;
    const quiet = performance.now() - this.streamAt;
    if (quiet < STREAM_REST_MS) {
      this.restTimer = window.setTimeout(this.rest, STREAM_REST_MS - quiet);
      return;
    }
    this.flushPanel();
  };

  /** The stream's last numbers go into the DOM, which shows them again. */
  private endStream(): void {
    clearTimeout(this.restTimer);
    this.restTimer = 0;
    const painted = this.painted;
    this.painted = null;
    if (painted) for (const p of painted) p.endPaint();
  }

  private readonly flushPanel = (): void => {
    if (this.panelTimer) this.refreshPanel();
    this.endStream();
  };

  private readonly refreshPanel = (): void => {
    clearTimeout(this.panelTimer);
    this.panelTimer = 0;
    this.panelAt = performance.now();
    this.panel?.update(this.current, this.derived);
  };

  private scheduleReflect(): void {
    clearTimeout(this.reflectTimer);
    this.reflectTimer = window.setTimeout(() => this.reflectAttributes(), 300);
  }

  /** Attributes mirror the state (only fields that are set or differ from the default), without feeding back. */
  private reflectAttributes(): void {
    const schema = this.schema;
    if (!schema) return;
    this.reflecting = true;
    try {
      for (const [key, f] of Object.entries(schema.fields)) {
        const value = this.current[key];
        const attr = this.getAttribute(key);
        if (attr === null && sameValue(value, schema.defaults[key])) continue;
        if (attr !== null) {
          const parsed = parseField(key, f, attr);
          if (parsed.ok && sameValue(parsed.value, value)) continue;
        }
        this.setAttribute(key, formatField(f, value));
      }
    } finally {
      this.reflecting = false;
    }
  }

  private scheduleAnnounce(source: Source): void {
    if (!this.def || source === 'tick' || source === 'init') return;
    clearTimeout(this.liveTimer);
    const delay = source === 'pointer' ? 700 : 250;
    this.liveTimer = window.setTimeout(() => {
      if (!this.def) return;
      const text = this.def.describe(this.current, this.derived);
      if (this.live.textContent !== text) this.live.textContent = text;
    }, delay);
  }

  // ── messages ─────────────────────────────────────────────────────────────────────────────────────────────

  private showAlert(text: string): void {
    clearTimeout(this.alertTimer);
    this.strip.show(text, 'alert');
    this.alertTimer = window.setTimeout(() => this.clearAlert(), 15000);
  }

  private clearAlert(): void {
    if (this.strip.kind !== 'alert') return;
    clearTimeout(this.alertTimer);
    this.paintStrip();
  }

  private setNotice(text: string): void {
    this.noticeText = text;
    if (this.strip.kind !== 'alert') this.paintStrip();
  }

  private setHint(text: string): void {
    this.hintText = text;
    if (this.strip.kind !== 'alert') this.paintStrip();
  }

  private paintStrip(): void {
    this.strip.show(this.noticeText || this.hintText, this.noticeText ? 'notice' : 'hint');
  }

  private setStatus(s: FigureStatus): void {
    this.statusValue = s;
    this.stage.classList.toggle('live', s === 'live');
    if (s !== 'live' && !this.remounting) this.showOwnStill(this.themeName);
    if (s === 'live' || s === 'still' || s === 'error') this.readyResolve?.();
  }

  // ── loading, proximity, the scene ────────────────────────────────────────────────────────────────────────

  private onProximity(near: boolean, visible: boolean): void {
    this.visible = visible;
    if (near !== this.near) {
      this.near = near;
      if (near) void this.load();
      else this.unmountScene();
    }
    this.syncPlaying();
  }

  private load(): Promise<void> {
    if (this.loading) return this.loading.then(() => this.mountScene());
    const schema = this.schema!;
    const loader = FIGURE_MODULES[`../scenes/${schema.name}/figure.ts`];
    if (!loader) {
      this.setStatus('still');
      this.setNotice('This figure’s interactive version is not built yet; the picture shows it.');
      this.loading = Promise.resolve();
      return this.loading;
    }
    this.setStatus('loading');
    startDrawThread(); // in parallel with the module and three.js: WebGL starts on the draw thread meanwhile
    this.loading = loader()
      .then((mod) => {
        const def = mod.default;
        this.def = def;
        this.derived = def.derive(this.current);
        this.panel = def.panel({
          panel: this.panelEl,
          controls: this.controlsEl,
          getState: () => this.current,
          setState: (p, source = 'control') => this.apply(p, source),
          highlight: (key) => this.highlight(key),
        });
        if (!this.hintText) this.setHint(viewHint(def.handles ?? []));
        this.panel.update(this.current, this.derived);
        this.scheduleAnnounce('api');
        this.syncPlaying();
        return this.mountScene();
      })
      .catch((error: unknown) => {
        this.setStatus('error');
        this.setNotice(`This figure failed to load (${String((error as Error)?.message ?? error).slice(0, 160)}).`);
      });
    return this.loading;
  }

  private async mountScene(): Promise<void> {
    const def = this.def;
    if (!def || this.mounted || !this.near || !this.connected) return;
    let runtime: typeof import('../scenes/runtime.ts');
    try {
      runtime = await loadRuntime();
    } catch (error) {
      this.setStatus('still');
      this.setNotice(`The 3-D view could not load (${String((error as Error)?.message ?? error).slice(0, 120)}); the picture and the numbers still show the state.`);
      return;
    }
    if (this.mounted || !this.near || !this.connected) return;
    const host: SceneHost = {
      stage: this.stage,
      overlay: this.overlay,
      tools: this.tools,
      theme: this.themeName,
      getState: () => this.current,
      setState: (p, source = 'pointer') => this.apply(p, source),
      highlight: (key) => this.highlight(key),
      lost: () => {
        this.unmountScene();
        this.setStatus('still');
        this.setNotice('The 3-D view paused: the browser reset the graphics context. Restoring it…');
      },
      restored: () => {
        this.setNotice('');
        void this.mountScene();
      },
      drawn: () => this.onViewDrawn(),
      failed: (reason) => {
        this.unmountScene();
        this.setStatus('still');
        this.setNotice(`No 3-D view: ${reason} The picture and the numbers below still show the state.`);
      },
    };
    const result = runtime.mountScene(def, host);
    if ('error' in result) {
      this.dropStale();
      this.setStatus('still');
      this.setNotice(`No 3-D view: ${result.error} The picture and the numbers below still show the state.`);
      return;
    }
    this.mounted = result;
    this.mounted.update(this.current, this.derived);
    if (this.lit) this.mounted.highlight(this.lit);
    if (this.noticeText && this.statusValue !== 'error') this.setNotice('');
    this.setStatus('live');
  }

  private unmountScene(): void {
    clearTimeout(this.coverTimer); // it was this view's
    this.coverTimer = 0;
    if (!this.remounting) this.dropStale();
    if (!this.mounted) return;
    if (this.remounting && (this.viewDrawn || !this.releaseStale)) {
      // A rebuild in another theme keeps showing the old view's last picture (its still is not fetched) until the
      // new view has drawn; anything else shows the still until the next view's first picture.
      this.dropStale();
      this.releaseStale = this.mounted.dispose(true);
    } else {
      // (rebuilt again before this view drew: the older view's picture stays instead)
      this.mounted.dispose();
      if (!this.remounting) this.stage.classList.remove('drawn', 'covered');
    }
    this.viewDrawn = false;
    this.mounted = null;
    if (this.statusValue === 'live') this.setStatus(this.def ? 'still' : 'waiting');
  }

  /** The draw thread has put the view's first picture on its canvas. That message and the picture take different
   *  paths to the screen, in either order, so the view's picture is opaque and goes over the still (and over the
   *  view a theme change took down); those go only COVER_MS later, when the picture has surely reached the screen. */
  private onViewDrawn(): void {
    this.viewDrawn = true;
    this.stage.classList.add('drawn');
    clearTimeout(this.coverTimer);
    this.coverTimer = window.setTimeout(() => {
      this.coverTimer = 0;
      if (!this.mounted) return;
      this.stage.classList.add('covered');
      this.dropStale();
    }, COVER_MS);
  }

  private dropStale(): void {
    this.releaseStale?.();
    this.releaseStale = null;
  }

  private highlight(key: string | null): void {
    if (key === this.lit) return;
    this.lit = key;
    this.panel?.highlight?.(key);
    this.mounted?.highlight(key);
  }

  // ── theme ────────────────────────────────────────────────────────────────────────────────────────────────

  private onThemeChange = (): void => {
    scheduleTheme(this);
  };

  /** What the theme depends on in the host page; read for every waiting figure before any of them writes. */
  readThemeInput(): string {
    const attr = (this.getAttribute('theme') ?? 'auto').trim().toLowerCase();
    if (attr === 'light' || attr === 'dark') return attr;
    return this.parentElement ? `auto ${getComputedStyle(this.parentElement).colorScheme}` : 'auto normal';
  }

  /** theme="light" | "dark" | "auto" (default): auto follows the host's color-scheme, else prefers-color-scheme. */
  applyTheme(input: string): void {
    let theme: ThemeName;
    if (input === 'light' || input === 'dark') theme = input;
    else {
      const words = input.split(/\s+/).slice(1);
      if (words.includes('dark') && !words.includes('light')) theme = 'dark';
      else if (words.includes('light') && !words.includes('dark')) theme = 'light';
      else theme = darkQuery?.matches ? 'dark' : 'light';
    }
    // A live figure's still is hidden: it gets the new theme's picture when it shows again (setStatus), not before.
    if (!this.mounted) this.showOwnStill(theme);
    if (theme === this.themeName && this.wrap.dataset.theme === theme) return;
    this.themeName = theme;
    this.wrap.dataset.theme = theme;
    if (this.mounted) {
      // Rebuilt in the new theme at once: the still is not fetched for the moment in between.
      this.remounting = true;
      this.unmountScene();
      this.remounting = false;
      void this.mountScene();
    }
  }

  // ── animation (state.playing) ────────────────────────────────────────────────────────────────────────────

  private syncPlaying(): void {
    const want = !!this.def?.tick && this.current.playing === true && this.visible && this.connected;
    if (want && !this.playRaf) {
      this.playLast = performance.now();
      this.playRaf = requestAnimationFrame(this.playFrame);
    } else if (!want) this.stopPlaying();
  }

  private stopPlaying(): void {
    if (this.playRaf) cancelAnimationFrame(this.playRaf);
    this.playRaf = 0;
  }

  private playFrame = (now: number): void => {
    this.playRaf = 0;
    const dt = Math.min(0.1, Math.max(0, (now - this.playLast) / 1000));
    this.playLast = now;
    const partial = this.def?.tick?.(this.current, dt);
    if (partial) this.apply(partial, 'tick');
    this.syncPlaying();
  };

  // ── keyboard ─────────────────────────────────────────────────────────────────────────────────────────────

  private onKey(e: KeyboardEvent): void {
    const def = this.def;
    if (!def || e.ctrlKey || e.metaKey) return;
    const target = e.composedPath()[0] as HTMLElement;
    const inField = target instanceof HTMLInputElement || target?.getAttribute?.('role') === 'radio';
    // + and − change the angle anywhere in the figure except inside a text/range field, which has its own keys.
    if (def.angleField && !inField && (e.key === '+' || e.key === '=' || e.key === '-' || e.key === '−' || e.key === '_')) {
      const f = this.schema!.fields[def.angleField];
      if (f?.kind !== 'angle') return;
      const sign = e.key === '+' || e.key === '=' ? 1 : -1;
      const step = (e.altKey ? 1 : 5) * DEG * sign;
      const lo = f.min ?? -2 * Math.PI;
      const hi = f.max ?? 2 * Math.PI;
      let a = (this.current[def.angleField] as number) + step;
      if (a > hi + 1e-9) a -= hi - lo;
      if (a < lo - 1e-9) a += hi - lo;
      e.preventDefault();
      this.apply({ [def.angleField]: a }, 'keyboard');
      return;
    }
    const arrows = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown'];
    if (!arrows.includes(e.key) || !def.handles?.length) return;
    const handleId = target?.dataset?.handle;
    const onStage = target === this.stage;
    if (!handleId && !onStage) return;
    const spec = def.handles.find((s) => s.id === handleId) ?? def.handles[0];
    e.preventDefault();
    this.nudgeHandle(spec, e.key, e.shiftKey);
  }

  /** Arrow keys: azimuth about y (←/→) and elevation (↑/↓) in 5° steps (Shift: 1°); PageUp/PageDown: length. */
  private nudgeHandle(spec: HandleSpec, key: string, fine: boolean): void {
    const v = this.current[spec.field] as Vec3Value;
    const len = Math.hypot(v[0], v[1], v[2]);
    // A zero vector has no direction to turn: PageUp grows it (along the last direction the keys gave it, else +z).
    const zero = !(len > 0);
    if (zero && !(spec.kind === 'free' && key === 'PageUp')) return;
    const [x, y, z] = zero ? [0, 0, 1] : [v[0] / len, v[1] / len, v[2] / len];
    let el = zero ? (this.directionMemory.get(spec.id)?.el ?? 0) : Math.asin(Math.max(-1, Math.min(1, y)));
    let az = !zero && Math.hypot(x, z) > 1e-9 ? Math.atan2(x, z) : (this.directionMemory.get(spec.id)?.az ?? 0);
    const step = (fine ? 1 : 5) * DEG;
    const maxLen = freeReach(spec);
    let newLen = spec.kind === 'sphere' ? 1 : len; // a sphere handle keeps a unit vector in the state
    if (key === 'ArrowLeft') az -= step;
    else if (key === 'ArrowRight') az += step;
    else if (key === 'ArrowUp') el = Math.min(Math.PI / 2, el + step);
    else if (key === 'ArrowDown') el = Math.max(-Math.PI / 2, el - step);
    else if (spec.kind === 'free' && key === 'PageUp') newLen = zero ? Math.min(maxLen, 0.5) : Math.max(len, Math.min(maxLen, len * 1.1)); // never down
    else if (spec.kind === 'free' && key === 'PageDown') newLen = len > 0.05 ? Math.max(0.05, len / 1.1) : len; // never to zero, never up
    else return;
    this.directionMemory.set(spec.id, { az, el });
    // Snap to the poles exactly (cos 90° is 6e-17 in floating point, which would not be the ±y special case).
    const atPole = Math.abs(Math.abs(el) - Math.PI / 2) < 1e-9;
    const c = atPole ? 0 : Math.cos(el);
    const next: Vec3Value = [c * Math.sin(az) * newLen, (atPole ? Math.sign(el) : Math.sin(el)) * newLen, c * Math.cos(az) * newLen];
    this.apply({ [spec.field]: next.map((n) => (Math.abs(n) < 1e-15 ? 0 : n)) }, 'keyboard');
  }
}

/** What the strip under the view says until something else is to be said: how to move the handles, if any, and how
 * to turn the view (a finger turns it once Turn view is pressed: until then it scrolls the page, src/scenes/runtime.ts). */
function viewHint(handles: readonly HandleSpec[]): string {
  const coarse = coarsePointer();
  if (!handles.length) return coarse ? 'Press Turn view, then drag the view to turn it.' : 'Drag the view to turn it.';
  const names = handles.map((s) => s.label.replace(/^Tip of (the )?(axis )?/i, '')).join(' or ');
  const length = handles.some((s) => s.kind === 'free') ? '; Page Up/Down: length' : '';
  const turn = coarse ? 'Press Turn view, then drag elsewhere to turn the view.' : 'Drag elsewhere to turn the view.';
  return `Drag the tip of ${names}, or Tab to it and use the arrow keys (Shift: fine steps${length}). ${turn}`;
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) < 1e-9);
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) < 1e-9;
  return a === b;
}
