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
//! *Symmetry*: b_i(t; λ, μ) = b_{3−i}(1 − t; μ, λ) (so for λ = μ, b_i(t) = b_{3−i}(1 − t)).
//! *Ends*: a curve Σ P_i b_i has P′(0) = (3+λ)(P1−P0), P′(1) = (3+μ)(P3−P2),
//! P″(0) = 6[(P2−P1) − (1+λ)(P1−P0)], P″(1) = 6[(1+μ)(P3−P2) − (P2−P1)] (eq. 2-6).
//!
//! It is the generalized Bernstein basis of degree 3 (3.1.1) with λ1 = λ, λ2 = 0, λ3 = μ, and
//! it is evaluated as one: its [`BernsteinForm`] is the staircase of degree 4 given by the
//! elevation weights w = (1, (3+λ)/4, 1/2, (1−μ)/4, 0),
//!
//! ```text
//! b0 = B_{0,4} + (1−λ)/4 B_{1,4}          b1 = (3+λ)/4 B_{1,4} + 1/2 B_{2,4}
//! b2 = 1/2 B_{2,4} + (3+μ)/4 B_{3,4}       b3 = (1−μ)/4 B_{3,4} + B_{4,4}
//! ```
//!
//! computed once by [`LambdaMu::new`]. The end coefficients 1 make b0(0) = b3(1) = 1 exactly
//! (the curve interpolates its end points), and on [−3, 1]² every coefficient is ≥ 0, so every
//! value is ≥ 0 exactly.

use super::form::BernsteinForm;
use super::Basis;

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
        // The compact path (loops, not unrolled): the S³ cumulative curve calls this, and the
        // S³ module's size is capped; [`Basis::eval`], the R³ hot path, is unrolled.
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
        self.form.eval_fixed::<4, 1>(t, order, out);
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

    #[test]
    fn negative_outside_range() {
        // λ = 3 (plotted in the thesis's figure 2-6) makes b0 negative near t = 1/2:
        // b0(0.5) = (1 − 1.5)·0.125 < 0. This is why the UI warns outside [−3, 1].
        assert!(LambdaMu::new(3.0, 0.0).eval4(0.5, 0)[0] < 0.0);
        assert!(LambdaMu::new(-3.5, 0.0).eval4(0.05, 0)[1] < 0.0);
    }
}
