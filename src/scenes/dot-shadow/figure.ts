// Fig 6.5, (6.14): drag a and b. Light falls straight onto the line of b; a's shadow there is the component
// a_b = (a · b / b · b) b, drawn with the dropped perpendicular and its right-angle mark. Its signed length is
// a · b / ‖b‖ = ‖a‖ cos θ, and what is left over, a − a_b, is perpendicular to b: (a − a_b) · b = 0.
import { angleBetween, componentAlong, dot, length, scaleVector, sub, unitize, type Vec3 } from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText } from '../../embed/dom.ts';
import { VectorTable, box, button, classSetter, fmtVec, m, num, styleElement, t } from '../dot-signs/panel-kit.ts';
import { Fill, Segments, VectorStage, placeArrow } from '../dot-signs/vector-stage.ts';
import type { LabelRun } from '../draw/protocol.ts';
import { schema } from './state.ts';

interface State {
  readonly a: Vec3;
  readonly b: Vec3;
  readonly [k: string]: unknown;
}

interface Derived {
  aLen: number;
  bLen: number;
  /** a · b and b · b (6.8), and their ratio: a_b = ratio · b (6.14). */
  ab: number;
  bb: number;
  ratio: number;
  /** (6.14), from componentAlong. */
  comp: Vec3;
  compLen: number;
  /** a − a_b, and its dot product with b (0: perpendicular). */
  perp: Vec3;
  perpLen: number;
  perpDotB: number;
  perpOk: boolean;
  /** The signed shadow length a · b / ‖b‖, and ‖a‖ cos θ (null when a = 0: no angle). */
  signed: number;
  theta: number | null;
  viaCos: number | null;
  agree: boolean;
  bHat: Vec3;
  /** The reverse button halves b (as in the chapter), or doubles a short b. */
  halve: boolean;
}

const DEG = 180 / Math.PI;
const MAX = 6;

export default defineFigure<State, Derived>({
  schema,
  handles: [
    { id: 'a', field: 'a', kind: 'free', label: 'Tip of a', radius: MAX },
    { id: 'b', field: 'b', kind: 'free', label: 'Tip of b', radius: MAX },
  ],

  derive(s) {
    const aLen = length(s.a);
    const bLen = length(s.b);
    const ab = dot(s.a, s.b);
    const bb = dot(s.b, s.b);
    const comp = componentAlong(s.a, s.b);
    const perp = sub(s.a, comp);
    const perpDotB = dot(perp, s.b);
    const theta = aLen > 0 ? angleBetween(s.a, s.b) : null;
    const viaCos = theta === null ? null : aLen * Math.cos(theta);
    const signed = ab / bLen;
    const ratio = ab / bb;
    // A b so short that b · b underflows (a subnormal b from the API) has no usable ratio: refuse it with words.
    if (!Number.isFinite(ratio) || !Number.isFinite(signed)) {
      throw new RangeError(`b = ${fmtVec(s.b)} is too short: b · b = ${bb} leaves a · b / b · b undefined`);
    }
    return {
      aLen,
      bLen,
      ab,
      bb,
      ratio,
      comp,
      compLen: length(comp),
      perp,
      perpLen: length(perp),
      perpDotB,
      perpOk: Math.abs(perpDotB) <= 1e-9 * Math.max(1, aLen * bLen),
      signed,
      theta,
      viaCos,
      agree: Math.abs((viaCos ?? 0) - signed) <= 1e-9 * Math.max(1, aLen),
      bHat: unitize(s.b),
      halve: bLen >= 0.5,
    };
  },

  describe(s, d) {
    const dir = Number(d.signed.toFixed(2)) === 0 ? 'a is perpendicular to b, so the shadow is the zero vector' : d.signed > 0 ? 'the shadow points along b' : 'the shadow points against b, since a · b is negative';
    return `a = ${fmtVec(s.a)}, b = ${fmtVec(s.b)}. a · b = ${fmt(d.ab)}, b · b = ${fmt(d.bb)}, so the component of a along b is a_b = ${fmt(d.ratio, 3)} b = ${fmtVec(d.comp)}; ${dir}. Its signed length a · b / ‖b‖ = ${fmt(d.signed)}${d.theta === null ? '' : ` = ‖a‖ cos θ with θ = ${fmt(d.theta * DEG, 1)}°`}. The rest, a − a_b = ${fmtVec(d.perp)}, is perpendicular to b: its dot product with b is ${fmt(d.perpDotB)}.`;
  },

  panel(ctx) {
    const setB = (b: Vec3) => ctx.setState({ b });
    const flip = button('b → −b/2', 'Reverse and halve b: the shadow does not change (the sign and scale of b cancel in (6.14))', () => {
      // −b/2, as in the chapter; a short b is reversed and doubled instead. Either way the shadow must not move.
      const b = ctx.getState().b;
      const f = length(b) >= 0.5 ? -0.5 : -2;
      setB([b[0] * f, b[1] * f, b[2] * f].map((x) => (x === 0 ? 0 : x)) as unknown as Vec3);
    });
    const unit = button('b/‖b‖', 'Unitize b: then b · b = 1 and a · b alone is the signed shadow length', () => {
      const b = ctx.getState().b;
      setB(unitize(b));
    });
    ctx.controls.append(
      h('span', { class: 'vx-group' },
        button('Running example', 'a = (1, 2, 2), b = (3, 0, 4): a_b = (11/25) b = (1.32, 0, 1.76)', () => ctx.setState({ a: [1, 2, 2], b: [3, 0, 4] })),
        flip),
      h('span', { class: 'vx-group', role: 'group', 'aria-label': 'Set b to a unit vector' },
        h('span', { class: 'vx-muted' }, 'Unit b:'),
        button('x', 'b = x: the shadow length is a · x = a_x, the x component of a', () => setB([1, 0, 0])),
        button('y', 'b = y: the shadow length is a · y = a_y, the y component of a', () => setB([0, 1, 0])),
        button('z', 'b = z: the shadow length is a · z = a_z, the z component of a', () => setB([0, 0, 1])),
        unit),
    );

    const hover = (key: string | null) => ctx.highlight(key);
    const sub = (x: string) => h('sub', {}, x);
    const table = new VectorTable('a, b, the component a sub b and the rest a minus a sub b', [
      { head: m(['a', 'key-a']), key: 'a' },
      { head: m(['b', 'key-b']), key: 'b' },
      { head: m(['a', 'key-c'], h('sub', { class: 'key-c' }, 'b')), key: 'ab' },
      { head: m(['a'], ' − ', ['a'], sub('b')), key: 'perp' },
    ], { onHover: hover });

    const ab1 = num(0), bb1 = num(0), ratio = num(0);
    const box14 = box('(6.14) the component of a along b',
      h('span', {}, t(m(['a'], h('sub', {}, 'b'), ' = (', ['a'], ' · ', ['b'], ' / ', ['b'], ' · ', ['b'], ') ', ['b'])), ' ', t(m(' = ('), ab1.el, ' / ', bb1.el, m(') ', ['b'])), ' ', t(m(' = '), h('span', { class: 'vx-big' }, ratio.el), m(' ', ['b']))));
    box14.classList.add('vx-wide');
    const ab2 = num(0), bl = num(0), signed = num(0), al = num(0), th = num(0), viaCos = num(0);
    const agree = liveMark();
    const boxLen = box('(6.12) the signed length of the shadow',
      h('span', {}, t(m(['a'], ' · ', ['b'], ' / ‖', ['b'], '‖ = '), ab2.el, ' / ', bl.el), ' ', t(m(' = '), h('span', { class: 'vx-big' }, signed.el))),
      h('span', {}, t(m('‖', ['a'], '‖ cos θ = '), al.el, ' × cos ', th.el), ' ', t(m(' = '), viaCos.el, ' ', agree.el)));
    boxLen.classList.add('vx-wide');
    const pd = num(0);
    const perpMark = liveMark();
    const dirWord = h('span', { class: 'vx-word' });
    const dirWhy = h('span', { class: 'vx-why' });
    const badge = h('span', { class: 'vx-sign vx-ok' }, dirWord, dirWhy);
    const setBadge = classSetter(badge, 'vx-sign');
    let lastDir = '';

    ctx.panel.append(
      styleElement(),
      h('div', { class: 'vx-eqs' }, box('the vectors', table.el), h('div', { class: 'vx-col' }, box14, boxLen)),
      h('div', { class: 'row' },
        h('span', {}, t(m('(', ['a'], ' − ', ['a'], h('sub', {}, 'b'), ') · ', ['b'], ' = '), pd.el, ' ', perpMark.el), ' ', h('span', { class: 'vx-hint' }, 'the rest is perpendicular to b')),
        badge),
    );

    return {
      update(s, d) {
        table.set(0, s.a);
        table.set(1, s.b);
        table.set(2, d.comp);
        table.set(3, d.perp);
        ab1.set(fmt(d.ab));
        bb1.set(fmt(d.bb));
        ratio.set(fmt(d.ratio, 3));
        ab2.set(fmt(d.ab));
        bl.set(fmt(d.bLen));
        signed.set(fmt(d.signed));
        al.set(fmt(d.aLen));
        th.set(d.theta === null ? '—' : `${fmt(d.theta * DEG, 1)}°`);
        viaCos.set(d.viaCos === null ? fmt(0) : fmt(d.viaCos));
        agree.set(d.agree);
        pd.set(fmt(d.perpDotB));
        perpMark.set(d.perpOk);
        const zero = Number(d.signed.toFixed(2)) === 0;
        const dir = zero ? 'zero' : d.signed > 0 ? 'along' : 'against';
        if (dir !== lastDir) {
          lastDir = dir;
          dirWord.textContent = zero ? 'no shadow' : dir === 'along' ? 'along b' : 'against b';
          dirWhy.textContent = zero ? 'a · b = 0: a is perpendicular to b' : dir === 'along' ? 'a · b > 0: the shadow points the way b does' : 'a · b < 0: the shadow points back along the line';
          setBadge(zero ? 'vx-accent' : dir === 'along' ? 'vx-ok' : 'vx-warn');
        }
        const flipText = d.halve ? 'b → −b/2' : 'b → −2b';
        if (flip.textContent !== flipText) flip.textContent = flipText;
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
    const shadow = kit.arrow({ color: 'c', key: 'ab', radius: 0.034 });
    const line = new Segments(kit, 2, 'b', 0.5);
    // What is left over, a − a_b: from the shadow's tip up to a's tip, perpendicular to the line.
    const rest = kit.arrow({ color: 'fg', key: 'perp', radius: 0.009, faint: true });
    const corner = new Segments(kit, 2, 'fg', 1);
    const tri = new Fill(kit, 1, 'a', 0.12);
    // One label under the shadow: its name and its signed length a · b / ‖b‖.
    const abLabel = kit.label('a_b', 'c');
    const abRuns = (value: string): LabelRun[] => [{ text: 'a', bold: true }, { text: 'b', sub: true }, { text: value, font: '600 13px/1 system-ui, sans-serif', gap: 6 }];
    scene.add(stage.group, line.object, tri.object, rest.object, corner.object, b.object, shadow.object, a.object);

    let last: { s: State; d: Derived } | null = null;
    const draw = (s: State, d: Derived) => {
      const k = stage.s;
      placeArrow(kit, a, [0, 0, 0], s.a, k);
      placeArrow(kit, b, [0, 0, 0], s.b, k);
      placeArrow(kit, shadow, [0, 0, 0], d.comp, k);
      stage.drawFrame([s.a, s.b], [s.a, s.b]);
      // The whole line b spans, through the origin, well past the view.
      const L = 3 * k + d.bLen;
      line.clear();
      line.seg(scaleVector(d.bHat, -L), scaleVector(d.bHat, L));
      line.commit();
      const P = d.comp;
      corner.clear();
      tri.clear();
      const hasPerp = d.perpLen > 1e-6 * Math.max(1, d.aLen);
      placeArrow(kit, rest, P, d.perp, k);
      rest.setShown(hasPerp);
      if (hasPerp) {
        tri.tri([0, 0, 0], P, s.a);
        // The right-angle mark at the foot P: one side back along the line, one side up toward a.
        const e2 = unitize(d.perp);
        const e1 = d.compLen > 1e-6 ? scaleVector(unitize(P), -1) : d.bHat;
        const q = Math.min(0.14 * k, 0.4 * d.perpLen, d.compLen > 1e-6 ? 0.4 * d.compLen : Infinity);
        const p1: Vec3 = [P[0] + e1[0] * q, P[1] + e1[1] * q, P[2] + e1[2] * q];
        const p2: Vec3 = [p1[0] + e2[0] * q, p1[1] + e2[1] * q, p1[2] + e2[2] * q];
        const p3: Vec3 = [P[0] + e2[0] * q, P[1] + e2[1] * q, P[2] + e2[2] * q];
        corner.seg(p1, p2);
        corner.seg(p2, p3);
      }
      corner.commit();
      tri.commit();
      // The label under the middle of the shadow, on the side away from a.
      const showShadow = d.compLen > 1e-6;
      const away = hasPerp ? scaleVector(unitize(d.perp), -1) : ([0, -1, 0] as Vec3);
      abLabel.visible = showShadow;
      abLabel.world.set(P[0] / 2 + away[0] * 0.28 * k, P[1] / 2 + away[1] * 0.28 * k, P[2] / 2 + away[2] * 0.28 * k);
      abLabel.setRuns(abRuns(`a·b/‖b‖ = ${fmt(d.signed)}`));
    };
    stage.redraw = () => {
      if (last) draw(last.s, last.d);
    };

    return {
      scene,
      camera: stage.camera,
      update(s, d) {
        last = { s, d };
        stage.fit([s.a, s.b, d.comp]);
        draw(s, d);
      },
      dispose() {
        stage.dispose();
      },
    };
  },
});
