// Rotation about a coordinate axis (6.36)–(6.39): pick x, y or z and an angle; a probe on one axis turns with the
// space, and the live product R(θ, ·)[p 1]ᵀ shows it landing where the matrix's column says (the cyclic rule at 90°).
import { cross, maxAbsDiff, rotationX, rotationY, rotationZ, transform, translation, type Mat4, type Vec3 } from '../../math/index.ts';
import { defineFigure } from '../contract.ts';
import { check, degreeSlider, fmt, fmtDeg, h, liveMark, liveText, segmented } from '../../embed/dom.ts';
import { MatrixView } from '../../embed/matrix-view.ts';
import { schema } from './state.ts';
import { tube } from './tube.ts';

type AxisName = 'x' | 'y' | 'z';

interface State {
  readonly about: AxisName;
  readonly angle: number;
  readonly probe: AxisName;
  readonly [k: string]: unknown;
}

interface Derived {
  /** R(θ, about): (6.36), (6.38) or (6.39). */
  R: Mat4;
  /** The probe as a homogeneous point [p 1]ᵀ (as in (6.37)) and its image R [p 1]ᵀ. */
  probe4: readonly number[];
  image4: readonly number[];
  image: Vec3;
  /** The three columns of R: where x, y and z land. */
  cols: readonly [Vec3, Vec3, Vec3];
  /** The probe lies on the rotation axis (it stays put). */
  onAxis: boolean;
  /** Where a positive quarter turn sends the probe: about × probe (the cyclic rule), or the probe itself. */
  quarter: Vec3;
  /** θ is exactly 90° (the chapter's "you can verify" cases) and max |R p − quarter| there. */
  at90: boolean;
  quarterError: number;
  /** The probe's path from 0 to θ, and its whole circle about the axis (flat x, y, z lists). */
  arc: Float64Array;
  orbit: Float64Array;
  /** Where the θ label goes: the middle of the arc, pushed outward. */
  thetaAt: Vec3;
}

const ROTATE: Record<AxisName, (theta: number) => Mat4> = { x: rotationX, y: rotationY, z: rotationZ };
const UNIT: Record<AxisName, Vec3> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const NAMES: readonly AxisName[] = ['x', 'y', 'z'];
const COLUMN_WORD: Record<AxisName, string> = { x: 'column 1', y: 'column 2', z: 'column 3' };
const EQUATION: Record<AxisName, string> = { x: '6.38', y: '6.39', z: '6.36' };
const ARC_POINTS = 61;
const ORBIT_POINTS = 97;

const fmtVec = (v: ArrayLike<number>) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
/** A vector named by its axis, e.g. (0, 0, −1) → "−z"; null when it is not ± an axis (within 1e-9). */
function axisWord(v: Vec3): string | null {
  for (const n of NAMES) {
    const u = UNIT[n];
    if (maxAbsDiff(v, u) < 1e-9) return n;
    if (maxAbsDiff(v, [-u[0], -u[1], -u[2]]) < 1e-9) return `−${n}`;
  }
  return null;
}

/** Caption text: strings are italic math, ['x'] is a bold vector name, a Node goes in as is. */
function math(...parts: (string | [string] | Node)[]): HTMLElement {
  const el = h('span', { class: 'm' });
  for (const p of parts) el.append(Array.isArray(p) ? h('b', {}, p[0]) : p);
  return el;
}

export default defineFigure<State, Derived>({
  schema,
  angleField: 'angle',

  derive(s) {
    const rotate = ROTATE[s.about];
    const R = rotate(s.angle);
    const p = UNIT[s.probe];
    const probe4 = [p[0], p[1], p[2], 1] as const;
    const image4 = transform(R, probe4);
    const image: Vec3 = [image4[0], image4[1], image4[2]];
    const cols: [Vec3, Vec3, Vec3] = [
      [R[0], R[4], R[8]],
      [R[1], R[5], R[9]],
      [R[2], R[6], R[10]],
    ];
    const onAxis = s.about === s.probe;
    const quarter = onAxis ? p : cross(UNIT[s.about], p);
    const at90 = Math.abs(s.angle - Math.PI / 2) < 1e-9;
    const arc = new Float64Array(ARC_POINTS * 3);
    for (let i = 0; i < ARC_POINTS; i++) {
      const q = transform(rotate((s.angle * i) / (ARC_POINTS - 1)), probe4);
      arc[3 * i] = q[0];
      arc[3 * i + 1] = q[1];
      arc[3 * i + 2] = q[2];
    }
    const orbit = new Float64Array(ORBIT_POINTS * 3);
    for (let i = 0; i < ORBIT_POINTS; i++) {
      const q = transform(rotate((2 * Math.PI * i) / (ORBIT_POINTS - 1)), probe4);
      orbit[3 * i] = q[0];
      orbit[3 * i + 1] = q[1];
      orbit[3 * i + 2] = q[2];
    }
    const mid = transform(rotate(s.angle / 2), probe4);
    const thetaAt: Vec3 = [mid[0] * 1.16, mid[1] * 1.16, mid[2] * 1.16];
    return { R, probe4, image4, image, cols, onAxis, quarter, at90, quarterError: maxAbsDiff(image, quarter), arc, orbit, thetaAt };
  },

  describe(s, d) {
    const where = d.onAxis
      ? `${s.probe} lies on the axis, so it stays at ${fmtVec(d.image)}.`
      : `${s.probe} = ${fmtVec(UNIT[s.probe])} goes to R ${s.probe} = ${fmtVec(d.image)}, ${COLUMN_WORD[s.probe]} of R(θ, ${s.about}).`;
    const rule = d.at90 && !d.onAxis
      ? ` At 90° the cyclic rule says ${s.probe} goes to ${axisWord(d.quarter)}: ${d.quarterError < 1e-12 ? 'it does' : 'it does not'}.`
      : '';
    return `Rotation about ${s.about} by θ = ${fmtDeg(s.angle)} (${EQUATION[s.about]}). The probe ${where}${rule}`;
  },

  panel(ctx) {
    const about = segmented<AxisName>(
      'Rotation axis',
      NAMES.map((n) => ({ value: n, text: math('about ', [n]), title: `R(θ, ${n}) (${EQUATION[n]})` })),
      (v) => ctx.setState({ about: v }),
    );
    const angle = degreeSlider('θ', ctx.getState().angle, (angle) => ctx.setState({ angle }));
    const probe = segmented<AxisName>(
      'Probe vector',
      NAMES.map((n) => ({ value: n, text: math('probe ', [n]) })),
      (v) => ctx.setState({ probe: v }),
    );
    const verify = h('span', { class: 'row', role: 'group', 'aria-label': 'You can verify' }, h('span', {}, 'Verify:'));
    const demo = (a: AxisName, p: AxisName, text: Node, title: string) => {
      const b = h('button', { type: 'button', title }, text);
      b.addEventListener('click', () => ctx.setState({ about: a, angle: Math.PI / 2, probe: p }));
      verify.append(b);
    };
    demo('z', 'x', math('R(90°, ', ['z'], ')', ['x'], ' = ', ['y']), '(6.37): a quarter turn about z takes x to y');
    demo('x', 'y', math('R(90°, ', ['x'], ')', ['y'], ' = ', ['z']), '(6.38): a quarter turn about x takes y to z');
    demo('y', 'z', math('R(90°, ', ['y'], ')', ['z'], ' = ', ['x']), '(6.39): a quarter turn about y takes z to x');
    demo('y', 'x', math('R(90°, ', ['y'], ')', ['x'], ' = −', ['z']), 'Against the loop: a quarter turn about y takes x to −z');
    ctx.controls.append(about.el, angle.el, probe.el, verify);

    const hover = (key: string | null) => ctx.highlight(key);
    const aboutName = liveText('');
    const probeName = liveText('');
    const mR = new MatrixView({
      label: 'R of theta about the chosen axis, 4 by 4',
      rows: 4,
      cols: 4,
      caption: math('R(θ, ', h('b', {}, aboutName.el), ') ='),
      colKeys: ['x', 'y', 'z', null],
      onHover: hover,
    });
    const mP = new MatrixView({ label: 'the probe as a point, 4 by 1', rows: 4, cols: 1, digits: 0 });
    const mImage = new MatrixView({ label: 'the image of the probe, 4 by 1', rows: 4, cols: 1 });
    // The probe's column of R, marked (column k is where axis k lands).
    const colCells: HTMLElement[][] = [[], [], []];
    for (const td of mR.el.querySelectorAll('td')) {
      const c = Number(td.dataset.c);
      if (c < 3) colCells[c].push(td);
    }
    const colValue = liveText('cell');
    const rule = liveText('badge');
    const ruleMark = liveMark();
    ctx.panel.append(
      h('div', { class: 'row' }, mR.el, h('span', { class: 'op' }, '·'), mP.el, h('span', { class: 'op' }, '='), mImage.el),
      h('div', { class: 'row' },
        check(math('R\u2009', h('b', {}, probeName.el)), colValue.el),
        check(rule.el, ruleMark.el),
      ),
      h('div', { class: 'row', style: 'color: var(--muted)' },
        h('span', {}, 'Read ', math('R'), ' by its columns: column ', math('k'), ' is where axis ', math('k'), ' lands.')),
    );
    let markedCol = -1;
    return {
      update(s, d) {
        about.set(s.about);
        probe.set(s.probe);
        angle.set(s.angle);
        aboutName.set(s.about);
        probeName.set(s.probe);
        mR.update(d.R);
        mP.update(d.probe4);
        mImage.update(d.image4);
        const c = NAMES.indexOf(s.probe);
        if (c !== markedCol) {
          markedCol = c;
          colCells.forEach((cells, k) => {
            for (const td of cells) {
              td.style.fontWeight = k === c ? '700' : '';
              td.style.background = k === c ? `color-mix(in srgb, var(--${NAMES[k]}) 16%, transparent)` : '';
            }
          });
        }
        colValue.set(`= ${COLUMN_WORD[s.probe]} = ${fmtVec(d.image)}`);
        const where = axisWord(d.quarter) ?? fmtVec(d.quarter);
        if (d.onAxis) {
          rule.set(`${s.probe} is the axis of the turn: it stays put`);
          ruleMark.set(null);
        } else if (d.at90) {
          rule.set(`90°: the cyclic rule says ${s.probe} → ${where}`);
          ruleMark.set(d.quarterError < 1e-12);
        } else {
          rule.set(`at 90° the cyclic rule says ${s.probe} → ${where}`);
          ruleMark.set(null);
        }
        const verified = d.at90 && !d.onAxis && d.quarterError < 1e-12;
        rule.el.style.borderColor = verified ? 'var(--ok)' : '';
        rule.el.style.color = verified ? 'var(--ok)' : '';
        rule.el.style.fontWeight = verified ? '600' : '';
      },
      highlight(key) {
        mR.highlight(key);
      },
    };
  },

  scene(ctx) {
    const { kit } = ctx;
    const scene = kit.scene();
    scene.add(kit.axes(1.35), kit.unitSphere(1));
    const orbit = kit.polyline(ORBIT_POINTS, 'muted', 0.55);
    const arc = tube(kit, ARC_POINTS, 'a', 0.014);
    // The spindle: the rotation axis, drawn as a translucent rod through the origin.
    const spindles = NAMES.map((n) => {
      const t = tube(kit, 2, n, 0.035, 0.22);
      const u = UNIT[n];
      t.set([-1.5 * u[0], -1.5 * u[1], -1.5 * u[2], 1.5 * u[0], 1.5 * u[1], 1.5 * u[2]]);
      scene.add(t.object);
      return t;
    });
    // The images of the three axes (the columns of R): the probe's is bold, the other two thin and faint.
    const images = NAMES.map((n) => kit.arrow({ color: n, key: n, radius: 0.014, faint: true }));
    const probeImage = NAMES.map((n) => kit.arrow({ color: n, key: n, radius: 0.022, label: `R${n}` }));
    for (const [i, a] of probeImage.entries()) {
      // "R x": italic R, bold upright x.
      a.label!.setRuns([{ text: 'R' }, { text: NAMES[i]!, bold: true }]);
    }
    const start = kit.dot('ghost', 0.05);
    const theta = kit.label('θ', 'a');
    scene.add(orbit.object, arc.object, start);
    for (const a of images) scene.add(a.object);
    for (const a of probeImage) scene.add(a.object);
    const O: Vec3 = [0, 0, 0];

    return {
      scene,
      update(s, d) {
        const c = NAMES.indexOf(s.probe);
        for (let k = 0; k < 3; k++) {
          spindles[k].object.visible = NAMES[k] === s.about;
          images[k].setShown(k !== c);
          images[k].set(O, d.cols[k]);
          probeImage[k].setShown(k === c);
          probeImage[k].set(O, d.cols[k]);
        }
        const p = UNIT[s.probe];
        kit.place(start, translation(p[0], p[1], p[2]));
        orbit.object.visible = !d.onAxis;
        orbit.set(d.orbit);
        const turning = !d.onAxis && Math.abs(s.angle) > 0.02;
        arc.object.visible = turning;
        arc.set(d.arc);
        theta.visible = turning;
        theta.world.set(d.thetaAt[0], d.thetaAt[1], d.thetaAt[2]);
      },
    };
  },
});
