//! Every S³ construction of chapter 3 for JS, in f64 (issue 13): delegates to
//! [`crate::sphere::constructions`], where the conversions, the checks and the mathematics
//! are — the quaternion algebra on any quaternion ([`crate::sphere::quat`], the `*_checked`
//! functions), Algorithm 1's elevated points and de Casteljau levels
//! ([`crate::sphere::bezier`]), Theorem 1 ([`crate::sphere::joining`]) and the spline's inner
//! points, end tangents, joint ratios and knots ([`crate::sphere::spline`]). In the library
//! module only (cargo feature `api`), so that the viewer's S³ module stays within its size
//! budget.
//!
//! Conventions: a quaternion is 4 values `[w, x, y, z]`; the algebra takes it as given (not
//! normalised); curves take flat wxyz arrays normalised on entry, validated as `s3Evaluate`
//! validates them (so a spline takes up to 4096 data points).

use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::sphere::constructions::{self as c, binary, of_spline, unary};
use crate::sphere::quat::{self, points_to_wxyz};

type Res<T> = Result<T, JsValue>;

/// The Hamilton product p q of any quaternions (1.3.2).
#[wasm_bindgen(js_name = s3QuatProduct)]
pub fn s3_quat_product(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::product_checked).map_err(to_js)
}

/// The conjugate q* = (w, −v).
#[wasm_bindgen(js_name = s3QuatConjugate)]
pub fn s3_quat_conjugate(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::conjugate_checked).map_err(to_js)
}

/// The inverse q⁻¹ = q* / ‖q‖² (`zero-norm` for q = 0).
#[wasm_bindgen(js_name = s3QuatInverse)]
pub fn s3_quat_inverse(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::inverse_checked).map_err(to_js)
}

/// The norm ‖q‖.
#[wasm_bindgen(js_name = s3QuatNorm)]
pub fn s3_quat_norm(q: &[f64]) -> Res<f64> {
    c::quat_of(q, 0).and_then(quat::norm_checked).map_err(to_js)
}

/// ln q = (ln‖q‖, v̂ atan2(‖v‖, w)) (`zero-norm` for q = 0 and negative real q).
#[wasm_bindgen(js_name = s3QuatLog)]
pub fn s3_quat_log(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::log_checked).map_err(to_js)
}

/// exp q = e^w (cos‖v‖, v̂ sin‖v‖).
#[wasm_bindgen(js_name = s3QuatExp)]
pub fn s3_quat_exp(q: &[f64]) -> Res<Vec<f64>> {
    unary(q, quat::exp_checked).map_err(to_js)
}

/// q^t = exp(t ln q).
#[wasm_bindgen(js_name = s3QuatPower)]
pub fn s3_quat_power(q: &[f64], t: f64) -> Res<Vec<f64>> {
    c::power(q, t).map_err(to_js)
}

/// Double(p, q) = 2(p·q)q − p (3.2.2).
#[wasm_bindgen(js_name = s3Double)]
pub fn s3_double(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::double_checked).map_err(to_js)
}

/// Bisect(p, q) = (p+q)/‖p+q‖ (3.2.2).
#[wasm_bindgen(js_name = s3Bisect)]
pub fn s3_bisect(p: &[f64], q: &[f64]) -> Res<Vec<f64>> {
    binary(p, q, quat::bisect_checked).map_err(to_js)
}

/// Algorithm 1's elevated points Q⁰_0..Q⁰_{n+1} (step 1 of 3.1.2): wxyz each.
#[wasm_bindgen(js_name = s3ElevatedPoints)]
pub fn s3_elevated_points(points: &[f64], lambdas: &[f64]) -> Res<Vec<f64>> {
    c::bezier(points, lambdas)
        .map(|c| points_to_wxyz(c.elevated_points()))
        .map_err(to_js)
}

/// Every de Casteljau level of Algorithm 1 at t (the nested forms (3-6)): level 0 (n+2
/// points), level 1 (n+1), …, level n+1 (q(t)), concatenated, wxyz each.
#[wasm_bindgen(js_name = s3DeCasteljauLevels)]
pub fn s3_de_casteljau_levels(points: &[f64], lambdas: &[f64], t: f64) -> Res<Vec<f64>> {
    c::de_casteljau_levels(points, lambdas, t).map_err(to_js)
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
    c::theorem1(points, lambdas, second_lambdas, mu).map_err(to_js)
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
    c::g1_check(points, lambdas, second_points, second_lambdas).map_err(to_js)
}

/// The spline's inner Bézier points (3.2.2): v_0..v_m, then ω_0..ω_m, wxyz each.
#[wasm_bindgen(js_name = s3SplineInnerPoints)]
pub fn s3_spline_inner_points(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    of_spline(points, params, tangent_scale, c::inner_points).map_err(to_js)
}

/// Each segment's end tangents q′_i(0), q′_i(1) in its local parameter: 8 values per segment.
#[wasm_bindgen(js_name = s3SplineEndTangents)]
pub fn s3_spline_end_tangents(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    of_spline(points, params, tangent_scale, |c| Ok(c::end_tangents(c))).map_err(to_js)
}

/// The tangent ratio μ_i at each interior joint i = 1..m−1: [measured, formula] per joint.
#[wasm_bindgen(js_name = s3SplineJointRatios)]
pub fn s3_spline_joint_ratios(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    of_spline(points, params, tangent_scale, c::joint_ratios).map_err(to_js)
}

/// The arc-length knots of the keyframe polygon: cumulative great-circle angles ∠(q_i, q_{i+1}).
#[wasm_bindgen(js_name = s3ArcLengthKnots)]
pub fn s3_arc_length_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    of_spline(points, params, tangent_scale, |c| Ok(c.arc_length_knots())).map_err(to_js)
}

/// The curve-length knots: cumulative lengths ∫‖q′_i‖ of the segments themselves (quadrature).
#[wasm_bindgen(js_name = s3CurveLengthKnots)]
pub fn s3_curve_length_knots(points: &[f64], params: &[f64], tangent_scale: f64) -> Res<Vec<f64>> {
    of_spline(points, params, tangent_scale, |c| c.curve_length_knots()).map_err(to_js)
}

/// The limits of every layer: [spline keyframes in the core and the library API (4096),
/// keyframes of the viewer's sampler (64), Bézier control points (11), viewer samples (8192),
/// the bound on |t| (10³, or 2·t_m for a longer spline)].
#[wasm_bindgen(js_name = s3Limits)]
pub fn s3_limits() -> Vec<f64> {
    c::limits()
}
