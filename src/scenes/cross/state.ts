// State schema of the `cross` figure (Fig 6.6, (6.15)–(6.26)): a, b, and whether to show b × a. No three.
// Components up to 6: the chapter's try-links use b = (3, 0, 4) and the parallel b = (2, 4, 4) (length 6).
import { boolean, defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('cross', 'The cross product', {
  a: vec3([-0.2, 0.6, -1.2], { maxAbs: 6, label: 'vector a' }),
  b: vec3([-1.2, 0.4, 0], { maxAbs: 6, label: 'vector b' }),
  swap: boolean(false, 'show b × a'),
}, { aspect: '4 / 3', reserve: '24.5em', reserveNarrow: '35.5em' });
