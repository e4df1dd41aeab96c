// State schema of the `cross` figure (Fig 6.6, (6.15)–(6.26)): a, b, and whether to show b × a. No three.
import { boolean, defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('cross', 'The cross product', {
  a: vec3([1, 0, 0], { maxAbs: 4, label: 'vector a' }),
  b: vec3([0.5, 1, 0], { maxAbs: 4, label: 'vector b' }),
  swap: boolean(false, 'show b × a'),
}, { aspect: '4 / 3', reserve: '13em', reserveNarrow: '21em' });
