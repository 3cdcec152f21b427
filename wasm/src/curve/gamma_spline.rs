//! The Gamma-spline with shape parameters λ, μ (thesis 2.1.2; MATH.md, "Gamma-spline with
//! λ, μ (2.1), open"): Böhm's γ-spline built from cubic λμ-B Bézier segments.
//!
//! Inputs: de Boor points d_0..d_{n+2} (n segments), spacings Δ_0..Δ_{n−1} > 0, one shape
//! parameter r > 0 per joint, and (λ_j, μ_j) per segment. Set Δ_{−1} = Δ_n = 0. Segment j
//! has Bézier points b_{3j}..b_{3j+3}:
//!
//! ```text
//! edge d_{j+1} d_{j+2} carries b_{3j+1}, b_{3j+2} in the ratios r_j Δ_{j−1} : Δ_j : r_{j+1} Δ_{j+1}
//! b_{3j} = [(3 + μ_{j−1}) Δ_j b_{3j−1} + (3 + λ_j) Δ_{j−1} b_{3j+1}]
//!          / [(3 + μ_{j−1}) Δ_j + (3 + λ_j) Δ_{j−1}]                           (joints)
//! b_0 = d_0, b_{3n} = d_{n+2}   (so b_1 = d_1, b_{3n−1} = d_{n+1})                 (open ends)
//! ```
//!
//! The joint divides b_{3j−1} b_{3j+1} in the ratio a1 : a2 = (3 + λ_j)Δ_{j−1} : (3 + μ_{j−1})Δ_j
//! of eq. 2-1, with λ, μ indexed per segment (MATH.md: the thesis's λ2, μ1 are the outgoing
//! segment's λ and the incoming segment's μ).
//!
//! *Index convention*: segment j is governed by d_j..d_{j+3}; its inner points lie on the
//! edge d_{j+1} d_{j+2}. The joint where segment j ends and segment j + 1 begins is b_{3j+3},
//! next to d_{j+2}. Per-joint inputs (r) are listed in the order of [`Piecewise::joints`]:
//! entry i belongs to the joint between segments i and i + 1, so the open spline's `r[i]` is
//! MATH.md's r_{i+1} (n − 1 entries). *Closed* polygons d_0..d_{N−1} (N ≥ 3) give N segments
//! with the same convention and every index mod N (entry N − 1 is the joint of segment N − 1
//! into segment 0; N entries); this extension of 2.1 is not in the thesis.
//!
//! *Interpolation*: the open spline starts at d_0 tangent to d_0 d_1 and ends at d_{n+2}
//! tangent to d_{n+1} d_{n+2}; inner de Boor points are not interpolated.
//! *Continuity*: C¹ in the global parameter u (d/du = (1/Δ_j) d/dt on segment j) and G² at
//! every joint. After the C¹ placement of b_{3j} the G² condition is free of λ, μ: the
//! second derivatives differ by 6[(b_{3j+2} − b_{3j+1})/Δ_j² + (b_{3j−1} − b_{3j−2})/Δ_{j−1}²]
//! modulo the tangent, which the edge ratios make parallel to it for every r. A single global
//! (λ, μ) pair in the joint formula, with segments that differ, keeps G¹ but breaks C¹ and
//! G² (test `global_lambda_mu_in_the_joint_keeps_g1_but_breaks_g2`).
//! *Parametrization*: segment j spans Δ_j of the global parameter ([`Piecewise::spans`]).
//! *Reduction*: λ = μ = 0 and r = 1 give the C² cubic B-spline on the knot spacings Δ
//! (clamped at both ends), for uniform Δ the uniform cubic B-spline.
//! *Range*: λ, μ ∈ [−3, 5] (the thesis's (−3, 1] widened to the registry's hard range); a
//! joint where 3 + μ_{j−1} = 3 + λ_j = 0 has no C¹ placement (an error); where only one
//! vanishes the joint is singular (zero velocity) but finite.
//!
//! *Usage*:
//! ```
//! use glam::DVec3;
//! use shape_splines::analysis::ParamCurve3;
//! use shape_splines::basis::LambdaMu;
//! use shape_splines::curve::GammaSpline;
//! let d: Vec<DVec3> = (0..6).map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0)).collect();
//! let bases = [LambdaMu::new(0.0, 1.0), LambdaMu::new(-1.0, 0.5), LambdaMu::new(0.0, 0.0)];
//! let s = GammaSpline::open(&d, &[1.0, 2.0, 1.0], &[1.0, 0.5], &bases).unwrap();
//! assert_eq!(s.points.len(), 10);
//! let c = s.piecewise();
//! // C¹ in the global parameter at the first joint.
//! assert!((c.eval_global(0, 1.0, 1) - c.eval_global(1, 0.0, 1)).length() < 1e-12);
//! ```

use glam::DVec3;

use super::joining::{
    check_finite, check_output, check_points, check_positive, check_shape, lambda_mu_piecewise,
    quotient,
};
use super::Piecewise;
use crate::basis::LambdaMu;
use crate::error::CurveError;

/// A Gamma-spline as piecewise λμ-B Bézier control points.
#[derive(Clone, Debug, PartialEq)]
pub struct GammaSpline {
    /// b_0..b_{3n}; segment j is b_{3j}..b_{3j+3}. Closed: b_{3N} = b_0.
    pub points: Vec<DVec3>,
    /// (λ_j, μ_j) of each segment.
    pub bases: Vec<LambdaMu>,
    /// Δ_j of each segment.
    pub spans: Vec<f64>,
    /// Whether the polygon was closed.
    pub closed: bool,
}

impl GammaSpline {
    /// The open spline on d_0..d_{n+2} (n ≥ 1): `spans` and `bases` have n entries, `r` has
    /// n − 1 (entry i for the joint between segments i and i + 1).
    pub fn open(
        d: &[DVec3],
        spans: &[f64],
        r: &[f64],
        bases: &[LambdaMu],
    ) -> Result<Self, CurveError> {
        Self::new(d, spans, r, bases, false)
    }

    /// The closed spline on d_0..d_{N−1} (N ≥ 3): `spans`, `r` and `bases` have N entries.
    pub fn closed(
        d: &[DVec3],
        spans: &[f64],
        r: &[f64],
        bases: &[LambdaMu],
    ) -> Result<Self, CurveError> {
        Self::new(d, spans, r, bases, true)
    }

    /// [`GammaSpline::open`] or [`GammaSpline::closed`].
    pub fn new(
        d: &[DVec3],
        spans: &[f64],
        r: &[f64],
        bases: &[LambdaMu],
        closed: bool,
    ) -> Result<Self, CurveError> {
        let n = validate(d, spans, r, bases, closed)?;
        let m = d.len();
        // The ratios are invariant under scaling all Δ: divide by the largest to keep the
        // products r·Δ in range.
        let top = spans.iter().fold(0.0f64, |a, b| a.max(*b));
        // Δ_j, with Δ_{−1} = Δ_n = 0 when open.
        let delta = |j: isize| -> f64 {
            if closed {
                spans[j.rem_euclid(n as isize) as usize] / top
            } else if (0..n as isize).contains(&j) {
                spans[j as usize] / top
            } else {
                0.0
            }
        };
        // r of the joint where segment j begins (its value is multiplied by a zero Δ at the
        // open ends, where there is no joint).
        let r_at = |j: isize| -> f64 {
            if closed {
                r[(j - 1).rem_euclid(n as isize) as usize]
            } else if (1..n as isize).contains(&j) {
                r[j as usize - 1]
            } else {
                0.0
            }
        };
        let mut b = vec![DVec3::ZERO; 3 * n + 1];
        for j in 0..n {
            let ji = j as isize;
            let (a, e) = (d[(j + 1) % m], d[(j + 2) % m]);
            let left = r_at(ji) * delta(ji - 1);
            let mid = delta(ji);
            let right = r_at(ji + 1) * delta(ji + 1);
            let sum = left + mid + right;
            b[3 * j + 1] = a + (left / sum) * (e - a);
            b[3 * j + 2] = e - (right / sum) * (e - a);
        }
        let first_joint = if closed { 0 } else { 1 };
        for j in first_joint..n {
            let before = if j == 0 { 3 * n - 1 } else { 3 * j - 1 };
            // Joint j divides b_{3j−1} b_{3j+1} in the ratio (3+λ_j)Δ_{j−1} : (3+μ_{j−1})Δ_j.
            let wl = (3.0 + bases[(j + n - 1) % n].mu) * delta(j as isize);
            let wr = (3.0 + bases[j].lambda) * delta(j as isize - 1);
            let t = quotient(
                || {
                    format!(
                        "(3 + μ{})Δ{} + (3 + λ{})Δ{} (the joint's C¹ ratio)",
                        (j + n - 1) % n,
                        j,
                        j,
                        (j + n - 1) % n
                    )
                },
                wr,
                wl + wr,
                wl.abs() + wr.abs(),
            )?;
            b[3 * j] = b[before] + t * (b[3 * j + 1] - b[before]);
        }
        if closed {
            b[3 * n] = b[0];
        } else {
            b[0] = d[0];
            b[3 * n] = d[m - 1];
        }
        check_output(&b)?;
        Ok(Self {
            points: b,
            bases: bases.to_vec(),
            spans: spans.to_vec(),
            closed,
        })
    }

    /// The spline in the shared representation: segment j on b_{3j}..b_{3j+3} with span Δ_j.
    pub fn piecewise(&self) -> Piecewise {
        lambda_mu_piecewise(&self.points, &self.bases, self.spans.clone(), self.closed)
    }
}

/// The Gamma-spline as a [`Piecewise`] (see [`GammaSpline::new`] for the inputs).
pub fn gamma_spline(
    d: &[DVec3],
    spans: &[f64],
    r: &[f64],
    bases: &[LambdaMu],
    closed: bool,
) -> Result<Piecewise, CurveError> {
    GammaSpline::new(d, spans, r, bases, closed).map(|s| s.piecewise())
}

/// Checks counts, lengths, finiteness, positivity and ranges; returns the segment count.
fn validate(
    d: &[DVec3],
    spans: &[f64],
    r: &[f64],
    bases: &[LambdaMu],
    closed: bool,
) -> Result<usize, CurveError> {
    let (n, joints) = if closed {
        if d.len() < 3 {
            return Err(CurveError::PointCount {
                family: "Gamma-spline (closed)",
                given: d.len(),
                expected: "at least 3".to_owned(),
            });
        }
        (d.len(), d.len())
    } else {
        if d.len() < 4 {
            return Err(CurveError::PointCount {
                family: "Gamma-spline (open)",
                given: d.len(),
                expected: "at least 4 (n + 3 for n segments)".to_owned(),
            });
        }
        (d.len() - 3, d.len() - 4)
    };
    for (what, len, expected) in [
        ("spacings Δ (one per segment)", spans.len(), n),
        (
            "shape parameters (λ, μ) (one pair per segment)",
            bases.len(),
            n,
        ),
        ("shape parameters r (one per joint)", r.len(), joints),
    ] {
        if len != expected {
            return Err(CurveError::WrongLength {
                what,
                expected,
                given: len,
            });
        }
    }
    check_points("control points", d)?;
    check_finite("spacings Δ", spans)?;
    check_finite("shape parameters r", r)?;
    for (j, dj) in spans.iter().enumerate() {
        check_positive(|| format!("Δ{j}"), *dj)?;
    }
    for (i, ri) in r.iter().enumerate() {
        check_positive(|| format!("r at joint {i}"), *ri)?;
    }
    for (j, b) in bases.iter().enumerate() {
        check_shape(j, b)?;
    }
    Ok(n)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::curve::curvature::curvature_vector;
    use crate::curve::ParamCurve3;
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn shape() -> impl Strategy<Value = LambdaMu> {
        (-2.9..=1.0f64, -2.9..=1.0f64).prop_map(|(l, m)| LambdaMu::new(l, m))
    }

    fn wide_shape() -> impl Strategy<Value = LambdaMu> {
        (-2.9..=5.0f64, -2.9..=5.0f64).prop_map(|(l, m)| LambdaMu::new(l, m))
    }

    /// Edges at least 0.5 long and consecutive edges at least ~6° from parallel, cyclically
    /// when `closed`.
    fn non_degenerate(d: &[DVec3], closed: bool) -> bool {
        let m = d.len();
        let count = if closed { m } else { m - 2 };
        let edges_ok =
            (0..if closed { m } else { m - 1 }).all(|i| (d[(i + 1) % m] - d[i]).length() >= 0.5);
        edges_ok
            && (0..count).all(|i| {
                let a = d[(i + 1) % m] - d[i];
                let b = d[(i + 2) % m] - d[(i + 1) % m];
                a.cross(b).length() >= 0.1 * a.length() * b.length()
            })
    }

    /// Position gap, unit-tangent jump, curvature-vector jump (relative) and, for `c1`, the
    /// jump of the global first derivative (relative) at every joint.
    fn joint_jumps(c: &Piecewise) -> Vec<[f64; 4]> {
        c.joints()
            .into_iter()
            .map(|(i, k)| {
                let (s0, s1) = (&c.segments[i], &c.segments[k]);
                let (p0, p1) = (s0.point(1.0), s1.point(0.0));
                let gap = (p1 - p0).length() / (1.0 + p0.length());
                let (v0, v1) = (s0.d1(1.0), s1.d1(0.0));
                let tan = (v1.normalize() - v0.normalize()).length();
                let k0 = curvature_vector(v0, s0.d2(1.0)).unwrap_or(DVec3::NAN);
                let k1 = curvature_vector(v1, s1.d2(0.0)).unwrap_or(DVec3::NAN);
                let curv = (k1 - k0).length() / k0.length().max(k1.length());
                let (g0, g1) = (c.eval_global(i, 1.0, 1), c.eval_global(k, 0.0, 1));
                let c1 = (g1 - g0).length() / g0.length().max(g1.length());
                [gap, tan, curv, c1]
            })
            .collect()
    }

    fn spline_inputs(
        closed: bool,
        shapes: BoxedStrategy<LambdaMu>,
    ) -> impl Strategy<Value = (Vec<DVec3>, Vec<f64>, Vec<f64>, Vec<LambdaMu>)> {
        (3usize..9).prop_flat_map(move |n| {
            let points = if closed { n } else { n + 3 };
            let joints = if closed { n } else { n - 1 };
            (
                prop::collection::vec(point(), points),
                prop::collection::vec(0.2..5.0f64, n),
                prop::collection::vec(0.2..5.0f64, joints),
                prop::collection::vec(shapes.clone(), n),
            )
        })
    }

    proptest! {
        #[test]
        fn open_spline_is_c1_and_g2(
            (d, spans, r, bases) in spline_inputs(false, shape().boxed()),
        ) {
            prop_assume!(non_degenerate(&d, false));
            let s = GammaSpline::open(&d, &spans, &r, &bases).unwrap();
            let c = s.piecewise();
            prop_assert_eq!(c.spans.clone(), spans);
            prop_assert_eq!(s.points[0], d[0]);
            prop_assert_eq!(s.points[1], d[1]);
            prop_assert_eq!(s.points[s.points.len() - 2], d[d.len() - 2]);
            prop_assert_eq!(*s.points.last().unwrap(), *d.last().unwrap());
            for (j, m) in joint_jumps(&c).iter().enumerate() {
                prop_assert!(m[0] <= 1e-15 && m[1] <= 1e-9 && m[2] <= 1e-9 && m[3] <= 1e-9, "joint {j}: {m:?}");
            }
        }

        #[test]
        fn closed_spline_is_c1_and_g2(
            (d, spans, r, bases) in spline_inputs(true, shape().boxed()),
        ) {
            prop_assume!(non_degenerate(&d, true));
            let c = gamma_spline(&d, &spans, &r, &bases, true).unwrap();
            prop_assert!(c.closed);
            prop_assert_eq!(c.joints().len(), d.len());
            for (j, m) in joint_jumps(&c).iter().enumerate() {
                prop_assert!(m[0] <= 1e-15 && m[1] <= 1e-9 && m[2] <= 1e-9 && m[3] <= 1e-9, "joint {j}: {m:?}");
            }
        }

        #[test]
        fn wide_shape_parameters_keep_c1_and_g2(
            (d, spans, r, bases) in spline_inputs(false, wide_shape().boxed()),
        ) {
            prop_assume!(non_degenerate(&d, false));
            let c = gamma_spline(&d, &spans, &r, &bases, false).unwrap();
            for (j, m) in joint_jumps(&c).iter().enumerate() {
                prop_assert!(m[1] <= 1e-9 && m[2] <= 1e-9 && m[3] <= 1e-9, "joint {j}: {m:?}");
            }
        }

        /// λ = μ = 0, r = 1: the clamped C² cubic B-spline on the knot spacings Δ.
        #[test]
        fn reduces_to_the_cubic_b_spline(
            d in prop::collection::vec(point(), 4..12),
            spans_seed in prop::collection::vec(0.2..5.0f64, 9),
            t in 0.0..=1.0f64,
        ) {
            let n = d.len() - 3;
            let spans = &spans_seed[..n];
            let bases = vec![LambdaMu::new(0.0, 0.0); n];
            let c = gamma_spline(&d, spans, &vec![1.0; n - 1], &bases, false).unwrap();
            let mut knots = vec![0.0; 4];
            for dj in spans {
                knots.push(knots.last().unwrap() + dj);
            }
            let end = *knots.last().unwrap();
            knots.extend([end; 3]);
            for (j, dj) in spans.iter().enumerate() {
                let u = knots[j + 3] + t * dj;
                let (p, q) = (c.segments[j].point(t), de_boor(&d, &knots, j + 3, u));
                prop_assert!((p - q).length() <= 1e-12 * (1.0 + q.length()), "segment {j}: {p} vs {q}");
            }
            // C²: the second derivatives in the global parameter agree too.
            for (i, k) in c.joints() {
                let (a, b) = (c.eval_global(i, 1.0, 2), c.eval_global(k, 0.0, 2));
                prop_assert!((a - b).length() <= 1e-10 * (1.0 + a.length()), "{a} vs {b}");
            }
        }

        /// The MATH.md failure mode: segments with different (λ, μ) but one global pair in the
        /// joint formula. The joint stays on the segment b_{3j−1} b_{3j+1} (G¹), but the speeds
        /// no longer match (C¹ fails) and the curvature vector jumps (G² fails).
        #[test]
        fn global_lambda_mu_in_the_joint_keeps_g1_but_breaks_g2(
            (d, spans, r, _) in spline_inputs(false, shape().boxed()),
            lg in -2.0..1.0f64, mg in -1.4..1.0f64, dl in 0.5..1.5f64,
        ) {
            prop_assume!(non_degenerate(&d, false));
            let n = spans.len();
            // Alternate the segments' λ, μ away from the global pair.
            let bases: Vec<LambdaMu> = (0..n)
                .map(|j| if j % 2 == 0 { LambdaMu::new(lg, mg) } else { LambdaMu::new(lg + dl, mg - dl) })
                .collect();
            let s = GammaSpline::open(&d, &spans, &r, &bases).unwrap();
            let mut wrong = s.points.clone();
            for j in 1..n {
                let (wl, wr) = ((3.0 + mg) * spans[j], (3.0 + lg) * spans[j - 1]);
                wrong[3 * j] = (wl * wrong[3 * j - 1] + wr * wrong[3 * j + 1]) / (wl + wr);
            }
            let c = lambda_mu_piecewise(&wrong, &bases, spans.clone(), false);
            let jumps = joint_jumps(&c);
            for m in &jumps {
                prop_assert!(m[0] <= 1e-15 && m[1] <= 1e-9, "G¹ lost: {m:?}");
            }
            // Every joint has one side with the global pair and one without: all break.
            for (j, m) in jumps.iter().enumerate() {
                prop_assert!(m[2] > 1e-3 && m[3] > 1e-3, "joint {j} still G²: {m:?}");
            }
        }

        /// Whatever the values (zero, negative, tiny, huge, NaN, coincident points), a typed
        /// error or finite points: never a panic or NaN.
        #[test]
        fn arbitrary_inputs_never_panic(
            (d, spans, r, shapes, closed) in (1usize..7, any::<bool>()).prop_flat_map(|(n, closed)| {
                let n = if closed { n.max(3) } else { n };
                let pt = prop_oneof![4 => point(), 1 => Just(DVec3::ZERO), 1 => Just(DVec3::NAN), 1 => Just(DVec3::splat(1e300))];
                let pos = prop_oneof![4 => 0.0..5.0f64, 1 => Just(0.0), 1 => Just(-1.0), 1 => Just(1e-300), 1 => Just(1e300), 1 => Just(f64::NAN), 1 => Just(f64::INFINITY)];
                let sh = prop_oneof![4 => -4.0..6.0f64, 1 => Just(-3.0), 1 => Just(f64::NAN)];
                (
                    prop::collection::vec(pt, if closed { n } else { n + 3 }),
                    prop::collection::vec(pos.clone(), n),
                    prop::collection::vec(pos, if closed { n } else { n - 1 }),
                    prop::collection::vec((sh.clone(), sh), n),
                    Just(closed),
                )
            }),
        ) {
            let bases: Vec<LambdaMu> = shapes.iter().map(|(l, m)| LambdaMu::new(*l, *m)).collect();
            if let Ok(s) = GammaSpline::new(&d, &spans, &r, &bases, closed) {
                prop_assert!(s.points.iter().all(|p| p.is_finite()));
                let c = s.piecewise();
                prop_assert!(c.segments.iter().all(|g| g.point(0.5).is_finite()));
            }
        }
    }

    /// de Boor's algorithm: the cubic B-spline on `d` with `knots` at u in [knots[k], knots[k+1]].
    fn de_boor(d: &[DVec3], knots: &[f64], k: usize, u: f64) -> DVec3 {
        let mut p: Vec<DVec3> = (0..4).map(|i| d[k - 3 + i]).collect();
        for r in 1..=3 {
            for j in (r..=3).rev() {
                let i = k - 3 + j;
                let a = (u - knots[i]) / (knots[i + 4 - r] - knots[i]);
                p[j] = (1.0 - a) * p[j - 1] + a * p[j];
            }
        }
        p[3]
    }

    #[test]
    fn uniform_closed_reduction_has_b_spline_bezier_points() {
        let d: Vec<DVec3> = (0..5)
            .map(|i| {
                let a = i as f64 * 1.3;
                DVec3::new(a.cos() * 3.0, a.sin() * 2.0, (i * i) as f64 * 0.1)
            })
            .collect();
        let n = d.len();
        let bases = vec![LambdaMu::new(0.0, 0.0); n];
        let s = GammaSpline::closed(&d, &vec![1.0; n], &vec![1.0; n], &bases).unwrap();
        for j in 0..n {
            let q = |i: usize| d[(j + i) % n];
            let expected = [
                (q(0) + 4.0 * q(1) + q(2)) / 6.0,
                (2.0 * q(1) + q(2)) / 3.0,
                (q(1) + 2.0 * q(2)) / 3.0,
                (q(1) + 4.0 * q(2) + q(3)) / 6.0,
            ];
            for (i, e) in expected.iter().enumerate() {
                assert!(
                    (s.points[3 * j + i] - *e).length() < 1e-14,
                    "b{}",
                    3 * j + i
                );
            }
        }
        assert_eq!(s.points[3 * n], s.points[0]);
    }

    #[test]
    fn one_segment_is_the_polygon() {
        let d = [DVec3::ZERO, DVec3::Y, DVec3::ONE, DVec3::X];
        let b = LambdaMu::new(0.5, -1.0);
        let s = GammaSpline::open(&d, &[2.0], &[], &[b]).unwrap();
        assert_eq!(s.points, d.to_vec());
        assert_eq!(s.piecewise().spans, vec![2.0]);
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let d: Vec<DVec3> = (0..5)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0))
            .collect();
        let b = LambdaMu::new(0.0, 0.0);
        let ok = GammaSpline::open(&d, &[1.0, 1.0], &[1.0], &[b, b]);
        assert!(ok.is_ok());
        let err = |spans: &[f64], r: &[f64], bases: &[LambdaMu]| {
            GammaSpline::open(&d, spans, r, bases).unwrap_err()
        };
        assert!(matches!(
            err(&[1.0], &[1.0], &[b, b]),
            CurveError::WrongLength {
                expected: 2,
                given: 1,
                ..
            }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[], &[b, b]),
            CurveError::WrongLength { .. }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[1.0], &[b]),
            CurveError::WrongLength { .. }
        ));
        assert_eq!(
            err(&[1.0, 0.0], &[1.0], &[b, b]).to_string(),
            "Δ1 = 0 must be a positive number"
        );
        assert!(matches!(
            err(&[1.0, -2.0], &[1.0], &[b, b]),
            CurveError::NotPositive { .. }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[0.0], &[b, b]),
            CurveError::NotPositive { .. }
        ));
        assert!(matches!(
            err(&[1.0, f64::NAN], &[1.0], &[b, b]),
            CurveError::NotFinite { index: 1, .. }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[f64::INFINITY], &[b, b]),
            CurveError::NotFinite { .. }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[1.0], &[b, LambdaMu::new(-3.5, 0.0)]),
            CurveError::ParamOutOfRange { .. }
        ));
        assert!(matches!(
            err(&[1.0, 1.0], &[1.0], &[b, LambdaMu::new(0.0, f64::NAN)]),
            CurveError::ParamOutOfRange { .. }
        ));
        // 3 + μ0 = 3 + λ1 = 0: no C¹ placement of the joint.
        let e = err(
            &[1.0, 1.0],
            &[1.0],
            &[LambdaMu::new(0.0, -3.0), LambdaMu::new(-3.0, 0.0)],
        );
        assert!(matches!(e, CurveError::ZeroDenominator { .. }), "{e}");
        // Only one of them: a singular but finite joint.
        let s = GammaSpline::open(&d, &[1.0, 1.0], &[1.0], &[b, LambdaMu::new(-3.0, 0.0)]).unwrap();
        assert_eq!(s.points[3], s.points[2]);
        assert!(matches!(
            GammaSpline::open(&d[..3], &[], &[], &[]),
            Err(CurveError::PointCount { given: 3, .. })
        ));
        assert!(matches!(
            GammaSpline::closed(&d[..2], &[1.0; 2], &[1.0; 2], &[b; 2]),
            Err(CurveError::PointCount { given: 2, .. })
        ));
        let mut nan = d.clone();
        nan[4].z = f64::NAN;
        assert!(matches!(
            GammaSpline::open(&nan, &[1.0, 1.0], &[1.0], &[b, b]),
            Err(CurveError::NotFinite { index: 4, .. })
        ));
    }

    #[test]
    fn degenerate_but_valid_inputs_give_finite_points() {
        let b = LambdaMu::new(0.0, 0.0);
        // Coincident points.
        let same = vec![DVec3::ONE; 6];
        let s = GammaSpline::open(&same, &[1.0; 3], &[1.0; 2], &[b; 3]).unwrap();
        assert!(s.points.iter().all(|p| *p == DVec3::ONE));
        // Extreme spacings and shape parameters.
        let d: Vec<DVec3> = (0..6)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0))
            .collect();
        for (spans, r) in [
            ([1e-300, 1.0, 1e300], [1.0, 1.0]),
            ([1.0, 1e-300, 1.0], [1e-300, 1e300]),
            ([f64::MAX, f64::MAX, f64::MAX], [1.0, 1.0]),
        ] {
            match GammaSpline::open(&d, &spans, &r, &[b; 3]) {
                Ok(s) => assert!(s.points.iter().all(|p| p.is_finite())),
                Err(e) => assert!(matches!(
                    e,
                    CurveError::NotFinite { .. } | CurveError::ZeroDenominator { .. }
                )),
            }
        }
    }
}
