//! The stateless functions of the documented JS API (README, "API"). Each validates its
//! input and returns a `Float64Array` (f64, no precision lost) or throws a `CurveError`:
//! delegates to [`crate::registry::flat`].

use wasm_bindgen::prelude::*;

use super::error::to_js;
#[cfg(doc)]
use crate::curve::BasisBezier;
use crate::registry::{self, flat};

/// The boundary checks and the curve builder, in the core now ([`crate::curve::batch`],
/// [`registry::bezier_curve`]); re-exported from their old place.
pub use crate::curve::batch::{check_order, check_ts};
pub use registry::bezier_curve as curve;

/// The registry of families as JSON (see [`registry::to_json`]).
#[wasm_bindgen]
pub fn families() -> String {
    registry::to_json(super::num)
}

/// Points (order 0) or first/second derivatives (order 1, 2) of a family's curve at each t:
/// 3 values per t, in one batch ([`BasisBezier::values_at`]: the λμ-B points by their own
/// kernel, two t per `simd128` register).
#[wasm_bindgen]
pub fn evaluate(
    family: &str,
    degree: i32,
    params: &[f64],
    control: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    flat::evaluate(family, degree, params, control, ts, order).map_err(to_js)
}

/// Curvature κ(t) = |r′×r″|/|r′|³ at each t; NaN where r′ = 0 (κ undefined there).
#[wasm_bindgen(js_name = curvatureAt)]
pub fn curvature_at(
    family: &str,
    degree: i32,
    params: &[f64],
    control: &[f64],
    ts: &[f64],
) -> Result<Vec<f64>, JsValue> {
    flat::curvature_at(family, degree, params, control, ts).map_err(to_js)
}

/// Basis values (order 0) or derivatives at each t: n+1 values per t (row per t).
#[wasm_bindgen(js_name = basisValues)]
pub fn basis_values(
    family: &str,
    degree: i32,
    params: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    flat::basis_values(family, degree, params, ts, order).map_err(to_js)
}

/// Degree elevation of a generalized Bernstein curve of degree n (3.1.1) to the n+2 control
/// points Q_0..Q_{n+1} of the equal ordinary Bézier curve of degree n+1.
#[wasm_bindgen(js_name = elevateDegree)]
pub fn elevate_degree(degree: i32, params: &[f64], control: &[f64]) -> Result<Vec<f64>, JsValue> {
    flat::elevate_degree(degree, params, control).map_err(to_js)
}

/// Warnings for valid parameters outside the non-negativity range (empty when none).
#[wasm_bindgen(js_name = paramWarnings)]
pub fn param_warnings(family: &str, degree: i32, params: &[f64]) -> Result<Vec<String>, JsValue> {
    flat::param_warnings(family, degree, params, super::num).map_err(to_js)
}
