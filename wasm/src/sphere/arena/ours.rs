//! The thesis's curves in the arena, on the same keyframes and times as the others.
//!
//! - [`ShapeSpline`]: the G¹ interpolating spline of 3.2 ([`SphereSpline`]: inner points
//!   v_i = Bisect(Double(q_{i−1}, q_i), q_{i+1}), ω_i = Double(v_i, q_i), slerped by the
//!   tangent scale s; segment i = Algorithm 1 (3.1.2), n = 3, on [q_i, v_i, ω_{i+1}, q_{i+1}]
//!   with one (λ1, λ2, λ3) for all segments), re-timed: segment i runs over [t_i, t_{i+1}]
//!   at u = (t − t_i)/Δ_i instead of the spline's chord-length knots. Interpolates every
//!   keyframe; G¹ (Theorem 1; C¹ only where (3+λ1)/Δ_i = (3+λ3)/Δ_{i−1} and the tangent
//!   lengths agree — in general not).
//! - [`Cumulative`]: the cumulative λμ-B curve of 3.4 ([`CumulativeCurve`],
//!   Q(u) = q0 Π_i exp(ln(q_{i−1}⁻¹q_i) B̃_i(u)) with the λμ-B basis) on exactly four
//!   keyframes, over [t0, t3] at u = (t − t0)/(t3 − t0): one piece, analytic (q″ in closed
//!   form); passes through q0 and q3 only (approximating q1, q2).

use glam::{DQuat, DVec3};

use super::{omega_of, sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::cumulative::CumulativeCurve;
use crate::sphere::quat::{conj, mul, vector_part};
use crate::sphere::spline::SphereSpline;

/// The thesis's G¹ spline (3.2) at the track's times.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeSpline {
    breaks: Vec<f64>,
    spline: SphereSpline,
}

impl ShapeSpline {
    /// The spline through `track` with (λ1, λ2, λ3) on every segment and tangent scale s.
    /// Errors: as [`SphereSpline::new`] (λ not finite, s outside [0, 4], antipodal
    /// constructions).
    pub fn new(track: &Track, lambdas: [f64; 3], s: f64) -> Result<Self, CurveError> {
        let spline = SphereSpline::new(track.keys(), &vec![lambdas; track.intervals()], s)?;
        Ok(Self {
            breaks: track.times().to_vec(),
            spline,
        })
    }

    /// The spline itself (in its own chord-length parameter).
    pub fn spline(&self) -> &SphereSpline {
        &self.spline
    }
}

impl ArenaCurve for ShapeSpline {
    fn id(&self) -> &'static str {
        "shape-spline"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let span = self.breaks[k + 1] - self.breaks[k];
        let (q, d) = self.spline.segments()[k].point_and_derivative((t - self.breaks[k]) / span)?;
        Ok((q, d * (1.0 / span)))
    }
}

/// The cumulative λμ-B curve (3.4) over [t0, t3].
#[derive(Clone, Debug, PartialEq)]
pub struct Cumulative {
    breaks: Vec<f64>,
    curve: CumulativeCurve,
}

impl Cumulative {
    /// The curve on `track`'s four keyframes with λ, μ. Errors: [`CurveError::WrongLength`]
    /// (not 4 keyframes), as [`CumulativeCurve::new`].
    pub fn new(track: &Track, lambda: f64, mu: f64) -> Result<Self, CurveError> {
        let curve = CumulativeCurve::new(track.keys(), lambda, mu).map_err(|e| match e {
            CurveError::WrongLength { given, .. } => CurveError::WrongLength {
                what: "arena keyframes for the cumulative curve (3.4 takes exactly 4)",
                expected: 4,
                given,
            },
            other => other,
        })?;
        let t = track.times();
        Ok(Self {
            breaks: vec![t[0], t[3]],
            curve,
        })
    }

    fn eval2(&self, t: f64) -> Result<[DQuat; 3], CurveError> {
        let span = self.breaks[1] - self.breaks[0];
        let [q, d1, d2] = self.curve.eval((t - self.breaks[0]) / span)?;
        Ok([q, d1 * (1.0 / span), d2 * (1.0 / (span * span))])
    }
}

impl ArenaCurve for Cumulative {
    fn id(&self) -> &'static str {
        "cumulative"
    }

    fn interpolates(&self) -> bool {
        false
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, _k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let [q, d, _] = self.eval2(t)?;
        Ok((q, d))
    }

    fn piece_omega(&self, _k: usize, t: f64) -> Result<DVec3, CurveError> {
        let [q, d, _] = self.eval2(t)?;
        Ok(omega_of(q, d))
    }

    fn piece_omega_dot(&self, _k: usize, t: f64) -> Result<DVec3, CurveError> {
        let [q, _, d2] = self.eval2(t)?;
        Ok(vector_part(mul(conj(q), d2)))
    }
}

sphere_curve_of_pieces!(ShapeSpline);
sphere_curve_of_pieces!(Cumulative);
