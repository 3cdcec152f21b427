//! The stateless R³ entry points on flat arrays (control points xyz after xyz, parameters in
//! the registry's order), as plain Rust: each builds its family's curve or basis from the
//! registry — every input validated — and returns flat f64 values. The facade (`js::api`) is
//! a list of delegates to these.

use super::{bezier_curve, control_points, family};
use crate::basis::{GenBernstein, SharedBasis};
use crate::curve::batch::{check_order, check_ts};
use crate::curve::{elevate, ParamCurve3};
use crate::error::CurveError;
use crate::text::NumFmt;

/// Points (order 0) or first/second derivatives (1, 2) of the family's curve at each
/// t ∈ [0, 1]: 3 values per t, in one batch ([`crate::curve::BasisBezier::values_at`]).
pub fn evaluate(
    id: &str,
    degree: i32,
    params: &[f64],
    control: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, CurveError> {
    let c = bezier_curve(id, degree, params, control)?;
    let order = check_order(order)?;
    check_ts(ts)?;
    let mut out = vec![0.0; 3 * ts.len()];
    c.values_at(ts, order, &mut out);
    Ok(out)
}

/// Curvature κ(t) = |r′×r″|/|r′|³ ([`ParamCurve3::curvature`]) at each t; NaN where r′ = 0.
pub fn curvature_at(
    id: &str,
    degree: i32,
    params: &[f64],
    control: &[f64],
    ts: &[f64],
) -> Result<Vec<f64>, CurveError> {
    let c = bezier_curve(id, degree, params, control)?;
    check_ts(ts)?;
    Ok(ts
        .iter()
        .map(|&t| c.curvature(t).unwrap_or(f64::NAN))
        .collect())
}

/// The basis functions' values (order 0) or derivatives at each t: n + 1 values per t.
pub fn basis_values(
    id: &str,
    degree: i32,
    params: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, CurveError> {
    rows(&family(id)?.basis(degree as i64, params)?, ts, order)
}

/// One segment's basis values (order 0) or derivatives at each t, from that segment's
/// parameters ([`super::FamilySpec::segment_basis`]: any family, a spline's segment basis
/// too): one row of values per t.
pub fn segment_basis_values(
    id: &str,
    degree: i32,
    params: &[f64],
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, CurveError> {
    rows(
        &family(id)?.segment_basis(degree as i64, params)?,
        ts,
        order,
    )
}

/// The values (order 0) or derivatives of every function of `basis` at each t: a row per t.
fn rows(basis: &SharedBasis, ts: &[f64], order: u32) -> Result<Vec<f64>, CurveError> {
    let order = check_order(order)?;
    check_ts(ts)?;
    let k = basis.count();
    let mut out = Vec::with_capacity(k * ts.len());
    for &t in ts {
        out.extend_from_slice(&basis.eval_array(t, order)[..k]);
    }
    Ok(out)
}

/// Degree elevation ([`elevate`], 3.1.1) of the generalized Bernstein curve of degree n: the
/// n + 2 control points of the equal ordinary Bézier curve of degree n + 1, xyz each.
pub fn elevate_degree(
    degree: i32,
    params: &[f64],
    control: &[f64],
) -> Result<Vec<f64>, CurveError> {
    let spec = family("gen_bernstein")?;
    let n = spec.check_degree(degree as i64)?;
    spec.validate(n, params)?;
    let pts = control_points(control, spec.control_points(n))?;
    let q = elevate(&GenBernstein::new(n, params), &pts);
    Ok(q.iter().flat_map(|p| p.to_array()).collect())
}

/// The warnings for valid parameters outside the non-negativity range.
pub fn param_warnings(
    id: &str,
    degree: i32,
    params: &[f64],
    num: NumFmt,
) -> Result<Vec<String>, CurveError> {
    let spec = family(id)?;
    let n = spec.check_degree(degree as i64)?;
    spec.validate(n, params)?;
    Ok(spec.warnings(n, params, num))
}
