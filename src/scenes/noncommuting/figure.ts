// Rotations do not commute (6.40), (6.41): two copies of the F side by side, one turned by R(φ, ·) R(θ, ·) and one by
// the same two turns in the other order; the tip of x traces each route. About x and y they part; about z they agree.
import { maxAbsDiff, multiply, rotationX, rotationY, rotationZ, scale, transform, translation, type Mat4, type Vec3 } from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { check, degreeSlider, fmt, fmtDeg, fmtSmall, h, liveMark, liveText, segmented } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import type { Label } from '../kit.ts';
import type { LabelRun } from '../draw/protocol.ts';
import { schema } from './state.ts';
import { tube, type Tube } from '../axis-rotations/tube.ts';

type Pair = 'y-x' | 'z-z';

interface State {
  readonly pair: Pair;
  readonly theta: number;
  readonly phi: number;
  readonly [k: string]: unknown;
}

interface Side {
  /** The product this copy gets (the right factor acts first). */
  product: Mat4;
  /** Where the tip of x goes, and its route: first turn, then second (local points, flat x, y, z). */
  end: Vec3;
  route: Float64Array;
}

interface Derived {
  /** Left: R(φ, y) R(θ, x) (x-turn first) or R(φ, z) R(θ, z); right: the same two in the other order. */
  left: Side;
  right: Side;
  /** left − right, entry by entry, and its largest |entry|. */
  diff: number[];
  maxDiff: number;
  /** z-z only: R(θ + φ, z) and max |left − R(θ + φ, z)|, max |right − R(θ + φ, z)|. */
  sum: Mat4;
  sumDiff: number;
}

const DEG = Math.PI / 180;
const ROUTE_POINTS = 40; // per turn
const X4 = [1, 0, 0, 1] as const;
// The two copies sit left and right as seen from the default camera (azimuth 35°), a little below the centre.
const AZ = 35 * DEG;
const RIGHT: Vec3 = [Math.cos(AZ), 0, -Math.sin(AZ)];
const OFFSET = 1.2;
const SIZE = 0.64; // each copy's scale
const SHIFT = -0.1; // the x-axes reach further right than the z-axes reach left: centre the pair by eye
const CENTRES: readonly Vec3[] = [
  [(SHIFT - OFFSET) * RIGHT[0], -0.2, (SHIFT - OFFSET) * RIGHT[2]],
  [(SHIFT + OFFSET) * RIGHT[0], -0.2, (SHIFT + OFFSET) * RIGHT[2]],
];
const AXIS_LEN = 1.2;
const F_AT: Vec3 = [0.1, 0.1, 0];
const F_SIZE = 0.75;

const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;

/** One side's product and the route of x's tip under its first, then its second turn. */
function side(first: (a: number) => Mat4, a1: number, second: (a: number) => Mat4, a2: number): Side {
  const F1 = first(a1);
  const product = multiply(second(a2), F1);
  const route = new Float64Array(2 * ROUTE_POINTS * 3);
  for (let i = 0; i < ROUTE_POINTS; i++) {
    const t = i / (ROUTE_POINTS - 1);
    const p = transform(first(a1 * t), X4);
    const q = transform(multiply(second(a2 * t), F1), X4);
    route.set([p[0], p[1], p[2]], 3 * i);
    route.set([q[0], q[1], q[2]], 3 * (ROUTE_POINTS + i));
  }
  const e = transform(product, X4);
  return { product, end: [e[0], e[1], e[2]], route };
}

/** " = −z" when v is ± a coordinate axis (within 1e-9), else "". */
function axisWord(v: Vec3): string {
  const names = ['x', 'y', 'z'];
  for (let i = 0; i < 3; i++) {
    const rest = [0, 1, 2].filter((j) => j !== i).every((j) => Math.abs(v[j]) < 1e-9);
    if (rest && Math.abs(Math.abs(v[i]) - 1) < 1e-9) return ` = ${v[i] > 0 ? '+' : '−'}${names[i]}`;
  }
  return '';
}

function math(...parts: (string | [string])[]): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}

/** The two orders' names, as math, per pair. */
const NAMES: Record<Pair, { left: (string | [string])[]; right: (string | [string])[]; leftWords: string; rightWords: string }> = {
  'y-x': {
    left: ['R(φ, ', ['y'], ') R(θ, ', ['x'], ')'],
    right: ['R(θ, ', ['x'], ') R(φ, ', ['y'], ')'],
    leftWords: 'x-turn first, then y',
    rightWords: 'y-turn first, then x',
  },
  'z-z': {
    left: ['R(φ, ', ['z'], ') R(θ, ', ['z'], ')'],
    right: ['R(θ, ', ['z'], ') R(φ, ', ['z'], ')'],
    leftWords: 'θ first, then φ',
    rightWords: 'φ first, then θ',
  },
};
/** The title's size: CSS's clamp(11px, 2.7cqi, 14px) of the figure's width. */
const titleSize = (w: number) => Math.min(14, Math.max(11, 0.027 * w));

/** A copy's two-line title: its product as math (vectors bold), then which turn acts first, in words. */
function titleRuns(label: Label, pair: Pair, which: 'left' | 'right'): LabelRun[] {
  const runs: LabelRun[] = NAMES[pair][which].map((p) => (Array.isArray(p) ? { text: p[0], bold: true } : { text: p }));
  runs.push({ text: NAMES[pair][which === 'left' ? 'leftWords' : 'rightWords'], font: '500 11px system-ui, sans-serif', color: label.css('muted'), newline: true });
  return runs;
}

const flatText = (parts: (string | [string])[]) => parts.map((p) => (Array.isArray(p) ? p[0] : p)).join('');

export default defineFigure<State, Derived>({
  schema,
  angleField: 'theta',

  derive(s) {
    const yx = s.pair === 'y-x';
    const left = yx ? side(rotationX, s.theta, rotationY, s.phi) : side(rotationZ, s.theta, rotationZ, s.phi);
    const right = yx ? side(rotationY, s.phi, rotationX, s.theta) : side(rotationZ, s.phi, rotationZ, s.theta);
    const diff = left.product.map((x, i) => x - right.product[i]);
    const sum = rotationZ(s.theta + s.phi);
    const sumDiff = Math.max(maxAbsDiff(left.product, sum), maxAbsDiff(right.product, sum));
    return { left, right, diff, maxDiff: maxAbsDiff(left.product, right.product), sum, sumDiff };
  },

  describe(s, d) {
    const n = NAMES[s.pair];
    const angles = `θ = ${fmtDeg(s.theta)}, φ = ${fmtDeg(s.phi)}`;
    const sides = `Left, ${flatText(n.left)} (${n.leftWords}), takes x to ${fmtVec(d.left.end)}; right, ${flatText(n.right)} (${n.rightWords}), takes x to ${fmtVec(d.right.end)}.`;
    const verdict =
      s.pair === 'z-z'
        ? ` Both orders agree (they differ by ${fmtSmall(d.maxDiff)}) and equal R(θ + φ, z) = R(${fmtDeg(s.theta + s.phi)}, z) (6.40).`
        : d.maxDiff > 1e-9
          ? ` The two products differ by up to ${fmt(d.maxDiff)}: order matters (6.41).`
          : ' With a zero angle the two products agree; make both angles nonzero to see them part.';
    return `${s.pair === 'y-x' ? 'Turns about x and y' : 'Two turns about z'}, ${angles}. ${sides}${verdict}`;
  },

  panel(ctx) {
    const pair = segmented<Pair>(
      'Pair of rotations',
      [
        { value: 'y-x', text: math('about ', ['x'], ' and ', ['y']), title: '(6.41): different axes' },
        { value: 'z-z', text: math('both about ', ['z']), title: '(6.40): the same axis' },
      ],
      (v) => ctx.setState({ pair: v }),
    );
    const angleSlider = (label: string, field: 'theta' | 'phi') => degreeSlider(label, ctx.getState()[field], (a) => ctx.setState({ [field]: a }));
    const theta = angleSlider('θ', 'theta');
    const phi = angleSlider('φ', 'phi');
    const demos = h('span', { class: 'row', role: 'group', 'aria-label': 'One-click examples' });
    const demo = (text: string, title: string, p: Pair, t: number, f: number) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => ctx.setState({ pair: p, theta: t * DEG, phi: f * DEG }));
      demos.append(b);
    };
    demo('Quarter turns x, y (6.41)', 'θ = φ = 90° about x and y: x ends at −z on the left, +y on the right', 'y-x', 90, 90);
    demo('30° + 60° about z (6.40)', 'Both orders give R(90°, z)', 'z-z', 30, 60);
    demo('Small turns x, y', 'θ = φ = 10°: the orders nearly agree (they differ by about θφ)', 'y-x', 10, 10);
    ctx.controls.append(pair.el, theta.el, phi.el, demos);

    // Captions: both pairs' names are built once; update shows one.
    const caption = (which: 'left' | 'right', tail: string) => {
      const yx = math(...NAMES['y-x'][which], tail);
      const zz = math(...NAMES['z-z'][which], tail);
      return { el: h('span', {}, yx, zz), yx, zz };
    };
    const capL = caption('left', ' =');
    const capR = caption('right', ' =');
    const mL = new MatrixView({ label: 'left product, 4 by 4', rows: 4, cols: 4, caption: capL.el });
    const mR = new MatrixView({ label: 'right product, 4 by 4', rows: 4, cols: 4, caption: capR.el });
    const mDiff = new MatrixView({ label: 'left minus right, 4 by 4', rows: 4, cols: 4, caption: math('left − right =') });
    const mSum = new MatrixView({ label: 'R of theta plus phi about z, 4 by 4', rows: 4, cols: 4, caption: math('R(θ + φ, ', ['z'], ') =') });
    const maxDiff = liveText('cell');
    maxDiff.el.style.minWidth = '4.5em';
    const verdict = liveText('badge');
    const sumDiff = liveText('cell');
    sumDiff.el.style.minWidth = '4.5em';
    const sumMark = liveMark();
    const sumCheck = check(h('span', {}, 'max |left − ', math('R(θ + φ, ', ['z'], ')'), '|'), '=', sumDiff.el, sumMark.el);
    // Where the tip of x ends on each side (y-x: two lines; z-z: the sum check, then one line).
    const endLeft = liveText('');
    const endRight = liveText('');
    // Captions above the matrices, so the two orders and their difference fit in one row at ~560 px.
    for (const m of [mL, mR, mDiff, mSum]) Object.assign(m.el.style, { flexDirection: 'column', alignItems: 'flex-start', gap: '0.1em' });
    ctx.panel.append(
      h('div', { class: 'row', style: 'align-items: flex-end' }, mL.el, mR.el, mDiff.el, mSum.el),
      h('div', { class: 'row' }, check('max |left − right| =', maxDiff.el), verdict.el),
      h('div', { class: 'row' }, sumCheck, endLeft.el),
      h('div', { class: 'row' }, endRight.el),
    );

    return {
      update(s, d) {
        pair.set(s.pair);
        theta.set(s.theta);
        phi.set(s.phi);
        const yx = s.pair === 'y-x';
        for (const c of [capL, capR]) {
          c.yx.style.display = yx ? '' : 'none';
          c.zz.style.display = yx ? 'none' : '';
        }
        mL.update(d.left.product);
        mR.update(d.right.product);
        mDiff.update(d.diff);
        mSum.update(d.sum);
        mDiff.el.style.display = yx ? '' : 'none';
        mSum.el.style.display = yx ? 'none' : '';
        sumCheck.style.display = yx ? 'none' : '';
        maxDiff.set(fmtSmall(d.maxDiff));
        const differ = d.maxDiff > 1e-9;
        verdict.set(differ ? '≠  order matters' : yx ? '=  (an angle is 0)' : '=  ✓ they commute');
        verdict.el.style.borderColor = differ ? 'var(--warn)' : 'var(--ok)';
        verdict.el.style.color = differ ? 'var(--warn)' : 'var(--ok)';
        verdict.el.style.fontWeight = '600';
        sumDiff.set(fmtSmall(d.sumDiff));
        const sumOk = d.sumDiff < 1e-12;
        sumMark.set(sumOk);
        endLeft.el.style.display = yx ? '' : 'none';
        if (yx) {
          endLeft.set(`left: x lands at ${fmtVec(d.left.end)}${axisWord(d.left.end)}`);
          endRight.set(`right: x lands at ${fmtVec(d.right.end)}${axisWord(d.right.end)}`);
        } else endRight.set(`both: x lands at ${fmtVec(d.left.end)}`);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    interface Copy {
      ghost: ReturnType<typeof kit.letterF>;
      f: ReturnType<typeof kit.letterF>;
      image: ReturnType<typeof kit.arrow>;
      route: Tube;
      end: ReturnType<typeof kit.dot>;
      title: Label;
      base: Mat4;
    }
    const copies: Copy[] = CENTRES.map((c, i) => {
      // Each copy's own axes (in world coordinates, so their labels and hover picking line up).
      for (const [name, dir] of [['x', [1, 0, 0]], ['y', [0, 1, 0]], ['z', [0, 0, 1]]] as const) {
        const a = kit.arrow({ color: name, label: name, key: name, radius: 0.01 });
        a.set(c, [dir[0] * AXIS_LEN * SIZE, dir[1] * AXIS_LEN * SIZE, dir[2] * AXIS_LEN * SIZE]);
        const neg = kit.polyline(2, 'muted', 0.5);
        const back = 0.7 * AXIS_LEN * SIZE; // the negative half-axes, a little shorter (room for the titles above)
        neg.set([c[0], c[1], c[2], c[0] - dir[0] * back, c[1] - dir[1] * back, c[2] - dir[2] * back]);
        scene.add(a.object, neg.object);
      }
      const base = multiply(translation(c[0], c[1], c[2]), scale(SIZE));
      const ghost = kit.letterF({ at: F_AT, size: F_SIZE, ghost: true });
      const f = kit.letterF({ at: F_AT, size: F_SIZE });
      kit.place(ghost, base);
      const image = kit.arrow({ color: 'x', radius: 0.018, label: 'x' });
      image.label!.setText('x′');
      const route = tube(kit, 2 * ROUTE_POINTS, 'a', 0.009);
      const end = kit.dot('a', 0.035);
      const start = kit.dot('ghost', 0.03);
      kit.place(start, translation(c[0] + SIZE, c[1], c[2]));
      scene.add(ghost, f, image.object, route.object, end, start);
      // A two-line title above the copy: the product, then which turn acts first.
      const title = kit.label('', 'fg');
      title.font = (w) => `italic 600 ${titleSize(w)}px Georgia, "Times New Roman", serif`;
      title.padX = 5;
      title.padY = 2;
      title.world.set(c[0], c[1] + (AXIS_LEN + 0.8) * SIZE, c[2]);
      return { ghost, f, image, route, end, title, base };
    });
    const sign = kit.label('≠', 'warn');
    sign.font = (w) => `700 ${Math.min(36, Math.max(22, 0.06 * w))}px Georgia, serif`;
    sign.backdrop = false;
    sign.world.set(SHIFT * RIGHT[0], -0.05, SHIFT * RIGHT[2]);
    const flat = new Float64Array(2 * ROUTE_POINTS * 3);
    let lastPair = '';
    let lastSign = '';

    return {
      scene,
      update(s, d) {
        const sides = [d.left, d.right];
        copies.forEach((cp, i) => {
          const sd = sides[i];
          const c = CENTRES[i];
          kit.place(cp.f, multiply(cp.base, sd.product));
          cp.image.set(c, [sd.end[0] * SIZE, sd.end[1] * SIZE, sd.end[2] * SIZE]);
          for (let k = 0; k < flat.length; k += 3) {
            flat[k] = c[0] + sd.route[k] * SIZE;
            flat[k + 1] = c[1] + sd.route[k + 1] * SIZE;
            flat[k + 2] = c[2] + sd.route[k + 2] * SIZE;
          }
          cp.route.set(flat);
          kit.place(cp.end, translation(c[0] + sd.end[0] * SIZE, c[1] + sd.end[1] * SIZE, c[2] + sd.end[2] * SIZE));
          if (s.pair !== lastPair) {
            cp.title.setRuns(titleRuns(cp.title, s.pair, i === 0 ? 'left' : 'right'));
          }
        });
        lastPair = s.pair;
        const text = d.maxDiff > 1e-9 ? '≠' : '=';
        if (text !== lastSign) {
          lastSign = text;
          sign.setRuns([{ text }]);
          sign.setColor(text === '≠' ? 'warn' : 'ok');
        }
      },
    };
  },
});
