// Fig 6.3, (6.6), (6.7): a point P = [x y z 1]ᵀ and a vector V = [x y z 0]ᵀ under the same translation T(a, b, c).
// T [x y z w]ᵀ = [x + aw, y + bw, z + cw, w]ᵀ: the point (w = 1) takes all of the offset and moves; the vector
// (w = 0) takes none of it and stays where it was. Drag p and the tip of v; the offset is on the sliders.
import { maxAbsDiff, point, sub, transform, translation, vector, type Mat4, type Vec3, type Vec4 } from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText, slider } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';
import { FitCamera, LevelGrids, ViewFit, freezeWhileDragging } from '../view-fit.ts';

interface State {
  readonly p: Vec3;
  readonly v: Vec3;
  readonly offset: Vec3;
  readonly [k: string]: unknown;
}

interface Derived {
  /** (6.4) */
  T: Mat4;
  /** The point (w = 1) and the vector (6.7) (w = 0). */
  P: Vec4;
  V: Vec4;
  TP: Vec4;
  TV: Vec4;
  /** [P V] and [TP TV] as 4 × 2, row-major (their columns are the homogeneous columns). */
  PV: number[];
  TPV: number[];
  /** How far each moved: TP − P and TV − V (x, y, z; the w's are equal). */
  pMoved: Vec3;
  vMoved: Vec3;
  /** max |TV − V| over the four entries (0: the vector is untouched). */
  vGap: number;
  /** TP − P as a homogeneous column: its w is 1 − 1 = 0, a vector, and it equals the offset. */
  diffW: number;
  diffIsOffset: boolean;
}

const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const col4 = (v: ArrayLike<number>) => `[${fmt(v[0])} ${fmt(v[1])} ${fmt(v[2])} ${fmt(v[3], 0)}]ᵀ`;

export default defineFigure<State, Derived>({
  schema,
  handles: [
    { id: 'p', field: 'p', kind: 'free', label: 'point p', radius: 7 },
    { id: 'v', field: 'v', kind: 'free', label: 'Tip of the vector v', radius: 7 },
  ],

  derive(s) {
    const T = translation(s.offset[0], s.offset[1], s.offset[2]);
    const P = point(s.p[0], s.p[1], s.p[2]);
    const V = vector(s.v[0], s.v[1], s.v[2]);
    const TP = transform(T, P);
    const TV = transform(T, V);
    const pMoved = sub([TP[0], TP[1], TP[2]], s.p);
    const vMoved = sub([TV[0], TV[1], TV[2]], s.v);
    const PV: number[] = [];
    const TPV: number[] = [];
    for (let r = 0; r < 4; r++) PV.push(P[r], V[r]), TPV.push(TP[r], TV[r]);
    return {
      T,
      P,
      V,
      TP,
      TV,
      PV,
      TPV,
      pMoved,
      vMoved,
      vGap: maxAbsDiff(TV, V),
      diffW: TP[3] - P[3],
      diffIsOffset: maxAbsDiff(pMoved, s.offset) < 1e-12,
    };
  },

  describe(s, d) {
    const still = d.vGap === 0;
    return `Point P = ${col4(d.P)} and vector V = ${col4(d.V)} under T${fmtVec(s.offset)}. TP = ${col4(d.TP)}: the point, with w = 1, moves by ${fmtVec(d.pMoved)}. TV = ${col4(d.TV)}${
      still ? ' = V: the vector, with w = 0, takes none of the offset and does not move.' : '.'
    }`;
  },

  panel(ctx) {
    const setOffset = (i: number, x: number) => {
      const cur = ctx.getState().offset;
      const next: [number, number, number] = [cur[0], cur[1], cur[2]];
      next[i] = x;
      ctx.setState({ offset: next });
    };
    const s0 = ctx.getState();
    const mk = (name: string, i: number) => {
      const sl = slider({ label: h('span', { class: 'm' }, name), min: -4, max: 4, step: 0.05, value: s0.offset[i], format: (x) => fmt(x, 2), onInput: (x) => setOffset(i, x) });
      sl.el.classList.add('pv-slider');
      sl.input.setAttribute('aria-label', `${name}, the translation along ${'xyz'[i]}`);
      return sl;
    };
    const sa = mk('a', 0);
    const sb = mk('b', 1);
    const sc = mk('c', 2);
    const demo = (text: string, title: string, partial: Partial<Record<keyof State, unknown>>) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => ctx.setState(partial));
      return b;
    };
    const style = h('style', {}, `.pv-group { margin: 0; } .pv-slider input { width: 7.5em; }
@container fig (max-width: 559px) { .pv-slider input { width: 4.9em; } .pv-slider .readout { min-width: 2.9em; }
  .pv-eq { gap: 0.3em 0.4em; } }
/* Cells wide enough for "−4.00" in wide-digit fonts too (DejaVu Sans: 3.06 em). */
.pv-eq .matrix, .pv-eq .matrix-heads { --cell-w: 3.6em; }
@container fig (max-width: 559px) { .pv-eq .matrix, .pv-eq .matrix-heads { --cell-w: 3.36em; font-size: 0.68em; } }`);
    ctx.controls.append(
      style,
      h('span', { class: 'row pv-group' },
        sa.el,
        sb.el,
        sc.el,
        demo('No translation', 'T(0, 0, 0) = I: nothing moves', { offset: [0, 0, 0] }),
        demo('Translate both by (2, 0, −1)', 'p = v = (1, 2, 3): the same numbers, a different w', { p: [1, 2, 3], v: [1, 2, 3], offset: [2, 0, -1] }),
        demo('Reset', 'Back to the starting state', { ...schema.defaults }),
      ),
    );

    // T [P V] = [TP TV]: one product, two columns; only the w row tells them apart.
    const hover = (key: string | null) => ctx.highlight(key === 'TP' ? 'P' : key === 'TV' ? 'V' : key);
    const mT = new MatrixView({ label: 'T of a, b, c, 4 by 4', rows: 4, cols: 4, caption: 'T(a, b, c)', colKeys: [null, null, null, 'w'], onHover: hover });
    const mPV = new MatrixView({ label: 'P and V as columns', rows: 4, cols: 2, colKeys: ['P', 'V'], rowKeys: [null, null, null, 'w'], onHover: hover });
    const mTPV = new MatrixView({ label: 'T P and T V as columns', rows: 4, cols: 2, colKeys: ['TP', 'TV'], rowKeys: [null, null, null, 'w'], onHover: hover });
    const pMoves = liveText('cell', '11.4em');
    const vMoves = liveText('cell', '11.4em');
    const tvMark = liveMark();
    const diffMark = liveMark();
    const m = (t: string) => h('span', { class: 'm' }, t);
    ctx.panel.append(
      h('div', { class: 'row pv-eq' }, mT.el, mPV.el, h('span', { class: 'op' }, '='), mTPV.el,
        h('span', { style: 'color: var(--muted); font-size: 0.9em; max-width: 14em' }, 'T [x y z w]ᵀ = [x + aw, y + bw, z + cw, w]ᵀ: the offset arrives multiplied by w.'),
      ),
      h('div', { class: 'row' }, h('span', { class: 'check', style: 'white-space: normal' }, m('P'), ' (', m('w'), ' = 1) moves ', pMoves.el)),
      h('div', { class: 'row' }, h('span', { class: 'check', style: 'white-space: normal' }, m('V'), ' (', m('w'), ' = 0) moves ', vMoves.el)),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, m('TV = V'), ' ', tvMark.el),
        h('span', { class: 'check', title: 'the difference of two points is a vector: the w’s cancel, 1 − 1 = 0' }, m('TP − P = [a b c 0]ᵀ'), ' ', diffMark.el),
      ),
    );

    return {
      update(s, d) {
        sa.set(s.offset[0]);
        sb.set(s.offset[1]);
        sc.set(s.offset[2]);
        mT.update(d.T);
        mPV.update(d.PV);
        mTPV.update(d.TPV);
        pMoves.set(fmtVec(d.pMoved));
        vMoves.set(fmtVec(d.vMoved));
        tvMark.set(d.vGap === 0);
        diffMark.set(d.diffIsOffset && d.diffW === 0);
      },
      highlight(key) {
        mT.highlight(key === 'w' ? 'w' : null);
        mPV.highlight(key);
        mTPV.highlight(key === 'P' ? 'TP' : key === 'V' ? 'TV' : key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    const camera = new FitCamera();
    const fit = new ViewFit(camera, 6);
    const grids = new LevelGrids(kit, scene); // unit-cell grids on the xz-plane, one per zoom level
    scene.add(kit.axes(1.35));

    const vec = kit.arrow({ color: 'v', label: 'V = TV', key: 'V', radius: 0.024 });
    const move = kit.arrow({ color: 'a', key: 'P', radius: 0.014 });
    const before = kit.dot('ghost', 0.065);
    const after = kit.dot('a', 0.075);
    const pLabel = kit.label('P', 'muted');
    const tpLabel = kit.label('TP', 'a');
    // Drop lines to the floor (y = 0) so the eye can place the points in depth.
    const drops = [kit.polyline(2, 'muted', 0.6), kit.polyline(2, 'muted', 0.6), kit.polyline(2, 'muted', 0.6)];
    const feet = [kit.dot('muted', 0.025), kit.dot('muted', 0.025), kit.dot('muted', 0.025)];
    scene.add(vec.object, move.object, before, after, ...drops.map((l) => l.object), ...feet);
    const seg = new Float64Array(6);
    const drop = (i: number, x: number, y: number, z: number) => {
      seg[0] = x;
      seg[1] = y;
      seg[2] = z;
      seg[3] = x;
      seg[4] = 0;
      seg[5] = z;
      drops[i].set(seg);
      const show = Math.abs(y) > 0.02;
      drops[i].object.visible = show;
      feet[i].visible = show;
      kit.place(feet[i], translation(x, 0, z));
    };

    let lastS: State | null = null;
    let lastD: Derived | null = null;
    const refit = (s: State, d: Derived) => {
      fit.clear();
      fit.add(0, 0.15, 0, 1.55);
      fit.add(s.p[0], s.p[1], s.p[2], 0.3);
      fit.add(d.TP[0], d.TP[1], d.TP[2], 0.3);
      fit.add(s.v[0], s.v[1], s.v[2], 0.35);
      fit.fit();
      grids.follow(camera); // the grid that covers the view
    };
    const unfreeze = freezeWhileDragging(kit.overlay, fit, () => {
      if (lastS && lastD) refit(lastS, lastD);
      ctx.requestRender();
    });

    return {
      scene,
      camera,
      update(s, d) {
        lastS = s;
        lastD = d;
        vec.set([0, 0, 0], s.v);
        // The trip from P to TP, stopped short of TP's dot so its head shows (display only).
        const len = Math.hypot(d.pMoved[0], d.pMoved[1], d.pMoved[2]);
        const k = len > 0.12 ? (len - 0.085) / len : 1;
        move.set(s.p, [d.pMoved[0] * k, d.pMoved[1] * k, d.pMoved[2] * k]);
        kit.place(before, translation(s.p[0], s.p[1], s.p[2]));
        kit.place(after, translation(d.TP[0], d.TP[1], d.TP[2]));
        pLabel.world.set(s.p[0], s.p[1] - 0.24, s.p[2]);
        tpLabel.world.set(d.TP[0], d.TP[1] + 0.24, d.TP[2]);
        drop(0, s.p[0], s.p[1], s.p[2]);
        drop(1, d.TP[0], d.TP[1], d.TP[2]);
        drop(2, s.v[0], s.v[1], s.v[2]);
        refit(s, d);
      },
      highlight(key) {
        pLabel.setLit(key === 'P');
        tpLabel.setLit(key === 'P');
      },
      dispose() {
        unfreeze();
      },
    };
  },
});
