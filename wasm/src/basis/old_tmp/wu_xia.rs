//! Wu–Xia blending functions of degree n with several shape parameters (thesis 1.2.2, after
//! its reference \[15\]), in the corrected form of MATH.md; B_{i,n} is the Bernstein polynomial.
//!
//! *Even n = 2m*, i = 0, …, m−1:
//!
//! ```text
//! b_i     = B_{i,2m}    [1 + λ_i (1−t)/(2m+1−i) − λ_{i+1} t/(i+1)]
//! b_{2m−i} = B_{2m−i,2m} [1 + μ_i t/(2m+1−i) − μ_{i+1} (1−t)/(i+1)]
//! b_m     = B_{m,2m}    [1 + λ_m (1−t)/(m+1) + μ_m t/(m+1)]
//! ```
//!
//! *Odd n = 2m+1*, i = 0, …, m (the thesis prints m+1, which would define b_m and b_{m+1} twice):
//!
//! ```text
//! b_i       = B_{i,2m+1}     [1 + λ_i (1−t)/(2m+2−i) − λ_{i+1} t/(i+1)]
//! b_{2m+1−i} = B_{2m+1−i,2m+1} [1 + μ_i t/(2m+2−i) − μ_{i+1} (1−t)/(i+1)]
//! ```
//!
//! with λ0 = μ0 = 0 and, for odd n, λ_{m+1} = −μ_{m+1}.
//!
//! *Corrections (MATH.md)*: the middle function of even n has **+μ_m t/(m+1)** (the printed
//! "−μ_m t" breaks the partition of unity: tested); for odd n the index runs to m, and the
//! partition of unity holds iff λ_{m+1} = −μ_{m+1} (the two middle functions carry
//! −λ_{m+1}X and −μ_{m+1}X with the same X = C(2m+1,m) t^{m+1}(1−t)^{m+1}/(m+1)).
//!
//! *Parameters* ([`param`], [`layout`]): n of them in both cases, stored as
//! [λ1, …, λ_L, μ1, …, μ_M] with L = ⌈n/2⌉, M = ⌊n/2⌋: for n = 2m, λ1..λm and μ1..μm; for
//! n = 2m+1, λ1..λ_{m+1} and μ1..μm, with μ_{m+1} = −λ_{m+1} implied. λ_i pulls the curve
//! towards P_i, μ_i towards P_{n−i}.
//!
//! *Range* ([`range`]): the basis is non-negative on [0, 1] exactly on the box
//! −(n+1−i) ≤ λ_i, μ_i ≤ i, each i (thesis and MATH.md agree: it is sharp). Every function is
//! B_{j,n} times a linear factor whose end values are 1 + λ_j/(n+1−j) and 1 − λ_{j+1}/(j+1)
//! (mirrored with μ), so non-negativity is exactly these end conditions. For odd n the box of
//! λ_{m+1} is [−(m+1), m+1] and μ_{m+1} = −λ_{m+1} lies in the same interval.
//! *Reduction*: all parameters 0 give the Bernstein basis of degree n. Wu et al.'s two bases
//! (1.2.1) are n = 4 with λ1 = μ1 = λ, λ2 = μ2 = ±λ/2 ([`super::wu`]).
//! *Symmetry*: b_i(t; λ, μ) = b_{n−i}(1−t; μ, λ) — λ and μ swapped; for odd n the swap sends
//! the free λ_{m+1} to μ_{m+1} = −λ_{m+1}.
//! *Ends*: b_i(0) = δ_{i0}, b_i(1) = δ_{in} exactly; P′(0) = (n + λ1)(P1 − P0),
//! P′(1) = (n + μ1)(P_n − P_{n−1}).
//!
//! *Degree elevation*: the b_i are polynomials of degree n+1 and, with w_0 = 1, w_{n+1} = 0,
//! w_k = (n+1−k+λ_k)/(n+1) for k ≤ L and w_k = (n+1−k−μ_{n+1−k})/(n+1) for k > L,
//! b_i = w_i B_{i,n+1} + (1−w_{i+1}) B_{i+1,n+1} ([`WuXia::weight`]). That is the generalized
//! Bernstein basis of 3.1.1 with its λ_k = s_k (C(n+1,k) w_k − C(n,k)) (tested): the two
//! families are reparametrizations of each other.

use super::bernstein::bernstein_derivative;
use super::{Basis, MAX_FUNCTIONS};

/// Largest supported degree (n + 1 = [`MAX_FUNCTIONS`] functions).
pub const MAX_DEGREE: usize = MAX_FUNCTIONS - 1;

/// Smallest supported degree.
pub const MIN_DEGREE: usize = 1;

/// m: n = 2m or n = 2m + 1.
pub fn half(n: usize) -> usize {
    n / 2
}

/// L = ⌈n/2⌉, the number of λ parameters (λ1..λ_L).
pub fn lambda_count(n: usize) -> usize {
    n.div_ceil(2)
}

/// M = ⌊n/2⌋, the number of free μ parameters (μ1..μ_M; for odd n, μ_{m+1} = −λ_{m+1}).
pub fn mu_count(n: usize) -> usize {
    n / 2
}

/// The number of free parameters, n = L + M.
pub fn param_count(n: usize) -> usize {
    lambda_count(n) + mu_count(n)
}

/// Which shape parameter a position of the flat parameter list is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// λ_i (1 ≤ i ≤ L).
    Lambda(usize),
    /// μ_i (1 ≤ i ≤ M).
    Mu(usize),
}

impl Param {
    /// The index i of λ_i or μ_i.
    pub fn index(self) -> usize {
        match self {
            Param::Lambda(i) | Param::Mu(i) => i,
        }
    }
}

/// The parameter at position k (0 ≤ k < n) of the flat list [λ1, …, λ_L, μ1, …, μ_M].
pub fn param(n: usize, k: usize) -> Param {
    let l = lambda_count(n);
    if k < l {
        Param::Lambda(k + 1)
    } else {
        Param::Mu(k - l + 1)
    }
}

/// The flat parameter list of degree n, in order.
pub fn layout(n: usize) -> impl Iterator<Item = Param> {
    (0..param_count(n)).map(move |k| param(n, k))
}

/// The sharp non-negativity range −(n+1−i) ≤ λ_i, μ_i ≤ i (the same for λ_i and μ_i; it is
/// also the range the thesis states).
pub fn range(n: usize, i: usize) -> (f64, f64) {
    (-((n + 1 - i) as f64), i as f64)
}

/// The range of the parameter at position k of the flat list.
pub fn param_range(n: usize, k: usize) -> (f64, f64) {
    range(n, param(n, k).index())
}

/// The Wu–Xia basis of degree n (1 ≤ n ≤ [`MAX_DEGREE`]).
#[derive(Clone, Debug, PartialEq)]
pub struct WuXia {
    n: usize,
    /// λ_0..λ_{m+1} at indices 0..=m+1 (λ0 = 0; unused entries 0).
    lambda: [f64; MAX_FUNCTIONS],
    /// μ_0..μ_{m+1} at indices 0..=m+1 (μ0 = 0; for odd n, μ_{m+1} = −λ_{m+1}).
    mu: [f64; MAX_FUNCTIONS],
}

impl WuXia {
    /// The basis of degree `n` with `lambdas` = [λ1, …, λ_L] and `mus` = [μ1, …, μ_M]
    /// (L = ⌈n/2⌉, M = ⌊n/2⌋; for odd n, μ_{m+1} is set to −λ_{m+1}).
    ///
    /// The caller validates: `1 ≤ n ≤ MAX_DEGREE` (clamped otherwise); extra entries are
    /// ignored, missing ones read as 0.
    pub fn new(n: usize, lambdas: &[f64], mus: &[f64]) -> Self {
        let n = n.clamp(MIN_DEGREE, MAX_DEGREE);
        let mut lambda = [0.0; MAX_FUNCTIONS];
        let mut mu = [0.0; MAX_FUNCTIONS];
        for (k, v) in lambdas.iter().take(lambda_count(n)).enumerate() {
            lambda[k + 1] = *v;
        }
        for (k, v) in mus.iter().take(mu_count(n)).enumerate() {
            mu[k + 1] = *v;
        }
        if !n.is_multiple_of(2) {
            let m = half(n);
            mu[m + 1] = -lambda[m + 1];
        }
        Self { n, lambda, mu }
    }

    /// The basis from the flat parameter list [λ1, …, λ_L, μ1, …, μ_M] (see [`layout`]).
    pub fn from_params(n: usize, params: &[f64]) -> Self {
        let n = n.clamp(MIN_DEGREE, MAX_DEGREE);
        let l = lambda_count(n).min(params.len());
        Self::new(n, &params[..l], &params[l..])
    }

    /// The degree n.
    pub fn degree(&self) -> usize {
        self.n
    }

    /// λ_i for 0 ≤ i ≤ L (λ0 = 0).
    pub fn lambda(&self, i: usize) -> f64 {
        self.lambda[i]
    }

    /// μ_i for 0 ≤ i ≤ m+1 (μ0 = 0; for odd n, μ_{m+1} = −λ_{m+1}).
    pub fn mu(&self, i: usize) -> f64 {
        self.mu[i]
    }

    /// The end values (e_j(0), e_j(1)) of the linear factor of b_j = B_{j,n}·e_j.
    fn factor_ends(&self, j: usize) -> (f64, f64) {
        let n = self.n;
        let m = half(n);
        let nf = n as f64;
        let (l, u) = (&self.lambda, &self.mu);
        if n.is_multiple_of(2) && j == m {
            let d = (m + 1) as f64;
            (1.0 + l[m] / d, 1.0 + u[m] / d)
        } else if j < n - j {
            // Left half: b_j = B_{j,n}[1 + λ_j(1−t)/(n+1−j) − λ_{j+1} t/(j+1)].
            let jf = j as f64;
            (1.0 + l[j] / (nf + 1.0 - jf), 1.0 - l[j + 1] / (jf + 1.0))
        } else {
            // Right half, i = n − j: b_j = B_{j,n}[1 + μ_i t/(n+1−i) − μ_{i+1}(1−t)/(i+1)].
            let i = n - j;
            let fi = i as f64;
            (1.0 - u[i + 1] / (fi + 1.0), 1.0 + u[i] / (nf + 1.0 - fi))
        }
    }

    /// The degree-elevation weight w_k, k = 0..=n+1 (module doc): Σ P_i b_i is the Bézier
    /// curve of degree n+1 on Q_k = (1 − w_k) P_{k−1} + w_k P_k.
    pub fn weight(&self, k: usize) -> f64 {
        let n = self.n;
        let nf = n as f64;
        if k == 0 {
            1.0
        } else if k > n {
            0.0
        } else if k <= lambda_count(n) {
            (nf + 1.0 - k as f64 + self.lambda[k]) / (nf + 1.0)
        } else {
            (nf + 1.0 - k as f64 - self.mu[n + 1 - k]) / (nf + 1.0)
        }
    }
}

impl Basis for WuXia {
    fn count(&self) -> usize {
        self.n + 1
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        let s = 1.0 - t;
        for (j, o) in out.iter_mut().enumerate().take(self.n + 1) {
            let (a, c) = self.factor_ends(j);
            let e = a * s + c * t;
            let de = c - a;
            let k = j as i64;
            let b = bernstein_derivative(self.n, k, t, 0);
            *o = match order {
                0 => b * e,
                1 => bernstein_derivative(self.n, k, t, 1) * e + b * de,
                2 => {
                    bernstein_derivative(self.n, k, t, 2) * e
                        + 2.0 * bernstein_derivative(self.n, k, t, 1) * de
                }
                _ => 0.0,
            };
        }
    }
}
