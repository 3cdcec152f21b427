//! The generalized Bernstein basis of degree n with n shape parameters (thesis 3.1.1,
//! eq. 3-1, in the corrected form of MATH.md), m = ⌈n/2⌉:
//!
//! ```text
//! B_0 = (1−t)ⁿ (1 − λ1 t)
//! B_i = tⁱ(1−t)ⁿ⁻ⁱ (C(n,i) + λ_i − λ_i t − λ_{i+1} t)      1 ≤ i ≤ m−1
//! B_m = tᵐ(1−t)ⁿ⁻ᵐ (C(n,m) + λ_m − λ_m t + λ_{m+1} t)
//! B_i = tⁱ(1−t)ⁿ⁻ⁱ (C(n,i) − λ_i + λ_i t + λ_{i+1} t)      m+1 ≤ i ≤ n−1
//! B_n = tⁿ (1 − λ_n + λ_n t)
//! ```
//!
//! *Degree elevation* (the identity behind Algorithm 1): with w_0 = 1, w_{n+1} = 0 and
//! w_k = (C(n,k) + s_k λ_k) / C(n+1,k), s_k = +1 for k ≤ m and −1 for k > m,
//!
//! ```text
//! B_i(t) = w_i B_{i,n+1}(t) + (1 − w_{i+1}) B_{i+1,n+1}(t),
//! ```
//!
//! i.e. Σ P_i B_i is the ordinary Bézier curve of degree n+1 on Q_k = (1−w_k)P_{k−1} + w_k P_k.
//! That is how this file evaluates the basis: the weights, computed once by
//! [`GenBernstein::new`], are the coefficients of its [`BernsteinForm`] — the staircase of
//! degree n+1 with rows [w_i, 1 − w_{i+1}] — and it reproduces the piecewise display above
//! for n ≥ 2 (tested). (The rows are laid out from the weights when the basis is evaluated,
//! not stored: the S³ module builds this basis for its weights only, and its size is capped.) For n = 1 the display
//! is contradictory (B_m and B_n coincide); the elevation identity gives
//! B_0 = (1−t)(1 − λ1 t), B_1 = t(1 + λ1 − λ1 t), which we adopt.
//!
//! *Range*: all w_k ∈ [0, 1] — hence non-negativity — exactly on the box
//! λ_i ∈ [−C(n,i), C(n,i−1)] for i ≤ m and [−C(n,i−1), C(n,i)] for i > m
//! (n = 3: [−3,1] × [−3,3] × [−3,1]). *Reduction*: all λ_i = 0 gives Bernstein.
//! *Symmetry* (odd n negates the middle parameter): B_i(t; λ) = B_{n−i}(1−t; λ′) with
//! λ′_k = λ_{n+1−k}, and additionally λ′_{m} negated when n is odd.

use super::bernstein::binomial;
use super::form::BernsteinForm;
use super::{Basis, MAX_FUNCTIONS};

/// Largest supported degree.
pub const MAX_DEGREE: usize = MAX_FUNCTIONS - 1;

/// The generalized Bernstein basis of degree n (1 ≤ n ≤ [`MAX_DEGREE`]) with λ1..λn.
#[derive(Clone, Debug, PartialEq)]
pub struct GenBernstein {
    n: usize,
    /// λ1..λn stored at indices 1..=n (index 0 unused, kept 0).
    lambda: [f64; MAX_FUNCTIONS],
    /// The elevation weights w_0..w_{n+1} (w_0 = 1, w_{n+1} = 0, zeros beyond).
    w: [f64; MAX_FUNCTIONS + 1],
}

/// m = ⌈n/2⌉, the index of the middle function.
pub fn middle(n: usize) -> usize {
    n.div_ceil(2)
}

/// The sign s_k of λ_k in the elevation weight: +1 for k ≤ m, −1 for k > m.
pub fn sign(n: usize, k: usize) -> f64 {
    if k <= middle(n) {
        1.0
    } else {
        -1.0
    }
}

/// The exact non-negativity range of λ_i (1 ≤ i ≤ n): where w_i ∈ [0, 1].
pub fn range(n: usize, i: usize) -> (f64, f64) {
    let c = |k: usize| binomial(n, k as i64);
    if i <= middle(n) {
        (-c(i), c(i - 1))
    } else {
        (-c(i - 1), c(i))
    }
}

impl GenBernstein {
    /// The basis of degree `n` with parameters `lambdas` = [λ1, ..., λn].
    ///
    /// The caller validates: `1 ≤ n ≤ MAX_DEGREE` and `lambdas.len() == n` (extra entries
    /// are ignored, missing ones read as 0).
    pub fn new(n: usize, lambdas: &[f64]) -> Self {
        let n = n.clamp(1, MAX_DEGREE);
        let mut lambda = [0.0; MAX_FUNCTIONS];
        for (k, l) in lambdas.iter().take(n).enumerate() {
            lambda[k + 1] = *l;
        }
        // w_0 = 1, w_k = (C(n,k) + s_k λ_k)/C(n+1,k), w_{n+1} = 0.
        // C(n, k) and C(n+1, k) by C(·, k) = C(·, k−1)(· − k + 1)/k: integers, exact in f64.
        let mut w = [0.0; MAX_FUNCTIONS + 1];
        w[0] = 1.0;
        let (mut cn, mut cn1) = (1.0, 1.0);
        for k in 1..=n {
            let kf = k as f64;
            cn = cn * (n + 1 - k) as f64 / kf;
            cn1 = cn1 * (n + 2 - k) as f64 / kf;
            w[k] = (cn + sign(n, k) * lambda[k]) / cn1;
        }
        Self { n, lambda, w }
    }

    /// The degree n.
    pub fn degree(&self) -> usize {
        self.n
    }

    /// λ_k for 1 ≤ k ≤ n.
    pub fn lambda(&self, k: usize) -> f64 {
        self.lambda[k]
    }

    /// The elevation weight w_k, k = 0..=n+1 (w_0 = 1, w_{n+1} = 0).
    pub fn weight(&self, k: usize) -> f64 {
        self.w.get(k).copied().unwrap_or(0.0)
    }

    /// The basis as its [`BernsteinForm`]: B_i = w_i B_{i,n+1} + (1 − w_{i+1}) B_{i+1,n+1}.
    pub fn form(&self) -> BernsteinForm<MAX_FUNCTIONS, 2> {
        let coef = core::array::from_fn(|i| [self.w[i], 1.0 - self.w[i + 1]]);
        BernsteinForm::staircase(self.n + 1, coef)
    }
}

impl Basis for GenBernstein {
    fn count(&self) -> usize {
        self.n + 1
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form().eval(t, order, out);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::bernstein::bernstein;
    use proptest::prelude::*;

    /// The piecewise display of MATH.md, written out literally, as an independent reference.
    fn printed(n: usize, lam: &[f64], i: usize, t: f64) -> f64 {
        let l = |k: usize| if k >= 1 && k <= n { lam[k - 1] } else { 0.0 };
        let m = middle(n);
        let c = binomial(n, i as i64);
        let f = t.powi(i as i32) * (1.0 - t).powi((n - i) as i32);
        if i == 0 {
            (1.0 - t).powi(n as i32) * (1.0 - l(1) * t)
        } else if i == n {
            t.powi(n as i32) * (1.0 - l(n) + l(n) * t)
        } else if i < m {
            f * (c + l(i) - l(i) * t - l(i + 1) * t)
        } else if i == m {
            f * (c + l(m) - l(m) * t + l(m + 1) * t)
        } else {
            f * (c - l(i) + l(i) * t + l(i + 1) * t)
        }
    }

    fn degree_and_params(in_box: bool) -> impl Strategy<Value = (usize, Vec<f64>)> {
        (1usize..=MAX_DEGREE).prop_flat_map(move |n| {
            let ranges: Vec<_> = (1..=n)
                .map(|i| {
                    let (lo, hi) = range(n, i);
                    if in_box {
                        lo..=hi
                    } else {
                        (lo - 5.0)..=(hi + 5.0)
                    }
                })
                .collect();
            (Just(n), ranges)
        })
    }

    proptest! {
        #[test]
        fn matches_the_printed_form((n, lam) in degree_and_params(false), t in 0.0..=1.0f64) {
            prop_assume!(n >= 2);
            let b = GenBernstein::new(n, &lam).eval_array(t, 0);
            for i in 0..=n {
                let p = printed(n, &lam, i, t);
                prop_assert!((b[i] - p).abs() < 1e-12 * (1.0 + p.abs()), "n={n} i={i}: {} vs {p}", b[i]);
            }
        }

    }

    proptest! {
        /// All λ = 0: the basis is Bernstein's, and the curve on random points is the
        /// ordinary Bézier curve (de Casteljau), at any t and degree.
        #[test]
        fn zero_parameters_give_bernstein(
            n in 1usize..=MAX_DEGREE,
            t in 0.0..=1.0f64,
            pts in prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64), MAX_DEGREE + 1),
        ) {
            let b = GenBernstein::new(n, &vec![0.0; n]).eval_array(t, 0);
            for i in 0..=n {
                prop_assert!((b[i] - bernstein(n, i as i64, t)).abs() < 1e-14, "n={n} i={i}");
            }
            let pts: Vec<glam::DVec3> = pts[..=n].iter().map(|&(x, y, z)| glam::DVec3::new(x, y, z)).collect();
            let sum: glam::DVec3 = pts.iter().zip(&b).map(|(p, w)| *p * *w).sum();
            let reference = crate::curve::degree_elevation::de_casteljau(&pts, t);
            prop_assert!((sum - reference).length() < 1e-12, "{sum} vs {reference}");
        }
    }

    #[test]
    fn cubic_ranges_and_weights() {
        assert_eq!(range(3, 1), (-3.0, 1.0));
        assert_eq!(range(3, 2), (-3.0, 3.0));
        assert_eq!(range(3, 3), (-3.0, 1.0));
        let b = GenBernstein::new(3, &[0.5, -1.0, 0.25]);
        assert!((b.weight(1) - 3.5 / 4.0).abs() < 1e-15);
        assert!((b.weight(2) - 2.0 / 6.0).abs() < 1e-15);
        assert!((b.weight(3) - 0.75 / 4.0).abs() < 1e-15);
    }

    #[test]
    fn degree_one_form() {
        let b = GenBernstein::new(1, &[0.4]);
        let t = 0.3;
        let v = b.eval_array(t, 0);
        assert!((v[0] - (1.0 - t) * (1.0 - 0.4 * t)).abs() < 1e-15);
        assert!((v[1] - t * (1.0 + 0.4 - 0.4 * t)).abs() < 1e-15);
    }
}
