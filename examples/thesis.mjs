// Two constructions of the thesis through the package, as a user would script them:
// - Example 1 (3.3): the four degree-3 shape-parameter spherical Bézier curves on the
//   example's keyframes, their points at t = 0, ¼, ½, ¾, 1 and their end tangents (3-8, 3-9);
// - a closed Beta-spline (2.2) on a spatial hexagon with β1, β2 per joint and λ, μ per segment:
//   each segment's ordinary Bézier points (the λμ-B segments are quartics in Bernstein form)
//   and the thesis's labelling of its joints.
// Run from the repository (after `npm run build:lib`) or from a project that installed the
// package: `node examples/thesis.mjs`. Prints one JSON object (tests/unit/package.test.ts
// checks it against the mathematics: unit norm, interpolation, G² at every joint).
import { loadShapeSplines } from 'shape-splines';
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

const ss = await loadShapeSplines();
const hexagon = [0, 1, 2, 3, 4, 5].map((k) => [3 * Math.cos((k * Math.PI) / 3), 3 * Math.sin((k * Math.PI) / 3), k % 2 ? 1 : -1]);
const beta = {
  family: 'beta',
  points: hexagon,
  closed: true,
  segment: hexagon.map((_, j) => [0.5 - 0.25 * j, 0.2 * j - 0.5]), // λ_j, μ_j
  joint: hexagon.map((_, i) => [1 + 0.3 * i, 2 - i]), // β1, β2 at joint i
};
const segments = ss.constructions.bezierPoints(beta).map((s) => ({ segment: s.segment, degree: s.bezierDegree, points: Array.from(s.bezierPoints) }));
const labels = ss.constructions.betaSpline(beta);
console.log(
  JSON.stringify({
    example1: { keyframes: points, t: ts, curves },
    betaSpline: {
      polygon: hexagon,
      joint: beta.joint,
      segments,
      joints: labels.joints.map((j) => ({ joint: j.joint, thesisIndex: j.thesisIndex, incoming: j.incoming, outgoing: j.outgoing })),
    },
  }),
);
