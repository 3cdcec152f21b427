//! Piecewise slerp: the great arc between consecutive keyframes, at constant speed within
//! each keyframe interval (Shoemake 1985, "Animating rotation with quaternion curves",
//! SIGGRAPH '85; the thesis's (3-3), (3-4)):
//!
//! ```text
//! q(t) = Slerp(q_i, q_{i+1}, u) = q_i (q_i⁻¹q_{i+1})ᵘ,   u = (t − t_i)/Δ_i,   t ∈ [t_i, t_{i+1}],
//! ω = ln(q_i⁻¹q_{i+1})/Δ_i (constant in the piece),   ω̇ = 0.
//! ```
//!
//! Interpolates every keyframe; C⁰ — ω jumps at every keyframe where the great circle or
//! the speed θ_i/Δ_i changes (with chordal times the speed is 1 everywhere, so only the
//! direction jumps).

use glam::{DQuat, DVec3};

use super::{sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::slerp::GreatArc;

/// Piecewise slerp on a [`Track`].
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseSlerp {
    breaks: Vec<f64>,
    arcs: Vec<GreatArc>,
}

impl PiecewiseSlerp {
    /// The piecewise slerp of `track`'s keyframes at its times. Errors:
    /// [`CurveError::Antipodal`] (not raised for a valid track).
    pub fn new(track: &Track) -> Result<Self, CurveError> {
        let q = track.keys();
        let arcs = (0..track.intervals())
            .map(|i| GreatArc::new_unit(q[i], q[i + 1], "arena keyframes", i))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            breaks: track.times().to_vec(),
            arcs,
        })
    }
}

impl ArenaCurve for PiecewiseSlerp {
    fn id(&self) -> &'static str {
        "slerp"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let span = self.breaks[k + 1] - self.breaks[k];
        let u = (t - self.breaks[k]) / span;
        let arc = &self.arcs[k];
        Ok((arc.point(u), arc.tangent(u) * (1.0 / span)))
    }

    fn piece_omega_dot(&self, _piece: usize, _t: f64) -> Result<DVec3, CurveError> {
        Ok(DVec3::ZERO)
    }
}

sphere_curve_of_pieces!(PiecewiseSlerp);
