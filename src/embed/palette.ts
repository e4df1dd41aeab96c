// The figure colours, one table for both themes: CSS (labels, cells) and three.js materials read the same values.
// Text colours meet WCAG AA (≥ 4.5:1) on their theme's stage background; x, y, z are also told apart by their labels.

export type ThemeName = 'light' | 'dark';

export interface Palette {
  readonly bg: string; // the figure's background (panel)
  readonly stage: string; // the 3-D view's background
  readonly fg: string;
  readonly muted: string;
  readonly border: string;
  readonly accent: string;
  readonly warn: string;
  readonly ok: string;
  readonly grid: string; // faint lines: unit sphere, grid
  readonly object: string; // the asymmetric object
  readonly ghost: string; // the object before it moves
  readonly x: string;
  readonly y: string;
  readonly z: string;
  readonly t: string;
  readonly u: string;
  readonly v: string;
  readonly a: string;
  readonly b: string;
  readonly c: string;
  readonly highlight: string;
}

export const PALETTES: Readonly<Record<ThemeName, Palette>> = {
  light: {
    bg: '#ffffff', stage: '#f6f6f3', fg: '#1b1b1b', muted: '#555555', border: '#c9c9c4', accent: '#0b57d0',
    warn: '#a4262c', ok: '#1e6b34', grid: '#b9bcc4', object: '#d9a400', ghost: '#9a9a9a',
    x: '#c62828', y: '#2e7d32', z: '#1565c0', t: '#b34700', u: '#7b1fa2', v: '#00695c',
    a: '#ad1457', b: '#283593', c: '#5d4037', highlight: '#ffcc00',
  },
  dark: {
    bg: '#17191d', stage: '#1f2228', fg: '#ececec', muted: '#b4b4b4', border: '#474b53', accent: '#8ab4f8',
    warn: '#ff8a80', ok: '#81c995', grid: '#4c515b', object: '#f2c94c', ghost: '#7a7a7a',
    x: '#ff8a80', y: '#8bd68f', z: '#8ab4f8', t: '#ffb870', u: '#d7a1e6', v: '#5fd3c3',
    a: '#f48fb1', b: '#9fa8da', c: '#bcaaa4', highlight: '#ffe066',
  },
};

/** A palette colour (`#rrggbb`) as its three bytes. */
export function rgbBytes(hex: string): [number, number, number] {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}
