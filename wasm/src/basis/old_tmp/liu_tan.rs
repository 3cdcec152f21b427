//! Liu–Tan blending functions with a local shape parameter λ (thesis 1.2.3, after its
//! reference \[17\]), in two forms, with s = 1 − u:
//!
//! ```text
//! cubic (LiuTanCubic)                 quartic (LiuTanQuartic), MATH.md's corrected b1
//! b0 = ½ (1 − λu) s²                  b0 = ½ (1 − λu) s³
//! b1 = ½ [1 + (2 + λ) u s]            b1 = ½ [1 + (3 + λ − 2λ u s) u s]
//! b2 = ½ (1 − λs) u²                  b2 = ½ (1 − λ + λu) u³ = ½ (1 − λs) u³
//! ```
//!
//! *Correction (MATH.md)*: the thesis prints the quartic middle function with "−2λu²" in
//! place of "−2λu(1−u)", which is not a partition of unity (the sum is
//! 1 + λu²(u−1)(2u−1): tested); it also calls both definitions "cubic".
//! *Partition of unity*: Σ b_i = 1 for every λ. *Symmetry*: b_i(u) = b_{2−i}(1 − u).
//!
//! *Ranges*: non-negative on [0, 1] exactly for
//! - cubic: λ ∈ [−6, 1] ([`CUBIC_SHARP_RANGE`]); b0, b2 need λ ≤ 1, and
//!   b1(½) = ½(1 + (2+λ)/4) ≥ 0 needs λ ≥ −6;
//! - quartic: λ ∈ [−7 − 2√10, 1] ≈ [−13.32456, 1] ([`QUARTIC_SHARP_RANGE`]): with x = u s ∈
//!   [0, ¼], 2b1 = 1 + (3+λ)x − 2λx²; for λ < −3 its minimum over x is
//!   1 + (3+λ)²/(8λ) at x = (3+λ)/(4λ) ∈ (0, ¼], ≥ 0 iff λ² + 14λ + 9 ≤ 0.
//!   (MATH.md writes the end as "7 − 2√10", which is ≈ +0.675; its decimal −13.3246 is right:
//!   the end is −7 − 2√10 — tested.)
//!
//! The thesis states −2 ≤ λ ≤ 1 for both ([`THESIS_RANGE`]): sufficient, not sharp.
//!
//! *Reductions*: cubic λ = 0 is the uniform quadratic B-spline basis
//! ½(1−u)², ½(1 + 2u − 2u²), ½u²; quartic(λ = 0) = cubic(λ = 1) = ½s³, ½(1 + 3us), ½u³.
//!
//! *Segments*: B-spline-like, 3 functions per segment; segment i is
//! P_i(u) = b0(u) d_i + b1(u) d_{i+1} + b2(u) d_{i+2} over three consecutive control points,
//! with its own λ_i. Its ends (derived from the formulas above; tested):
//!
//! ```text
//! cubic:   P(0) = (d_i + d_{i+1})/2,      P(1) = (d_{i+1} + d_{i+2})/2,
//!          P′(0) = (2+λ)/2 (d_{i+1} − d_i),  P′(1) = (2+λ)/2 (d_{i+2} − d_{i+1}),
//!          P″(0) = (1+2λ) d_i − (2+λ) d_{i+1} + (1−λ) d_{i+2}  (mirrored at u = 1)
//! quartic: P(0), P(1) as for the cubic,
//!          P′(0) = (3+λ)/2 (d_{i+1} − d_i),  P′(1) = (3+λ)/2 (d_{i+2} − d_{i+1}),
//!          P″(0) = 3(1+λ)(d_i − d_{i+1}),    P″(1) = 3(1+λ)(d_{i+2} − d_{i+1})
//! ```
//!
//! So consecutive segments meet at the midpoint of their shared leg with tangents along it,
//! scaled by (2+λ)/2 (cubic) or (3+λ)/2 (quartic): C¹ when λ_i = λ_{i+1}, G¹ whenever the two
//! factors are positive — e.g. on the thesis's range λ ≥ −2 (cubic λ = −2 makes the end
//! tangent vanish, λ < −2 reverses it, although the basis stays non-negative down to −6).
//! For the quartic, P″ at the ends is parallel to the leg, so the curvature vanishes at every
//! joint from both sides (λ ≠ −3): G² for any λ_i, λ_{i+1} (the thesis's G² claim).
//!
//! Evaluation in factored form (the forms above), derivatives by the product rule.

use super::Basis;

/// Sharp non-negativity range of λ for the cubic form.
pub const CUBIC_SHARP_RANGE: (f64, f64) = (-6.0, 1.0);

/// Sharp non-negativity range of λ for the quartic form: [−7 − 2√10, 1].
pub const QUARTIC_SHARP_RANGE: (f64, f64) = (-13.324_555_320_336_759, 1.0);

/// The range the thesis states for both forms (−2 ≤ λ ≤ 1; sufficient, not sharp).
pub const THESIS_RANGE: (f64, f64) = (-2.0, 1.0);

/// Number of functions (= control points) per segment.
pub const SEGMENT_POINTS: usize = 3;

/// The cubic Liu–Tan basis b0, b1, b2 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiuTanCubic {
    /// λ: pulls the segment towards its middle control point as it grows (range [−6, 1]).
    pub lambda: f64,
}

impl LiuTanCubic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Values, first or second derivatives of b0, b1, b2 at u.
    pub fn eval3(&self, u: f64, order: usize) -> [f64; 3] {
        let l = self.lambda;
        let s = 1.0 - u;
        match order {
            0 => [
                0.5 * (1.0 - l * u) * s * s,
                0.5 * (1.0 + (2.0 + l) * u * s),
                0.5 * (1.0 - l * s) * u * u,
            ],
            // (e g)′ = e′g + e g′ with e = 1 − λu, g = s² (b0) and e = 1 − λs, g = u² (b2).
            1 => [
                0.5 * (-l * s * s - 2.0 * (1.0 - l * u) * s),
                0.5 * (2.0 + l) * (s - u),
                0.5 * (l * u * u + 2.0 * (1.0 - l * s) * u),
            ],
            // (e g)″ = 2e′g′ + e g″.
            2 => [
                0.5 * (4.0 * l * s + 2.0 * (1.0 - l * u)),
                -(2.0 + l),
                0.5 * (4.0 * l * u + 2.0 * (1.0 - l * s)),
            ],
            _ => [0.0; 3],
        }
    }
}

impl Basis for LiuTanCubic {
    fn count(&self) -> usize {
        3
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..3].copy_from_slice(&self.eval3(t, order));
    }
}

/// The quartic Liu–Tan basis b0, b1, b2 with local shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiuTanQuartic {
    /// λ: pulls the segment towards its middle control point as it grows
    /// (range [−7 − 2√10, 1]).
    pub lambda: f64,
}

impl LiuTanQuartic {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }

    /// Values, first or second derivatives of b0, b1, b2 at u.
    pub fn eval3(&self, u: f64, order: usize) -> [f64; 3] {
        let l = self.lambda;
        let s = 1.0 - u;
        // b1 = ½ q(x) with x = u s, q(x) = 1 + (3+λ)x − 2λx²; x′ = s − u, x″ = −2.
        let x = u * s;
        let dx = s - u;
        let dq = (3.0 + l) - 4.0 * l * x;
        match order {
            0 => [
                0.5 * (1.0 - l * u) * s * s * s,
                0.5 * (1.0 + (3.0 + l - 2.0 * l * x) * x),
                0.5 * (1.0 - l * s) * u * u * u,
            ],
            1 => [
                0.5 * (-l * s * s * s - 3.0 * (1.0 - l * u) * s * s),
                0.5 * dq * dx,
                0.5 * (l * u * u * u + 3.0 * (1.0 - l * s) * u * u),
            ],
            2 => [
                0.5 * (6.0 * l * s * s + 6.0 * (1.0 - l * u) * s),
                0.5 * (-4.0 * l * dx * dx - 2.0 * dq),
                0.5 * (6.0 * l * u * u + 6.0 * (1.0 - l * s) * u),
            ],
            _ => [0.0; 3],
        }
    }
}

impl Basis for LiuTanQuartic {
    fn count(&self) -> usize {
        3
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        out[..3].copy_from_slice(&self.eval3(t, order));
    }
}
