//! The cubic λμ-B basis (thesis 1.1, after its reference \[14\]).
//!
//! ```text
//! b0 = (1 − λt)(1 − t)³          b1 = (3 + λ − λt)(1 − t)² t
//! b2 = (3 + μt)(1 − t) t²        b3 = (1 − μ + μt) t³
//! ```
//!
//! *Range*: non-negative on [0, 1] exactly for λ, μ ∈ [−3, 1] (MATH.md, chapter 1 bases);
//! the functions sum to 1 for every λ, μ.
//! *Reduction*: λ = μ = 0 gives the cubic Bernstein basis.
//! *Symmetry*: b_i(t; λ, μ) = b_{3−i}(1 − t; μ, λ) (so for λ = μ, b_i(t) = b_{3−i}(1 − t)).
//! *Ends*: a curve Σ P_i b_i has P′(0) = (3+λ)(P1−P0), P′(1) = (3+μ)(P3−P2),
//! P″(0) = 6[(P2−P1) − (1+λ)(P1−P0)], P″(1) = 6[(1+μ)(P3−P2) − (P2−P1)] (eq. 2-6).
//!
//! It is the generalized Bernstein basis of degree 3 (3.1.1) with λ1 = λ, λ2 = 0, λ3 = μ, and
//! its derivatives are evaluated as one: its [`BernsteinForm`] is the staircase of degree 4
//! given by the elevation weights w = (1, (3+λ)/4, 1/2, (1−μ)/4, 0),
//!
//! ```text
//! b0 = B_{0,4} + (1−λ)/4 B_{1,4}          b1 = (3+λ)/4 B_{1,4} + 1/2 B_{2,4}
//! b2 = 1/2 B_{2,4} + (3+μ)/4 B_{3,4}       b3 = (1−μ)/4 B_{3,4} + B_{4,4}
//! ```
//!
//! computed once by [`LambdaMu::new`]; on [−3, 1]² every coefficient is ≥ 0.
//!
//! The values are written once, in [`values`] (the factored form above), for any [`Lanes`]:
//! one f64 ([`Basis::eval`] at order 0) or two in a wasm `simd128` register — the
//! curve-sampling kernel [`sample_curve`] the viewer's lean path runs. Both do the same IEEE
//! operations in the same order, so the kernel's points equal Σ P_i b_i(t) from
//! [`Basis::eval`] bit for bit, and b0(0) = b3(1) = 1 exactly (the curve interpolates its end
//! points). Values are the viewer's hot path: the factored form takes fewer operations than
//! the Bernstein form, which gives the derivatives (and [`LambdaMu::eval4`], the compact
//! path of the size-capped S³ module, where the two agree to rounding).

use core::ops::Range;

use glam::DVec3;

use super::form::BernsteinForm;
use super::Basis;
use crate::sphere::lanes::{Chains, Lanes, Register};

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

/// The points Σ_i P_i b_i(t) of the λμ-B curve on `p` (4 points) at every t of `ts` into
/// `out` (x, y, z per t): [`values`] with the control points hoisted, over two independent
/// chains of registers (instruction-level parallelism; two t per `simd128` register in the
/// wasm build). The sums pair terms, (b0 P0 + b1 P1) + (b2 P2 + b3 P3), so a point may differ
/// from [`sample_curve`]'s in the last bit; the ends are exact.
pub fn points_at(lambda: f64, mu: f64, p: &[DVec3], ts: &[f64], out: &mut [f64]) {
    type Batch = Chains<Register, 2>;
    const W: usize = Batch::LANES;
    let (l, m) = (Batch::splat(lambda), Batch::splat(mu));
    let c: [[Batch; 3]; 4] = core::array::from_fn(|i| p[i].to_array().map(Batch::splat));
    let point = |t: Batch| -> [Batch; 3] {
        let b = values(l, m, t);
        core::array::from_fn(|d| {
            (b[0] * c[0][d] + b[1] * c[1][d]) + (b[2] * c[2][d] + b[3] * c[3][d])
        })
    };
    let full = ts.len() / W * W;
    for (tc, oc) in ts[..full].chunks_exact(W).zip(out.chunks_exact_mut(3 * W)) {
        let v = point(Batch::from_fn(|k| tc[k]));
        for (k, o) in oc.chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&[v[0].lane(k), v[1].lane(k), v[2].lane(k)]);
        }
    }
    // The last partial group: its missing lanes repeat the last t (computed, never written).
    if let Some(&last) = ts.last() {
        let rest = &ts[full..];
        let v = point(Batch::from_fn(|k| rest.get(k).copied().unwrap_or(last)));
        for (k, o) in out[3 * full..3 * ts.len()].chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&[v[0].lane(k), v[1].lane(k), v[2].lane(k)]);
        }
    }
}

/// The cubic λμ-B basis with its two shape parameters.
///
/// Build it with [`LambdaMu::new`]: the Bernstein coefficients are computed there from λ, μ
/// (the fields are public for reading; writing one does not update the coefficients).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LambdaMu {
    /// λ: pulls the curve towards P1 as it grows (non-negative range [−3, 1]).
    pub lambda: f64,
    /// μ: pulls the curve towards P2 as it grows (non-negative range [−3, 1]).
    pub mu: f64,
    form: BernsteinForm<4, 2>,
}

impl LambdaMu {
    /// The basis for the given λ, μ (any finite values; see the module doc for ranges).
    pub fn new(lambda: f64, mu: f64) -> Self {
        let (l, m) = (lambda, mu);
        let coef = [
            [1.0, (1.0 - l) / 4.0],
            [(3.0 + l) / 4.0, 0.5],
            [0.5, (3.0 + m) / 4.0],
            [(1.0 - m) / 4.0, 1.0],
        ];
        Self {
            lambda,
            mu,
            form: BernsteinForm::staircase(4, coef),
        }
    }

    /// Values, first or second derivatives of b0..b3 at t.
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        // The Bernstein form on its compact path (loops, not unrolled): the S³ cumulative curve
        // calls this, and the S³ module's size is capped. [`Basis::eval`], the R³ hot path,
        // gives the values by [`values`] and the derivatives by the unrolled form.
        let mut out = [0.0; 4];
        self.form.eval(t, order, &mut out);
        out
    }
}

impl Basis for LambdaMu {
    fn count(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        if order == 0 {
            out[..4].copy_from_slice(&values(self.lambda, self.mu, t));
        } else {
            self.form.eval_fixed::<4, 1>(t, order, out);
        }
    }

    fn sample_curve(&self, points: &[DVec3], step: f64, out: &mut [f64]) -> bool {
        sample_curve(self.lambda, self.mu, points, step, out);
        true
    }

    fn points_at(&self, points: &[DVec3], ts: &[f64], out: &mut [f64]) -> bool {
        points_at(self.lambda, self.mu, points, ts, out);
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

    proptest! {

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
    /// [`Basis::eval`] exactly (same operations, same order), and at λ = μ = 0 the ordinary
    /// cubic Bézier curve (de Casteljau).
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
                    let q = crate::basis::combine(&p, &b.eval_array(t, 0)[..4]);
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
