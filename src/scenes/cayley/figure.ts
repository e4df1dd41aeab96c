// Cayley's formula (6.48)–(6.51): drag any v (zero allowed); 𝕏_v, Q = (I + 𝕏_v)(I − 𝕏_v)⁻¹ and the F turned by Q update
// live, the angle 2·atan‖v‖ is checked against (6.50), and the corrected inverse (Q − I)(Q + I)⁻¹ gives v back.
import {
  cayley,
  cayleyAngle,
  crossMatrix,
  determinant3,
  dot,
  homogeneous3,
  identity4,
  inverseCayley,
  length,
  maxAbsDiff,
  rotationAboutAxis,
  rotationError,
  transform,
  transform3,
  unitize,
  type Mat3,
  type Mat4,
  type Vec3,
} from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { check, fmt, fmtSmall, h, liveMark, liveText, slider } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { tube } from '../axis-rotations/tube.ts';
import { schema } from './state.ts';

interface State {
  readonly v: Vec3;
  readonly [k: string]: unknown;
}

interface Derived {
  v: Vec3;
  /** ‖v‖ and v·v. */
  n: number;
  vv: number;
  /** 𝕏_v (6.48), I + 𝕏_v, I − 𝕏_v, Q (6.49) and Q as a homogeneous 4×4 for the scene. */
  X: Mat3;
  Q: Mat3;
  Q4: Mat4;
  /** θ = 2 atan‖v‖ (cayleyAngle) and the literal (6.50) arccos((1 − v·v)/(1 + v·v)). */
  theta: number;
  thetaArccos: number;
  /** det(I − 𝕏_v) = 1 + v·v: the inverse in (6.49) always exists. */
  detIminusX: number;
  /** max |QᵀQ − I|, |det Q − 1|, max |Q v − v| and max |Q − R(θ, v̂)| (6.64). */
  orth: number;
  detErr: number;
  axisErr: number;
  matchR: number;
  /** The round trip: v′ from the corrected (6.51), or the reason it failed; max |v′ − v|. */
  back: Vec3 | null;
  backError: number;
  backFail: string;
  /** det(I − Q) (the printed (6.51) needs its inverse: always 0) and det(Q + I) (the corrected one: 8/(1 + v·v)). */
  detBook: number;
  detFixed: number;
  /** The F corner's path about v̂ from 0 to θ (flat), and where the θ label goes. */
  arc: Float64Array;
  thetaAt: Vec3;
}

const DEG = Math.PI / 180;
const ARC_POINTS = 61;
const F_AT: Vec3 = [0.2, 0.12, 0.0];
const F_SIZE = 0.55;
/** The F's top-left corner, whose path about v is drawn (on none of the axes the buttons and try-links use). */
const F_CORNER = [F_AT[0], F_AT[1] + F_SIZE, F_AT[2], 1] as const;
const LINE_HALF = 2.4;
/** How far a drag of v's tip reaches, and the longest v drawn to scale: a longer one (the slider reaches 20, the
 * state 100·√3) is drawn shortened to this length, and its label says so, so that its tip and handle stay on stage. */
const REACH = 1.8;
const V_RUNS = [{ text: 'v', bold: true }];
const V_SHORTENED_RUNS = [{ text: 'v', bold: true }, { text: ' (shortened)' }];
/** The length slider: position p in 0…1000 ↦ ‖v‖ = 20 (p/1000)² (fine steps near 0 and 1, reaches 20 = 174°). */
const LEN_MAX = 20;
const toLen = (p: number) => LEN_MAX * (p / 1000) ** 2;
const toPos = (len: number) => Math.round(1000 * Math.sqrt(Math.min(len, LEN_MAX) / LEN_MAX));

const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
const fmtAngle = (rad: number) => `${fmt(rad / DEG, 2)}°`;
/** I + s M for a 3×3 M (s = −1: I − M). */
const plusI = (M: Mat3, s: number): Mat3 => [1 + s * M[0], s * M[1], s * M[2], s * M[3], 1 + s * M[4], s * M[5], s * M[6], s * M[7], 1 + s * M[8]];

function math(...parts: (string | [string] | Node)[]): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}
/** 𝕏 with a bold subscript v. */
const Xv = () => h('span', {}, '𝕏', h('sub', {}, h('b', {}, 'v')));

const styled = (style: string, ...parts: (Node | string)[]) => {
  const el = check(...parts);
  el.setAttribute('style', style);
  return el;
};

export default defineFigure<State, Derived>({
  schema,
  handles: [{ id: 'v', field: 'v', kind: 'free', label: 'Tip of the vector v', radius: REACH, shortenBeyondRadius: true }],

  derive(s) {
    const v = s.v;
    const n = length(v);
    const vv = dot(v, v);
    const X = crossMatrix(v);
    const Q = cayley(v);
    const Q4 = homogeneous3(Q);
    const theta = cayleyAngle(v);
    const thetaArccos = Math.acos((1 - vv) / (1 + vv));
    const err = rotationError(Q);
    const axisErr = maxAbsDiff(transform3(Q, v), v);
    const matchR = n > 0 ? maxAbsDiff(Q4, rotationAboutAxis(theta, v)) : maxAbsDiff(Q4, identity4());
    let back: Vec3 | null = null;
    let backFail = '';
    try {
      back = inverseCayley(Q);
    } catch (e) {
      backFail = (e as Error).message;
    }
    const backError = back ? maxAbsDiff(back, v) : NaN;
    const arc = new Float64Array(ARC_POINTS * 3);
    let thetaAt: Vec3 = [0, 0, 0];
    if (n > 0) {
      const u = unitize(v);
      for (let i = 0; i < ARC_POINTS; i++) {
        const p = transform(rotationAboutAxis((theta * i) / (ARC_POINTS - 1), v), F_CORNER);
        arc[3 * i] = p[0];
        arc[3 * i + 1] = p[1];
        arc[3 * i + 2] = p[2];
      }
      const mid = transform(rotationAboutAxis(theta / 2, v), F_CORNER);
      const k = mid[0] * u[0] + mid[1] * u[1] + mid[2] * u[2];
      const radial: Vec3 = [mid[0] - k * u[0], mid[1] - k * u[1], mid[2] - k * u[2]];
      const r = length(radial);
      const out = r > 1e-9 ? 0.16 / r : 0;
      thetaAt = [mid[0] + radial[0] * out, mid[1] + radial[1] * out, mid[2] + radial[2] * out];
    }
    return {
      v,
      n,
      vv,
      X,
      Q,
      Q4,
      theta,
      thetaArccos,
      detIminusX: determinant3(plusI(X, -1)),
      orth: err.orthogonality,
      detErr: err.determinant,
      axisErr,
      matchR,
      back,
      backError,
      backFail,
      detBook: determinant3(plusI(Q, -1)),
      detFixed: determinant3(plusI(Q, 1)),
      arc,
      thetaAt,
    };
  },

  describe(_s, d) {
    if (d.n === 0) {
      return 'v = (0, 0, 0): 𝕏_v = 0, so Q = (I + 0)(I − 0)⁻¹ = I, the identity; θ = 2 atan 0 = 0°. The round trip gives v = 0 back.';
    }
    const trip = d.back ? `The round trip (Q − I)(Q + I)⁻¹ gives back v = ${fmtVec(d.back)}.` : `The round trip fails: ${d.backFail}`;
    const drawn = d.n > REACH ? ` On the stage v is drawn shortened to length ${fmt(REACH)}.` : '';
    return `v = ${fmtVec(d.v)}, ‖v‖ = ${fmt(d.n)}.${drawn} Q turns the F by θ = 2 atan‖v‖ = ${fmtAngle(d.theta)} about the line through v, counter-clockwise seen from its tip; (6.50) arccos((1 − v·v)/(1 + v·v)) gives ${fmtAngle(d.thetaArccos)}. det(I − 𝕏_v) = 1 + v·v = ${fmt(d.detIminusX)}, so the inverse exists. ${trip}`;
  },

  panel(ctx) {
    let dir: Vec3 = [0, 0, 1]; // the last non-zero direction of v (the length controls keep it)
    const setLength = (len: number) => ctx.setState({ v: [dir[0] * len, dir[1] * len, dir[2] * len] });
    const len = slider({
      label: h('span', {}, '‖', h('b', {}, 'v'), '‖'),
      min: 0,
      max: 1000,
      step: 1,
      value: toPos(length(ctx.getState().v)),
      format: (p) => fmt(toLen(p)),
      onInput: (p) => setLength(toLen(p)),
    });
    const demos = h('span', { class: 'row', role: 'group', 'aria-label': 'One-click lengths (the direction stays)' });
    const demo = (text: Node | string, title: string, l: number) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => setLength(l));
      demos.append(b);
    };
    demo(math(['v'], ' = 0 → I'), 'The zero vector: Q is the identity, θ = 0', 0);
    demo(math('‖', ['v'], '‖ = 1 → 90°'), 'A unit vector: θ = arccos 0 = 90°', 1);
    demo(math('‖', ['v'], '‖ = 3 → 143°'), 'θ = 2 atan 3 ≈ 143.13°', 3);
    demo(math('‖', ['v'], '‖ = 20 → 174°'), 'A long v: θ = 2 atan 20 ≈ 174.28°, creeping toward 180° (v is drawn shortened)', 20);
    // The slider moves in steps of its position; the readout shows the exact ‖v‖ of the state instead.
    const lenText = liveText('readout');
    len.el.querySelector('output')?.replaceWith(lenText.el);
    ctx.controls.append(len.el, demos);

    // Wider cells for 𝕏_v and v: their entries reach ±100.
    // X_v holds the components of v, and v's may reach ±100 (the state's limit; the slider stops at 20).
    const WIDEST = '−100.00';
    const mX = new MatrixView({ label: 'X sub v, 3 by 3', rows: 3, cols: 3, caption: math(Xv(), ' ='), widest: WIDEST });
    const mQ = new MatrixView({ label: 'Q, 3 by 3', rows: 3, cols: 3, caption: math('Q = (I + ', Xv(), ')(I − ', Xv(), ')⁻¹ =') });
    const mV = new MatrixView({ label: 'v', rows: 3, cols: 1, caption: math(['v'], ' ='), widest: WIDEST });
    const mBack = new MatrixView({ label: 'v recovered from Q', rows: 3, cols: 1, caption: math('(Q − I)(Q + I)⁻¹ → ', ['v'], '′ ='), widest: WIDEST });
    const normText = liveText('cell');
    const theta = liveText('cell');
    const thetaAc = liveText('cell');
    const thetaMark = liveMark();
    const detIX = liveText('cell');
    const detIXMark = liveMark();
    const orth = liveMark();
    const axisMark = liveMark();
    const matchMark = liveMark();
    const backErr = liveText('cell');
    const backMark = liveMark();
    const detBook = liveText('cell');
    const detFixed = liveText('cell');
    const detFixedMark = liveMark();
    for (const t of [theta, thetaAc]) t.el.style.minWidth = '4.2em';
    const muted = 'color: var(--muted)';
    // Captions above the matrices, so 𝕏_v, Q, v and the round trip share one row at ~560 px.
    for (const m of [mX, mQ, mV, mBack]) Object.assign(m.el.style, { flexDirection: 'column', alignItems: 'flex-start', gap: '0.1em' });
    ctx.panel.append(
      h('div', { class: 'row', style: 'align-items: flex-end' }, mX.el, mQ.el, mV.el, mBack.el),
      h('div', { class: 'row' },
        check(math('‖', ['v'], '‖ ='), normText.el),
        check(math('θ = 2 atan‖', ['v'], '‖ ='), theta.el),
        styled('white-space: normal', '(6.50)', math('arccos((1 − ', ['v'], '·', ['v'], ')/(1 + ', ['v'], '·', ['v'], ')) ='), check(thetaAc.el, thetaMark.el)),
      ),
      h('div', { class: 'row' },
        check(math('det(I − ', Xv(), ') = 1 + ', ['v'], '·', ['v'], ' ='), detIX.el, detIXMark.el),
        check(math('Q', 'ᵀ', 'Q = I, det Q = 1'), orth.el),
        check(math('Q', ['v'], ' = ', ['v']), axisMark.el),
        check(math('Q = R(θ, ', ['v'], ')'), h('span', { style: muted }, '(6.64)'), matchMark.el),
      ),
      h('div', { class: 'row' },
        check('round trip:', h('span', {}, 'max |', math(['v'], '′ − ', ['v']), '|'), '=', backErr.el, backMark.el),
      ),
      h('div', { class: 'row', style: 'border-top: 1px dashed var(--border); padding-top: 0.3em' },
        styled(muted, 'printed (6.51):', math('(I + Q)(I − Q)⁻¹')),
        styled(muted, 'needs', math('det(I − Q) ='), detBook.el),
        check(h('span', { class: 'no' }, '✗ never invertible')),
      ),
      h('div', { class: 'row' },
        check('corrected (6.51):', math('(Q − I)(Q + I)⁻¹')),
        check('needs', math('det(Q + I) ='), detFixed.el, detFixedMark.el),
        styled(muted, '(0 only at 180°)'),
      ),
    );

    return {
      update(s, d) {
        if (d.n > 0) dir = unitize(s.v);
        len.set(toPos(d.n));
        lenText.set(fmt(d.n));
        mX.update(d.X);
        mQ.update(d.Q);
        mV.update(d.v);
        mBack.update(d.back ?? [NaN, NaN, NaN]);
        mBack.setDim(!d.back);
        normText.set(fmt(d.n));
        theta.set(fmtAngle(d.theta));
        thetaAc.set(fmtAngle(d.thetaArccos));
        thetaMark.set(Math.abs(d.theta - d.thetaArccos) < 1e-6);
        detIX.set(fmt(d.detIminusX));
        detIXMark.set(Math.abs(d.detIminusX - (1 + d.vv)) <= 1e-12 * (1 + d.vv));
        orth.set(d.orth < 1e-12 && d.detErr < 1e-12);
        axisMark.set(d.axisErr <= 1e-12 * Math.max(1, d.n));
        matchMark.set(d.matchR < 1e-12);
        const backOk = !!d.back && d.backError <= 1e-9 * Math.max(1, d.n);
        backMark.set(backOk);
        backErr.set(d.back ? fmtSmall(d.backError) : 'fails (180°)');
        detBook.set(fmt(Math.abs(d.detBook) < 5e-13 ? 0 : d.detBook));
        detFixed.set(fmt(d.detFixed));
        detFixedMark.set(d.detFixed > 1e-9);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    const camera = kit.camera();
    camera.zoom = 0.8; // a wider view: v may be longer than 1 (drawn to scale up to ‖v‖ = REACH)
    scene.add(kit.axes(1.35), kit.unitSphere(1));
    const line = tube(kit, 2, 'v', 0.02, 0.22);
    const v = kit.arrow({ color: 'v', label: 'v', key: 'v', radius: 0.024 });
    const ghost = kit.letterF({ at: F_AT, size: F_SIZE, ghost: true });
    const f = kit.letterF({ at: F_AT, size: F_SIZE });
    const arc = tube(kit, ARC_POINTS, 'a', 0.012);
    const theta = kit.label('θ', 'a');
    scene.add(line.object, v.object, ghost, f, arc.object);
    const O: Vec3 = [0, 0, 0];
    const ends = new Float64Array(6);
    const drawnV: [number, number, number] = [0, 0, 0];

    return {
      scene,
      camera,
      update(_s, d) {
        const shortened = d.n > REACH;
        const k = shortened ? REACH / d.n : 1;
        for (let i = 0; i < 3; i++) drawnV[i] = d.v[i]! * k;
        v.set(O, drawnV);
        v.label?.setRuns(shortened ? V_SHORTENED_RUNS : V_RUNS);
        kit.place(f, d.Q4);
        const on = d.n > 0;
        line.object.visible = on;
        arc.object.visible = on && d.theta > 0.02;
        theta.visible = arc.object.visible;
        if (on) {
          for (let i = 0; i < 3; i++) {
            const u = d.v[i] / d.n;
            ends[i] = -LINE_HALF * u;
            ends[3 + i] = LINE_HALF * u;
          }
          line.set(ends);
          arc.set(d.arc);
          theta.world.set(d.thetaAt[0], d.thetaAt[1], d.thetaAt[2]);
        }
      },
    };
  },
});
