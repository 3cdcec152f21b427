//! Xu–Wang blending functions with a local shape parameter λ (thesis 1.2.4, after its
//! reference \[18\]), in a cubic and a quartic form (MATH.md's corrections applied):
//!
//! ```text
//! cubic (XuWangCubic)
//! b0 = (1 − λt)(1 − t)²/6
//! b1 = [4 − (7 − λ)t² + (4 − λ)t³]/6
//! b2 = [1 + (2 + λ)t + (5 − 2λ)t² − (4 − λ)t³]/6
//! b3 = [1 − λ(1 − t)] t²/6
//!
//! quartic (XuWangQuartic)
//! b0 = (1 − λt)(1 − t)³/6
//! b1 = [4 − 6t² + (3 + λ)t³ − λt⁴]/6
//! b2 = [1 + (3 + λ)t + 3(1 − λ)t² − 3(1 − λ)t³ − λt⁴]/6
//! b3 = [1 − λ(1 − t)] t³/6
//! ```
//!
//! *Corrections (MATH.md)*: the thesis prints the cubic b0 as (1 − λ)(1 − t)²/6, which is not
//! a partition of unity (the sum is 1 − λ(1−t)³/6: tested); the quartic's last function is
//! printed b₃³ and is b₃⁴.
//! *Partition of unity*: Σ b_i = 1 for every λ. *Symmetry*: b_i(t) = b_{3−i}(1 − t).
//!
//! *Evaluation*: by the dense [`BernsteinForm`] (cubic: degree 3, quartic: degree 4) computed
//! once by `new`, s = 1 − t, a sum of factored terms t^a s^b — the printed power forms are
//! tested against it:
//!
//! ```text
//! cubic:   6b0 = s³ + (1−λ) t s²             6b3 = (1−λ) t² s + t³
//!          6b1 = 4s³ + 12 t s² + (5+λ) t² s + t³
//!          6b2 = s³ + (5+λ) t s² + 12 t² s + 4t³
//! quartic: 6b0 = s⁴ + (1−λ) t s³             6b3 = (1−λ) t³ s + t⁴
//!          6b1 = 4s⁴ + 16 t s³ + 18 t² s² + (7+λ) t³ s + t⁴
//!          6b2 = s⁴ + (7+λ) t s³ + 18 t² s² + 16 t³ s + 4t⁴
//! ```
//!
//! *Ranges*: non-negative on [0, 1] exactly for
//! - cubic: λ ∈ [−2 − 6√3 cos(π/18), 1] ≈ [−12.23442, 1] ([`CUBIC_SHARP_RANGE`]). b0, b3 need
//!   λ ≤ 1; for λ < −2, 6b1 = 4 − a t² + c t³ (a = 7−λ, c = 4−λ) has its minimum
//!   4 − 4a³/(27c²) at t = 2a/(3c) ∈ (0, 1), ≥ 0 iff (7−λ)³ ≤ 27(4−λ)², i.e. iff λ is at
//!   least the root −2 − 6√3 cos(π/18) of λ³ + 6λ² − 69λ + 89 (b2 is b1 mirrored);
//! - quartic: λ ∈ [−16.27197, 1] ([`QUARTIC_SHARP_RANGE`]). 6b1 = 4 − 6t² + 3t³ + λt³(1−t),
//!   so the end is −min_t (4 − 6t² + 3t³)/(t³(1−t)), attained at the root
//!   t* ≈ 0.833042 of 3t⁴ − 12t³ + 6t² + 16t − 12; it is the smallest root of
//!   27λ⁴ + 484λ³ + 666λ² − 972λ + 243, a factor of the discriminant of 6b1 in t.
//!
//! The thesis states −2 ≤ λ ≤ 1 for both ([`THESIS_RANGE`]): sufficient, not sharp
//! (MATH.md's [−12.2344, 1] and [−16.2720, 1] agree with the above).
//!
//! *Reductions*: cubic λ = 1 and quartic λ = 0 are both the uniform cubic B-spline basis
//! s³/6, (4 − 6t² + 3t³)/6, (1 + 3t + 3t² − 3t³)/6, t³/6.
//!
//! *Segments*: B-spline-like, 4 functions per segment; segment i is
//! P_i(t) = Σ_{j=0}^{3} b_j(t) d_{i+j} over four consecutive control points, with its own λ_i.
//! Its ends (derived from the formulas above; tested):
//!
//! ```text
//! both:    P(0) = (d_i + 4d_{i+1} + d_{i+2})/6,   P(1) = (d_{i+1} + 4d_{i+2} + d_{i+3})/6
//! cubic:   P′(0) = (2+λ)/6 (d_{i+2} − d_i),       P′(1) = (2+λ)/6 (d_{i+3} − d_{i+1})
//!          P″(0) = [(1+2λ)d_i − (7−λ)d_{i+1} + (5−2λ)d_{i+2} + (1−λ)d_{i+3}]/3
//!          P″(1) = [(1−λ)d_i + (5−2λ)d_{i+1} − (7−λ)d_{i+2} + (1+2λ)d_{i+3}]/3
//! quartic: P′(0) = (3+λ)/6 (d_{i+2} − d_i),       P′(1) = (3+λ)/6 (d_{i+3} − d_{i+1})
//!          P″(0) = (1+λ)d_i − 2d_{i+1} + (1−λ)d_{i+2}
//!          P″(1) = (1−λ)d_{i+1} − 2d_{i+2} + (1+λ)d_{i+3}
//! ```
//!
//! So consecutive segments join C¹ when λ_i = λ_{i+1}, and G¹ whenever the tangent factors
//! (2+λ)/6 (cubic) or (3+λ)/6 (quartic) of both are positive — e.g. on the thesis's range
//! λ ≥ −2 (cubic λ = −2 makes the end tangent vanish, λ < −2 reverses it). With a common λ
//! the second derivatives jump, P_i″(1) − P_{i+1}″(0), by
//! (1−λ)/3 (d_i + 4d_{i+1} − 4d_{i+3} − d_{i+4}) for the cubic (C² only at λ = 1), and by
//! 2λ(d_{i+3} − d_{i+1}), a multiple of the tangent, for the quartic: G² for every common λ
//! (C² at λ = 0).

use super::form::BernsteinForm;
use super::Basis;

/// Sharp non-negativity range of λ for the cubic form: [−2 − 6√3 cos(π/18), 1].
pub const CUBIC_SHARP_RANGE: (f64, f64) = (-12.234_422_383_429_319, 1.0);

/// Sharp non-negativity range of λ for the quartic form (lower end: the smallest root of
/// 27λ⁴ + 484λ³ + 666λ² − 972λ + 243).
pub const QUARTIC_SHARP_RANGE: (f64, f64) = (-16.271_974_849_819_54, 1.0);

/// The range the thesis states for both forms (−2 ≤ λ ≤ 1; sufficient, not sharp).
pub const THESIS_RANGE: (f64, f64) = (-2.0, 1.0);

/// Number of functions (= control points) per segment.
pub const SEGMENT_POINTS: usize = 4;

/// The cubic Xu–Wang basis b0..b3 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct XuWangCubic {
    /// λ: λ = 1 is the uniform cubic B-spline (range [−12.23442, 1]). Build with
    /// [`XuWangCubic::new`]: writing the field does not update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<4, 4>,
}

impl XuWangCubic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let coef = six_times_cubic(lambda).map(|row| row.map(|c| c / 6.0));
        Self {
            lambda,
            form: BernsteinForm::dense(coef),
        }
    }

    /// Six times the cubic Bernstein coefficients of b0..b3 (module doc).
    pub fn bernstein_coefficients(&self) -> [[f64; 4]; 4] {
        six_times_cubic(self.lambda)
    }

    /// Values, first or second derivatives of b0..b3 at t.
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        let mut out = [0.0; 4];
        self.form.eval_fixed::<3, 0>(t, order, &mut out);
        out
    }
}

/// Six times the Bernstein coefficients of degree 3 (module doc).
fn six_times_cubic(lambda: f64) -> [[f64; 4]; 4] {
    let l = lambda;
    let (e, m) = ((1.0 - l) / 3.0, (5.0 + l) / 3.0);
    [
        [1.0, e, 0.0, 0.0],
        [4.0, 4.0, m, 1.0],
        [1.0, m, 4.0, 4.0],
        [0.0, 0.0, e, 1.0],
    ]
}

impl Basis for XuWangCubic {
    fn count(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval_fixed::<3, 0>(t, order, out);
    }
}

/// The quartic Xu–Wang basis b0..b3 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct XuWangQuartic {
    /// λ: λ = 0 is the uniform cubic B-spline (range [−16.27197, 1]). Build with
    /// [`XuWangQuartic::new`]: writing the field does not update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<4, 5>,
}

impl XuWangQuartic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let coef = six_times_quartic(lambda).map(|row| row.map(|c| c / 6.0));
        Self {
            lambda,
            form: BernsteinForm::dense(coef),
        }
    }

    /// Six times the quartic Bernstein coefficients of b0..b3 (module doc).
    pub fn bernstein_coefficients(&self) -> [[f64; 5]; 4] {
        six_times_quartic(self.lambda)
    }

    /// Values, first or second derivatives of b0..b3 at t.
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        let mut out = [0.0; 4];
        self.form.eval_fixed::<4, 0>(t, order, &mut out);
        out
    }
}

/// Six times the Bernstein coefficients of degree 4 (module doc).
fn six_times_quartic(lambda: f64) -> [[f64; 5]; 4] {
    let l = lambda;
    let (e, m) = ((1.0 - l) / 4.0, (7.0 + l) / 4.0);
    [
        [1.0, e, 0.0, 0.0, 0.0],
        [4.0, 4.0, 3.0, m, 1.0],
        [1.0, m, 3.0, 4.0, 4.0],
        [0.0, 0.0, 0.0, e, 1.0],
    ]
}

impl Basis for XuWangQuartic {
    fn count(&self) -> usize {
        4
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
    use std::f64::consts::PI;

    type Eval = Box<dyn Fn(f64, usize) -> [f64; 4]>;

    fn cubic(l: f64) -> Eval {
        Box::new(move |t, o| XuWangCubic::new(l).eval4(t, o))
    }

    fn quartic(l: f64) -> Eval {
        Box::new(move |t, o| XuWangQuartic::new(l).eval4(t, o))
    }

    fn both(l: f64) -> [(&'static str, Eval); 2] {
        [("cubic", cubic(l)), ("quartic", quartic(l))]
    }

    /// The thesis's printed formulas (cubic b0 corrected unless `printed_b0`), values and
    /// derivatives of the power forms, as an independent reference.
    fn reference(quart: bool, printed_b0: bool, l: f64, t: f64, order: usize) -> [f64; 4] {
        // Power coefficients a_k of 6b_i.
        let rows: [[f64; 5]; 4] = if quart {
            [
                [1.0, -(3.0 + l), 3.0 + 3.0 * l, -(1.0 + 3.0 * l), l],
                [4.0, 0.0, -6.0, 3.0 + l, -l],
                [1.0, 3.0 + l, 3.0 * (1.0 - l), -3.0 * (1.0 - l), -l],
                [0.0, 0.0, 0.0, 1.0 - l, l],
            ]
        } else {
            let b0 = if printed_b0 {
                // (1 − λ)(1 − t)²
                [1.0 - l, -2.0 * (1.0 - l), 1.0 - l, 0.0, 0.0]
            } else {
                // (1 − λt)(1 − t)²
                [1.0, -(2.0 + l), 1.0 + 2.0 * l, -l, 0.0]
            };
            [
                b0,
                [4.0, 0.0, -(7.0 - l), 4.0 - l, 0.0],
                [1.0, 2.0 + l, 5.0 - 2.0 * l, -(4.0 - l), 0.0],
                [0.0, 0.0, 1.0 - l, l, 0.0],
            ]
        };
        rows.map(|a| {
            (order..5)
                .map(|k| {
                    let falling: f64 = (0..order).map(|r| (k - r) as f64).product();
                    a[k] * falling * t.powi((k - order) as i32)
                })
                .sum::<f64>()
                / 6.0
        })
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

    fn points<const K: usize>() -> impl Strategy<Value = [DVec3; K]> {
        prop::array::uniform::<_, K>(prop::array::uniform3(-10.0..10.0f64))
            .prop_map(|a| a.map(DVec3::from_array))
    }

    fn segment(f: &Eval, d: &[DVec3], t: f64, order: usize) -> DVec3 {
        let b = f(t, order);
        (0..4).map(|j| b[j] * d[j]).sum()
    }

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-11 * (1.0 + b.length())
    }

    proptest! {
        #[test]
        fn matches_the_printed_power_forms(l in -20.0..20.0f64, t in 0.0..=1.0f64) {
            for (quart, f) in [(false, cubic(l)), (true, quartic(l))] {
                for order in 0..=2 {
                    let (a, r) = (f(t, order), reference(quart, false, l, t, order));
                    for i in 0..4 {
                        prop_assert!((a[i] - r[i]).abs() < 1e-12 * (1.0 + r[i].abs()), "quartic={quart} b{i} order {order}: {} vs {}", a[i], r[i]);
                    }
                }
            }
        }

        #[test]
        fn segment_ends(l in -15.0..15.0f64, d in points::<4>()) {
            for (quart, f) in [(false, cubic(l)), (true, quartic(l))] {
                prop_assert!(close(segment(&f, &d, 0.0, 0), (d[0] + 4.0 * d[1] + d[2]) / 6.0));
                prop_assert!(close(segment(&f, &d, 1.0, 0), (d[1] + 4.0 * d[2] + d[3]) / 6.0));
                let k = if quart { (3.0 + l) / 6.0 } else { (2.0 + l) / 6.0 };
                prop_assert!(close(segment(&f, &d, 0.0, 1), k * (d[2] - d[0])));
                prop_assert!(close(segment(&f, &d, 1.0, 1), k * (d[3] - d[1])));
                let (p0, p1) = if quart {
                    (
                        (1.0 + l) * d[0] - 2.0 * d[1] + (1.0 - l) * d[2],
                        (1.0 - l) * d[1] - 2.0 * d[2] + (1.0 + l) * d[3],
                    )
                } else {
                    (
                        ((1.0 + 2.0 * l) * d[0] - (7.0 - l) * d[1] + (5.0 - 2.0 * l) * d[2] + (1.0 - l) * d[3]) / 3.0,
                        ((1.0 - l) * d[0] + (5.0 - 2.0 * l) * d[1] - (7.0 - l) * d[2] + (1.0 + 2.0 * l) * d[3]) / 3.0,
                    )
                };
                prop_assert!(close(segment(&f, &d, 0.0, 2), p0), "quartic={quart}");
                prop_assert!(close(segment(&f, &d, 1.0, 2), p1), "quartic={quart}");
            }
        }

        #[test]
        fn joints_with_a_common_lambda(l in -10.0..1.0f64, d in points::<5>()) {
            // Segment i on d0..d3, segment i+1 on d1..d4, same λ.
            let (a, b) = (&d[0..4], &d[1..5]);
            for (quart, f) in [(false, cubic(l)), (true, quartic(l))] {
                prop_assert!(close(segment(&f, a, 1.0, 0), segment(&f, b, 0.0, 0)));
                let (t0, t1) = (segment(&f, a, 1.0, 1), segment(&f, b, 0.0, 1));
                prop_assert!(close(t0, t1));
                let jump = segment(&f, a, 1.0, 2) - segment(&f, b, 0.0, 2);
                let expected = if quart {
                    2.0 * l * (d[3] - d[1])
                } else {
                    (1.0 - l) / 3.0 * (d[0] + 4.0 * d[1] - 4.0 * d[3] - d[4])
                };
                prop_assert!(close(jump, expected), "quartic={quart}");
            }
        }
    }

    #[test]
    fn reductions_to_the_uniform_cubic_b_spline() {
        for j in 0..=50 {
            let t = j as f64 / 50.0;
            let n = [
                (1.0 - t).powi(3) / 6.0,
                (4.0 - 6.0 * t * t + 3.0 * t.powi(3)) / 6.0,
                (1.0 + 3.0 * t + 3.0 * t * t - 3.0 * t.powi(3)) / 6.0,
                t.powi(3) / 6.0,
            ];
            let (c, q) = (
                XuWangCubic::new(1.0).eval4(t, 0),
                XuWangQuartic::new(0.0).eval4(t, 0),
            );
            for i in 0..4 {
                assert!((c[i] - n[i]).abs() < 1e-15, "cubic λ = 1, b{i}");
                assert!((q[i] - n[i]).abs() < 1e-15, "quartic λ = 0, b{i}");
            }
        }
    }

    #[test]
    fn printed_cubic_b0_is_not_a_partition_of_unity() {
        let (l, t) = (1.0, 0.0);
        let sum: f64 = reference(false, true, l, t, 0).iter().sum();
        // 1 − λ(1 − t)³/6.
        assert!((sum - (1.0 - 1.0 / 6.0)).abs() < 1e-15, "{sum}");
    }

    #[test]
    fn cubic_lower_end() {
        let lo = CUBIC_SHARP_RANGE.0;
        assert!((lo - (-2.0 - 6.0 * 3f64.sqrt() * (PI / 18.0).cos())).abs() < 1e-14);
        assert!((lo.powi(3) + 6.0 * lo * lo - 69.0 * lo + 89.0).abs() < 1e-11);
        // The minimum of b1 is 0 there, at t = 2(7−λ)/(3(4−λ)).
        let t = 2.0 * (7.0 - lo) / (3.0 * (4.0 - lo));
        assert!(XuWangCubic::new(lo).eval4(t, 0)[1].abs() < 1e-15);
        assert!(XuWangCubic::new(lo).eval4(t, 1)[1].abs() < 1e-14);
    }

    #[test]
    fn quartic_lower_end() {
        let lo = QUARTIC_SHARP_RANGE.0;
        let p = 27.0 * lo.powi(4) + 484.0 * lo.powi(3) + 666.0 * lo * lo - 972.0 * lo + 243.0;
        assert!(p.abs() < 1e-9 * 27.0 * lo.powi(4), "{p}");
        // The minimum of b1 is 0 there, at the root t* of 3t⁴ − 12t³ + 6t² + 16t − 12.
        let t: f64 = 0.833_042_080_828_745_6;
        assert!((3.0 * t.powi(4) - 12.0 * t.powi(3) + 6.0 * t * t + 16.0 * t - 12.0).abs() < 1e-14);
        assert!(XuWangQuartic::new(lo).eval4(t, 0)[1].abs() < 1e-15);
        assert!(XuWangQuartic::new(lo).eval4(t, 1)[1].abs() < 1e-14);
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
        assert!(grid_min(&cubic(-12.0)) >= 0.0 && grid_min(&quartic(-16.0)) >= 0.0);
    }
}
