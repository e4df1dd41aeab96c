// State schema of the `cayley` figure ((6.48)–(6.51)): any vector v, zero allowed. No three.
import { defineSchema, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('cayley', "Cayley's formula", {
  v: vec3([0, 0, 1], { maxAbs: 100, label: 'vector v' }),
}, { aspect: '4 / 3', reserve: '25em', reserveNarrow: '37em' });
