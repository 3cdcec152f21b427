//! The constructions of chapter 3 on flat scalar-first arrays, as plain Rust (the library
//! API's `s3c`, issue 13; the facade `js::s3_constructions` is a list of delegates to these):
//! the quaternion algebra on any quaternion ([`super::quat`]'s `*_checked` functions, taken
//! as given, not normalised), Algorithm 1's elevated points and de Casteljau levels
//! ([`super::bezier`]), Theorem 1 and its check ([`super::joining`]), and the spline's inner
//! points, end tangents, joint ratios and knots ([`super::spline`]). Curves take flat wxyz
//! arrays normalised on entry and are validated as `s3Evaluate` validates them
//! ([`S3Curve::from_flat`]).

use glam::DQuat;

use super::bezier::{SphereBezier, MAX_DEGREE};
use super::curve::{check_ts, S3Curve, MAX_ABS_T};
use super::flat::spline;
use super::joining::{g1_joint, theorem1_join};
use super::kinds::{check_params, Kind};
use super::quat::{from_wxyz, points_to_wxyz, to_wxyz};
use super::spline::{SphereSpline, MAX_DATA_POINTS};
use super::viewer::{MAX_S3_POINTS, MAX_S3_SAMPLES};
use crate::error::CurveError;

/// One quaternion of 4 values, not normalised: `p` (index 0) or `q` (index 1) of the algebra.
pub fn quat_of(a: &[f64], index: usize) -> Result<DQuat, CurveError> {
    match a {
        [w, x, y, z] => Ok(from_wxyz([*w, *x, *y, *z])),
        _ => Err(CurveError::WrongLength {
            what: if index == 0 {
                "quaternion p (w, x, y, z)"
            } else {
                "quaternion q (w, x, y, z)"
            },
            expected: 4,
            given: a.len(),
        }),
    }
}

/// `f(q)` of one quaternion of the algebra, wxyz.
pub fn unary(q: &[f64], f: fn(DQuat) -> Result<DQuat, CurveError>) -> Result<Vec<f64>, CurveError> {
    Ok(to_wxyz(f(quat_of(q, 0)?)?).to_vec())
}

/// `f(p, q)` of two quaternions of the algebra, wxyz.
pub fn binary(
    p: &[f64],
    q: &[f64],
    f: fn(DQuat, DQuat) -> Result<DQuat, CurveError>,
) -> Result<Vec<f64>, CurveError> {
    Ok(to_wxyz(f(quat_of(p, 0)?, quat_of(q, 1)?)?).to_vec())
}

/// q^t = exp(t ln q) of one quaternion of the algebra ([`super::quat::power_checked`]), wxyz.
pub fn power(q: &[f64], t: f64) -> Result<Vec<f64>, CurveError> {
    Ok(to_wxyz(super::quat::power_checked(quat_of(q, 0)?, t)?).to_vec())
}

/// The Algorithm-1 curve (kind `bezier`) on flat wxyz points and λ1..λn.
pub fn bezier(points: &[f64], lambdas: &[f64]) -> Result<SphereBezier, CurveError> {
    match S3Curve::from_flat("bezier", points, lambdas, 1.0)? {
        S3Curve::Bezier(c) => Ok(c),
        _ => unreachable!("S3Curve::from_flat(\"bezier\") builds an Algorithm-1 curve"),
    }
}

/// Every de Casteljau level of Algorithm 1 at t (|t| ≤ [`MAX_ABS_T`]), concatenated, wxyz.
pub fn de_casteljau_levels(
    points: &[f64],
    lambdas: &[f64],
    t: f64,
) -> Result<Vec<f64>, CurveError> {
    check_ts(&[t], MAX_ABS_T)?;
    let levels = bezier(points, lambdas)?.de_casteljau_levels(t)?;
    Ok(levels.iter().flat_map(|l| points_to_wxyz(l)).collect())
}

/// Theorem 1: the second curve's Q0, Q1 (wxyz, wxyz), its λ checked against their hard range
/// when their count is a degree.
pub fn theorem1(
    points: &[f64],
    lambdas: &[f64],
    second_lambdas: &[f64],
    mu: f64,
) -> Result<Vec<f64>, CurveError> {
    if (1..=MAX_DEGREE).contains(&second_lambdas.len()) {
        check_params(Kind::Bezier, second_lambdas.len() + 1, second_lambdas)?;
    }
    let [q0, q1] = theorem1_join(&bezier(points, lambdas)?, second_lambdas, mu)?;
    Ok(points_to_wxyz(&[q0, q1]))
}

/// The joint of two Algorithm-1 curves measured ([`g1_joint`]): [‖Pn − Q0‖, tangent angle,
/// μ, Q1's distance from the great circle of P_{n−1}, Pn].
pub fn g1_check(
    points: &[f64],
    lambdas: &[f64],
    second_points: &[f64],
    second_lambdas: &[f64],
) -> Result<Vec<f64>, CurveError> {
    let first = bezier(points, lambdas)?;
    let c = g1_joint(&first, &bezier(second_points, second_lambdas)?)?;
    Ok(vec![c.g0_gap, c.tangent_angle, c.mu, c.off_circle])
}

/// The spline's inner Bézier points v_0..v_m, then ω_0..ω_m, wxyz each.
pub fn inner_points(c: &SphereSpline) -> Result<Vec<f64>, CurveError> {
    let (v, w) = c.inner_points()?;
    Ok([points_to_wxyz(&v), points_to_wxyz(&w)].concat())
}

/// Each segment's end tangents q′_i(0), q′_i(1): 8 values per segment.
pub fn end_tangents(c: &SphereSpline) -> Vec<f64> {
    let t = c.segment_end_tangents();
    t.iter()
        .flat_map(|(a, b)| points_to_wxyz(&[*a, *b]))
        .collect()
}

/// The tangent ratio μ_i at each interior joint i = 1..m−1: [measured, formula] per joint.
pub fn joint_ratios(c: &SphereSpline) -> Result<Vec<f64>, CurveError> {
    let mut out = Vec::with_capacity(2 * c.segment_count());
    for j in 1..c.segment_count() {
        out.extend_from_slice(&[c.joint_ratio_measured(j)?, c.joint_ratio_formula(j)?]);
    }
    Ok(out)
}

/// `f` of the G¹ spline on flat data points, λ1..λ3 per segment, tangent scale `s`.
pub fn of_spline<T>(
    points: &[f64],
    params: &[f64],
    s: f64,
    f: impl FnOnce(&SphereSpline) -> Result<T, CurveError>,
) -> Result<T, CurveError> {
    f(&spline(points, params, s)?)
}

/// The limits of every layer: [spline keyframes in the core and the library API, keyframes of
/// the viewer's sampler, Bézier control points, viewer samples, the bound on |t|].
pub fn limits() -> Vec<f64> {
    [
        MAX_DATA_POINTS,
        MAX_S3_POINTS,
        MAX_DEGREE + 1,
        MAX_S3_SAMPLES,
    ]
    .map(|n| n as f64)
    .into_iter()
    .chain([MAX_ABS_T])
    .collect()
}
