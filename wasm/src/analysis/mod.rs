//! Analysis written once for every R³ curve, against the curve trait [`ParamCurve3`] (which
//! lives beside the curves, in [`crate::curve`]: this layer depends on the curves, never the
//! other way round): a curve type supplies its point and derivatives — and with them its
//! curvature and torsion ([`crate::curve::curvature`], [`crate::curve::torsion`], re-exported
//! here) — and gets frames and arc length for free through [`CurveAnalysis`]; a
//! [`crate::curve::Piecewise`] curve also gets its joint continuity and whole-curve
//! curvature/torsion sampling.
//!
//! - [`frames`] — the Frenet frame and the rotation-minimizing frame (double reflection).
//! - [`arclength`](mod@arclength) — adaptive Gauss–Legendre arc length and its inverse.
//! - [`continuity`] — C0/C1/C2 and G0/G1/G2 classification of the joints of a piecewise curve.
//! - [`sampling`] — curvature, torsion and rotation-minimizing frames of a piecewise curve over
//!   parameter or arc length, into caller-provided buffers, and the viewer's per-segment walk
//!   (point, curvature vector, τ, polyline length).
//! - [`spline_geometry`] — a piecewise curve at its global parameter: derivatives of order
//!   1–3 (the third exact, from the segments' Bézier form), curvature vector, torsion.
//! - [`spline`] — a registry family's spline built once from its flat inputs, and every
//!   quantity the R³ constructions of the library API report (Bézier forms, geometry, end
//!   curvatures, the Gamma- and Beta-splines' constructions, joint continuity).
//! - [`viewer`] — the R³ viewer's sampler: a registry family's curve, its samples, comb,
//!   joints and basis plot in reused buffers (the facade hands them to JS as views).

pub mod arclength;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod closed_form_tests;
pub mod continuity;
pub mod frames;
pub mod sampling;
pub mod spline;
pub mod spline_geometry;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod test_curves;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod third_derivative_tests;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod torsion_tests;
pub mod viewer;
mod viewer_local;

pub use crate::curve::{curvature, third_derivative, torsion, ParamCurve3};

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
    sample_curvature_torsion, sample_locations, sample_rmf, sample_segment, sample_segments,
    CurvatureSummary, SampleLocation, SegmentSample, SegmentSummary, Spacing,
};
pub use third_derivative::numerical_d3;
pub use torsion::{osculating_cross, torsion};

/// What the analysis layer adds to every [`ParamCurve3`]: the Frenet frame and arc length
/// (implemented once, for every curve type, by the blanket impl).
pub trait CurveAnalysis: ParamCurve3 {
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

impl<C: ParamCurve3 + ?Sized> CurveAnalysis for C {}
