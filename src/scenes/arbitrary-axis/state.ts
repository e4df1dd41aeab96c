// State schema of the flagship `arbitrary-axis` figure (the algebraic card, (6.59)–(6.64)). No three.
import { angle, boolean, deg, defineSchema, int, vec3 } from '../../embed/schema.ts';

export const schema = defineSchema('arbitrary-axis', 'Rotation about an arbitrary axis', {
  axis: vec3([-0.48, 0.6, 0.64], { nonZero: true, label: 'axis v' }),
  angle: angle(deg(60), { min: -Math.PI, max: Math.PI, label: 'angle θ' }),
  /** 0 = all of R(θ, v) = R R(θ, z) Rᵀ; 1 = Rᵀ only; 2 = R(θ, z) Rᵀ; 3 = R R(θ, z) Rᵀ built up. */
  step: int(0, 0, 3, 'step'),
  playing: boolean(false, 'playing'),
}, { aspect: '4 / 3', reserve: '21em', reserveNarrow: '27em' });
