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
//!
//! *Evaluation*: by those weights, the staircase [`BernsteinForm`] of degree n+1 with rows
//! [w_i, 1 − w_{i+1}], computed once by [`WuXia::new`]. w_0 = 1 − w_{n+1} = 1 makes the end
//! values exact; on the box every w_k ∈ [0, 1], so every value is exactly ≥ 0.

use super::form::BernsteinForm;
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
    /// Row i = [w_i, 1 − w_{i+1}]: the coefficients of B_{i,n+1}, B_{i+1,n+1} in b_i.
    form: BernsteinForm<MAX_FUNCTIONS, 2>,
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
        let w = |k: usize| weight(n, &lambda, &mu, k);
        let coef = core::array::from_fn(|i| [w(i), 1.0 - w(i + 1)]);
        Self {
            n,
            lambda,
            mu,
            form: BernsteinForm::staircase(n + 1, coef),
        }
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

    /// The degree-elevation weight w_k, k = 0..=n+1 (module doc): Σ P_i b_i is the Bézier
    /// curve of degree n+1 on Q_k = (1 − w_k) P_{k−1} + w_k P_k.
    pub fn weight(&self, k: usize) -> f64 {
        weight(self.n, &self.lambda, &self.mu, k)
    }
}

/// w_k of degree n (see [`WuXia::weight`]): w_0 = 1, w_{n+1} = 0,
/// w_k = (n+1−k+λ_k)/(n+1) for k ≤ L, (n+1−k−μ_{n+1−k})/(n+1) for k > L.
fn weight(n: usize, lambda: &[f64; MAX_FUNCTIONS], mu: &[f64; MAX_FUNCTIONS], k: usize) -> f64 {
    let nf = n as f64;
    if k == 0 {
        1.0
    } else if k > n {
        0.0
    } else if k <= lambda_count(n) {
        (nf + 1.0 - k as f64 + lambda[k]) / (nf + 1.0)
    } else {
        (nf + 1.0 - k as f64 - mu[n + 1 - k]) / (nf + 1.0)
    }
}

impl Basis for WuXia {
    fn count(&self) -> usize {
        self.n + 1
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval(t, order, out);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::bernstein::{bernstein, binomial};
    use crate::basis::gen_bernstein::{self, GenBernstein};
    use proptest::prelude::*;

    /// The thesis's display written out literally, with MATH.md's corrections: `plus_middle`
    /// chooses +μ_m t (corrected) or −μ_m t (printed) in the even middle function.
    fn printed(n: usize, lam: &[f64], mu: &[f64], plus_middle: bool, t: f64) -> Vec<f64> {
        let m = n / 2;
        let lk = |k: usize| if k == 0 { 0.0 } else { lam[k - 1] };
        let mk = |k: usize| {
            if k == 0 {
                0.0
            } else if !n.is_multiple_of(2) && k == m + 1 {
                -lam[m]
            } else {
                mu[k - 1]
            }
        };
        let b = |k: usize| bernstein(n, k as i64, t);
        let mut out = vec![0.0; n + 1];
        let top = if n.is_multiple_of(2) { m } else { m + 1 };
        for i in 0..top {
            let (ni, ii) = ((n + 1 - i) as f64, (i + 1) as f64);
            out[i] = b(i) * (1.0 + lk(i) * (1.0 - t) / ni - lk(i + 1) * t / ii);
            out[n - i] = b(n - i) * (1.0 + mk(i) * t / ni - mk(i + 1) * (1.0 - t) / ii);
        }
        if n.is_multiple_of(2) {
            let d = (m + 1) as f64;
            let sign = if plus_middle { 1.0 } else { -1.0 };
            out[m] = b(m) * (1.0 + lk(m) * (1.0 - t) / d + sign * mk(m) * t / d);
        }
        out
    }

    /// A degree and a flat parameter list, inside the box or up to 5 beyond it.
    fn degree_and_params(in_box: bool) -> impl Strategy<Value = (usize, Vec<f64>)> {
        (MIN_DEGREE..=MAX_DEGREE).prop_flat_map(move |n| {
            let ranges: Vec<_> = (0..param_count(n))
                .map(|k| {
                    let (lo, hi) = param_range(n, k);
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

    fn split(n: usize, p: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let l = lambda_count(n);
        (p[..l].to_vec(), p[l..].to_vec())
    }

    proptest! {
        #[test]
        fn matches_the_corrected_printed_form((n, p) in degree_and_params(false), t in 0.0..=1.0f64) {
            let (lam, mu) = split(n, &p);
            let b = WuXia::new(n, &lam, &mu).eval_array(t, 0);
            let q = printed(n, &lam, &mu, true, t);
            for i in 0..=n {
                prop_assert!((b[i] - q[i]).abs() < 1e-12 * (1.0 + q[i].abs()), "n={n} i={i}: {} vs {}", b[i], q[i]);
            }
        }

        #[test]
        fn is_generalized_bernstein_reparametrized((n, p) in degree_and_params(false), t in 0.0..=1.0f64) {
            let a = WuXia::from_params(n, &p);
            let gl: Vec<f64> = (1..=n)
                .map(|k| gen_bernstein::sign(n, k) * (binomial(n + 1, k as i64) * a.weight(k) - binomial(n, k as i64)))
                .collect();
            let g = GenBernstein::new(n, &gl);
            for order in 0..=2 {
                let (x, y) = (a.eval_array(t, order), g.eval_array(t, order));
                for i in 0..=n {
                    prop_assert!((x[i] - y[i]).abs() < 1e-10 * (1.0 + x[i].abs()), "n={n} order={order} i={i}: {} vs {}", x[i], y[i]);
                }
            }
        }

        #[test]
        fn end_values_and_tangents((n, p) in degree_and_params(false)) {
            let b = WuXia::from_params(n, &p);
            let (v0, v1) = (b.eval_array(0.0, 0), b.eval_array(1.0, 0));
            for i in 0..=n {
                prop_assert_eq!(v0[i], if i == 0 { 1.0 } else { 0.0 });
                prop_assert_eq!(v1[i], if i == n { 1.0 } else { 0.0 });
            }
            let (d0, d1) = (b.eval_array(0.0, 1), b.eval_array(1.0, 1));
            let k0 = n as f64 + b.lambda(1);
            let k1 = n as f64 + b.mu(1);
            let tol = 1e-11 * (1.0 + k0.abs() + k1.abs());
            prop_assert!((d0[0] + k0).abs() < tol && (d0[1] - k0).abs() < tol);
            prop_assert!((d1[n - 1] + k1).abs() < tol && (d1[n] - k1).abs() < tol);
            for i in 2..=n {
                prop_assert!(d0[i].abs() < tol && d1[n - i].abs() < tol);
            }
        }
    }

    #[test]
    fn zero_parameters_give_bernstein() {
        for n in MIN_DEGREE..=MAX_DEGREE {
            let b = WuXia::from_params(n, &vec![0.0; n]);
            for j in 0..=20 {
                let t = j as f64 / 20.0;
                let v = b.eval_array(t, 0);
                for i in 0..=n {
                    assert!(
                        (v[i] - bernstein(n, i as i64, t)).abs() < 1e-14,
                        "n={n} i={i}"
                    );
                }
            }
        }
    }

    #[test]
    fn layout_and_ranges() {
        assert_eq!(
            layout(4).collect::<Vec<_>>(),
            [
                Param::Lambda(1),
                Param::Lambda(2),
                Param::Mu(1),
                Param::Mu(2)
            ]
        );
        assert_eq!(
            layout(5).collect::<Vec<_>>(),
            [
                Param::Lambda(1),
                Param::Lambda(2),
                Param::Lambda(3),
                Param::Mu(1),
                Param::Mu(2)
            ]
        );
        assert_eq!(layout(1).collect::<Vec<_>>(), [Param::Lambda(1)]);
        for n in MIN_DEGREE..=MAX_DEGREE {
            assert_eq!(param_count(n), n);
        }
        assert_eq!(range(4, 1), (-4.0, 1.0));
        assert_eq!(range(4, 2), (-3.0, 2.0));
        assert_eq!(param_range(5, 2), (-3.0, 3.0)); // λ3 of n = 5: [−(m+1), m+1]
        let b = WuXia::from_params(5, &[0.1, 0.2, 0.7, 0.4, 0.5]);
        assert_eq!((b.lambda(3), b.mu(3)), (0.7, -0.7));
        assert_eq!((b.mu(1), b.mu(2)), (0.4, 0.5));
    }

    #[test]
    fn printed_minus_mu_breaks_partition_of_unity() {
        // MATH.md: the thesis's "−μ_m t" in the even middle function must be "+μ_m t".
        let (n, lam, mu) = (4, [0.0, 0.0], [0.0, 1.0]);
        let t = 0.5;
        let sum: f64 = printed(n, &lam, &mu, false, t).iter().sum();
        assert!((sum - 1.0).abs() > 0.1, "{sum}");
        let fixed: f64 = printed(n, &lam, &mu, true, t).iter().sum();
        assert!((fixed - 1.0).abs() < 1e-15);
    }

    #[test]
    fn odd_degree_needs_lambda_equal_minus_mu() {
        // With μ_{m+1} ≠ −λ_{m+1} the odd-degree functions do not sum to 1.
        let (n, m, t) = (5usize, 2usize, 0.5f64);
        let (l3, u3) = (1.0f64, 1.0f64);
        let f = t.powi((m + 1) as i32) * (1.0 - t).powi((m + 1) as i32);
        let x = binomial(n, m as i64) * f / (m + 1) as f64;
        // Σ b_i − 1 = −(λ_{m+1} + μ_{m+1}) X (module doc): the two middle functions.
        let bm = bernstein(n, m as i64, t) * (1.0 - l3 * t / (m + 1) as f64);
        let bm1 = bernstein(n, m as i64 + 1, t) * (1.0 - u3 * (1.0 - t) / (m + 1) as f64);
        let defect = bm + bm1 - bernstein(n, m as i64, t) - bernstein(n, m as i64 + 1, t);
        assert!((defect + (l3 + u3) * x).abs() < 1e-15 && defect.abs() > 0.1);
    }
}
