// State schema of the `dot-signs` figure (Fig 6.4, (6.8)–(6.13)): two vectors a and b. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('dot-signs', 'The sign of a dot product', {
  a: vec3([1.2, 0.5, 0.6], { maxAbs: 4, label: 'vector a' }),
  b: vec3([0.3, 1.1, -0.2], { maxAbs: 4, label: 'vector b' }),
}, { aspect: '4 / 3', reserve: '19em', reserveNarrow: '33em' });
