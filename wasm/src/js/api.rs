//! The stateless functions of the documented JS API (README, "API"). Each validates its
//! input and returns a `Float64Array` (f64, no precision lost) or throws a `CurveError`.

use glam::DVec3;
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::analysis::ParamCurve3;
use crate::basis::GenBernstein;
use crate::curve::elevate;
#[cfg(doc)]
use crate::curve::BasisBezier;
use crate::error::CurveError;
use crate::registry::{self, control_points};

/// The boundary checks and the curve builder, in the core now ([`crate::curve::batch`],
/// [`registry::bezier_curve`]); re-exported from their old place.
pub use crate::curve::batch::{check_order, check_ts};
pub use registry::bezier_curve as curve;

fn push(out: &mut Vec<f64>, p: DVec3) {
    out.extend_from_slice(&[p.x, p.y, p.z]);
}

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
    let run = || -> Result<Vec<f64>, CurveError> {
        let c = curve(family, degree, params, control)?;
        let order = check_order(order)?;
        check_ts(ts)?;
        let mut out = vec![0.0; 3 * ts.len()];
        c.values_at(ts, order, &mut out);
        Ok(out)
    };
    run().map_err(to_js)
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
    let run = || -> Result<Vec<f64>, CurveError> {
        let c = curve(family, degree, params, control)?;
        check_ts(ts)?;
        Ok(ts
            .iter()
            .map(|&t| c.curvature(t).unwrap_or(f64::NAN))
            .collect())
    };
    run().map_err(to_js)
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
    let run = || -> Result<Vec<f64>, CurveError> {
        let basis = registry::family(family)?.basis(degree as i64, params)?;
        let order = check_order(order)?;
        check_ts(ts)?;
        let k = basis.count();
        let mut out = Vec::with_capacity(k * ts.len());
        for &t in ts {
            out.extend_from_slice(&basis.eval_array(t, order)[..k]);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// Degree elevation of a generalized Bernstein curve of degree n (3.1.1) to the n+2 control
/// points Q_0..Q_{n+1} of the equal ordinary Bézier curve of degree n+1.
#[wasm_bindgen(js_name = elevateDegree)]
pub fn elevate_degree(degree: i32, params: &[f64], control: &[f64]) -> Result<Vec<f64>, JsValue> {
    let run = || -> Result<Vec<f64>, CurveError> {
        let spec = registry::family("gen_bernstein")?;
        let n = spec.check_degree(degree as i64)?;
        spec.validate(n, params)?;
        let pts = control_points(control, spec.control_points(n))?;
        let mut out = Vec::with_capacity(3 * (n + 2));
        for q in elevate(&GenBernstein::new(n, params), &pts) {
            push(&mut out, q);
        }
        Ok(out)
    };
    run().map_err(to_js)
}

/// Warnings for valid parameters outside the non-negativity range (empty when none).
#[wasm_bindgen(js_name = paramWarnings)]
pub fn param_warnings(family: &str, degree: i32, params: &[f64]) -> Result<Vec<String>, JsValue> {
    let run = || -> Result<Vec<String>, CurveError> {
        let spec = registry::family(family)?;
        let n = spec.check_degree(degree as i64)?;
        spec.validate(n, params)?;
        Ok(spec.warnings(n, params, super::num))
    };
    run().map_err(to_js)
}
