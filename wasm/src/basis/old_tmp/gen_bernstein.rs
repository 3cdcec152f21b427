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
//! That is how this file evaluates the basis: as two factored Bernstein terms, exact for every
//! n, and it reproduces the piecewise display above for n ≥ 2 (tested). For n = 1 the display
//! is contradictory (B_m and B_n coincide); the elevation identity gives
//! B_0 = (1−t)(1 − λ1 t), B_1 = t(1 + λ1 − λ1 t), which we adopt.
//!
//! *Range*: all w_k ∈ [0, 1] — hence non-negativity — exactly on the box
//! λ_i ∈ [−C(n,i), C(n,i−1)] for i ≤ m and [−C(n,i−1), C(n,i)] for i > m
//! (n = 3: [−3,1] × [−3,3] × [−3,1]). *Reduction*: all λ_i = 0 gives Bernstein.
//! *Symmetry* (odd n negates the middle parameter): B_i(t; λ) = B_{n−i}(1−t; λ′) with
//! λ′_k = λ_{n+1−k}, and additionally λ′_{m} negated when n is odd.

use super::bernstein::{bernstein_derivative, binomial};
use super::{Basis, MAX_FUNCTIONS};

/// Largest supported degree.
pub const MAX_DEGREE: usize = MAX_FUNCTIONS - 1;

/// The generalized Bernstein basis of degree n (1 ≤ n ≤ [`MAX_DEGREE`]) with λ1..λn.
#[derive(Clone, Debug, PartialEq)]
pub struct GenBernstein {
    n: usize,
    /// λ1..λn stored at indices 1..=n (index 0 unused, kept 0).
    lambda: [f64; MAX_FUNCTIONS],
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
        Self { n, lambda }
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
        let n = self.n;
        if k == 0 {
            1.0
        } else if k > n {
            0.0
        } else {
            (binomial(n, k as i64) + sign(n, k) * self.lambda[k]) / binomial(n + 1, k as i64)
        }
    }
}

impl Basis for GenBernstein {
    fn count(&self) -> usize {
        self.n + 1
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        let up = self.n + 1;
        for (i, o) in out.iter_mut().enumerate().take(self.n + 1) {
            let a = self.weight(i) * bernstein_derivative(up, i as i64, t, order);
            let b = (1.0 - self.weight(i + 1)) * bernstein_derivative(up, i as i64 + 1, t, order);
            *o = a + b;
        }
    }
}
