//! Wu et al.'s two single-parameter extensions of the quartic Bernstein basis (thesis 1.2.1,
//! after its reference \[12\]), with s = 1 − t:
//!
//! ```text
//! type 1 (WuB)                               type 2 (WuU)
//! b0 = (1 − λt) s⁴                           u0 = (1 − λt) s⁴
//! b1 = (4 + λ − 2λt) s³ t                    u1 = (4 + λ) s³ t
//! b2 = (6 + λ) s² t²                         u2 = (6 − λ) s² t²
//! b3 = (4 − λ + 2λt) s t³                    u3 = (4 + λ) s t³
//! b4 = (1 − λ + λt) t⁴                       u4 = (1 − λ + λt) t⁴
//! ```
//!
//! *Degree*: both families are polynomials of degree 5 (five functions each), not quartic as
//! the section title suggests; the printed u₃,₃ is u₃,₄ (MATH.md, chapter 1 bases).
//! *Partition of unity*: Σ b_i = Σ u_i = 1 for every λ.
//! *Range*: each family is non-negative on [0, 1] exactly for λ ∈ [−4, 1] ([`SHARP_RANGE`]):
//! every function is t^a s^b times a factor linear in t, which is non-negative on [0, 1] iff
//! it is at t = 0 and t = 1, and those end values are 1, 1 − λ, 4 ± λ, 6 ± λ. The thesis
//! states −4 ≤ λ ≤ 1 after type 2 ([`THESIS_RANGE_U`]) and λ ∈ ℝ for type 1
//! ([`THESIS_RANGE_B`]); MATH.md's correction applied here: type 1 needs [−4, 1] too
//! (λ = 2 makes b0 negative near t = 1, λ = −5 makes b1 negative near t = 0: tested).
//! *Reduction*: λ = 0 gives the quartic Bernstein basis in both families. Both are the
//! Wu–Xia basis of degree 4 ([`super::wu_xia`]): type 1 with λ1 = μ1 = λ, λ2 = μ2 = λ/2,
//! type 2 with λ1 = μ1 = λ, λ2 = μ2 = −λ/2 (tested).
//! *Symmetry*: B_i(t) = B_{4−i}(1 − t) for B = b, u.
//! *Ends*: B_i(0) = δ_{i0}, B_i(1) = δ_{i4} exactly (the curve Σ P_i B_i interpolates P0, P4),
//! and P′(0) = (4 + λ)(P1 − P0), P′(1) = (4 + λ)(P4 − P3) for both types.
//!
//! Evaluation: each linear factor is written through its end values, e(t) = e(0)·s + e(1)·t,
//! so that the end values are exact and, for λ in the range, every value is exactly ≥ 0;
//! derivatives by the product rule (e g)′ = e′g + e g′, (e g)″ = 2e′g′ + e g″.

use super::Basis;

/// The sharp non-negativity range of λ, for both families (MATH.md).
pub const SHARP_RANGE: (f64, f64) = (-4.0, 1.0);

/// The range the thesis states for type 1 (λ ∈ ℝ — wrong: see [`SHARP_RANGE`]).
pub const THESIS_RANGE_B: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);

/// The range the thesis states for type 2 (−4 ≤ λ ≤ 1, which is sharp).
pub const THESIS_RANGE_U: (f64, f64) = (-4.0, 1.0);

/// Values, first or second derivatives of e_i(t)·t^i s^{4−i}, i = 0..4, with the linear
/// factors e_i given by their end values a_i = e_i(0), c_i = e_i(1).
fn eval_linear_times_monomials(a: [f64; 5], c: [f64; 5], t: f64, order: usize) -> [f64; 5] {
    let s = 1.0 - t;
    let g = [
        s * s * s * s,
        s * s * s * t,
        s * s * t * t,
        s * t * t * t,
        t * t * t * t,
    ];
    let dg = [
        -4.0 * s * s * s,
        s * s * (s - 3.0 * t),
        2.0 * s * t * (s - t),
        t * t * (3.0 * s - t),
        4.0 * t * t * t,
    ];
    let ddg = [
        12.0 * s * s,
        6.0 * s * (t - s),
        2.0 * (s * s - 4.0 * s * t + t * t),
        6.0 * t * (s - t),
        12.0 * t * t,
    ];
    let mut out = [0.0; 5];
    for i in 0..5 {
        let e = a[i] * s + c[i] * t;
        let de = c[i] - a[i];
        out[i] = match order {
            0 => e * g[i],
            1 => de * g[i] + e * dg[i],
            2 => 2.0 * de * dg[i] + e * ddg[i],
            _ => 0.0,
        };
    }
    out
}

/// Wu et al.'s type-1 basis b0..b4 (degree 5) with shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WuB {
    /// λ: pulls the curve towards P1, P2, P3 as it grows (non-negative range [−4, 1]).
    pub lambda: f64,
}

impl WuB {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Values, first or second derivatives of b0..b4 at t.
    pub fn eval5(&self, t: f64, order: usize) -> [f64; 5] {
        let l = self.lambda;
        let a = [1.0, 4.0 + l, 6.0 + l, 4.0 - l, 1.0 - l];
        let c = [1.0 - l, 4.0 - l, 6.0 + l, 4.0 + l, 1.0];
        eval_linear_times_monomials(a, c, t, order)
    }
}

impl Basis for WuB {
    fn count(&self) -> usize {
        5
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.eval5(t, order));
    }
}

/// Wu et al.'s type-2 basis u0..u4 (degree 5) with shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WuU {
    /// λ: pulls the curve towards P1 and P3, away from P2, as it grows (range [−4, 1]).
    pub lambda: f64,
}

impl WuU {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Values, first or second derivatives of u0..u4 at t.
    pub fn eval5(&self, t: f64, order: usize) -> [f64; 5] {
        let l = self.lambda;
        let a = [1.0, 4.0 + l, 6.0 - l, 4.0 + l, 1.0 - l];
        let c = [1.0 - l, 4.0 + l, 6.0 - l, 4.0 + l, 1.0];
        eval_linear_times_monomials(a, c, t, order)
    }
}

impl Basis for WuU {
    fn count(&self) -> usize {
        5
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.eval5(t, order));
    }
}
