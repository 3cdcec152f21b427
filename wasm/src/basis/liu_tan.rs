//! Liu–Tan blending functions with a local shape parameter λ (thesis 1.2.3, after its
//! reference \[17\]), in two forms, with s = 1 − u:
//!
//! ```text
//! cubic (LiuTanCubic)                 quartic (LiuTanQuartic), MATH.md's corrected b1
//! b0 = ½ (1 − λu) s²                  b0 = ½ (1 − λu) s³
//! b1 = ½ [1 + (2 + λ) u s]            b1 = ½ [1 + (3 + λ − 2λ u s) u s]
//! b2 = ½ (1 − λs) u²                  b2 = ½ (1 − λ + λu) u³ = ½ (1 − λs) u³
//! ```
//!
//! *Correction (MATH.md)*: the thesis prints the quartic middle function with "−2λu²" in
//! place of "−2λu(1−u)", which is not a partition of unity (the sum is
//! 1 + λu²(u−1)(2u−1): tested); it also calls both definitions "cubic".
//! *Partition of unity*: Σ b_i = 1 for every λ. *Symmetry*: b_i(u) = b_{2−i}(1 − u).
//!
//! *Ranges*: non-negative on [0, 1] exactly for
//! - cubic: λ ∈ [−6, 1] ([`CUBIC_SHARP_RANGE`]); b0, b2 need λ ≤ 1, and
//!   b1(½) = ½(1 + (2+λ)/4) ≥ 0 needs λ ≥ −6;
//! - quartic: λ ∈ [−7 − 2√10, 1] ≈ [−13.32456, 1] ([`QUARTIC_SHARP_RANGE`]): with x = u s ∈
//!   [0, ¼], 2b1 = 1 + (3+λ)x − 2λx²; for λ < −3 its minimum over x is
//!   1 + (3+λ)²/(8λ) at x = (3+λ)/(4λ) ∈ (0, ¼], ≥ 0 iff λ² + 14λ + 9 ≤ 0.
//!   (MATH.md writes the end as "7 − 2√10", which is ≈ +0.675; its decimal −13.3246 is right:
//!   the end is −7 − 2√10 — tested.)
//!
//! The thesis states −2 ≤ λ ≤ 1 for both ([`THESIS_RANGE`]): sufficient, not sharp.
//!
//! *Reductions*: cubic λ = 0 is the uniform quadratic B-spline basis
//! ½(1−u)², ½(1 + 2u − 2u²), ½u²; quartic(λ = 0) = cubic(λ = 1) = ½s³, ½(1 + 3us), ½u³.
//!
//! *Segments*: B-spline-like, 3 functions per segment; segment i is
//! P_i(u) = b0(u) d_i + b1(u) d_{i+1} + b2(u) d_{i+2} over three consecutive control points,
//! with its own λ_i. Its ends (derived from the formulas above; tested):
//!
//! ```text
//! cubic:   P(0) = (d_i + d_{i+1})/2,      P(1) = (d_{i+1} + d_{i+2})/2,
//!          P′(0) = (2+λ)/2 (d_{i+1} − d_i),  P′(1) = (2+λ)/2 (d_{i+2} − d_{i+1}),
//!          P″(0) = (1+2λ) d_i − (2+λ) d_{i+1} + (1−λ) d_{i+2}  (mirrored at u = 1)
//! quartic: P(0), P(1) as for the cubic,
//!          P′(0) = (3+λ)/2 (d_{i+1} − d_i),  P′(1) = (3+λ)/2 (d_{i+2} − d_{i+1}),
//!          P″(0) = 3(1+λ)(d_i − d_{i+1}),    P″(1) = 3(1+λ)(d_{i+2} − d_{i+1})
//! ```
//!
//! So consecutive segments meet at the midpoint of their shared leg with tangents along it,
//! scaled by (2+λ)/2 (cubic) or (3+λ)/2 (quartic): C¹ when λ_i = λ_{i+1}, G¹ whenever the two
//! factors are positive — e.g. on the thesis's range λ ≥ −2 (cubic λ = −2 makes the end
//! tangent vanish, λ < −2 reverses it, although the basis stays non-negative down to −6).
//! For the quartic, P″ at the ends is parallel to the leg, so the curvature vanishes at every
//! joint from both sides (λ ≠ −3): G² for any λ_i, λ_{i+1} (the thesis's G² claim).
//!
//! *Evaluation*: by the dense [`BernsteinForm`] computed once by `new` (cubic: degree 3,
//! quartic: degree 4; b1 = 1 − b0 − b2 row by row):
//!
//! ```text
//! cubic:   b0 = [1/2, (1−λ)/6, 0, 0]          b2 = [0, 0, (1−λ)/6, 1/2]
//!          b1 = [1/2, (5+λ)/6, (5+λ)/6, 1/2]
//! quartic: b0 = [1/2, (1−λ)/8, 0, 0, 0]       b2 = [0, 0, 0, (1−λ)/8, 1/2]
//!          b1 = [1/2, (7+λ)/8, 1, (7+λ)/8, 1/2]
//! ```

use super::form::BernsteinForm;
use super::Basis;

/// Sharp non-negativity range of λ for the cubic form.
pub const CUBIC_SHARP_RANGE: (f64, f64) = (-6.0, 1.0);

/// Sharp non-negativity range of λ for the quartic form: [−7 − 2√10, 1].
pub const QUARTIC_SHARP_RANGE: (f64, f64) = (-13.324_555_320_336_759, 1.0);

/// The range the thesis states for both forms (−2 ≤ λ ≤ 1; sufficient, not sharp).
pub const THESIS_RANGE: (f64, f64) = (-2.0, 1.0);

/// Number of functions (= control points) per segment.
pub const SEGMENT_POINTS: usize = 3;

/// The cubic Liu–Tan basis b0, b1, b2 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiuTanCubic {
    /// λ: pulls the segment towards its middle control point as it grows (range [−6, 1]).
    /// Build with [`LiuTanCubic::new`]: writing the field does not update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<3, 4>,
}

impl LiuTanCubic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let (e, m) = ((1.0 - lambda) / 6.0, (5.0 + lambda) / 6.0);
        let coef = [[0.5, e, 0.0, 0.0], [0.5, m, m, 0.5], [0.0, 0.0, e, 0.5]];
        Self {
            lambda,
            form: BernsteinForm::dense(coef),
        }
    }

    /// Values, first or second derivatives of b0, b1, b2 at u.
    pub fn eval3(&self, u: f64, order: usize) -> [f64; 3] {
        let mut out = [0.0; 3];
        self.form.eval_fixed::<3, 0>(u, order, &mut out);
        out
    }
}

impl Basis for LiuTanCubic {
    fn count(&self) -> usize {
        3
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval_fixed::<3, 0>(t, order, out);
    }
}

/// The quartic Liu–Tan basis b0, b1, b2 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiuTanQuartic {
    /// λ: pulls the segment towards its middle control point as it grows
    /// (range [−7 − 2√10, 1]). Build with [`LiuTanQuartic::new`]: writing the field does not
    /// update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<3, 5>,
}

impl LiuTanQuartic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let (e, m) = ((1.0 - lambda) / 8.0, (7.0 + lambda) / 8.0);
        let coef = [
            [0.5, e, 0.0, 0.0, 0.0],
            [0.5, m, 1.0, m, 0.5],
            [0.0, 0.0, 0.0, e, 0.5],
        ];
        Self {
            lambda,
            form: BernsteinForm::dense(coef),
        }
    }

    /// Values, first or second derivatives of b0, b1, b2 at u.
    pub fn eval3(&self, u: f64, order: usize) -> [f64; 3] {
        let mut out = [0.0; 3];
        self.form.eval_fixed::<4, 0>(u, order, &mut out);
        out
    }
}

impl Basis for LiuTanQuartic {
    fn count(&self) -> usize {
        3
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval_fixed::<4, 0>(t, order, out);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use glam::DVec3;
    use proptest::prelude::*;

    type Eval = Box<dyn Fn(f64, usize) -> [f64; 3]>;

    fn cubic(l: f64) -> Eval {
        Box::new(move |u, o| LiuTanCubic::new(l).eval3(u, o))
    }

    fn quartic(l: f64) -> Eval {
        Box::new(move |u, o| LiuTanQuartic::new(l).eval3(u, o))
    }

    fn both(l: f64) -> [(&'static str, Eval); 2] {
        [("cubic", cubic(l)), ("quartic", quartic(l))]
    }

    /// The thesis's formulas in expanded power form (quartic with the corrected b1), as an
    /// independent reference; `printed_b1` uses the thesis's literal "−2λu²".
    fn reference(quart: bool, printed_b1: bool, l: f64, u: f64) -> [f64; 3] {
        let s = 1.0 - u;
        if !quart {
            return [
                0.5 * (1.0 - (2.0 + l) * u + (1.0 + 2.0 * l) * u * u - l * u.powi(3)),
                0.5 * (1.0 + (2.0 + l) * u - (2.0 + l) * u * u),
                0.5 * ((1.0 - l) * u * u + l * u.powi(3)),
            ];
        }
        let w = if printed_b1 { u * u } else { u * s };
        [
            0.5 * (1.0 - l * u) * s.powi(3),
            0.5 * (1.0 + (3.0 + l - 2.0 * l * w) * u * s),
            0.5 * (1.0 - l + l * u) * u.powi(3),
        ]
    }

    fn grid_min(f: &Eval) -> f64 {
        grid_min_on(f, 20000)
    }

    /// The smallest value of any function over a grid of steps + 1 points of [0, 1].
    fn grid_min_on(f: &Eval, steps: usize) -> f64 {
        (0..=steps)
            .flat_map(|j| f(j as f64 / steps as f64, 0))
            .fold(f64::INFINITY, f64::min)
    }

    fn points() -> impl Strategy<Value = [DVec3; 3]> {
        prop::array::uniform3(prop::array::uniform3(-10.0..10.0f64))
            .prop_map(|a| a.map(DVec3::from_array))
    }

    fn segment(f: &Eval, d: &[DVec3; 3], u: f64, order: usize) -> DVec3 {
        let b = f(u, order);
        (0..3).map(|j| b[j] * d[j]).sum()
    }

    proptest! {
        #[test]
        fn matches_the_reference_forms(l in -20.0..20.0f64, u in 0.0..=1.0f64) {
            for (quart, f) in [(false, cubic(l)), (true, quartic(l))] {
                let (a, r) = (f(u, 0), reference(quart, false, l, u));
                for i in 0..3 {
                    prop_assert!((a[i] - r[i]).abs() < 1e-13 * (1.0 + r[i].abs()), "quartic={quart} b{i}");
                }
            }
        }

        #[test]
        fn segment_ends(l in -15.0..15.0f64, d in points()) {
            let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-11 * (1.0 + b.length());
            for (quart, f) in [(false, cubic(l)), (true, quartic(l))] {
                let k = if quart { (3.0 + l) / 2.0 } else { (2.0 + l) / 2.0 };
                prop_assert!(close(segment(&f, &d, 0.0, 0), (d[0] + d[1]) / 2.0));
                prop_assert!(close(segment(&f, &d, 1.0, 0), (d[1] + d[2]) / 2.0));
                prop_assert!(close(segment(&f, &d, 0.0, 1), k * (d[1] - d[0])));
                prop_assert!(close(segment(&f, &d, 1.0, 1), k * (d[2] - d[1])));
                let (p0, p1) = if quart {
                    (3.0 * (1.0 + l) * (d[0] - d[1]), 3.0 * (1.0 + l) * (d[2] - d[1]))
                } else {
                    (
                        (1.0 + 2.0 * l) * d[0] - (2.0 + l) * d[1] + (1.0 - l) * d[2],
                        (1.0 - l) * d[0] - (2.0 + l) * d[1] + (1.0 + 2.0 * l) * d[2],
                    )
                };
                prop_assert!(close(segment(&f, &d, 0.0, 2), p0), "quartic={quart}");
                prop_assert!(close(segment(&f, &d, 1.0, 2), p1), "quartic={quart}");
            }
        }

        #[test]
        fn quartic_joints_have_zero_curvature(l in -10.0..1.0f64, m in -10.0..1.0f64, d in prop::array::uniform4(prop::array::uniform3(-10.0..10.0f64))) {
            // Segment i on d0, d1, d2 with λ = l, segment i+1 on d1, d2, d3 with λ = m.
            let d = d.map(DVec3::from_array);
            prop_assume!((d[2] - d[1]).length() > 1e-3);
            let (f, g) = (quartic(l), quartic(m));
            let (a, b) = ([d[0], d[1], d[2]], [d[1], d[2], d[3]]);
            for (curve, pts, u) in [(&f, &a, 1.0), (&g, &b, 0.0)] {
                let (p1, p2) = (segment(curve, pts, u, 1), segment(curve, pts, u, 2));
                prop_assert!(p1.cross(p2).length() <= 1e-10 * (1.0 + p1.length() * p2.length()));
            }
            prop_assert!((segment(&f, &a, 1.0, 0) - segment(&g, &b, 0.0, 0)).length() < 1e-12);
        }
    }

    #[test]
    fn reductions() {
        for j in 0..=50 {
            let u = j as f64 / 50.0;
            let s = 1.0 - u;
            // Cubic λ = 0: the uniform quadratic B-spline.
            let q = [
                0.5 * s * s,
                0.5 * (1.0 + 2.0 * u - 2.0 * u * u),
                0.5 * u * u,
            ];
            let c0 = LiuTanCubic::new(0.0).eval3(u, 0);
            // Quartic λ = 0 equals cubic λ = 1, values and derivatives.
            for order in 0..=2 {
                let (a, b) = (
                    LiuTanQuartic::new(0.0).eval3(u, order),
                    LiuTanCubic::new(1.0).eval3(u, order),
                );
                for i in 0..3 {
                    assert!((a[i] - b[i]).abs() < 1e-14, "order {order} b{i}");
                }
            }
            for i in 0..3 {
                assert!((c0[i] - q[i]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn printed_quartic_middle_function_is_not_a_partition_of_unity() {
        let (l, u) = (1.0, 0.25);
        let sum: f64 = reference(true, true, l, u).iter().sum();
        // 1 + λu²(u−1)(2u−1) = 1 + (1/16)·(−3/4)·(−1/2).
        assert!((sum - (1.0 + 3.0 / 128.0)).abs() < 1e-15, "{sum}");
    }

    #[test]
    fn quartic_lower_end_is_minus_seven_minus_two_sqrt_ten() {
        let lo = QUARTIC_SHARP_RANGE.0;
        assert!((lo - (-7.0 - 2.0 * 10f64.sqrt())).abs() < 1e-14);
        // λ² + 14λ + 9 = 0 there.
        assert!((lo * lo + 14.0 * lo + 9.0).abs() < 1e-12);
        // MATH.md's symbolic "7 − 2√10" ≈ 0.675 cannot be the lower end: λ = 0 (the
        // quartic reduces to a non-negative basis) lies below it.
        assert!(7.0 - 2.0 * 10f64.sqrt() > 0.0);
        assert!(grid_min(&quartic(0.0)) >= 0.0);
        // At the end the minimum of b1 is 0, attained at u s = (3+λ)/(4λ).
        let x = (3.0 + lo) / (4.0 * lo);
        let u = 0.5 - (0.25 - x).sqrt();
        assert!(LiuTanQuartic::new(lo).eval3(u, 0)[1].abs() < 1e-14);
    }

    #[test]
    fn thesis_range_is_sufficient_not_sharp() {
        let (lo, hi) = THESIS_RANGE;
        for k in 0..=30 {
            let l = lo + (hi - lo) * k as f64 / 30.0;
            for (name, f) in both(l) {
                assert!(grid_min(&f) >= -1e-15, "{name} at {l}");
            }
        }
        assert!(CUBIC_SHARP_RANGE.0 < lo && QUARTIC_SHARP_RANGE.0 < lo);
        assert!(grid_min(&cubic(-5.0)) >= 0.0 && grid_min(&quartic(-13.0)) >= 0.0);
    }
}
