// Labels sent to the draw thread as numbers (src/scenes/draw/label-styles.ts): each style crosses once, every label
// comes back on the other side exactly as the figure drew it, and neither side's table of styles grows without end.
// A kit Label keeps its style object while it looks the same, and makes a new one when anything about its look changes.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { LabelStyleNames, LabelStyleTable, MAX_STYLES, styleKey } from '../../src/scenes/draw/label-styles.ts';
import type { LabelDraw, LabelPlacement, LabelStyle } from '../../src/scenes/draw/protocol.ts';
import { Label } from '../../src/scenes/kit.ts';
import { PALETTES } from '../../src/embed/palette.ts';

const style = (text: string, lit: string | null = null): LabelStyle => ({ runs: [{ text, bold: true }], font: 'italic 700 15px serif', color: '#c62828', backdrop: 'rgba(246, 246, 243, 0.78)', lit });

/** One frame across: the page places and names, the message is cloned (as postMessage would), the draw thread reads. */
function send(names: LabelStyleNames, table: LabelStyleTable, labels: LabelPlacement[]) {
  names.startFrame();
  const placed = names.place(labels);
  const msg = structuredClone({ placed, ...names.take() });
  table.learn(msg.styles, msg.resetStyles);
  return { sent: msg.styles.length, reset: msg.resetStyles, drawn: table.labels(msg.placed) };
}

/** What the draw thread must draw for a placement: its style's fields at its place (written out, not by our code). */
const expected = (l: LabelPlacement): LabelDraw => ({ ...l.style, x: l.x, y: l.y, key: JSON.stringify([l.style.runs, l.style.font, l.style.color, l.style.backdrop, l.style.lit, l.style.padX, l.style.padY, l.style.lineHeight]) });

describe('label styles across to the draw thread', () => {
  it('sends each style once; every later frame is three numbers a label, drawn as placed', () => {
    const names = new LabelStyleNames(), table = new LabelStyleTable();
    const x = style('x'), y = style('y');
    const first = send(names, table, [{ x: 1.5, y: 2.25, style: x }, { x: 3, y: 4, style: y }]);
    expect(first.sent).toBe(2);
    expect(first.drawn).toEqual([expected({ x: 1.5, y: 2.25, style: x }), expected({ x: 3, y: 4, style: y })]);
    for (let i = 0; i < 5; i++) {
      const labels = [{ x: 10 + i, y: 20 - i / 3, style: x }, { x: -i, y: 0.1 * i, style: y }];
      const later = send(names, table, labels);
      expect(later.sent, 'nothing new to tell').toBe(0);
      expect(later.drawn).toEqual(labels.map(expected));
    }
  });

  it('a label whose look changed (a new style object) is sent again; the others keep their numbers', () => {
    const names = new LabelStyleNames(), table = new LabelStyleTable();
    const x = style('x'), xLit = style('x', '#f9a825'), z = style('z');
    send(names, table, [{ x: 0, y: 0, style: x }, { x: 1, y: 1, style: z }]);
    const lit = send(names, table, [{ x: 0, y: 0, style: xLit }, { x: 1, y: 1, style: z }]);
    expect(lit.sent).toBe(1);
    expect(lit.drawn.map((d) => d.lit)).toEqual(['#f9a825', null]);
    const back = send(names, table, [{ x: 0, y: 0, style: x }]);
    expect(back.sent, 'the unlit style is still known').toBe(0);
    expect(back.drawn).toEqual([expected({ x: 0, y: 0, style: x })]);
  });

  it(`starts over after ${MAX_STYLES} styles: both sides forget the old ones, and the labels stay right`, () => {
    const names = new LabelStyleNames(), table = new LabelStyleTable();
    const keep = style('kept');
    let resets = 0;
    for (let i = 0; i < 3 * MAX_STYLES; i++) {
      // A label whose text changes every frame (a number in it), beside one that never changes.
      const labels = [{ x: i, y: 0, style: style(`θ = ${i}°`) }, { x: 0, y: i, style: keep }];
      const r = send(names, table, labels);
      if (r.reset) {
        resets++;
        expect(r.sent, 'both styles told again after a reset').toBe(2);
      }
      expect(r.drawn).toEqual(labels.map(expected));
      expect(table.size).toBeLessThanOrEqual(MAX_STYLES);
    }
    expect(resets).toBeGreaterThanOrEqual(2);
  });

  it('the draw thread leaves out a label whose style it was never told, and a part-label at the end', () => {
    const table = new LabelStyleTable();
    table.learn([{ id: 1, style: style('a') }], false);
    expect(table.labels(new Float64Array([5, 6, 1, 7, 8, 2, 9, 10]))).toEqual([expected({ x: 5, y: 6, style: style('a') })]);
    table.learn([], true);
    expect(table.labels(new Float64Array([5, 6, 1]))).toEqual([]);
  });

  it('any sequence of looks, places and resets draws what was placed (property)', () => {
    const looks = [style('x'), style('y'), style('x', '#f9a825'), { ...style('v'), padX: 5, lineHeight: 17 }];
    fc.assert(fc.property(fc.array(fc.array(fc.record({ look: fc.nat(looks.length - 1), x: fc.double({ noNaN: true }), y: fc.double({ noNaN: true }), fresh: fc.boolean() }), { maxLength: 6 }), { maxLength: 40 }), (frames) => {
      const names = new LabelStyleNames(), table = new LabelStyleTable();
      for (const f of frames) {
        const labels = f.map((l) => ({ x: l.x, y: l.y, style: l.fresh ? { ...looks[l.look]! } : looks[l.look]! }));
        expect(send(names, table, labels).drawn).toEqual(labels.map(expected));
      }
    }));
  });
});

describe('kit Label', () => {
  const label = () => {
    const l = new Label(PALETTES.light, 'v', 'accent');
    l.place(10, 20, true);
    return l;
  };

  it('keeps its style object while it looks the same, wherever it is placed', () => {
    const l = label();
    const a = l.draw()!;
    l.place(30, 40, true);
    const b = l.draw()!;
    expect(b.style).toBe(a.style);
    expect([b.x, b.y]).toEqual([30, 40]);
    expect(styleKey(a.style)).toBe(JSON.stringify([[{ text: 'v', bold: true }], a.style.font, PALETTES.light.accent, a.style.backdrop, null, undefined, undefined, undefined]));
  });

  it('makes a new style object when its text, colour, light, backdrop or padding changes', () => {
    const l = label();
    const changes: Array<[string, () => void]> = [
      ['text', () => l.setText('u')],
      ['colour', () => l.setColor('x')],
      ['lit', () => l.setLit(true)],
      ['backdrop', () => (l.backdrop = false)],
      ['padding', () => (l.padX = 6)],
      ['line height', () => (l.lineHeight = 18)],
    ];
    let last = l.draw()!.style;
    for (const [what, change] of changes) {
      change();
      const now = l.draw()!.style;
      expect(now, what).not.toBe(last);
      expect(l.draw()!.style, `${what}: the same again next frame`).toBe(now);
      last = now;
    }
    expect(last).toMatchObject({ runs: [{ text: 'u', bold: true }], color: PALETTES.light.x, lit: PALETTES.light.highlight, backdrop: null, padX: 6, lineHeight: 18 });
  });
});
