// State schema of the `points-vectors` figure (Fig 6.3, (6.6), (6.7)): a point, a vector and a translation. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('points-vectors', 'Points move, vectors do not', {
  p: vec3([1, 0.5, 0], { maxAbs: 4, label: 'point p' }),
  v: vec3([0, 1, 0.5], { maxAbs: 4, label: 'vector v' }),
  offset: vec3([1, 0, 0.5], { maxAbs: 4, label: 'translation' }),
}, { aspect: '4 / 3', reserve: '23.8em', reserveNarrow: '24.7em' });
