// One runnable example per R³ family of the registry and per S³ kind, through the package —
// the examples the API reference points to (README, "API"). Prints one JSON object keyed by
// family id; tests/unit/package.test.ts runs it, checks that every family of the registry has
// its example and checks each result against the mathematics.
import { loadShapeSplines } from 'shape-splines';
import { loadS3 } from 'shape-splines/s3';

const ss = await loadShapeSplines();
const s3 = await loadS3();
const ts = [0, 0.25, 0.5, 0.75, 1];

/** A single curve: its points at ts, its basis at ts (n + 1 values per t), its control points. */
function single(curve) {
  const degree = curve.degree ?? ss.registry.family(curve.family).defaultDegree;
  return {
    kind: 'single',
    points: curve.points,
    curve: Array.from(ss.evaluate(curve, ts)),
    basis: Array.from(ss.basis(curve.family, degree, curve.params, ts)),
  };
}

/**
 * A spline on `points` with the same parameters on every segment and joint: the counts follow
 * from the family's window and step (open: (N − window)/step + 1 segments; closed: N).
 */
function spline(family, points, segment, joint, continuity, closed = false) {
  const t = ss.registry.family(family).topology;
  const segments = closed ? points.length : (points.length - t.window) / t.step + 1;
  const joints = closed ? segments : segments - 1;
  const s = { family, points, closed, segment: Array(segments).fill(segment), joint: joint ? Array(joints).fill(joint) : undefined };
  return { kind: 'spline', continuity, segments: ss.constructions.bezierPoints(s).map((g) => ({ degree: g.bezierDegree, points: Array.from(g.bezierPoints) })) };
}

const quad = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]];
const quint = [[0, 0, 0], [1, 2, 0], [2, 3, 1], [3, 2, 1], [4, 0, 0]];
const polygon = (n) => Array.from({ length: n }, (_, k) => [k, Math.sin(k) * 2, Math.cos(1.3 * k)]);

const out = {
  // 1.1: the cubic λμ-B curve, λ = 1 (tangent at P0 grows to 4(P1 − P0)), μ = −1.
  lambda_mu: single({ family: 'lambda_mu', params: [1, -1], points: quad }),
  // 3.1.1: the generalized Bernstein curve of degree 3 with λ1, λ2, λ3.
  gen_bernstein: single({ family: 'gen_bernstein', degree: 3, params: [0.5, -0.5, 0.25], points: quad }),
  // 1.2.1: Wu's quartic B-type and U-type bases with one λ.
  wu_b: single({ family: 'wu_b', params: [0.5], points: quint }),
  wu_u: single({ family: 'wu_u', params: [-0.5], points: quint }),
  // 1.2.2: Wu–Xia's multi-parameter basis of degree 4 (λ1, λ2, μ1, μ2).
  wu_xia: single({ family: 'wu_xia', degree: 4, params: [0.5, 0.25, -0.5, 0.25], points: quint }),
  // 1.2.3: Liu–Tan's cubic (C¹) and quartic (C²) splines, one λ per segment (B-spline-like).
  liu_tan_cubic: spline('liu_tan_cubic', polygon(7), [0.5], null, 'G1'),
  liu_tan_quartic: spline('liu_tan_quartic', polygon(7), [0.5], null, 'G2'),
  // 1.2.4: Xu–Wang's cubic (C¹) and quartic (C²) splines, one λ per segment.
  xu_wang_cubic: spline('xu_wang_cubic', polygon(7), [1.5], null, 'G1'),
  xu_wang_quartic: spline('xu_wang_quartic', polygon(7), [0.5], null, 'G2'),
  // 2.1.1: λμ-B Bézier segments joined G¹ (β1 per joint) and G² (β1, β2 per joint).
  lambda_mu_g1: spline('lambda_mu_g1', polygon(8), [0.5, -0.5], [1.5], 'G1'),
  lambda_mu_g2: spline('lambda_mu_g2', polygon(6), [0.5, -0.5], [1.5, 1], 'G2'),
  // 2.1.2: the Gamma-spline with λ, μ, Δ per segment and r per joint; 2.2: the Beta-spline with β1, β2 per joint.
  gamma: spline('gamma', polygon(7), [0.5, -0.5, 1.5], [1.2], 'G2'),
  beta: spline('beta', polygon(7), [0.5, -0.5], [1.5, 2], 'G2', true),
};

// 3.1.2, 3.2, 3.4: the S³ kinds on the thesis's Example 1 keyframes.
const q = s3.examples.example1.points;
const kinds = {
  bezier: { kind: 'bezier', points: q, lambdas: [0.5, -1, 0.25] },
  spline: { kind: 'spline', points: q, lambdas: [[0, 0, 0], [0.5, 0.5, 0.5], [-1, 0, 1]] },
  cumulative: { kind: 'cumulative', points: q, lambda: 0.5, mu: -0.5 },
};
const s3out = Object.fromEntries(
  Object.entries(kinds).map(([id, c]) => {
    const end = id === 'spline' ? s3.knots(c).at(-1) : 1;
    return [id, { keyframes: q, domainEnd: end, points: Array.from(s3.evaluate(c, [0, end / 2, end])) }];
  }),
);
console.log(JSON.stringify({ r3: out, s3: s3out }));
