// The Gram–Schmidt card as a figure: drag v; y × v, its unit t and u = v × t follow, step by step; at v = ±y the card's
// special cases take over (t = x, u = ∓z) — the frame of (6.32)–(6.35) from src/math.
import { cross, dot, length, maxAbsDiff, orthonormalFrame, type Frame, type Vec3 } from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { fmt, h, liveMark, liveText, segmented } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';

interface State {
  readonly axis: Vec3;
  readonly step: number;
  readonly [k: string]: unknown;
}

interface Derived {
  frame: Frame;
  /** Step 1: y × v for the unit v (perpendicular to v, not unit). */
  yxv: Vec3;
  yxvLength: number;
  special: 'plus-y' | 'minus-y' | null;
  /** t·u, u·v, v·t and max |t × u − v|. */
  tu: number;
  uv: number;
  vt: number;
  handed: number;
}

const Y: Vec3 = [0, 1, 0];
const fmtVec = (v: Vec3) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const STEP_WORDS = [
  'All steps.',
  'Step 1: y × v is perpendicular to v, but not unit length.',
  'Step 2: unitize y × v to get t, which lies in the xz-plane.',
  'Step 3: u = v × t is perpendicular to v and t, and already unit length.',
  'Step 4: ⟨t, u, v⟩ is an orthonormal, right-handed frame.',
];

export default defineFigure<State, Derived>({
  schema,
  handles: [{ id: 'axis', field: 'axis', kind: 'sphere', label: 'Tip of the axis v', radius: 1, snapTo: [[0, 1, 0], [0, -1, 0]] }],

  derive(s) {
    const frame = orthonormalFrame(s.axis);
    const yxv = cross(Y, frame.v);
    const yxvLength = length(yxv);
    const special = yxvLength === 0 ? (frame.v[1] > 0 ? 'plus-y' : 'minus-y') : null;
    return {
      frame,
      yxv,
      yxvLength,
      special,
      tu: dot(frame.t, frame.u),
      uv: dot(frame.u, frame.v),
      vt: dot(frame.v, frame.t),
      handed: maxAbsDiff(cross(frame.t, frame.u), frame.v),
    };
  },

  describe(s, d) {
    const f = d.frame;
    const sp = d.special === 'plus-y' ? ' v = +y, the special case: t = x, u = −z.' : d.special === 'minus-y' ? ' v = −y, the special case: t = x, u = z.' : '';
    return `${STEP_WORDS[s.step] ?? ''} v = ${fmtVec(f.v)}; y × v = ${fmtVec(d.yxv)} of length ${fmt(d.yxvLength)}; t = ${fmtVec(f.t)}; u = ${fmtVec(f.u)}.${sp}`;
  },

  panel(ctx) {
    const steps = segmented<number>(
      'Step of the Gram–Schmidt card',
      [
        { value: 0, text: 'All' },
        { value: 1, text: '1 y × v' },
        { value: 2, text: '2 unitize → t' },
        { value: 3, text: '3 u = v × t' },
        { value: 4, text: '4 done' },
      ],
      (v) => ctx.setState({ step: v }),
    );
    const plusY = h('button', { type: 'button', title: 'Try the special case v = +y' }, 'v = +y');
    const minusY = h('button', { type: 'button', title: 'Try the special case v = −y' }, 'v = −y');
    plusY.addEventListener('click', () => ctx.setState({ axis: [0, 1, 0] }));
    minusY.addEventListener('click', () => ctx.setState({ axis: [0, -1, 0] }));
    ctx.controls.append(steps.el, plusY, minusY);

    const hover = (key: string | null) => ctx.highlight(key);
    const col = (label: string, key: string | null, caption: Node | string, head?: string) =>
      new MatrixView({ label, rows: 3, cols: 1, caption, colKeys: key ? [key] : undefined, colHeads: head ? [head] : undefined, onHover: key ? hover : undefined });
    const math = (...parts: (string | [string])[]) => {
      const el = h('span');
      for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
      return el;
    };
    const mV = col('v', 'v', math(['v'], ' ='));
    const mYxv = col('y cross v', 'yxv', math(['y'], ' × ', ['v'], ' ='), 'y×v');
    const mT = col('t', 't', math(['t'], ' ='));
    const mU = col('u', 'u', math(['u'], ' = ', ['v'], ' × ', ['t'], ' ='));
    const len = liveText('cell', '3.4em');
    const special = liveText('badge');
    const tu = liveText('cell', '3.4em');
    const uv = liveText('cell', '3.4em');
    const vt = liveText('cell', '3.4em');
    const handed = liveMark();
    const stepText = liveText('');
    ctx.panel.append(
      h('div', { class: 'row' }, mV.el, mYxv.el, mT.el, mU.el),
      h('div', { class: 'row' }, h('span', { class: 'check' }, '‖', h('b', {}, 'y'), ' × ', h('b', {}, 'v'), '‖ =', len.el), special.el),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, h('b', {}, 't'), '·', h('b', {}, 'u'), ' =', tu.el),
        h('span', { class: 'check' }, h('b', {}, 'u'), '·', h('b', {}, 'v'), ' =', uv.el),
        h('span', { class: 'check' }, h('b', {}, 'v'), '·', h('b', {}, 't'), ' =', vt.el),
        h('span', { class: 'check' }, h('b', {}, 't'), ' × ', h('b', {}, 'u'), ' = ', h('b', {}, 'v'), handed.el),
      ),
      h('div', { class: 'row' }, stepText.el),
    );
    return {
      update(s, d) {
        steps.set(s.step);
        const shown = s.step === 0 ? 4 : s.step;
        mV.update(d.frame.v);
        mYxv.update(d.yxv);
        mT.update(d.frame.t);
        mU.update(d.frame.u);
        mYxv.setDim(shown < 1);
        mT.setDim(shown < 2);
        mU.setDim(shown < 3);
        len.set(fmt(d.yxvLength));
        special.set(
          d.special === 'plus-y' ? 'v = +y: y × v = 0, so set t = x, u = −z' : d.special === 'minus-y' ? 'v = −y: y × v = 0, so set t = x, u = z' : d.yxvLength < 0.1 ? 'near ±y: t turns fast' : 'general case',
        );
        special.el.classList.toggle('on', d.special !== null || d.yxvLength < 0.1);
        tu.set(fmt(d.tu, 3));
        uv.set(fmt(d.uv, 3));
        vt.set(fmt(d.vt, 3));
        handed.set(d.handed < 1e-12);
        stepText.set(STEP_WORDS[s.step] ?? '');
      },
      highlight(key) {
        for (const [m, k] of [[mV, 'v'], [mYxv, 'yxv'], [mT, 't'], [mU, 'u']] as const) m.highlight(key === k ? k : null);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    scene.add(kit.axes(1.35), kit.unitSphere(1), kit.grid(2.4, 4));
    const v = kit.arrow({ color: 'v', label: 'v', key: 'v', radius: 0.026 });
    const yxv = kit.arrow({ color: 't', label: 'y×v', key: 'yxv', radius: 0.014, faint: true });
    const t = kit.arrow({ color: 't', label: 't', key: 't', radius: 0.02 });
    const u = kit.arrow({ color: 'u', label: 'u', key: 'u', radius: 0.02 });
    scene.add(v.object, yxv.object, t.object, u.object);
    return {
      scene,
      update(s, d) {
        const shown = s.step === 0 ? 4 : s.step;
        v.set([0, 0, 0], d.frame.v);
        yxv.set([0, 0, 0], d.yxv);
        t.set([0, 0, 0], d.frame.t);
        u.set([0, 0, 0], d.frame.u);
        yxv.setShown(shown >= 1 && shown <= 2 && d.special === null);
        t.setShown(shown >= 2 || d.special !== null);
        u.setShown(shown >= 3 || d.special !== null);
      },
    };
  },
});
