// Fig 6.1, (6.2)–(6.4): a unit sphere under the stretch and squash S(h, v, d) and the translation T(a, b, c), in
// either order. The applied product (TS: scale, then translate; ST: translate, then scale) is solid, the other order
// a ghost, and the centre's trip is drawn: under ST the scale, which works about the origin, scales the offset too.
import {
  determinant4,
  maxAbsDiff,
  multiply,
  point,
  scale,
  sub,
  transform,
  translation,
  vector,
  type Mat4,
  type Vec3,
  type Vec4,
} from '../../math/index.ts';
import { BufferAttribute, BufferGeometry, Group, LineBasicMaterial, LineSegments, Mesh, MeshLambertMaterial, SphereGeometry } from 'three';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText, segmented, slider, toggle } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';
import { FitCamera, LevelGrids, ViewFit, freezeWhileDragging } from '../view-fit.ts';

type Order = 'scale-then-translate' | 'translate-then-scale';

interface State {
  readonly scale: Vec3;
  readonly offset: Vec3;
  readonly order: Order;
  readonly [k: string]: unknown;
}

interface Derived {
  /** (6.3) S(h, v, d); (6.2) when h = v = d. */
  S: Mat4;
  /** (6.4) T(a, b, c). */
  T: Mat4;
  TS: Mat4;
  ST: Mat4;
  /** The applied product and the other order. */
  M: Mat4;
  other: Mat4;
  /** M [0 0 0 1]ᵀ and other [0 0 0 1]ᵀ: where the sphere's centre lands. */
  centre: Vec4;
  otherCentre: Vec4;
  /** The semi-axes of the ellipsoid: M applied to the vectors x, y, z (w = 0, so the offset does not touch them). */
  ax: Vec4;
  ay: Vec4;
  az: Vec4;
  /** Under ST: the scale's push of the centre, S T o − T o. */
  push: Vec3;
  /** Column 4 of TS, (a, b, c), and of ST, S (a, b, c): the only place the two orders differ. */
  tsCol: Vec3;
  stCol: Vec3;
  /** det S = h v d, the volume factor. */
  det: number;
  /** max |TS − ST| over the 16 entries (0: the order makes no difference here). */
  orderGap: number;
  uniform: boolean;
}

const ORIGIN = point(0, 0, 0);
const EX = vector(1, 0, 0);
const EY = vector(0, 1, 0);
const EZ = vector(0, 0, 1);

/** Compact number text for captions: "1.5", "−0.75", "3". */
function num(x: number): string {
  let s = x.toFixed(2).replace(/\.?0+$/, '');
  if (s === '-0') s = '0';
  return s.replace('-', '−');
}
const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const numVec = (v: ArrayLike<number>) => `(${num(v[0])}, ${num(v[1])}, ${num(v[2])})`;

const SPHERE_WIRE_LAT = [-60, -30, 0, 30, 60];
const SPHERE_WIRE_LON = 12;

export default defineFigure<State, Derived>({
  schema,
  handles: [{ id: 'offset', field: 'offset', kind: 'free', label: 'Tip of the offset (a, b, c)', radius: 5.2 }],

  derive(s) {
    const [hh, vv, dd] = s.scale;
    const [a, b, c] = s.offset;
    const S = scale(hh, vv, dd);
    const T = translation(a, b, c);
    const TS = multiply(T, S);
    const ST = multiply(S, T);
    const tsOrder = s.order !== 'translate-then-scale';
    const M = tsOrder ? TS : ST;
    const other = tsOrder ? ST : TS;
    const centre = transform(M, ORIGIN);
    const otherCentre = transform(other, ORIGIN);
    const moved = transform(T, ORIGIN);
    const sto = transform(ST, ORIGIN);
    return {
      S,
      T,
      TS,
      ST,
      M,
      other,
      centre,
      otherCentre,
      ax: transform(M, EX),
      ay: transform(M, EY),
      az: transform(M, EZ),
      tsCol: [TS[3], TS[7], TS[11]],
      stCol: [ST[3], ST[7], ST[11]],
      push: sub([sto[0], sto[1], sto[2]], [moved[0], moved[1], moved[2]]),
      det: determinant4(S),
      orderGap: maxAbsDiff(TS, ST),
      uniform: hh === vv && vv === dd,
    };
  },

  describe(s, d) {
    const ts = s.order !== 'translate-then-scale';
    const [hh, vv, dd] = s.scale;
    const first = ts ? 'Scale, then translate: M = TS.' : 'Translate, then scale: M = ST.';
    const sWords = d.uniform ? `S(${num(hh)}) (uniform)` : `S(${num(hh)}, ${num(vv)}, ${num(dd)})`;
    const shape = d.uniform ? `a sphere of radius ${fmt(Math.abs(hh))}` : `an ellipsoid with semi-axes ${fmt(Math.abs(hh))}, ${fmt(Math.abs(vv))}, ${fmt(Math.abs(dd))}`;
    const otherWords =
      d.orderGap < 1e-12
        ? ' Here TS = ST: the order makes no difference.'
        : ` The other order, ${ts ? 'ST' : 'TS'}, would put the centre at ${fmtVec(d.otherCentre)} instead${ts ? ', because the scale would act on the offset too' : ''}.`;
    return `${first} ${sWords}, T${numVec(s.offset)}. The unit sphere becomes ${shape}, centred at ${fmtVec(d.centre)}; det S = h v d = ${fmt(d.det)}, the factor its volume is multiplied by.${otherWords}`;
  },

  panel(ctx) {
    let linked = false;
    const setScale = (i: number, x: number) => {
      const cur = ctx.getState().scale;
      const next: [number, number, number] = linked ? [x, x, x] : [cur[0], cur[1], cur[2]];
      next[i] = x;
      ctx.setState({ scale: next });
    };
    const setOffset = (i: number, x: number) => {
      const cur = ctx.getState().offset;
      const next: [number, number, number] = [cur[0], cur[1], cur[2]];
      next[i] = x;
      ctx.setState({ offset: next });
    };
    const mk = (name: string, what: string, cls: string, min: number, max: number, value: number, on: (x: number) => void) => {
      const sl = slider({ label: h('span', { class: `m ${cls}` }, name), min, max, step: 0.05, value, format: (x) => fmt(x, 2), onInput: on });
      sl.el.classList.add('sc-slider');
      sl.input.setAttribute('aria-label', `${name}, ${what}`);
      return sl;
    };
    const s0 = ctx.getState();
    const sh = mk('h', 'the scale factor along x', 'key-x', 0.05, 3, s0.scale[0], (x) => setScale(0, x));
    const sv = mk('v', 'the scale factor along y', 'key-y', 0.05, 3, s0.scale[1], (x) => setScale(1, x));
    const sd = mk('d', 'the scale factor along z', 'key-z', 0.05, 3, s0.scale[2], (x) => setScale(2, x));
    const oa = mk('a', 'the offset along x', '', -3, 3, s0.offset[0], (x) => setOffset(0, x));
    const ob = mk('b', 'the offset along y', '', -3, 3, s0.offset[1], (x) => setOffset(1, x));
    const oc = mk('c', 'the offset along z', '', -3, 3, s0.offset[2], (x) => setOffset(2, x));
    const link = toggle('Link h = v = d', 'Linked: S(s)', (on) => {
      linked = on;
      link.set(on);
      if (on) {
        const x = ctx.getState().scale[0];
        ctx.setState({ scale: [x, x, x] });
      }
    });
    link.el.title = 'Move h, v and d together: the uniform scale S(s) = S(s, s, s) of (6.2)';
    const order = segmented<Order>(
      'Order of S and T',
      [
        { value: 'scale-then-translate', text: 'TS: scale first', title: 'M = T S: the matrix nearest the point, S, acts first' },
        { value: 'translate-then-scale', text: 'ST: translate first', title: 'M = S T: the matrix nearest the point, T, acts first' },
      ],
      (v) => ctx.setState({ order: v }),
    );
    const demo = (text: string, title: string, partial: Partial<Record<keyof State, unknown>>) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => ctx.setState(partial));
      return b;
    };
    const group = (...kids: Node[]) => h('span', { class: 'row sc-group' }, ...kids);
    // Figure-local layout: sliders two to a row in the narrow side column.
    const style = h('style', {}, `.sc-group { margin: 0; } .sc-slider input { width: 7.5em; }
@container fig (max-width: 559px) { .sc-slider input { width: 4.9em; } .sc-slider .readout { min-width: 2.9em; }
  .sc-mats { gap: 0.3em 0.4em; } }
/* Cells wide enough for "−9.00" in wide-digit fonts too (DejaVu Sans: 3.06 em); two matrices to a row when narrow. */
.sc-mats .matrix, .sc-mats .matrix-heads { --cell-w: 3.6em; }
@container fig (max-width: 559px) { .sc-mats .matrix, .sc-mats .matrix-heads { --cell-w: 3.36em; font-size: 0.68em; } }`);
    ctx.controls.append(
      style,
      group(sh.el, sv.el, sd.el, oa.el, ob.el, oc.el),
      group(order.el, link.el),
      group(
        demo('Squash the ball', 'S(1.4, 0.5, 1.4): volume × 0.98, the same amount of ball', { scale: [1.4, 0.5, 1.4], offset: [0, 0, 0], order: 'scale-then-translate' }),
        demo('S(2), then T(3, 0, 0)', 'TS: the centre lands at (3, 0, 0)', { scale: [2, 2, 2], offset: [3, 0, 0], order: 'scale-then-translate' }),
        demo('T(3, 0, 0), then S(2)', 'ST: the centre lands at (6, 0, 0)', { scale: [2, 2, 2], offset: [3, 0, 0], order: 'translate-then-scale' }),
        demo('Reset', 'Back to the starting state', { ...schema.defaults }),
      ),
    );

    const hover = (key: string | null) => ctx.highlight(key);
    const rows = ['h', 'v', 'd', null] as const;
    const mS = new MatrixView({ label: 'S of h, v, d, 4 by 4', rows: 4, cols: 4, caption: 'S(h, v, d) =', rowKeys: rows, onHover: hover });
    const mT = new MatrixView({ label: 'T of a, b, c, 4 by 4', rows: 4, cols: 4, caption: 'T(a, b, c) =' });
    const capTS = liveText('');
    const capST = liveText('');
    const mTS = new MatrixView({ label: 'T times S: scale, then translate', rows: 4, cols: 4, caption: capTS.el, rowKeys: rows, onHover: hover });
    const mST = new MatrixView({ label: 'S times T: translate, then scale', rows: 4, cols: 4, caption: capST.el, rowKeys: rows, onHover: hover });
    const centre = liveText('cell', '11.4em');
    const det = liveText('cell', '3.2em');
    const volume = liveText('badge');
    const same = liveMark();
    const sameText = liveText('');
    sameText.el.style.color = 'var(--muted)';
    ctx.panel.append(
      h('div', { class: 'row sc-mats' }, mS.el, mT.el),
      h('div', { class: 'row sc-mats' }, mTS.el, mST.el),
      h('div', { class: 'row' }, h('span', { class: 'check', title: 'where the centre of the sphere lands' }, h('span', { class: 'm' }, 'M'), ' [0 0 0 1]ᵀ = ', centre.el)),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'det S = h v d'), ' = ', det.el, ' ', volume.el),
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'T S = S T'), ' ', same.el, ' ', sameText.el),
      ),
    );

    let lastTs: boolean | null = null;
    return {
      update(s, d) {
        sh.set(s.scale[0]);
        sv.set(s.scale[1]);
        sd.set(s.scale[2]);
        oa.set(s.offset[0]);
        ob.set(s.offset[1]);
        oc.set(s.offset[2]);
        if (linked && !d.uniform) {
          linked = false;
          link.set(false);
        }
        order.set(s.order);
        mS.update(d.S);
        mT.update(d.T);
        mTS.update(d.TS);
        mST.update(d.ST);
        const ts = s.order !== 'translate-then-scale';
        if (ts !== lastTs) {
          lastTs = ts;
          mTS.setDim(!ts);
          mST.setDim(ts);
          mTS.el.classList.toggle('current', ts);
          mST.el.classList.toggle('current', !ts);
          // The applied product is M; the other order stays in view, dimmed, for comparison.
          capTS.set(ts ? 'M = T S =' : 'T S =');
          capST.set(ts ? 'S T =' : 'M = S T =');
        }
        centre.set(fmtVec(d.centre));
        det.set(fmt(d.det));
        volume.set(Math.abs(d.det) < 1e-12 ? 'flat: no volume' : `volume × ${fmt(Math.abs(d.det))}`);
        const commute = d.orderGap < 1e-12;
        same.set(commute);
        sameText.set(commute ? 'same here' : 'column 4 differs');
      },
      highlight(key) {
        mS.highlight(key);
        mTS.highlight(key);
        mST.highlight(key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    const camera = new FitCamera();
    const fit = new ViewFit(camera, 8);

    const grids = new LevelGrids(kit, scene); // unit-cell grids on the xz-plane, one per zoom level
    scene.add(kit.axes(1.35), kit.unitSphere(1));

    // The unit sphere's lines of latitude and longitude (placed by the same matrix as the surface, so they stretch).
    const wirePoints: number[] = [];
    const N = 64;
    for (const lat of SPHERE_WIRE_LAT) {
      const y = Math.sin((lat * Math.PI) / 180), r = Math.cos((lat * Math.PI) / 180);
      for (let i = 0; i < N; i++) {
        const a0 = (2 * Math.PI * i) / N, a1 = (2 * Math.PI * (i + 1)) / N;
        wirePoints.push(r * Math.cos(a0), y, r * Math.sin(a0), r * Math.cos(a1), y, r * Math.sin(a1));
      }
    }
    for (let k = 0; k < SPHERE_WIRE_LON; k++) {
      const lon = (Math.PI * 2 * k) / SPHERE_WIRE_LON;
      for (let i = 0; i < N / 2; i++) {
        const p0 = -Math.PI / 2 + (Math.PI * i) / (N / 2), p1 = -Math.PI / 2 + (Math.PI * (i + 1)) / (N / 2);
        wirePoints.push(Math.cos(p0) * Math.cos(lon), Math.sin(p0), Math.cos(p0) * Math.sin(lon));
        wirePoints.push(Math.cos(p1) * Math.cos(lon), Math.sin(p1), Math.cos(p1) * Math.sin(lon));
      }
    }
    const wireGeo = kit.track(new BufferGeometry());
    wireGeo.setAttribute('position', new BufferAttribute(new Float32Array(wirePoints), 3));
    const wire = (color: 'fg' | 'muted', opacity: number) => {
      const l = new LineSegments(wireGeo, kit.track(new LineBasicMaterial({ color: kit.color(color), transparent: true, opacity })));
      l.matrixAutoUpdate = false;
      return l;
    };

    const solid = new Group();
    solid.matrixAutoUpdate = false;
    const surface = new Mesh(
      kit.track(new SphereGeometry(1, 48, 24)),
      kit.track(new MeshLambertMaterial({ color: kit.color('object'), transparent: true, opacity: 0.55, depthWrite: false })),
    );
    surface.matrixAutoUpdate = false;
    solid.add(surface, wire('fg', 0.28));
    const ghost = new Group();
    ghost.matrixAutoUpdate = false;
    ghost.add(wire('muted', 0.55));
    scene.add(solid, ghost);

    const semi = [
      kit.arrow({ color: 'x', label: 'h', key: 'h', radius: 0.014 }),
      kit.arrow({ color: 'y', label: 'v', key: 'v', radius: 0.014 }),
      kit.arrow({ color: 'z', label: 'd', key: 'd', radius: 0.014 }),
    ];
    // h, v, d are numbers, not vectors: italic, not bold.
    for (const a of semi) a.label?.setRuns([{ text: a.label.text }]);
    const tArrow = kit.arrow({ color: 'a', label: 'T', key: 'T', radius: 0.02 });
    const sArrow = kit.arrow({ color: 'b', label: 'S', key: 'S', radius: 0.02 });
    for (const a of [...semi, tArrow, sArrow]) scene.add(a.object);
    const centreDot = kit.dot('fg', 0.035);
    const ghostDot = kit.dot('ghost', 0.035);
    scene.add(centreDot, ghostDot);
    const solidLabel = kit.label('TS', 'fg');
    const ghostLabel = kit.label('ST', 'muted');
    let solidText = 'TS';
    let ghostText = 'ST';

    let lastS: State | null = null;
    let lastD: Derived | null = null;
    const refit = (s: State, d: Derived) => {
      fit.clear();
      fit.add(0, 0.15, 0, 1.55); // the axes and their labels
      const r = Math.max(Math.abs(s.scale[0]), Math.abs(s.scale[1]), Math.abs(s.scale[2]));
      fit.add(d.centre[0], d.centre[1], d.centre[2], r + 0.25);
      fit.add(d.otherCentre[0], d.otherCentre[1], d.otherCentre[2], r + 0.25);
      fit.add(d.centre[0], d.centre[1] - Math.abs(s.scale[1]) - 0.35, d.centre[2], 0.3);
      fit.add(s.offset[0], s.offset[1], s.offset[2], 0.3);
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
        const ts = s.order !== 'translate-then-scale';
        const commute = d.orderGap < 1e-12;
        kit.place(solid, d.M);
        kit.place(ghost, d.other);
        ghost.visible = !commute;
        const c: Vec3 = [d.centre[0], d.centre[1], d.centre[2]];
        semi[0].set(c, [d.ax[0], d.ax[1], d.ax[2]]);
        semi[1].set(c, [d.ay[0], d.ay[1], d.ay[2]]);
        semi[2].set(c, [d.az[0], d.az[1], d.az[2]]);
        // h, v, d name lengths: their labels sit beside the middle of each semi-axis, clear of the axis labels.
        semi[0].label?.world.set(c[0] + d.ax[0] * 0.55, c[1] + 0.13, c[2]);
        semi[1].label?.world.set(c[0] + 0.13, c[1] + d.ay[1] * 0.55, c[2]);
        semi[2].label?.world.set(c[0], c[1] + 0.13, c[2] + d.az[2] * 0.55);
        kit.place(centreDot, translation(c[0], c[1], c[2]));
        kit.place(ghostDot, translation(d.otherCentre[0], d.otherCentre[1], d.otherCentre[2]));
        ghostDot.visible = !commute;
        // The centre's trip: T carries it to (a, b, c); under ST the scale then pushes it on to S(a, b, c).
        // (setShown and set in either order: a hidden arrow keeps where the last set put it.)
        sArrow.setShown(!ts);
        tArrow.set([0, 0, 0], s.offset);
        sArrow.set(s.offset, d.push);
        const st = commute ? 'TS = ST' : ts ? 'TS' : 'ST';
        if (st !== solidText) solidLabel.setRuns([{ text: (solidText = st) }]);
        const gt = ts ? 'ST' : 'TS';
        if (gt !== ghostText) ghostLabel.setRuns([{ text: (ghostText = gt) }]);
        const drop = Math.abs(s.scale[1]) + 0.3;
        solidLabel.world.set(d.centre[0], d.centre[1] - drop, d.centre[2]);
        ghostLabel.world.set(d.otherCentre[0], d.otherCentre[1] - drop, d.otherCentre[2]);
        ghostLabel.visible = !commute;
        refit(s, d);
      },
      dispose() {
        unfreeze();
      },
    };
  },
});
