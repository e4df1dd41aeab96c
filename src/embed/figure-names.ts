// The thirteen figure names: the one list the content build, the embed and the tests agree on.
export const FIGURE_NAMES = [
  'scale',
  'handedness',
  'points-vectors',
  'dot-signs',
  'dot-shadow',
  'cross',
  'frame',
  'axis-rotations',
  'noncommuting',
  'cayley',
  'to-xz-plane',
  'geometric-steps',
  'arbitrary-axis',
] as const;

export type FigureName = (typeof FIGURE_NAMES)[number];

export function isFigureName(name: unknown): name is FigureName {
  return typeof name === 'string' && (FIGURE_NAMES as readonly string[]).includes(name);
}
