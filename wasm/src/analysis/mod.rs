//! Analysis written once for every R³ curve, against the [`ParamCurve3`] trait: a curve type
//! supplies its point and derivatives, and gets curvature, torsion, frames and arc length for
//! free; a [`crate::curve::Piecewise`] curve also gets its joint continuity and whole-curve
//! curvature/torsion sampling.
//!
//! - [`curvature`](mod@curvature) — κ = |r′×r″|/|r′|³ and the curvature vector (MATH.md,
//!   "Conventions").
//! - [`third_derivative`] — the numerical r‴ behind [`ParamCurve3::d3`].
//! - [`torsion`](mod@torsion) — τ = (r′×r″)·r‴ / |r′×r″|².
//! - [`frames`] — the Frenet frame and the rotation-minimizing frame (double reflection).
//! - [`arclength`](mod@arclength) — adaptive Gauss–Legendre arc length and its inverse.
//! - [`continuity`] — C0/C1/C2 and G0/G1/G2 classification of the joints of a piecewise curve.
//! - [`sampling`] — curvature, torsion and rotation-minimizing frames of a piecewise curve over
//!   parameter or arc length, into caller-provided buffers, and the viewer's per-segment walk
//!   (point, curvature vector, τ, polyline length).

pub mod arclength;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod closed_form_tests;
pub mod continuity;
pub mod curvature;
pub mod frames;
pub mod sampling;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod test_curves;
pub mod third_derivative;
pub mod torsion;

pub use arclength::{arclength, param_at_arclength, piecewise_arclength};
pub use continuity::{
    joint_continuity, piecewise_continuity, polygon_size, Degeneracy, JointContinuity, Residual,
    Tolerances,
};
pub use curvature::{curvature, curvature_vector};
pub use frames::{
    frenet_frame, rmf_along, rotation_minimizing_frames, Frame, RotationMinimizingFrames,
};
pub use sampling::{
    sample_curvature_torsion, sample_locations, sample_rmf, sample_segments, CurvatureSummary,
    SampleLocation, SegmentSample, SegmentSummary, Spacing,
};
pub use third_derivative::numerical_d3;
pub use torsion::{osculating_cross, torsion};

use glam::DVec3;

/// A parametric curve in R³ on its local parameter t ∈ [0, 1].
///
/// Implement [`ParamCurve3::eval`] (orders 0, 1, 2); everything else has a default. A type
/// that knows its third derivative exactly should also override [`ParamCurve3::d3`].
pub trait ParamCurve3 {
    /// The `order`-th derivative r⁽ᵒʳᵈᵉʳ⁾(t), order 0 (the point), 1 or 2.
    fn eval(&self, t: f64, order: usize) -> DVec3;

    /// The point r(t).
    fn point(&self, t: f64) -> DVec3 {
        self.eval(t, 0)
    }

    /// The first derivative r′(t).
    fn d1(&self, t: f64) -> DVec3 {
        self.eval(t, 1)
    }

    /// The second derivative r″(t).
    fn d2(&self, t: f64) -> DVec3 {
        self.eval(t, 2)
    }

    /// The third derivative r‴(t), or `None` where it cannot be computed (non-finite `t` or
    /// non-finite derivatives).
    ///
    /// The default differentiates [`ParamCurve3::d2`] numerically with the five-point stencil
    /// of [`numerical_d3`] (step h = 5·10⁻⁴, centred inside [2h, 1 − 2h], shifted to one side
    /// near t = 0 and t = 1 so that r″ is only evaluated on [0, 1]): truncation error
    /// O(h⁴ r⁽⁷⁾), rounding error about 1.5–11 ε |r″| / h. It is exact up to rounding when r″
    /// is a polynomial of degree ≤ 4 (every cubic and quartic segment: measured 6·10⁻¹³
    /// relative on a cubic); on a one-turn helix over [0, 1] the measured relative error is
    /// 4·10⁻¹² inside and 2·10⁻¹¹ at the ends.
    /// The basis layer stops at order 2 today ([`crate::basis::MAX_ORDER`]); once it offers
    /// order 3, curve types should override this with the exact value.
    fn d3(&self, t: f64) -> Option<DVec3> {
        numerical_d3(self, t)
    }

    /// Curvature κ(t) = |r′×r″| / |r′|³; `None` where r′ vanishes (a cusp or a degenerate
    /// polygon), where κ is undefined.
    fn curvature(&self, t: f64) -> Option<f64> {
        curvature(self.d1(t), self.d2(t))
    }

    /// Torsion τ(t) = (r′×r″)·r‴ / |r′×r″|²; `None` where r′×r″ vanishes (inflections,
    /// straight parts, cusps), where τ is undefined. See [`torsion()`].
    fn torsion(&self, t: f64) -> Option<f64> {
        torsion(self.d1(t), self.d2(t), self.d3(t)?)
    }

    /// The Frenet frame (T, N, B) at t; `None` where r′×r″ vanishes. See [`frenet_frame()`].
    fn frenet_frame(&self, t: f64) -> Option<Frame> {
        frenet_frame(self.d1(t), self.d2(t))
    }

    /// Arc length ∫_{t0}^{t1} |r′(t)| dt to relative accuracy `rel_tol`. See [`arclength()`].
    fn arclength(&self, t0: f64, t1: f64, rel_tol: f64) -> f64 {
        arclength(self, t0, t1, rel_tol)
    }

    /// The parameter t ∈ [0, 1] at which the arc length from t = 0 equals `s` (clamped to
    /// [0, L]). See [`param_at_arclength()`].
    fn param_at_arclength(&self, s: f64, rel_tol: f64) -> f64 {
        param_at_arclength(self, s, rel_tol)
    }
}
