// Thesis Example 1 (3.3) through the package, as a user would script it: the four
// degree-3 shape-parameter spherical Bézier curves on the example's keyframes, their points
// at t = 0, ¼, ½, ¾, 1 and their end tangents (3-8, 3-9). Run from the repository (after
// `npm run build:lib`) or from a project that installed the package: `node examples/thesis.mjs`.
// Prints one JSON object (tests/unit/package.test.ts checks it against the mathematics).
import { loadS3 } from 'shape-splines/s3';

const s3 = await loadS3(); // Node: the wasm beside the package's modules
const { points, sets } = s3.examples.example1;
const ts = [0, 0.25, 0.5, 0.75, 1];
const curves = sets.map((set) => {
  const curve = { kind: 'bezier', points, lambdas: set.lambdas };
  const tangents = s3.endTangents(curve);
  return {
    name: set.name,
    lambdas: set.lambdas,
    points: Array.from(s3.evaluate(curve, ts)),
    start: Array.from(tangents.start),
    end: Array.from(tangents.end),
  };
});
console.log(JSON.stringify({ example: 1, keyframes: points, t: ts, curves }));
