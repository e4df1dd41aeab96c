// State schema of the `dot-shadow` figure (Fig 6.5, (6.14)): a and b, and the component of a along b. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('dot-shadow', 'The component of a along b', {
  a: vec3([1, 2, 2], { maxAbs: 6, label: 'vector a' }),
  b: vec3([3, 0, 4], { maxAbs: 6, nonZero: true, label: 'vector b' }),
}, { aspect: '4 / 3', reserve: '20.5em', reserveNarrow: '34em' });
