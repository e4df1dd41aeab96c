// Fig 6.6, (6.15)–(6.26): drag a and b. a × b stands perpendicular to both (6.22), by the right-hand rule (the curl
// from the first factor to the second); its length is the area of the shaded parallelogram, ‖a‖ ‖b‖ sin θ (6.26). The
// panel multiplies the skew matrix χ_a by b (6.17), (6.18) live; "b × a" flips the arrow: b × a = −a × b (6.21).
import {
  add,
  angleBetween,
  cross,
  crossMatrix,
  dot,
  length,
  maxAbsDiff,
  negate,
  scaleVector,
  transform3,
  unitize,
  type Mat3,
  type Vec3,
} from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText, toggle } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { box, button, classSetter, fmtVec, m, num, styleElement, t } from '../dot-signs/panel-kit.ts';
import { Fill, LiveLabel, Segments, VectorStage, placeArrow } from '../dot-signs/vector-stage.ts';
import { schema } from './state.ts';

interface State {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly swap: boolean;
  readonly [k: string]: unknown;
}

interface Derived {
  /** The factors in the order shown: a × b, or b × a when swapped. */
  first: Vec3;
  second: Vec3;
  /** The product shown (6.15), and the other order. */
  p: Vec3;
  other: Vec3;
  /** χ_first (6.17) and χ_first · second (6.18), equal to p. */
  chi: Mat3;
  chiTimes: Vec3;
  chiOk: boolean;
  /** (6.21) b × a = −(a × b). */
  antiOk: boolean;
  /** (6.22) p · a and p · b. */
  pa: number;
  pb: number;
  paOk: boolean;
  pbOk: boolean;
  /** (6.26) ‖p‖ = ‖a‖ ‖b‖ sin θ (θ null when a or b is zero). */
  aLen: number;
  bLen: number;
  pLen: number;
  theta: number | null;
  sinForm: number;
  areaOk: boolean;
  /** (a · b)² + ‖a × b‖² = (‖a‖ ‖b‖)². */
  ab2: number;
  p2: number;
  lens2: number;
  lagrangeOk: boolean;
  parallel: boolean;
  /** The far corner a + b of the parallelogram. */
  corner: Vec3;
}

const DEG = 180 / Math.PI;
const MAX = 6;
const ARC_N = 32;
const tol = (scale: number) => 1e-12 * Math.max(1, scale);
const name = (swap: boolean): readonly [string, string] => (swap ? ['b', 'a'] : ['a', 'b']);

export default defineFigure<State, Derived>({
  schema,
  handles: [
    { id: 'a', field: 'a', kind: 'free', label: 'Tip of a', radius: MAX },
    { id: 'b', field: 'b', kind: 'free', label: 'Tip of b', radius: MAX },
  ],

  derive(s) {
    const first = s.swap ? s.b : s.a;
    const second = s.swap ? s.a : s.b;
    const p = cross(first, second);
    const other = cross(second, first);
    const chi = crossMatrix(first);
    const chiTimes = transform3(chi, second);
    const aLen = length(s.a);
    const bLen = length(s.b);
    const lens = aLen * bLen;
    const pLen = length(p);
    const theta = aLen > 0 && bLen > 0 ? angleBetween(s.a, s.b) : null;
    const sinForm = theta === null ? 0 : lens * Math.sin(theta);
    const pa = dot(p, s.a);
    const pb = dot(p, s.b);
    const abDot = dot(s.a, s.b);
    const ab2 = abDot * abDot;
    const p2 = dot(p, p);
    const lens2 = lens * lens;
    return {
      first,
      second,
      p,
      other,
      chi,
      chiTimes,
      chiOk: maxAbsDiff(chiTimes, p) <= tol(lens),
      antiOk: maxAbsDiff(cross(s.b, s.a), negate(cross(s.a, s.b))) === 0,
      pa,
      pb,
      paOk: Math.abs(pa) <= 1e-9 * Math.max(1, lens * aLen),
      pbOk: Math.abs(pb) <= 1e-9 * Math.max(1, lens * bLen),
      aLen,
      bLen,
      pLen,
      theta,
      sinForm,
      areaOk: Math.abs(pLen - sinForm) <= 1e-9 * Math.max(1, lens),
      ab2,
      p2,
      lens2,
      lagrangeOk: Math.abs(ab2 + p2 - lens2) <= 1e-9 * Math.max(1, lens2),
      parallel: pLen <= tol(lens) * 1e3 || lens === 0,
      corner: add(s.a, s.b),
    };
  },

  describe(s, d) {
    const [f, g] = name(s.swap);
    const head = `a = ${fmtVec(s.a)}, b = ${fmtVec(s.b)}. ${f} × ${g} = ${fmtVec(d.p)}`;
    if (d.parallel) return `${head}: the zero vector, because ${d.aLen === 0 || d.bLen === 0 ? 'one factor is zero' : 'a and b are parallel'}; the parallelogram is flat, its area 0.`;
    return `${head}, perpendicular to both: (${f} × ${g}) · a = ${fmt(d.pa)} and (${f} × ${g}) · b = ${fmt(d.pb)}. Its length ${fmt(d.pLen)} is the parallelogram's area, ‖a‖ ‖b‖ sin θ = ${fmt(d.aLen)} × ${fmt(d.bLen)} × sin ${fmt((d.theta ?? 0) * DEG, 1)}°. The other order gives ${g} × ${f} = ${fmtVec(d.other)}, the opposite arrow.`;
  },

  panel(ctx) {
    const swap = toggle('Show b × a', 'Show a × b', (on) => ctx.setState({ swap: on }));
    const demo = (a: Vec3, b: Vec3) => ctx.setState({ a, b, swap: false });
    const parallel = button('Parallel', 'b = 2a: parallel vectors, θ = 0°, so a × b = 0', () => {
      const a = ctx.getState().a;
      const big = Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2])) * 2 > MAX;
      // 2a while it fits the ±6 box, else a/2: exact either way (scaling by 2 is exact), so a × b is exactly 0.
      ctx.setState({ b: scaleVector(a, big ? 0.5 : 2), swap: false });
    });
    ctx.controls.append(
      h('span', { class: 'vx-group' },
        swap.el,
        button('Worked example', 'a = (1, 2, 2), b = (3, 0, 4): a × b = (8, 2, −6)', () => demo([1, 2, 2], [3, 0, 4])),
        parallel),
      h('span', { class: 'vx-group', role: 'group', 'aria-label': 'The axes, around the cycle' },
        h('span', { class: 'vx-muted' }, 'Axes:'),
        button('x × y = z', '(6.23) a = x, b = y', () => demo([1, 0, 0], [0, 1, 0])),
        button('y × z = x', '(6.24) a = y, b = z', () => demo([0, 1, 0], [0, 0, 1])),
        button('z × x = y', '(6.25) a = z, b = x', () => demo([0, 0, 1], [1, 0, 0]))),
    );

    const hover = (key: string | null) => ctx.highlight(key);
    // χ_first · second = first × second, with the names swapped in place.
    const chiSub = liveText('');
    const secName = liveText('');
    const prodName = liveText('');
    const mChi = new MatrixView({ label: 'chi, the cross-product matrix of the first factor', rows: 3, cols: 3, caption: m('χ', h('sub', {}, h('b', {}, chiSub.el))) });
    const secB = h('b', {}, secName.el);
    const mSec = new MatrixView({ label: 'the second factor', rows: 3, cols: 1, caption: m(secB) });
    const mProd = new MatrixView({ label: 'the cross product', rows: 3, cols: 1, caption: m(' = '), colKeys: ['p'], onHover: hover, widest: '−72.00' }); // |a×b|'s components ≤ 2 · 6 · 6
    mProd.el.querySelector('.matrix-heads b')?.replaceChildren(prodName.el);
    const chiOk = liveMark();
    const boxChi = box('(6.17), (6.18) crossing with a fixed vector is a matrix',
      h('div', { class: 'row', style: 'margin: 0' }, mChi.el, mSec.el, mProd.el, chiOk.el));

    const pl = num(0), la = num(0), lb = num(0), th = num(0), sf = num(0);
    const areaOk = liveMark();
    const box26 = box('(6.26) length = area of the parallelogram',
      h('span', {}, t(m('‖', ['a'], ' × ', ['b'], '‖ = ')), h('span', { class: 'vx-big' }, pl.el)),
      h('span', {}, t(m('‖', ['a'], '‖ ‖', ['b'], '‖ sin θ = ')), ' ', t(la.el, ' × ', lb.el, ' × sin ', th.el), ' ', t(m(' = '), sf.el, ' ', areaOk.el)));
    box26.classList.add('vx-wide');

    const pa = num(0), pb = num(0);
    const paOk = liveMark(), pbOk = liveMark();
    const pName1 = liveText(''), pName2 = liveText('');
    const other = liveText('vx-num');
    const antiOk = liveMark();
    const antiL = liveText(''), antiR = liveText('');
    const ab2 = num(0), p2 = num(0), lens2 = num(0);
    const lagOk = liveMark();
    const badgeWord = h('span', { class: 'vx-word' });
    const badgeWhy = h('span', { class: 'vx-why' });
    const badge = h('span', { class: 'vx-sign vx-ok' }, badgeWord, badgeWhy);
    const setBadge = classSetter(badge, 'vx-sign');
    let lastBadge = '';

    ctx.panel.append(
      styleElement(),
      h('div', { class: 'row' }, badge),
      h('div', { class: 'vx-eqs' }, boxChi, box26),
      h('div', { class: 'row' },
        t(m('(6.22)  (', pName1.el, ') · ', ['a'], ' = '), pa.el, ' ', paOk.el),
        t(m('(', pName2.el, ') · ', ['b'], ' = '), pb.el, ' ', pbOk.el)),
      h('div', { class: 'row' },
        h('span', {}, t(m('(6.21)  ', antiL.el, ' = ')), ' ', t(other.el), ' ', t(m(' = −(', antiR.el, ')'), ' ', antiOk.el))),
      h('div', { class: 'row' },
        h('span', {}, t(m('(', ['a'], ' · ', ['b'], ')² + ‖', ['a'], ' × ', ['b'], '‖² = ')), ' ', t(ab2.el, ' + ', p2.el), ' ', t(m(' = '), lens2.el), ' ', t(m(' = (‖', ['a'], '‖ ‖', ['b'], '‖)²'), ' ', lagOk.el))),
    );

    return {
      update(s, d) {
        swap.set(s.swap);
        const [f, g] = name(s.swap);
        chiSub.set(f);
        secName.set(g);
        prodName.set(`${f}×${g}`);
        mChi.update(d.chi);
        mSec.update(d.second);
        mProd.update(d.chiTimes);
        chiOk.set(d.chiOk);
        pl.set(fmt(d.pLen));
        la.set(fmt(d.aLen));
        lb.set(fmt(d.bLen));
        th.set(d.theta === null ? '—' : `${fmt(d.theta * DEG, 1)}°`);
        sf.set(fmt(d.sinForm));
        areaOk.set(d.areaOk);
        const pn = `${f} × ${g}`;
        pName1.set(pn);
        pName2.set(pn);
        pa.set(fmt(d.pa));
        pb.set(fmt(d.pb));
        paOk.set(d.paOk);
        pbOk.set(d.pbOk);
        antiL.set(`${g} × ${f}`);
        antiR.set(pn);
        other.set(fmtVec(d.other));
        antiOk.set(d.antiOk);
        ab2.set(fmt(d.ab2));
        p2.set(fmt(d.p2));
        lens2.set(fmt(d.lens2));
        lagOk.set(d.lagrangeOk);
        const key = d.parallel ? 'zero' : s.swap ? 'swap' : 'right';
        if (key !== lastBadge) {
          lastBadge = key;
          badgeWord.textContent = d.parallel ? `${pn} = 0` : 'right-hand rule';
          badgeWhy.textContent = d.parallel
            ? d.aLen === 0 || d.bLen === 0
              ? 'a zero factor: no parallelogram'
              : 'a and b are parallel: the parallelogram is flat'
            : `curl your fingers from ${f} to ${g}: your thumb gives ${pn}`;
          setBadge(d.parallel ? 'vx-accent' : 'vx-ok');
        }
        parallel.disabled = d.aLen === 0;
      },
      highlight(key) {
        mProd.highlight(key === 'p' ? 'p' : null);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    const stage = new VectorStage(kit, ctx.requestRender, 2);
    const a = kit.arrow({ color: 'a', label: 'a', key: 'a', radius: 0.02 });
    const b = kit.arrow({ color: 'b', label: 'b', key: 'b', radius: 0.02 });
    const p = kit.arrow({ color: 'v', key: 'p', radius: 0.028 });
    const ghost = kit.arrow({ color: 'v', radius: 0.016, faint: true });
    const area = new Fill(kit, 2, 'v', 0.2);
    const edges = new Segments(kit, 60, 'v', 0.8);
    const curl = new Fill(kit, 2 * ARC_N + 1, 'fg', 0.7);
    const pLabel = new LiveLabel(kit, 'v');
    const ghostLabel = new LiveLabel(kit, 'muted');
    const areaLabel = new LiveLabel(kit, 'v');
    for (const l of [pLabel, ghostLabel]) l.label.font = 'italic 700 15px/1 Georgia, serif';
    areaLabel.label.font = '600 13px/1 system-ui, sans-serif';
    scene.add(stage.group, area.object, edges.object, curl.object, ghost.object, a.object, b.object, p.object);

    let last: { s: State; d: Derived } | null = null;
    const draw = (s: State, d: Derived) => {
      const k = stage.s;
      const [f, g] = name(s.swap);
      placeArrow(kit, a, [0, 0, 0], s.a, k);
      placeArrow(kit, b, [0, 0, 0], s.b, k);
      placeArrow(kit, p, [0, 0, 0], d.p, k);
      ghost.setShown(s.swap);
      placeArrow(kit, ghost, [0, 0, 0], d.other, k);
      stage.drawFrame([s.a, s.b, d.p], [s.a, s.b]);
      area.clear();
      edges.clear();
      curl.clear();
      if (!d.parallel) {
        area.tri([0, 0, 0], s.a, d.corner);
        area.tri([0, 0, 0], d.corner, s.b);
        edges.dashed(s.a, d.corner, 0.05 * k);
        edges.dashed(s.b, d.corner, 0.05 * k);
        // The right-hand curl: a ribbon arc from the first factor toward the second, just above their plane.
        const u = unitize(d.first);
        const pHat = unitize(d.p);
        const w = cross(pHat, u); // in the plane, 90° from u toward the second factor
        const th = d.theta ?? 0;
        const r = Math.min(0.6 * k, 0.62 * Math.min(d.aLen, d.bLen));
        const half = 0.022 * k;
        const lift = 0.06 * r;
        const at = (ang: number, rr: number): Vec3 => {
          const c = Math.cos(ang), sn = Math.sin(ang);
          return [rr * (c * u[0] + sn * w[0]) + lift * pHat[0], rr * (c * u[1] + sn * w[1]) + lift * pHat[1], rr * (c * u[2] + sn * w[2]) + lift * pHat[2]];
        };
        const hl = Math.min(0.16 * k, 0.5 * r);
        const start = th * 0.12;
        const end = Math.max(start, th * 0.9 - hl / r);
        let i0 = at(start, r - half), o0 = at(start, r + half);
        for (let i = 1; i < ARC_N; i++) {
          const ang = start + ((end - start) * i) / (ARC_N - 1);
          const i1 = at(ang, r - half), o1 = at(ang, r + half);
          curl.tri(i0, o0, o1);
          curl.tri(i0, o1, i1);
          i0 = i1;
          o0 = o1;
        }
        // Its flat arrowhead, in the ribbon's plane, along the tangent at the end.
        const mid = at(end, r);
        const tan: Vec3 = [-Math.sin(end) * u[0] + Math.cos(end) * w[0], -Math.sin(end) * u[1] + Math.cos(end) * w[1], -Math.sin(end) * u[2] + Math.cos(end) * w[2]];
        const wide = 3.2 * half;
        const out = at(end, r + wide), inn = at(end, r - wide);
        curl.tri(inn, out, [mid[0] + tan[0] * hl, mid[1] + tan[1] * hl, mid[2] + tan[2] * hl]);
        const c: Vec3 = scaleVector(d.corner, 0.5);
        areaLabel.set(`area ${fmt(d.pLen)}`);
        areaLabel.at(c, true);
        const pu = unitize(d.p);
        pLabel.set(`${f}×${g}`);
        pLabel.at([d.p[0] + pu[0] * 0.24 * k, d.p[1] + pu[1] * 0.24 * k, d.p[2] + pu[2] * 0.24 * k], true);
        ghostLabel.set(`${g}×${f}`);
        ghostLabel.at([d.other[0] - pu[0] * 0.24 * k, d.other[1] - pu[1] * 0.24 * k, d.other[2] - pu[2] * 0.24 * k], s.swap);
      } else {
        areaLabel.at([0, 0, 0], false);
        ghostLabel.at([0, 0, 0], false);
        pLabel.set(`${f}×${g} = 0`);
        pLabel.at([0, -0.25 * k, 0], true);
      }
      area.commit();
      edges.commit();
      curl.commit();
    };
    stage.redraw = () => {
      if (last) draw(last.s, last.d);
    };

    return {
      scene,
      camera: stage.camera,
      update(s, d) {
        last = { s, d };
        // The product's label sits past its tip: keep that in the frame too.
        const pl = scaleVector(d.p, 1.12);
        stage.fit(s.swap ? [s.a, s.b, pl, scaleVector(d.other, 1.12), d.corner] : [s.a, s.b, pl, d.corner]);
        draw(s, d);
      },
      dispose() {
        stage.dispose();
      },
    };
  },
});
