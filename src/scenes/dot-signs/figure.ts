// Fig 6.4, (6.8)–(6.13): drag a and b. The wedge between them is coloured by the sign of a · b (green positive, blue
// zero, red negative) and the panel computes a · b twice, side by side: component by component (6.8) and as
// ‖a‖ ‖b‖ cos θ (6.12), with θ from (6.13). The faint disc is the plane ⟂ a: b's tip on it makes a · b = 0.
import {
  angleBetween,
  componentAlong,
  cross,
  dot,
  length,
  orthonormalFrame,
  scaleVector,
  sub,
  unitize,
  type Vec3,
} from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark } from '../../embed/dom.ts';
import { VectorTable, box, button, classSetter, fmtVec, m, num, styleElement, t } from './panel-kit.ts';
import { Fill, LiveLabel, Segments, TOWARD_VIEWER, VectorStage, colors, placeArrow } from './vector-stage.ts';
import { schema } from './state.ts';

interface State {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly [k: string]: unknown;
}

type Sign = 'positive' | 'zero' | 'negative';

interface Derived {
  aLen: number;
  bLen: number;
  /** (6.8) and its three terms a_x b_x, a_y b_y, a_z b_z. */
  dot: number;
  terms: Vec3;
  /** θ in [0, π] from (6.13) (null when a or b is zero: no angle). */
  theta: number | null;
  /** (6.12) ‖a‖ ‖b‖ cos θ. */
  polar: number | null;
  /** cos θ = a·b / (‖a‖‖b‖) (6.13). */
  cos: number | null;
  sign: Sign;
  /** ‖a‖ ‖b‖, and whether (6.12) gives the same number as (6.8) (to rounding). */
  lens: number;
  agree: boolean;
  /** The sign is zero exactly (not only to the two decimals shown). */
  exactZero: boolean;
  /** A unit vector in the plane of a and b, ⟂ a, on b's side (for the wedge); null when a is zero. */
  w: Vec3 | null;
  aHat: Vec3 | null;
  /** Unit, ⟂ a: where the disc ⟂ a gets its label. */
  rimDir: Vec3;
}

const DEG = 180 / Math.PI;
const fmtAngle = (rad: number) => `${fmt(rad * DEG, 1)}°`;
/** A negative factor in a product goes in parentheses: "× (−0.913)". */
const paren = (text: string) => (text.startsWith('−') ? `(${text})` : text);
/** "2.00 + 3.00 − 1.00": a sum of terms with the signs written as operators. */
const sumText = (xs: readonly number[]) => xs.map((x, i) => (i === 0 ? fmt(x) : Number(x.toFixed(2)) < 0 ? ` − ${fmt(-x)}` : ` + ${fmt(x)}`)).join('');
const SIGN_COLOR = { positive: 'ok', zero: 'accent', negative: 'warn' } as const;
const WEDGE_N = 40;


/** b turned to make angle `phi` with a, keeping its length (≤ 4 so no component is clamped). */
function bAt(s: State, phi: number): Vec3 | null {
  const aLen = length(s.a);
  if (aLen === 0) return null;
  const aHat = unitize(s.a);
  const rest = sub(s.b, componentAlong(s.b, s.a));
  const w = length(rest) > 1e-9 * Math.max(1, length(s.b)) ? unitize(rest) : orthonormalFrame(s.a).t;
  const L = Math.min(4, length(s.b) || aLen);
  const c = Math.cos(phi), sn = Math.sin(phi);
  // Exact zeros for the special angles (cos 90° is 6e-17 in floating point).
  const cc = Math.abs(c) < 1e-12 ? 0 : c;
  const ss = Math.abs(sn) < 1e-12 ? 0 : sn;
  const v: Vec3 = [L * (cc * aHat[0] + ss * w[0]), L * (cc * aHat[1] + ss * w[1]), L * (cc * aHat[2] + ss * w[2])];
  return v.map((x) => (Math.abs(x) < 1e-12 ? 0 : x)) as unknown as Vec3;
}

export default defineFigure<State, Derived>({
  schema,
  handles: [
    { id: 'a', field: 'a', kind: 'free', label: 'Tip of a', radius: 4 },
    { id: 'b', field: 'b', kind: 'free', label: 'Tip of b', radius: 4 },
  ],

  derive(s) {
    const aLen = length(s.a);
    const bLen = length(s.b);
    const d = dot(s.a, s.b);
    const terms: Vec3 = [s.a[0] * s.b[0], s.a[1] * s.b[1], s.a[2] * s.b[2]];
    const theta = aLen > 0 && bLen > 0 ? angleBetween(s.a, s.b) : null;
    const cos = theta === null ? null : Math.cos(theta); // not d / (‖a‖‖b‖): that is 0 / 0 when the lengths underflow
    const polar = theta === null ? null : aLen * bLen * Math.cos(theta);
    const exactZero = Math.abs(d) <= 1e-12 * Math.max(1, aLen * bLen);
    const sign: Sign = Number(d.toFixed(2)) === 0 ? 'zero' : d > 0 ? 'positive' : 'negative';
    let w: Vec3 | null = null;
    let aHat: Vec3 | null = null;
    if (aLen > 0) {
      aHat = unitize(s.a);
      const rest = bLen > 0 ? sub(s.b, componentAlong(s.b, s.a)) : ([0, 0, 0] as Vec3);
      w = length(rest) > 1e-9 * Math.max(1, bLen) ? unitize(rest) : orthonormalFrame(s.a).t;
    }
    const lens = aLen * bLen;
    const agree = Math.abs((polar ?? 0) - d) <= 1e-9 * Math.max(1, lens);
    // Where to label the disc ⟂ a: the rim point that looks farthest from the origin (⟂ a and ⟂ the view), on the side
    // away from b.
    let rimDir: Vec3 = [0, -1, 0];
    if (aHat) {
      const n = cross(aHat, TOWARD_VIEWER);
      const dir = length(n) > 1e-6 ? unitize(n) : orthonormalFrame(aHat).t;
      rimDir = dot(dir, s.b) > 0 || (dot(dir, s.b) === 0 && dir[1] > 0) ? scaleVector(dir, -1) : dir;
    }
    return { aLen, bLen, dot: d, terms, theta, polar, cos, sign, lens, agree, exactZero, w, aHat, rimDir };
  },

  describe(s, d) {
    const head = `a = ${fmtVec(s.a)}, b = ${fmtVec(s.b)}. a · b = ${sumText(d.terms)} = ${fmt(d.dot)}`;
    if (d.theta === null) return `${head}: zero, because ${d.aLen === 0 ? 'a' : 'b'} is the zero vector (there is no angle).`;
    const words =
      d.sign === 'positive'
        ? 'positive: the angle is less than 90°, the vectors lean the same way'
        : d.sign === 'negative'
          ? 'negative: the angle is more than 90°, the vectors lean apart'
          : d.exactZero
            ? 'zero: the vectors are perpendicular'
            : 'zero to two decimals: the vectors are almost perpendicular';
    return `${head}, ${words}. θ = ${fmtAngle(d.theta)}; ‖a‖ ‖b‖ cos θ = ${fmt(d.aLen)} × ${fmt(d.bLen)} × ${fmt(d.cos ?? 0, 3)} = ${fmt(d.polar ?? 0)}, the same number.`;
  },

  panel(ctx) {
    const set = (a: Vec3, b: Vec3) => ctx.setState({ a, b });
    const turn = (phi: number) => {
      const b = bAt(ctx.getState(), phi);
      if (b) ctx.setState({ b });
    };
    const bAlong = button('along a', 'Turn b onto a’s direction (θ = 0°): a · b = ‖a‖ ‖b‖, the largest it can be', () => turn(0));
    const bPerp = button('⟂ a', 'Turn b to 90° from a, keeping its length: a · b = 0', () => turn(Math.PI / 2));
    const bOpp = button('against a', 'Turn b to point against a (θ = 180°): a · b = −‖a‖ ‖b‖, the most negative', () => turn(Math.PI));
    ctx.controls.append(
      h('span', { class: 'vx-group', role: 'group', 'aria-label': 'The chapter’s three cases' },
        h('span', { class: 'vx-muted' }, 'Try:'),
        button('Together', 'Leaning together: a = (2, 1, 0), b = (1, 3, 0), a · b = 5', () => set([2, 1, 0], [1, 3, 0])),
        button('Perpendicular', 'Perpendicular: a = (2, 1, 0), b = (−1, 2, 0), a · b = −2 + 2 + 0 = 0', () => set([2, 1, 0], [-1, 2, 0])),
        button('Apart', 'Leaning apart: a = (2, 1, 0), b = (−2, −1, 1), a · b = −5', () => set([2, 1, 0], [-2, -1, 1]))),
      h('span', { class: 'vx-group', role: 'group', 'aria-label': 'Turn b, keeping its length' }, h('span', { class: 'vx-muted' }, 'Turn b:'), bAlong, bPerp, bOpp),
    );

    const hover = (key: string | null) => ctx.highlight(key);
    // (6.8) as a table: a and b side by side, matching components multiplied, then added.
    const table = new VectorTable('a dot b, component by component', [
      { head: m(['a', 'key-a']), key: 'a' },
      { op: '×' },
      { head: m(['b', 'key-b']), key: 'b' },
      { op: '=' },
      { head: m('a', h('sub', {}, 'i'), ' b', h('sub', {}, 'i')) },
    ], { footLabel: m(['a'], ' · ', ['b'], ' ='), onHover: hover });
    const box8 = box('(6.8) multiply, then add', table.el);

    // (6.12) lengths and the angle, and (6.13) the angle itself.
    const la = num(0), lb = num(0), th12 = num(0), ab = num(0), cth = num(0), polar = num(0);
    const same = liveMark();
    const cos13 = num(0), th13 = num(0);
    const box12 = box('(6.12) lengths times cos θ',
      h('span', {}, t(m('‖', ['a'], '‖ ‖', ['b'], '‖ cos θ = ')), ' ', t(la.el, ' × ', lb.el), ' ', t(' × cos ', th12.el)),
      h('span', {}, t(m('= '), ab.el, ' × ', cth.el), ' ', t(m(' = '), h('span', { class: 'vx-big' }, polar.el), ' ', same.el), ' ', h('span', { class: 'vx-hint' }, 'same as (6.8)')),
      h('span', { class: 'vx-eqno' }, '(6.13) the angle'),
      h('span', {}, t(m('θ = arccos(', ['a'], ' · ', ['b'], ' / ‖', ['a'], '‖ ‖', ['b'], '‖)')), ' ', t(m(' = arccos('), cos13.el, m(')')), ' ', t(m(' = '), h('span', { class: 'vx-big' }, th13.el))));
    box12.classList.add('vx-wide');

    const signRel = h('span', {});
    const signWord = h('span', { class: 'vx-word' });
    const signWhy = h('span', { class: 'vx-why' });
    const badge = h('span', { class: 'vx-sign vx-ok' }, signWord, h('span', { class: 'vx-why' }, m(['a'], ' · ', ['b'], ' '), signRel, ','), signWhy);
    const setBadge = classSetter(badge, 'vx-sign');
    let lastWord = '', lastWhy = '';

    ctx.panel.append(styleElement(), h('div', { class: 'vx-eqs' }, box8, box12), h('div', { class: 'row' }, badge));

    return {
      update(s, d) {
        table.set(0, s.a);
        table.set(2, s.b);
        table.set(4, d.terms);
        table.setFoot(fmt(d.dot));
        la.set(fmt(d.aLen));
        lb.set(fmt(d.bLen));
        ab.set(fmt(d.lens));
        if (d.theta === null) {
          th12.set('—');
          cth.set('—');
          polar.set(fmt(0));
          cos13.set('—');
          th13.set('no angle');
        } else {
          th12.set(fmtAngle(d.theta));
          cth.set(paren(fmt(d.cos ?? 0, 3)));
          polar.set(fmt(d.polar ?? 0));
          cos13.set(fmt(d.cos ?? 0, 3));
          th13.set(fmtAngle(d.theta));
        }
        same.set(d.agree);
        let word: string, why: string;
        if (d.theta === null) {
          word = 'zero';
          why = `${d.aLen === 0 ? 'a' : 'b'} is the zero vector`;
        } else if (d.sign === 'positive') {
          word = 'positive';
          why = 'θ < 90°: a and b lean the same way';
        } else if (d.sign === 'negative') {
          word = 'negative';
          why = 'θ > 90°: a and b lean apart';
        } else {
          word = d.exactZero ? 'zero' : '≈ zero';
          why = d.exactZero ? 'θ = 90°: perpendicular' : 'θ ≈ 90°: almost perpendicular';
        }
        if (word !== lastWord) {
          lastWord = word;
          signRel.textContent = word === 'positive' ? '> 0' : word === 'negative' ? '< 0' : word === 'zero' ? '= 0' : '≈ 0';
          signWord.textContent = word;
        }
        if (why !== lastWhy) signWhy.textContent = lastWhy = why;
        setBadge(`vx-${SIGN_COLOR[d.theta === null ? 'zero' : d.sign]}`);
        bAlong.disabled = bPerp.disabled = bOpp.disabled = d.aLen === 0;
      },
      highlight(key) {
        table.highlight(key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    const stage = new VectorStage(kit, ctx.requestRender, 2);
    const a = kit.arrow({ color: 'a', label: 'a', key: 'a', radius: 0.02 });
    const b = kit.arrow({ color: 'b', label: 'b', key: 'b', radius: 0.02 });
    const wedge = new Fill(kit, WEDGE_N, 'ok', 0.38);
    const arc = new Segments(kit, WEDGE_N + 4, 'ok', 1);
    const disc = new Fill(kit, 64, 'grid', 0.16);
    const rim = new Segments(kit, 64, 'grid', 0.9);
    const thetaLabel = new LiveLabel(kit, 'ok');
    const rimLabel = new LiveLabel(kit, 'muted');
    rimLabel.label.font = '13px/1 system-ui, sans-serif';
    rimLabel.set('plane ⟂ a: a · b = 0');
    const palette = colors(kit, ['ok', 'accent', 'warn'] as const);
    scene.add(stage.group, disc.object, rim.object, wedge.object, arc.object, a.object, b.object);

    let last: { s: State; d: Derived } | null = null;
    const draw = (s: State, d: Derived) => {
      const k = stage.s;
      placeArrow(kit, a, [0, 0, 0], s.a, k);
      placeArrow(kit, b, [0, 0, 0], s.b, k);
      stage.drawFrame([s.a, s.b], [s.a, s.b]);

      const color = palette[SIGN_COLOR[d.theta === null ? 'zero' : d.sign]];
      wedge.material.color.copy(color);
      arc.material.color.copy(color);
      wedge.clear();
      arc.clear();
      disc.clear();
      rim.clear();
      const showAngle = d.theta !== null && d.aHat !== null && d.w !== null;
      if (showAngle) {
        const th = d.theta as number;
        const aH = d.aHat as Vec3, w = d.w as Vec3;
        const r = Math.min(0.42 * k, 0.6 * Math.min(d.aLen, d.bLen));
        const at = (ang: number, rr: number): Vec3 => {
          const c = Math.cos(ang), sn = Math.sin(ang);
          return [rr * (c * aH[0] + sn * w[0]), rr * (c * aH[1] + sn * w[1]), rr * (c * aH[2] + sn * w[2])];
        };
        if (d.sign === 'zero') {
          // The right-angle mark instead of a wedge.
          const q = 0.55 * r;
          const p1 = at(0, q), p2 = at(th, q);
          const p3: Vec3 = [p1[0] + p2[0], p1[1] + p2[1], p1[2] + p2[2]];
          wedge.tri([0, 0, 0], p1, p3);
          wedge.tri([0, 0, 0], p3, p2);
          arc.seg(p1, p3);
          arc.seg(p3, p2);
        } else {
          let prev = at(0, r);
          for (let i = 1; i <= WEDGE_N; i++) {
            const p = at((th * i) / WEDGE_N, r);
            wedge.tri([0, 0, 0], prev, p);
            arc.seg(prev, p);
            prev = p;
          }
        }
        const mid = at(th / 2, r * 1.55 + 0.12 * k);
        thetaLabel.set(`θ = ${fmtAngle(th)}`, SIGN_COLOR[d.sign]);
        thetaLabel.at(mid, true);
        // The plane ⟂ a through the origin: where b's tip gives a · b = 0.
        const f = orthonormalFrame(aH);
        const R = Math.max(0.9 * d.bLen, 0.6 * k);
        const n = 48;
        let p0: Vec3 = [R * f.t[0], R * f.t[1], R * f.t[2]];
        for (let i = 1; i <= n; i++) {
          const ang = (2 * Math.PI * i) / n;
          const c = Math.cos(ang), sn = Math.sin(ang);
          const p: Vec3 = [R * (c * f.t[0] + sn * f.u[0]), R * (c * f.t[1] + sn * f.u[1]), R * (c * f.t[2] + sn * f.u[2])];
          disc.tri([0, 0, 0], p0, p);
          rim.seg(p0, p);
          p0 = p;
        }
        const rd = d.rimDir;
        rimLabel.at([R * rd[0] * 1.05, R * rd[1] * 1.05, R * rd[2] * 1.05], true);
      } else {
        thetaLabel.at([0, 0, 0], false);
        rimLabel.at([0, 0, 0], false);
      }
      wedge.commit();
      arc.commit();
      disc.commit();
      rim.commit();
    };
    stage.redraw = () => {
      if (last) draw(last.s, last.d);
    };

    return {
      scene,
      camera: stage.camera,
      update(s, d) {
        last = { s, d };
        stage.fit([s.a, s.b]);
        draw(s, d);
      },
      dispose() {
        stage.dispose();
      },
    };
  },
});
