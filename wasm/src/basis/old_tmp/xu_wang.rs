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
//! *Evaluation*: in Bernstein (Bézier-ordinate) form, s = 1 − t, a sum of factored terms
//! t^a s^b — the printed power forms are tested against it:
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

/// Σ_j c_{ij} B_{j,N}^{(order)}(t) / 6 for each row i, N + 1 = `N1` ≤ 5, by the hodograph:
/// (Σ c_j B_{j,N})′ = N Σ (c_{j+1} − c_j) B_{j,N−1}, applied `order` times.
fn combine<const N1: usize>(coeffs: &[[f64; N1]; 4], t: f64, order: usize) -> [f64; 4] {
    let n = N1 - 1;
    if order > n {
        return [0.0; 4];
    }
    let m = n - order;
    // B_{j,m}(t) = C(m,j) tʲ s^{m−j}, j = 0..=m.
    let s = 1.0 - t;
    let mut tp = [1.0; N1];
    let mut sp = [1.0; N1];
    for j in 1..=m {
        tp[j] = tp[j - 1] * t;
        sp[j] = sp[j - 1] * s;
    }
    let mut b = [0.0; N1];
    let mut binom = 1.0;
    for j in 0..=m {
        b[j] = binom * tp[j] * sp[m - j];
        binom = binom * (m - j) as f64 / (j + 1) as f64;
    }
    coeffs.map(|row| {
        let mut c = row;
        for r in 0..order {
            let k = (n - r) as f64;
            for j in 0..n - r {
                c[j] = k * (c[j + 1] - c[j]);
            }
        }
        (0..=m).map(|j| c[j] * b[j]).sum::<f64>() / 6.0
    })
}

/// The cubic Xu–Wang basis b0..b3 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct XuWangCubic {
    /// λ: λ = 1 is the uniform cubic B-spline (range [−12.23442, 1]).
    pub lambda: f64,
}

impl XuWangCubic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Six times the cubic Bernstein coefficients of b0..b3 (module doc).
    pub fn bernstein_coefficients(&self) -> [[f64; 4]; 4] {
        let l = self.lambda;
        let (e, m) = ((1.0 - l) / 3.0, (5.0 + l) / 3.0);
        [
            [1.0, e, 0.0, 0.0],
            [4.0, 4.0, m, 1.0],
            [1.0, m, 4.0, 4.0],
            [0.0, 0.0, e, 1.0],
        ]
    }

    /// Values, first or second derivatives of b0..b3 at t.
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        combine(&self.bernstein_coefficients(), t, order)
    }
}

impl Basis for XuWangCubic {
    fn count(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..4].copy_from_slice(&self.eval4(t, order));
    }
}

/// The quartic Xu–Wang basis b0..b3 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct XuWangQuartic {
    /// λ: λ = 0 is the uniform cubic B-spline (range [−16.27197, 1]).
    pub lambda: f64,
}

impl XuWangQuartic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Six times the quartic Bernstein coefficients of b0..b3 (module doc).
    pub fn bernstein_coefficients(&self) -> [[f64; 5]; 4] {
        let l = self.lambda;
        let (e, m) = ((1.0 - l) / 4.0, (7.0 + l) / 4.0);
        [
            [1.0, e, 0.0, 0.0, 0.0],
            [4.0, 4.0, 3.0, m, 1.0],
            [1.0, m, 3.0, 4.0, 4.0],
            [0.0, 0.0, 0.0, e, 1.0],
        ]
    }

    /// Values, first or second derivatives of b0..b3 at t.
    pub fn eval4(&self, t: f64, order: usize) -> [f64; 4] {
        combine(&self.bernstein_coefficients(), t, order)
    }
}

impl Basis for XuWangQuartic {
    fn count(&self) -> usize {
        4
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..4].copy_from_slice(&self.eval4(t, order));
    }
}
