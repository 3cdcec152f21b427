//! One curve of any S³ kind ([`super::kinds`]): [`S3Curve`] dispatches to Algorithm 1
//! (3.1.2), the G¹ spline (3.2) or the cumulative curve (3.4), and carries the spline's chain
//! rule from its segments' local parameter to the global chord-length parameter u.

use glam::DQuat;

use super::bezier::SphereBezier;
use super::cumulative::CumulativeCurve;
use super::kinds::{check_params, Kind};
use super::quat::unit_points_from_wxyz;
use super::spline::{check_tangent_scale, SphereSpline, MAX_DATA_POINTS};
use super::SphereCurve;
use crate::error::CurveError;

/// One curve of any kind.
#[derive(Clone, Debug, PartialEq)]
pub enum S3Curve {
    /// Algorithm 1.
    Bezier(SphereBezier),
    /// The G¹ spline.
    Spline(SphereSpline),
    /// The cumulative-basis curve.
    Cumulative(CumulativeCurve),
}

impl S3Curve {
    /// The curve of `kind` on unit `points` with flat `params` (already checked) and tangent
    /// scale `s` (spline only); `lambdas` is scratch for the spline's per-segment triples.
    pub fn build(
        kind: Kind,
        points: &[DQuat],
        params: &[f64],
        s: f64,
        lambdas: &mut Vec<[f64; 3]>,
    ) -> Result<S3Curve, CurveError> {
        Ok(match kind {
            Kind::Bezier => S3Curve::Bezier(SphereBezier::new(points, params)?),
            Kind::Spline => {
                lambdas.clear();
                lambdas.extend(params.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
                S3Curve::Spline(SphereSpline::new(points, lambdas, s)?)
            }
            Kind::Cumulative => {
                S3Curve::Cumulative(CumulativeCurve::new(points, params[0], params[1])?)
            }
        })
    }

    /// q(t) and dq/dt together (spline: in the global parameter).
    pub fn point_and_derivative(&self, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        match self {
            S3Curve::Bezier(c) => c.point_and_derivative(t),
            S3Curve::Spline(c) => {
                let (i, tau, span) = c.locate(t)?;
                let (q, d) = c.segments()[i].point_and_derivative(tau)?;
                Ok((
                    q,
                    if span > 0.0 {
                        d * (1.0 / span)
                    } else {
                        d * 0.0
                    },
                ))
            }
            S3Curve::Cumulative(c) => {
                let [q, d, _] = c.eval(t)?;
                Ok((q, d))
            }
        }
    }

    /// q″(t): the cumulative curve only (in closed form, MATH.md 3.4).
    pub fn second_derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        match self {
            S3Curve::Cumulative(c) => c.second_derivative(t),
            _ => Err(CurveError::CountOutOfRange {
                what: "derivative order (2 is available for the cumulative curve only)",
                value: 2,
                min: 0,
                max: 1,
            }),
        }
    }

    /// q′ at the start and at the end of the domain (3-8, 3-9 for Algorithm 1; the
    /// cumulative curve's (3+λ) q0 ln(q0⁻¹q1), (3+μ) q3 ln(q2⁻¹q3); the spline's in its
    /// global parameter).
    pub fn end_tangents(&self) -> Result<(DQuat, DQuat), CurveError> {
        match self {
            S3Curve::Bezier(c) => Ok((c.start_tangent(), c.end_tangent())),
            S3Curve::Cumulative(c) => Ok((c.start_tangent(), c.end_tangent())),
            S3Curve::Spline(c) => {
                let (t0, t1) = c.domain();
                Ok((c.derivative_global(t0)?, c.derivative_global(t1)?))
            }
        }
    }
}

/// Joint tangents shorter than this (absolute, in the local parameter) count as vanishing:
/// with s = 0 or λ = −3 both are rounding noise (≈1e-17), whose ratio the core's relative
/// test does not catch, and whose angle is meaningless.
const VANISHING_TANGENT: f64 = 1e-12;

/// The G¹ residual (radians) at interior joint `j` of a spline, −1 where it is undefined (a
/// vanishing tangent): [`SphereSpline::g1_residual`] with an absolute vanishing test added.
pub fn g1_residual(c: &SphereSpline, j: usize) -> Result<f64, CurveError> {
    let (a, b) = c.joint_tangents(j)?;
    if a.length().min(b.length()) < VANISHING_TANGENT {
        return Ok(-1.0);
    }
    Ok(c.g1_residual(j)?.unwrap_or(-1.0))
}

impl SphereCurve for S3Curve {
    fn domain(&self) -> (f64, f64) {
        match self {
            S3Curve::Bezier(c) => c.domain(),
            S3Curve::Spline(c) => c.domain(),
            S3Curve::Cumulative(c) => c.domain(),
        }
    }

    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        match self {
            S3Curve::Bezier(c) => c.point(t),
            S3Curve::Spline(c) => c.point_global(t),
            S3Curve::Cumulative(c) => c.point(t),
        }
    }

    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.point_and_derivative(t)?.1)
    }
}

/// Largest |t| accepted: beyond [0, 1] the curves extrapolate along their great circles (and
/// the spline clamps), but for huge t the cumulative curve's polynomial exponents overflow to
/// NaN (found by the fuzz suite) — and such extrapolation means nothing anyway.
pub const MAX_ABS_T: f64 = 1e3;

/// An error unless every t is finite and |t| ≤ `bound`.
pub fn check_ts(ts: &[f64], bound: f64) -> Result<(), CurveError> {
    if let Some(index) = ts.iter().position(|t| !t.is_finite()) {
        return Err(CurveError::NotFinite {
            what: "parameter values t",
            index,
        });
    }
    match ts.iter().find(|t| t.abs() > bound) {
        Some(t) => Err(CurveError::ParamOutOfRange {
            param: "t".into(),
            value: *t,
            min: -bound,
            max: bound,
        }),
        None => Ok(()),
    }
}

impl S3Curve {
    /// The curve of kind `id` on the flat wxyz `points` (normalised here, at most
    /// [`MAX_DATA_POINTS`] for a spline) with flat `params` and tangent scale `s` (spline
    /// only), every input validated.
    pub fn from_flat(
        id: &str,
        points: &[f64],
        params: &[f64],
        s: f64,
    ) -> Result<S3Curve, CurveError> {
        let kind = Kind::from_id(id)?;
        if !points.len().is_multiple_of(4) {
            return Err(CurveError::WrongLength {
                what: "quaternion components (4 per point, wxyz)",
                expected: points.len().div_ceil(4) * 4,
                given: points.len(),
            });
        }
        S3Curve::from_buffer(kind, points, points.len() / 4, params, s)
    }

    /// The curve of `kind` on the first `count` flat wxyz points of `buffer` (the count
    /// checked against the kind before the buffer is read), as [`S3Curve::from_flat`].
    pub fn from_buffer(
        kind: Kind,
        buffer: &[f64],
        count: usize,
        params: &[f64],
        s: f64,
    ) -> Result<S3Curve, CurveError> {
        kind.check_points(count, MAX_DATA_POINTS)?;
        let points = buffer.get(..4 * count).ok_or(CurveError::WrongLength {
            what: "quaternion components (4 per point, wxyz)",
            expected: 4 * count,
            given: buffer.len(),
        })?;
        check_params(kind, count, params)?;
        let pts = unit_points_from_wxyz(points, kind.what())?;
        if kind == Kind::Spline {
            check_tangent_scale(s)?;
        }
        S3Curve::build(kind, &pts, params, s, &mut Vec::new())
    }

    /// The bound on |t|: [`MAX_ABS_T`], or twice the end of the domain where that is larger
    /// (a spline's chord-length domain grows with its keyframes: ≈ 10⁴ for 4096 of them).
    pub fn t_bound(&self) -> f64 {
        let (a, b) = self.domain();
        MAX_ABS_T.max(2.0 * a.abs().max(b.abs()))
    }

    /// [`check_ts`] with this curve's [`S3Curve::t_bound`].
    pub fn check_ts(&self, ts: &[f64]) -> Result<(), CurveError> {
        check_ts(ts, self.t_bound())
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::examples::*;
    use crate::sphere::quat::from_wxyz;

    #[test]
    fn cumulative_curve_and_its_second_derivative() {
        let pts: Vec<DQuat> = EXAMPLE1_POINTS
            .iter()
            .map(|p| crate::sphere::quat::try_normalize(from_wxyz(*p)).unwrap())
            .collect();
        let c = S3Curve::build(Kind::Cumulative, &pts, &[0.5, -1.0], 1.0, &mut Vec::new()).unwrap();
        let (a, b) = c.end_tangents().unwrap();
        let h = 1e-5;
        let fd = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
        assert!((fd - a).length() < 1e-7 * (1.0 + a.length()));
        let fd = (c.point(1.0 + h).unwrap() - c.point(1.0 - h).unwrap()) * (0.5 / h);
        assert!((fd - b).length() < 1e-7 * (1.0 + b.length()));
        assert!(c.second_derivative(0.3).is_ok());
        let bz = S3Curve::build(Kind::Bezier, &pts, &[0.0; 3], 1.0, &mut Vec::new()).unwrap();
        assert!(bz.second_derivative(0.3).is_err());
    }
}
