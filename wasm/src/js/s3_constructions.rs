//! Every S³ construction of chapter 3 for JS, in f64 (issue 13): the quaternion algebra on any
//! quaternion ([`crate::sphere::quat`], the `*_checked` functions), Algorithm 1's elevated
//! points and de Casteljau levels ([`crate::sphere::bezier`]), Theorem 1
//! ([`crate::sphere::joining`]) and the spline's inner points, end tangents, joint ratios and
//! knots ([`crate::sphere::spline`]). Each function converts, delegates and converts back:
//! the mathematics and its documentation are in the core. In the library module only (cargo
//! feature `api`), so that the viewer's S³ module stays within its size budget.
//!
//! Conventions: a quaternion is 4 values `[w, x, y, z]`; the algebra takes it as given (not
//! normalised); curves take flat wxyz arrays normalised on entry, validated as `s3Evaluate`
//! validates them (so a spline takes up to 4096 data points, [`MAX_DATA_POINTS`]).

use glam::DQuat;
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::error::CurveError;
use crate::sphere::bezier::{SphereBezier, MAX_DEGREE};
use crate::sphere::curve::{check_ts, S3Curve, MAX_ABS_T};
use crate::sphere::joining::{g1_joint, theorem1_join};
use crate::sphere::kinds::{check_params, Kind};
use crate::sphere::quat::{self, from_wxyz, points_to_wxyz, to_wxyz};
use crate::sphere::spline::{SphereSpline, MAX_DATA_POINTS};
use crate::sphere::viewer::{MAX_S3_POINTS, MAX_S3_SAMPLES};

type Res<T> = Result<T, JsValue>;

/// One quaternion from 4 values, not normalised.
fn quat_of(a: &[f64], index: usize) -> Result<DQuat, CurveError> {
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

fn unary(q: &[f64], f: fn(DQuat) -> Result<DQuat, CurveError>) -> Res<Vec<f64>> {
    quat_of(q, 0)
        .and_then(f)
        .map(|r| to_wxyz(r).to_vec())
        .map_err(to_js)
}

fn binary(p: &[f64], q: &[f64], f: fn(DQuat, DQuat) -> Result<DQuat, CurveError>) -> Res<Vec<f64>> {
    let run = || Ok(to_wxyz(f(quat_of(p, 0)?, quat_of(q, 1)?)?).to_vec());
    run().map_err(to_js)
}

/// The Hamilton product p q of any quaternions (1.3.2).
#[wasm_bindgen(js_name = s3QuatProduct)]
pub fn s3_quat_product(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::product_checked)
}

/// The conjugate q* = (w, −v).
#[wasm_bindgen(js_name = s3QuatConjugate)]
pub fn s3_quat_conjugate(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::conjugate_checked)
}

/// The inverse q⁻¹ = q* / ‖q‖² (`zero-norm` for q = 0).
#[wasm_bindgen(js_name = s3QuatInverse)]
pub fn s3_quat_inverse(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::inverse_checked)
}

/// The norm ‖q‖.
#[wasm_bindgen(js_name = s3QuatNorm)]
pub fn s3_quat_norm(q: &[f64]) -> Res<f64> {
    quat_of(q, 0).and_then(quat::norm_checked).map_err(to_js)
}

/// ln q = (ln‖q‖, v̂ atan2(‖v‖, w)) (`zero-norm` for q = 0 and negative real q).
#[wasm_bindgen(js_name = s3QuatLog)]
pub fn s3_quat_log(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::log_checked)
}

/// exp q = e^w (cos‖v‖, v̂ sin‖v‖).
#[wasm_bindgen(js_name = s3QuatExp)]
pub fn s3_quat_exp(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::exp_checked)
}

/// q^t = exp(t ln q).
#[wasm_bindgen(js_name = s3QuatPower)]
pub fn s3_quat_power(q: &[f64], t: f64) -> Res<Vec<f64>> {
    let run = || Ok(to_wxyz(quat::power_checked(quat_of(q, 0)?, t)?).to_vec());
    run().map_err(to_js)
}

/// Double(p, q) = 2(p·q)q − p (3.2.2).
#[wasm_bindgen(js_name = s3Double)]
pub fn s3_double(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::double_checked)
}

/// Bisect(p, q) = (p+q)/‖p+q‖ (3.2.2).
#[wasm_bindgen(js_name = s3Bisect)]
pub fn s3_bisect(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::bisect_checked)
}

fn bezier(points: &[f64], lambdas: &[f64]) -> Result<SphereBezier, CurveError> {
    match S3Curve::from_flat("bezier", points, lambdas, 1.0)? {
        S3Curve::Bezier(c) => Ok(c),
        _ => unreachable!("S3Curve::from_flat(\"bezier\") builds an Algorithm-1 curve"),
    }
}

fn spline(points: &[f64], params: &[f64], s: f64) -> Result<SphereSpline, CurveError> {
    match S3Curve::from_flat("spline", points, params, s)? {
        S3Curve::Spline(c) => Ok(c),
        _ => unreachable!("S3Curve::from_flat(\"spline\") builds a spline"),
    }
}

/// Algorithm 1's elevated points Q⁰_0..Q⁰_{n+1} (step 1 of 3.1.2): wxyz each.
#[wasm_bindgen(js_name = s3ElevatedPoints)]
pub fn s3_elevated_points(points: &[f64], lambdas: &[f64]) -> Res<Vec<f64>> {
    bezier(points, lambdas)
        .map(|c| points_to_wxyz(c.elevated_points()))
        .map_err(to_js)
}

/// Every de Casteljau level of Algorithm 1 at t (the nested forms (3-6)): level 0 (n+2
/// points), level 1 (n+1), …, level n+1 (q(t)), concatenated, wxyz each.
#[wasm_bindgen(js_name = s3DeCasteljauLevels)]
pub fn s3_de_casteljau_levels(points: &[f64], lambdas: &[f64], t: f64) -> Res<Vec<f64>> {
    let run = || {
        check_ts(&[t], MAX_ABS_T)?;
        let levels = bezier(points, lambdas)?.de_casteljau_levels(t)?;
        Ok(levels.iter().flat_map(|l| points_to_wxyz(l)).collect())
    };
    run().map_err(to_js)
}

/// Theorem 1 (3-12): the second curve's Q0, Q1 (8 values) joining it G¹ with ratio μ to the
/// first curve (its points and λ), given the second's λ1..λn′.
#[wasm_bindgen(js_name = s3Theorem1Join)]
pub fn s3_theorem1_join(
    points: &[f64],
    lambdas: &[f64],
    second_lambdas: &[f64],
    mu: f64,
) -> Res<Vec<f64>> {
    let run = || {
        if (1..=MAX_DEGREE).contains(&second_lambdas.len()) {
            check_params(Kind::Bezier, second_lambdas.len() + 1, second_lambdas)?;
        }
        let [q0, q1] = theorem1_join(&bezier(points, lambdas)?, second_lambdas, mu)?;
        Ok(points_to_wxyz(&[q0, q1]))
    };
    run().map_err(to_js)
}

/// The joint of two Algorithm-1 curves measured: [‖Pn − Q0‖, tangent angle, μ, Q1's
/// distance from the great circle of P_{n−1}, Pn] (NaN where undefined).
#[wasm_bindgen(js_name = s3G1Joint)]
pub fn s3_g1_joint(
    points: &[f64],
    lambdas: &[f64],
    second_points: &[f64],
    second_lambdas: &[f64],
) -> Res<Vec<f64>> {
    let run = || {
        let c = g1_joint(
            &bezier(points, lambdas)?,
            &bezier(second_points, second_lambdas)?,
        )?;
        Ok(vec![c.g0_gap, c.tangent_angle, c.mu, c.off_circle])
    };
    run().map_err(to_js)
}

/// The spline's inner Bézier points (3.2.2): v_0..v_m, then ω_0..ω_m, wxyz each.
#[wasm_bindgen(js_name = s3SplineInnerPoints)]
pub fn s3_spline_inner_points(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    let run = || {
        let (v, w) = spline(points, params, tangent_scale)?.inner_points()?;
        Ok([points_to_wxyz(&v), points_to_wxyz(&w)].concat())
    };
    run().map_err(to_js)
}

/// Each segment's end tangents q′_i(0), q′_i(1) in its local parameter: 8 values per segment.
#[wasm_bindgen(js_name = s3SplineEndTangents)]
pub fn s3_spline_end_tangents(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    let run = || {
        let t = spline(points, params, tangent_scale)?.segment_end_tangents();
        Ok(t.iter()
            .flat_map(|(a, b)| points_to_wxyz(&[*a, *b]))
            .collect())
    };
    run().map_err(to_js)
}

/// The tangent ratio μ_i at each interior joint i = 1..m−1: [measured, formula] per joint.
#[wasm_bindgen(js_name = s3SplineJointRatios)]
pub fn s3_spline_joint_ratios(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    let run = || {
        let c = spline(points, params, tangent_scale)?;
        let mut out = Vec::with_capacity(2 * c.segment_count());
        for j in 1..c.segment_count() {
            out.extend_from_slice(&[c.joint_ratio_measured(j)?, c.joint_ratio_formula(j)?]);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// The arc-length knots of the keyframe polygon: cumulative great-circle angles ∠(q_i, q_{i+1}).
#[wasm_bindgen(js_name = s3ArcLengthKnots)]
pub fn s3_arc_length_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    spline(points, params, tangent_scale)
        .map(|c| c.arc_length_knots())
        .map_err(to_js)
}

/// The curve-length knots: cumulative lengths ∫‖q′_i‖ of the segments themselves (quadrature).
#[wasm_bindgen(js_name = s3CurveLengthKnots)]
pub fn s3_curve_length_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    let run = || spline(points, params, tangent_scale)?.curve_length_knots();
    run().map_err(to_js)
}

/// The limits of every layer: [spline keyframes in the core and the library API (4096),
/// keyframes of the viewer's sampler (64), Bézier control points (11), viewer samples (8192),
/// the bound on |t| (10³, or 2·t_m for a longer spline)].
#[wasm_bindgen(js_name = s3Limits)]
pub fn s3_limits() -> Vec<f64> {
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
