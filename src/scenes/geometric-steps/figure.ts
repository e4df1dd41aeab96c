// The geometric way, one step at a time (Fig 6.8 and its card, (6.52)–(6.58)): R(φx, x) takes v into the xz-plane,
// R(−φy, y) onto z, R(θ, z) turns, and the two inverses bring it back. Scrub the steps; each shows its matrix.
import {
  geometricAngles,
  geometricSteps,
  identity4,
  multiply,
  orthonormalFrame,
  transform,
  type Mat4,
  type Vec3,
} from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { degreeSlider, fmt, fmtDeg, h, liveText, segmented } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';

interface State {
  readonly axis: Vec3;
  readonly angle: number;
  readonly step: number;
  readonly [k: string]: unknown;
}

interface Derived {
  v: Vec3;
  d: number;
  phiX: number;
  phiY: number;
  /** S1 … S5, the card's steps (step 1 acts first). */
  steps: readonly Mat4[];
  /** C_k = S_k ⋯ S_1, for k = 0 … 5 (C_0 = I, C_5 = R(θ, v)). */
  cumulative: readonly Mat4[];
  /** The matrix applied at this state's step (step 0 = all five). */
  applied: Mat4;
  /** Where v is after the applied steps. */
  carried: Vec3;
}

const F_AT: Vec3 = [0.28, 0.18, 0];
const F_SIZE = 0.55;
const fmtVec = (v: Vec3) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const CAPTIONS: readonly (readonly (string | [string])[])[] = [
  ['1 R(φ', 'ₓ', ', ', ['x'], ')'],
  ['2 R(−φ', 'ᵧ', ', ', ['y'], ')'],
  ['3 R(θ, ', ['z'], ')'],
  ['4 R(φ', 'ᵧ', ', ', ['y'], ')'],
  ['5 R(−φ', 'ₓ', ', ', ['x'], ')'],
];
const WORDS = [
  'All five steps: R(θ, v) = S5 S4 S3 S2 S1.',
  'Step 1: rotate v about x by φx into the xz-plane.',
  'Step 2: rotate v_xz about y onto the z-axis.',
  'Step 3: rotate by θ about the z-axis.',
  'Step 4: rotate about y by the opposite of step 2.',
  'Step 5: rotate about x by the opposite of step 1.',
];

function caption(parts: readonly (string | [string])[]): HTMLElement {
  const el = h('span');
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}

export default defineFigure<State, Derived>({
  schema,
  angleField: 'angle',
  handles: [{ id: 'axis', field: 'axis', kind: 'sphere', label: 'Tip of the axis v', radius: 1, snapTo: [[1, 0, 0], [-1, 0, 0]] }],

  derive(s) {
    const v = orthonormalFrame(s.axis).v; // the unit axis
    const { d, phiX, phiY } = geometricAngles(s.axis);
    const steps = geometricSteps(s.angle, s.axis).map((x) => x.matrix);
    const cumulative: Mat4[] = [identity4()];
    for (const S of steps) cumulative.push(multiply(S, cumulative[cumulative.length - 1]));
    const applied = cumulative[s.step === 0 ? 5 : s.step];
    const c = transform(applied, [v[0], v[1], v[2], 0]);
    return { v, d, phiX, phiY, steps, cumulative, applied, carried: [c[0], c[1], c[2]] };
  },

  describe(s, d) {
    return `${WORDS[s.step] ?? ''} v = ${fmtVec(d.v)}, d = ${fmt(d.d)}, φx = ${fmtDeg(d.phiX, 1)}, φy = ${fmtDeg(d.phiY, 1)}, θ = ${fmtDeg(s.angle)}. After this step v is at ${fmtVec(d.carried)}.`;
  },

  panel(ctx) {
    const steps = segmented<number>(
      'Step of the geometric way',
      [0, 1, 2, 3, 4, 5].map((k) => ({ value: k, text: k === 0 ? 'All' : String(k), title: WORDS[k] })),
      (v) => ctx.setState({ step: v }),
    );
    const angle = degreeSlider('θ', ctx.getState().angle, (angle) => ctx.setState({ angle }));
    const vx = h('button', { type: 'button', title: 'v = x: d = 0, so step 1 is the identity' }, 'v = x');
    vx.addEventListener('click', () => ctx.setState({ axis: [1, 0, 0] }));
    ctx.controls.append(steps.el, angle.el, vx);

    const views = CAPTIONS.map((c, i) => new MatrixView({ label: `step ${i + 1} matrix`, rows: 4, cols: 4, caption: caption(c) }));
    const product = new MatrixView({ label: 'the product so far', rows: 4, cols: 4, caption: '' });
    const productCaption = liveText('matrix-caption');
    product.el.prepend(productCaption.el);
    const dText = liveText('cell', '3.2em');
    const phiX = liveText('cell', '3.8em');
    const phiY = liveText('cell', '3.8em');
    const note = liveText('badge');
    const words = liveText('');
    ctx.panel.append(
      h('div', { class: 'row' }, words.el),
      h('div', { class: 'row' }, ...views.map((m) => m.el)),
      h('div', { class: 'row' }, product.el),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'd'), ' = √(y² + z²) =', dText.el),
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'φ', 'ₓ'), ' =', phiX.el),
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'φ', 'ᵧ'), ' =', phiY.el),
        note.el,
      ),
    );
    return {
      update(s, d) {
        steps.set(s.step);
        angle.set(s.angle);
        const upto = s.step === 0 ? 5 : s.step;
        views.forEach((m, i) => {
          m.update(d.steps[i]);
          m.setDim(i + 1 > upto);
          m.el.classList.toggle('current', i + 1 === s.step);
        });
        product.update(d.applied);
        productCaption.set(s.step === 0 || s.step === 5 ? 'R(θ, v) = S₅S₄S₃S₂S₁ =' : upto === 1 ? 'S₁ =' : `S${'₁₂₃₄₅'[upto - 1]}⋯S₁ =`);
        dText.set(fmt(d.d, 3));
        phiX.set(fmtDeg(d.phiX, 1));
        phiY.set(fmtDeg(d.phiY, 1));
        note.set(d.d === 0 ? 'v = ±x: d = 0, no x-rotation is needed' : 'after step 1, v′ = (x, 0, d)');
        note.el.classList.toggle('on', d.d === 0);
        words.set(WORDS[s.step] ?? '');
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    scene.add(kit.axes(1.35), kit.unitSphere(1));
    const v = kit.arrow({ color: 'v', label: 'v', key: 'v', radius: 0.026 });
    const carried = kit.arrow({ color: 'a', label: 'v′', radius: 0.018 });
    const proj = kit.arrow({ color: 'muted', label: 'v_yz', radius: 0.01, faint: true });
    const ghost = kit.letterF({ at: F_AT, size: F_SIZE, ghost: true });
    const f = kit.letterF({ at: F_AT, size: F_SIZE });
    scene.add(v.object, carried.object, proj.object, ghost, f);
    return {
      scene,
      update(s, d) {
        v.set([0, 0, 0], d.v);
        const moved = s.step !== 0 && s.step !== 5;
        carried.set([0, 0, 0], d.carried);
        carried.setShown(moved);
        // Fig 6.7: the yz-projection of v, which step 1 turns onto the z-axis.
        proj.set([0, 0, 0], [0, d.v[1], d.v[2]]);
        proj.setShown(s.step === 1 && d.d > 1e-9);
        kit.place(f, d.applied);
      },
    };
  },
});
