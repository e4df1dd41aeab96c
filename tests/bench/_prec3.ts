import { compTS } from './_scratch.ts';
import { exactOrthogonalityError as eo, exactDeterminantError as ed, seededRandom, randomAxis, upperLeft } from '../math/reference.ts';
const rand = seededRandom(42); let wo = 0, wd = 0;
for (let i = 0; i < 30000; i++) { const v = randomAxis(rand, false); const th = (rand() * 4 - 2) * Math.PI; const Q = upperLeft(compTS(th, v)); wo = Math.max(wo, eo(Q)); wd = Math.max(wd, ed(Q)); }
console.log(wo, wd);
