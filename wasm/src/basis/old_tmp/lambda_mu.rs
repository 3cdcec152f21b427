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

use super::Basis;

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
                0 => e[i] * g[i],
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
}
