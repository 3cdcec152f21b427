//! The stateless S³ entry points on flat scalar-first arrays (`[w0, x0, y0, z0, w1, …]`,
//! MATH.md's boundary convention), as plain Rust: each parses its arrays into the core's
//! types (normalising quaternions), runs the curve, slerp or projection of its module, and
//! returns flat f64 values. The facade (`js::sphere`) is a list of delegates to these.

use glam::{DQuat, DVec3};

use super::curve::{check_ts, g1_residual, S3Curve, MAX_ABS_T};
use super::kinds::{check_params, Kind};
use super::projection::{rotation_from_angles, Projection, Rotation4};
use super::quat::{from_wxyz, normalize, to_wxyz, unit_points_from_wxyz};
use super::slerp::{slerp_orientations, slerp_points};
use super::spline::{SphereSpline, MAX_DATA_POINTS};
use super::SphereCurve;
use crate::error::CurveError;
use crate::text::NumFmt;

fn push4(out: &mut Vec<f64>, q: DQuat) {
    out.extend_from_slice(&to_wxyz(q));
}

fn exactly<const N: usize>(a: &[f64], what: &'static str) -> Result<[f64; N], CurveError> {
    a.try_into().map_err(|_| CurveError::WrongLength {
        what,
        expected: N,
        given: a.len(),
    })
}

/// One quaternion of 4 values (wxyz), normalised.
pub fn quat_arg(a: &[f64], what: &'static str, index: usize) -> Result<DQuat, CurveError> {
    normalize(from_wxyz(exactly::<4>(a, what)?), what, index)
}

/// The 4D rotation from 8 values (l wxyz, r wxyz), or the identity for none.
pub fn rotation_arg(rotation: &[f64]) -> Result<Rotation4, CurveError> {
    if rotation.is_empty() {
        return Ok(Rotation4::IDENTITY);
    }
    let r = exactly::<8>(rotation, "4D rotation (l then r, wxyz each)")?;
    Rotation4::from_wxyz([r[0], r[1], r[2], r[3]], [r[4], r[5], r[6], r[7]])
}

/// The projection named `id` ([`Projection::id`]).
pub fn projection_arg(id: &str) -> Result<Projection, CurveError> {
    Projection::from_id(id).ok_or_else(|| CurveError::UnknownFamily {
        id: format!("projection {id}"),
    })
}

/// The derivative order `order` ≤ `max`.
pub fn check_order(order: u32, max: usize) -> Result<usize, CurveError> {
    if order as usize > max {
        return Err(CurveError::CountOutOfRange {
            what: "derivative order",
            value: order as i64,
            min: 0,
            max,
        });
    }
    Ok(order as usize)
}

/// The curve of kind `kind` on flat arrays ([`S3Curve::from_flat`]) with the parameters `ts`
/// it is to be evaluated at checked ([`S3Curve::check_ts`]): the validation every evaluation
/// at caller-given t shares (this module's, and the fast [`super::batch`]'s).
pub fn curve_at(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
) -> Result<S3Curve, CurveError> {
    let c = S3Curve::from_flat(kind, points, params, tangent_scale)?;
    c.check_ts(ts)?;
    Ok(c)
}

/// Points (order 0), first (1) or second (2, cumulative only) derivatives of the curve of
/// kind `kind` at each t, by the exact one-t-at-a-time formulas: 4 values (wxyz) per t. (The
/// reference `s3Evaluate`; `s3EvaluateBatch` is [`super::batch::evaluate`], the fast
/// kernels, kept beside it on purpose: a different algorithm, checked against this one.)
pub fn evaluate(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, CurveError> {
    let c = curve_at(kind, points, params, tangent_scale, ts)?;
    let order = check_order(order, 2)?;
    let mut out = Vec::with_capacity(4 * ts.len());
    for &t in ts {
        let q = match order {
            0 => c.point(t)?,
            1 => c.derivative(t)?,
            _ => c.second_derivative(t)?,
        };
        push4(&mut out, q);
    }
    Ok(out)
}

/// The angular velocity ω(t) = q(t)⁻¹q′(t) (pure: its xyz) at each t: 3 values per t.
pub fn angular_velocity(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
) -> Result<Vec<f64>, CurveError> {
    let c = curve_at(kind, points, params, tangent_scale, ts)?;
    let mut out = Vec::with_capacity(3 * ts.len());
    for &t in ts {
        let w = c.angular_velocity(t)?;
        out.extend_from_slice(&[w.x, w.y, w.z]);
    }
    Ok(out)
}

/// The end tangents q′(start), q′(end): 8 values (wxyz, wxyz) ([`S3Curve::end_tangents`]).
pub fn end_tangents(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
) -> Result<Vec<f64>, CurveError> {
    let (a, b) = S3Curve::from_flat(kind, points, params, tangent_scale)?.end_tangents()?;
    Ok([to_wxyz(a), to_wxyz(b)].concat())
}

/// The G¹ spline (3.2) on flat data points, λ1..λ3 per segment, tangent scale `s`.
pub fn spline(points: &[f64], params: &[f64], s: f64) -> Result<SphereSpline, CurveError> {
    match S3Curve::from_flat("spline", points, params, s)? {
        S3Curve::Spline(c) => Ok(c),
        _ => unreachable!("S3Curve::from_flat(\"spline\") builds a spline"),
    }
}

/// The G¹ residual (radians, [`g1_residual`]) at each interior joint of the spline; −1
/// where a tangent vanishes.
pub fn g1_residuals(points: &[f64], params: &[f64], s: f64) -> Result<Vec<f64>, CurveError> {
    let c = spline(points, params, s)?;
    (1..c.segment_count()).map(|j| g1_residual(&c, j)).collect()
}

/// `f(a, b, t)` (a slerp of [`super::slerp`]) at each t, |t| ≤ [`MAX_ABS_T`]: 4 values per t.
pub fn slerp_many(
    a: &[f64],
    b: &[f64],
    ts: &[f64],
    f: fn(DQuat, DQuat, f64) -> Result<DQuat, CurveError>,
) -> Result<Vec<f64>, CurveError> {
    let a = quat_arg(a, "slerp end points", 0)?;
    let b = quat_arg(b, "slerp end points", 1)?;
    check_ts(ts, MAX_ABS_T)?;
    let mut out = Vec::with_capacity(4 * ts.len());
    for &t in ts {
        push4(&mut out, f(a, b, t)?);
    }
    Ok(out)
}

/// Slerp for points of S³ ([`slerp_points`], no hemisphere flip) at each t.
pub fn slerp_points_at(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, CurveError> {
    slerp_many(a, b, ts, slerp_points)
}

/// The shortest-path slerp for orientations ([`slerp_orientations`]) at each t.
pub fn slerp_orientations_at(a: &[f64], b: &[f64], ts: &[f64]) -> Result<Vec<f64>, CurveError> {
    slerp_many(a, b, ts, slerp_orientations)
}

/// The image of each quaternion (normalised, rotated by `rotation`) under `projection`: 3
/// values each; `Ok(Err(i))` where quaternion i lies at the pole. Rounding in a rotation
/// that sends a pole to −1 leaves the pole a vector part of ~1e-17: an image beyond 1e15 is
/// the pole.
pub fn project(
    projection: &str,
    rotation: &[f64],
    quats: &[f64],
) -> Result<Result<Vec<f64>, usize>, CurveError> {
    let pr = projection_arg(projection)?;
    let rot = rotation_arg(rotation)?;
    let pts = unit_points_from_wxyz(quats, "quaternions")?;
    let mut out = Vec::with_capacity(3 * pts.len());
    for (i, q) in pts.iter().enumerate() {
        match pr.project(rot.apply(*q)).filter(|p| p.length() <= 1e15) {
            Some(p) => out.extend_from_slice(&[p.x, p.y, p.z]),
            None => return Ok(Err(i)),
        }
    }
    Ok(Ok(out))
}

/// The inverse of [`project`]: the quaternion (wxyz) shown at each point (xyz), un-rotated;
/// `Ok(Err(i))` where point i is the image of no point of S³ (`w0` outside the unit ball).
pub fn unproject(
    projection: &str,
    rotation: &[f64],
    points: &[f64],
) -> Result<Result<Vec<f64>, usize>, CurveError> {
    let pr = projection_arg(projection)?;
    let rot = rotation_arg(rotation)?.inverse();
    if !points.len().is_multiple_of(3) {
        return Err(CurveError::WrongLength {
            what: "point coordinates (3 per point)",
            expected: points.len().div_ceil(3) * 3,
            given: points.len(),
        });
    }
    let mut out = Vec::with_capacity(points.len() / 3 * 4);
    for (i, c) in points.chunks_exact(3).enumerate() {
        match pr.unproject(DVec3::new(c[0], c[1], c[2])) {
            Some(q) => push4(&mut out, rot.apply(q)),
            None => return Ok(Err(i)),
        }
    }
    Ok(Ok(out))
}

/// The rotation by six plane angles ([`rotation_from_angles`]) as 8 values, l then r.
pub fn rotation(angles: &[f64]) -> Result<Vec<f64>, CurveError> {
    let a = exactly::<6>(angles, "rotation angles (wx, wy, wz, xy, xz, yz)")?;
    let r = rotation_from_angles(&a)?;
    Ok([to_wxyz(r.left()), to_wxyz(r.right())].concat())
}

/// `rotation` followed by the rotation sending the image of `pole` to −1
/// ([`Rotation4::with_pole`]): 8 values, l then r.
pub fn pole_rotation(rotation: &[f64], pole: &[f64]) -> Result<Vec<f64>, CurveError> {
    let p = exactly::<4>(pole, "projection pole (w, x, y, z)")?;
    let r = rotation_arg(rotation)?.with_pole(from_wxyz(p))?;
    Ok([to_wxyz(r.left()), to_wxyz(r.right())].concat())
}

/// The warnings for valid parameters of kind `kind` on `points` points outside their box.
pub fn param_warnings(
    kind: &str,
    points: u32,
    params: &[f64],
    num: NumFmt,
) -> Result<Vec<String>, CurveError> {
    let kind = Kind::from_id(kind)?;
    let count = points as usize;
    kind.check_points(count, MAX_DATA_POINTS)?;
    check_params(kind, count, params)?;
    Ok(super::warnings::warnings(kind, count, params, num))
}
