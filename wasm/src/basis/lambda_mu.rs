//! The cubic λμ-B basis (thesis 1.1, after its reference [14]).
//!
//! ```text
//! b0 = (1 − λt)(1 − t)³          b1 = (3 + λ − λt)(1 − t)² t
//! b2 = (3 + μt)(1 − t) t²        b3 = (1 − μ + μt) t³
//! ```
//!
//! *Range*: non-negative on [0, 1] exactly for λ, μ ∈ [−3, 1] (MATH.md, chapter 1 bases);
//! the functions sum to 1 for every λ, μ.
//! *Reduction*: λ = μ = 0 gives the cubic Bernstein basis.
//! *Symmetry*: for λ = μ, b_i(t) = b_{3−i}(1 − t).
//! *Ends*: a curve Σ P_i b_i has P′(0) = (3+λ)(P1−P0), P′(1) = (3+μ)(P3−P2),
//! P″(0) = 6[(P2−P1) − (1+λ)(P1−P0)], P″(1) = 6[(1+μ)(P3−P2) − (P2−P1)] (eq. 2-6).
//!
//! It is the generalized Bernstein basis of degree 3 (3.1.1) with λ1 = λ, λ2 = 0, λ3 = μ;
//! the derivatives below are written out by hand and tested against that identity.
//!
//! The values are written once, in [`values`], for any [`Lanes`]: one f64 (the basis's
//! [`LambdaMu::eval4`]) or two in a wasm `simd128` register — the curve-sampling kernel
//! [`sample_curve`] the viewer's lean path runs. Both do the same IEEE operations in the same
//! order, so the kernel's points equal Σ P_i b_i(t) from [`LambdaMu::eval4`] bit for bit.

use core::ops::Range;

use glam::DVec3;

use super::Basis;
use crate::sphere::lanes::{Lanes, Register};

/// b0..b3 at t (lane by lane), in the factored form of the module doc:
/// b0 = (1 − λt)·s³, b1 = (3 + λs)·s²t, b2 = (3 + μt)·st², b3 = (1 − μs)·t³, s = 1 − t.
/// The linear factors are written so that b0(0) and b3(1) are exactly 1 (1 − μ + μt would
/// round to 0.9999999999999998 at t = 1), and the curve interpolates its end points exactly.
#[inline(always)]
pub fn values<L: Lanes>(lambda: L, mu: L, t: L) -> [L; 4] {
    let (one, three) = (L::splat(1.0), L::splat(3.0));
    let s = one - t;
    [
        (one - lambda * t) * (s * s * s),
        (three + lambda * s) * (s * s * t),
        (three + mu * t) * (s * t * t),
        (one - mu * s) * (t * t * t),
    ]
}

/// The points Σ_i P_i b_i(t) of the λμ-B curve on `p` (4 points) at t = i·`step` into `out`
/// (x, y, z per point): [`values`] with the control points hoisted, two parameters per step
/// in a `simd128` register when the crate is built with it, the odd last one (and every one
/// without SIMD) on one lane. The sums run in index order, as in [`super::combine`].
pub fn sample_curve(lambda: f64, mu: f64, p: &[DVec3], step: f64, out: &mut [f64]) {
    let n = out.len() / 3;
    let wide = n / Register::LANES * Register::LANES;
    sample_range::<Register>(lambda, mu, p, step, 0..wide, out);
    sample_range::<f64>(lambda, mu, p, step, wide..n, out);
}

/// [`sample_curve`] for the points `range` (its length a multiple of `L::LANES`).
#[inline(always)]
fn sample_range<L: Lanes>(
    lambda: f64,
    mu: f64,
    p: &[DVec3],
    step: f64,
    range: Range<usize>,
    out: &mut [f64],
) {
    let (l, m) = (L::splat(lambda), L::splat(mu));
    let coords = |f: fn(&DVec3) -> f64| [0, 1, 2, 3].map(|i| L::splat(f(&p[i])));
    let (px, py, pz) = (coords(|q| q.x), coords(|q| q.y), coords(|q| q.z));
    let block = &mut out[3 * range.start..3 * range.end];
    for (j, o) in block.chunks_exact_mut(3 * L::LANES).enumerate() {
        let i = range.start + j * L::LANES;
        let b = values(l, m, L::from_fn(|k| (i + k) as f64 * step));
        let dot = |q: &[L; 4]| b[0] * q[0] + b[1] * q[1] + b[2] * q[2] + b[3] * q[3];
        let (x, y, z) = (dot(&px), dot(&py), dot(&pz));
        for (k, xyz) in o.chunks_exact_mut(3).enumerate() {
            xyz.copy_from_slice(&[x.lane(k), y.lane(k), z.lane(k)]);
        }
    }
}

/// The cubic λμ-B basis with its two shape parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LambdaMu {
    /// λ: pulls the curve towards P1 as it grows (non-negative range [−3, 1]).
    pub lambda: f64,
    /// μ: pulls the curve towards P2 as it grows (non-negative range [−3, 1]).
    pub mu: f64,
}

impl LambdaMu {
    /// The basis for the given λ, μ (any finite values; see the module doc for ranges).
    pub fn new(lambda: f64, mu: f64) -> Self {
        Self { lambda, mu }
    }

    /// Values, first or second derivatives of b0..b3 at t (product rule on the factored form).
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        let (l, m) = (self.lambda, self.mu);
        if order == 0 {
            return values(l, m, t);
        }
        let s = 1.0 - t;
        // Each function is e(t)·g(t) with e linear: (e g)' = e' g + e g', (e g)'' = 2e' g' + e g''.
        // e is written so that e(0) of b0 and e(1) of b3 are exactly 1: the curve interpolates
        // its end points exactly (1 − μ + μt would round to 0.9999999999999998 at t = 1).
        let e = [1.0 - l * t, 3.0 + l * s, 3.0 + m * t, 1.0 - m * s];
        let de = [-l, -l, m, m];
        let g = [s * s * s, s * s * t, s * t * t, t * t * t];
        let dg = [
            -3.0 * s * s,
            s * (1.0 - 3.0 * t),
            t * (2.0 - 3.0 * t),
            3.0 * t * t,
        ];
        let ddg = [6.0 * s, 6.0 * t - 4.0, 2.0 - 6.0 * t, 6.0 * t];
        let mut out = [0.0; 4];
        for i in 0..4 {
            out[i] = match order {
                1 => de[i] * g[i] + e[i] * dg[i],
                2 => 2.0 * de[i] * dg[i] + e[i] * ddg[i],
                _ => 0.0,
            };
        }
        out
    }
}

impl Basis for LambdaMu {
    fn count(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..4].copy_from_slice(&self.eval4(t, order));
    }

    fn sample_curve(&self, points: &[DVec3], step: f64, out: &mut [f64]) -> bool {
        sample_curve(self.lambda, self.mu, points, step, out);
        true
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::bernstein::bernstein;
    use crate::basis::GenBernstein;
    use proptest::prelude::*;

    fn in_range() -> impl Strategy<Value = f64> {
        -3.0..=1.0f64
    }

    proptest! {
        #[test]
        fn partition_of_unity_for_any_parameters(l in -20.0..20.0f64, m in -20.0..20.0f64, t in 0.0..=1.0f64) {
            let b = LambdaMu::new(l, m);
            prop_assert!((b.eval4(t, 0).iter().sum::<f64>() - 1.0).abs() < 1e-12);
            prop_assert!(b.eval4(t, 1).iter().sum::<f64>().abs() < 1e-10);
            prop_assert!(b.eval4(t, 2).iter().sum::<f64>().abs() < 1e-10);
        }

        #[test]
        fn non_negative_in_range(l in in_range(), m in in_range(), t in 0.0..=1.0f64) {
            for v in LambdaMu::new(l, m).eval4(t, 0) {
                prop_assert!(v >= -1e-15, "value {v}");
            }
        }

        #[test]
        fn derivatives_match_central_differences(l in -6.0..6.0f64, m in -6.0..6.0f64, t in 0.01..0.99f64) {
            let b = LambdaMu::new(l, m);
            let h = 1e-5;
            for order in 1..=2 {
                let num: Vec<f64> = (0..4).map(|i| (b.eval4(t + h, order - 1)[i] - b.eval4(t - h, order - 1)[i]) / (2.0 * h)).collect();
                let exact = b.eval4(t, order);
                for i in 0..4 {
                    prop_assert!((num[i] - exact[i]).abs() < 1e-6 * (1.0 + exact[i].abs()), "order {order} b{i}: {} vs {}", num[i], exact[i]);
                }
            }
        }

        #[test]
        fn quasi_symmetry_when_lambda_equals_mu(l in in_range(), t in 0.0..=1.0f64) {
            let b = LambdaMu::new(l, l);
            let (a, r) = (b.eval4(t, 0), b.eval4(1.0 - t, 0));
            for i in 0..4 {
                prop_assert!((a[i] - r[3 - i]).abs() < 1e-14);
            }
        }

        #[test]
        fn is_generalized_bernstein_with_zero_middle_parameter(l in -6.0..6.0f64, m in -6.0..6.0f64, t in 0.0..=1.0f64) {
            let a = LambdaMu::new(l, m);
            let g = GenBernstein::new(3, &[l, 0.0, m]);
            for order in 0..=2 {
                let (x, y) = (a.eval4(t, order), g.eval_array(t, order));
                for i in 0..4 {
                    prop_assert!((x[i] - y[i]).abs() < 1e-11 * (1.0 + x[i].abs()));
                }
            }
        }
    }

    proptest! {
        /// λ = μ = 0: the cubic Bernstein basis, and on random points the ordinary cubic
        /// Bézier curve (de Casteljau), at any t.
        #[test]
        fn zero_parameters_give_bernstein(
            t in 0.0..=1.0f64,
            pts in prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64), 4),
        ) {
            let v = LambdaMu::new(0.0, 0.0).eval4(t, 0);
            for (i, vi) in v.iter().enumerate() {
                prop_assert!((vi - bernstein(3, i as i64, t)).abs() < 1e-15, "b{i}");
            }
            let pts: Vec<glam::DVec3> = pts.iter().map(|&(x, y, z)| glam::DVec3::new(x, y, z)).collect();
            let sum: glam::DVec3 = pts.iter().zip(&v).map(|(p, w)| *p * *w).sum();
            let reference = crate::curve::degree_elevation::de_casteljau(&pts, t);
            prop_assert!((sum - reference).length() < 1e-13, "{sum} vs {reference}");
        }
    }

    proptest! {
        #[test]
        fn end_values_are_exact(l in -7.0..5.0f64, m in -7.0..5.0f64) {
            let b = LambdaMu::new(l, m);
            prop_assert_eq!(b.eval4(0.0, 0), [1.0, 0.0, 0.0, 0.0]);
            prop_assert_eq!(b.eval4(1.0, 0), [0.0, 0.0, 0.0, 1.0]);
        }
    }

    /// The sampling kernel: the end points exactly, the points of Σ P_i b_i(t) from
    /// [`LambdaMu::eval4`] exactly (same operations, same order), and at λ = μ = 0 the
    /// ordinary cubic Bézier curve (de Casteljau).
    #[test]
    fn sampling_kernel_is_the_curve() {
        let p = [
            glam::DVec3::new(-3.0, -1.0, 0.2),
            glam::DVec3::new(-2.0, 2.0, 1.5),
            glam::DVec3::new(2.0, 2.4, -1.5),
            glam::DVec3::new(3.0, -1.0, 1.0),
        ];
        for (l, m) in [(0.0, 0.0), (1.0, -2.0), (3.0, -6.5), (-3.0, 5.0)] {
            for n in [2usize, 3, 101] {
                let step = 1.0 / (n - 1) as f64;
                let mut out = vec![0.0; 3 * n];
                sample_curve(l, m, &p, step, &mut out);
                assert_eq!(&out[..3], &p[0].to_array());
                assert_eq!(&out[3 * n - 3..], &p[3].to_array());
                let b = LambdaMu::new(l, m);
                for (i, o) in out.chunks_exact(3).enumerate() {
                    let t = i as f64 * step;
                    let q = crate::basis::combine(&p, &b.eval4(t, 0));
                    assert_eq!(o, &q.to_array(), "λ {l} μ {m} t {t}");
                    if l == 0.0 && m == 0.0 {
                        let r = crate::curve::degree_elevation::de_casteljau(&p, t);
                        assert!((q - r).length() < 1e-14, "{q} vs {r}");
                    }
                }
            }
        }
    }

    #[test]
    fn negative_outside_range() {
        // λ = 3 (plotted in the thesis's figure 2-6) makes b0 negative near t = 1/2:
        // b0(0.5) = (1 − 1.5)·0.125 < 0. This is why the UI warns outside [−3, 1].
        assert!(LambdaMu::new(3.0, 0.0).eval4(0.5, 0)[0] < 0.0);
        assert!(LambdaMu::new(-3.5, 0.0).eval4(0.05, 0)[1] < 0.0);
    }
}
