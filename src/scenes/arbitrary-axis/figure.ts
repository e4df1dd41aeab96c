// The flagship figure: drag the axis v; the frame ⟨t, u, v⟩, the F rotated by R(θ, v) = R R(θ, z) Rᵀ (6.64) and the
// matrices R (6.60), R(θ, z) (6.36), Rᵀ (6.62) update live, with RᵀR = I and det R = 1 checked as you drag.
import {
  cross,
  determinant4,
  frameMatrix,
  length,
  multiply,
  orthonormalFrame,
  rotationAboutAxis,
  rotationError,
  rotationZ,
  transform,
  transpose4,
  unitize,
  type Frame,
  type Mat4,
  type Vec3,
  type Vec4,
} from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { degreeSlider, fmt, fmtDeg, h, liveMark, liveText, segmented, toggle } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';

interface State {
  readonly axis: Vec3;
  readonly angle: number;
  readonly step: number;
  readonly playing: boolean;
  readonly [k: string]: unknown;
}

interface Derived {
  frame: Frame;
  /** (6.60) R = [t u v], maps z to v. */
  R: Mat4;
  /** (6.36) */
  Rz: Mat4;
  /** (6.62) */
  Rt: Mat4;
  /** (6.64) R R(θ, z) Rᵀ */
  Rv: Mat4;
  /** What the F gets at this step: 1 → Rᵀ, 2 → R(θ, z) Rᵀ, 3 or 0 → R R(θ, z) Rᵀ. */
  applied: Mat4;
  /** max |RᵀR − I| over the 4×4 (6.47) and det R. */
  orthError: number;
  det: number;
  /** ‖y × v‖ for the unit v: 0 exactly at the special case. */
  yxv: number;
  special: 'plus-y' | 'minus-y' | null;
}

const Y: Vec3 = [0, 1, 0];
/** The F's reference corner (top right of its top arm), whose circle about v is drawn. */
const F_AT: Vec3 = [0.28, 0.18, 0.0];
const F_SIZE = 0.55;
const F_CORNER: Vec3 = [F_AT[0] + F_SIZE * 0.85, F_AT[1] + F_SIZE, F_AT[2]]; // the top arm's tip
const ARC_POINTS = 49;

const fmtVec = (v: Vec3) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const fmtSci = (x: number) => (x === 0 ? '0' : x.toExponential(1).replace('e-', ' × 10^−').replace('e+', ' × 10^'));

function superscript(text: string): string {
  const map: Record<string, string> = { '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹', '−': '⁻' };
  return text.replace(/\^([−\d]+)/g, (_, e: string) => [...e].map((c) => map[c] ?? c).join(''));
}

function caption(...parts: (string | [string])[]): HTMLElement {
  // ['v'] is a bold vector name; strings are italic math text.
  const el = h('span');
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}

export default defineFigure<State, Derived>({
  schema,
  angleField: 'angle',
  handles: [{ id: 'axis', field: 'axis', kind: 'sphere', label: 'Tip of the axis v', radius: 1, snapTo: [[0, 1, 0], [0, -1, 0]] }],

  derive(s) {
    const frame = orthonormalFrame(s.axis);
    const R = frameMatrix(frame.t, frame.u, frame.v);
    const Rz = rotationZ(s.angle);
    const Rt = transpose4(R);
    const RzRt = multiply(Rz, Rt);
    const Rv = multiply(R, RzRt);
    const applied = s.step === 1 ? Rt : s.step === 2 ? RzRt : Rv;
    const err = rotationError(R);
    const yxv = length(cross(Y, frame.v));
    const special = yxv === 0 ? (frame.v[1] > 0 ? 'plus-y' : 'minus-y') : null;
    return { frame, R, Rz, Rt, Rv, applied, orthError: err.orthogonality, det: determinant4(R), yxv, special };
  },

  describe(s, d) {
    const f = d.frame;
    const frameWords =
      d.special === 'plus-y'
        ? 'v is +y, the special case: t = x, u = −z.'
        : d.special === 'minus-y'
          ? 'v is −y, the special case: t = x, u = z.'
          : `t = y × v / ‖y × v‖ with ‖y × v‖ = ${fmt(d.yxv)}.`;
    const stepWords = ['', ' Showing step 1: Rᵀ takes v to z.', ' Showing step 2: then R(θ, z) turns by θ.', ' Showing step 3: then R takes z back to v.'][s.step] ?? '';
    return `Axis v = ${fmtVec(f.v)}, angle θ = ${fmtDeg(s.angle)}. Frame t = ${fmtVec(f.t)}, u = ${fmtVec(f.u)}; ${frameWords} RᵀR = I within ${fmtSci(d.orthError).replace(' × 10^', ' times 10 to the power ')}, det R = ${d.det.toFixed(6)}.${stepWords}`;
  },

  tick(s, dt) {
    let a = s.angle + dt * (Math.PI / 4);
    if (a > Math.PI) a -= 2 * Math.PI;
    return { angle: a };
  },

  panel(ctx) {
    const angle = degreeSlider('θ', ctx.getState().angle, (angle) => ctx.setState({ angle }));
    const play = toggle('Play', 'Pause', (on) => ctx.setState({ playing: on }));
    const steps = segmented<number>(
      'Step of R(θ, v) = R R(θ, z) Rᵀ',
      [
        { value: 0, text: 'All', title: 'R(θ, v) = R R(θ, z) Rᵀ' },
        { value: 1, text: '1 Rᵀ', title: 'Rᵀ takes v to z (6.63)' },
        { value: 2, text: '2 R(θ, z)', title: 'then rotate by θ about z (6.36)' },
        { value: 3, text: '3 R', title: 'then R takes z back to v (6.61)' },
      ],
      (v) => ctx.setState({ step: v }),
    );
    ctx.controls.append(angle.el, play.el, steps.el);

    const hover = (key: string | null) => ctx.highlight(key);
    // The four read as one equation, (6.64), however they wrap: R(θ, v) = [numbers] = R [numbers] · R(θ, z) … · Rᵀ …
    const mProduct = new MatrixView({ label: 'R of theta and v, 4 by 4', rows: 4, cols: 4, caption: caption('R(θ, ', ['v'], ') =') });
    const mR = new MatrixView({ label: 'R, columns t, u, v', rows: 4, cols: 4, caption: caption('= R'), colKeys: ['t', 'u', 'v', null], onHover: hover });
    const mRz = new MatrixView({ label: 'R of theta and z', rows: 4, cols: 4, caption: caption('· R(θ, ', ['z'], ')') });
    const mRt = new MatrixView({ label: 'R transpose, rows t, u, v', rows: 4, cols: 4, caption: caption('· R', 'ᵀ'), rowKeys: ['t', 'u', 'v', null], onHover: hover });
    const orth = liveText('cell', '7em');
    const det = liveText('cell', '5em');
    const orthMark = liveMark();
    const detMark = liveMark();
    const frameCase = liveText('badge');
    const yxv = liveText('cell', '2.8em');
    ctx.panel.append(
      h('div', { class: 'row eq' }, mProduct.el, mR.el, mRz.el, mRt.el),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'R', 'ᵀ', 'R = I:'), ' max |RᵀR − I| =', orth.el, orthMark.el),
        h('span', { class: 'check' }, h('span', { class: 'm' }, 'det R ='), det.el, detMark.el),
      ),
      h('div', { class: 'row' },
        h('span', { class: 'check' }, '‖', h('b', {}, 'y'), ' × ', h('b', {}, 'v'), '‖ =', yxv.el),
        frameCase.el,
      ),
    );

    return {
      update(s, d) {
        angle.set(s.angle);
        play.set(s.playing);
        steps.set(s.step);
        mProduct.update(d.Rv);
        mR.update(d.R);
        mRz.update(d.Rz);
        mRt.update(d.Rt);
        // Steps 1–3 read right to left: Rᵀ acts first.
        mRt.setDim(false);
        mRz.setDim(s.step === 1);
        mR.setDim(s.step === 1 || s.step === 2);
        orth.set(superscript(fmtSci(d.orthError)));
        orthMark.set(d.orthError < 1e-12);
        det.set(d.det.toFixed(6));
        detMark.set(Math.abs(d.det - 1) < 1e-12);
        yxv.set(fmt(d.yxv));
        const text =
          d.special === 'plus-y'
            ? 'special case v = +y: t = x, u = −z'
            : d.special === 'minus-y'
              ? 'special case v = −y: t = x, u = z'
              : d.yxv < 0.1
                ? 'near ±y: t = y × v/‖y × v‖ swings fast'
                : 'general case: t = y × v/‖y × v‖';
        frameCase.set(text);
        frameCase.el.classList.toggle('on', d.special !== null || d.yxv < 0.1);
      },
      highlight(key) {
        mR.highlight(key);
        mRt.highlight(key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    scene.add(kit.axes(1.35), kit.unitSphere(1));
    const t = kit.arrow({ color: 't', label: 't', key: 't', radius: 0.02 });
    const u = kit.arrow({ color: 'u', label: 'u', key: 'u', radius: 0.02 });
    const v = kit.arrow({ color: 'v', label: 'v', key: 'v', radius: 0.026 });
    // Where the axis goes under the current step's matrix (Rᵀ takes it to z; R brings it back).
    const carried = kit.arrow({ color: 'v', radius: 0.014, faint: true });
    const ghost = kit.letterF({ at: F_AT, size: F_SIZE, ghost: true });
    const f = kit.letterF({ at: F_AT, size: F_SIZE });
    const arc = kit.polyline(ARC_POINTS, 'object');
    const theta = kit.label('θ', 'fg');
    scene.add(t.object, u.object, v.object, carried.object, ghost, f, arc.object);
    const flat = new Float64Array(ARC_POINTS * 3);
    const corner4: Vec4 = [F_CORNER[0], F_CORNER[1], F_CORNER[2], 1];

    return {
      scene,
      update(s, d) {
        t.set([0, 0, 0], d.frame.t);
        u.set([0, 0, 0], d.frame.u);
        v.set([0, 0, 0], d.frame.v);
        const c = transform(d.applied, [0, 0, 1, 0]);
        carried.set([0, 0, 0], [c[0] * 1.2, c[1] * 1.2, c[2] * 1.2]);
        carried.setShown(s.step !== 0 && s.step !== 3);
        kit.place(f, d.applied);
        // The circle the F's corner travels about v, from 0 to θ (only for the full rotation).
        const showArc = s.step === 0 || s.step === 3;
        arc.object.visible = showArc && Math.abs(s.angle) > 1e-3;
        theta.visible = arc.object.visible;
        if (arc.object.visible) {
          // One small rotation R(θ/48, v), applied 48 times, walks the corner along its circle.
          const stepR = rotationAboutAxis(s.angle / (ARC_POINTS - 1), d.frame.v);
          let p: Vec4 = corner4;
          for (let i = 0; i < ARC_POINTS; i++) {
            if (i > 0) p = transform(stepR, p);
            flat[3 * i] = p[0];
            flat[3 * i + 1] = p[1];
            flat[3 * i + 2] = p[2];
          }
          arc.set(flat);
          const mid = transform(rotationAboutAxis(s.angle * 0.3, d.frame.v), corner4); // label near the arc's start
          const k = (mid[0] * d.frame.v[0] + mid[1] * d.frame.v[1] + mid[2] * d.frame.v[2]);
          const radial: Vec3 = [mid[0] - k * d.frame.v[0], mid[1] - k * d.frame.v[1], mid[2] - k * d.frame.v[2]];
          const out = length(radial) > 1e-6 ? unitize(radial) : ([0, 0, 0] as Vec3);
          theta.world.set(mid[0] + out[0] * 0.1, mid[1] + out[1] * 0.1, mid[2] + out[2] * 0.1);
        }
      },
    };
  },
});
