//! Builders: from a family's validated [`Inputs`] to the shared [`Piecewise`] representation.
//! Each registry entry names its builder; a builder reuses the allocations of `out`.

use super::{FamilySpec, Inputs};
use crate::basis::{FamilyBasis, GenBernstein, LambdaMu};
use crate::curve::{BasisBezier, Piecewise};
use crate::error::CurveError;

/// A builder: fills `out` from inputs the registry has already validated.
pub type Builder = fn(&FamilySpec, &Inputs, &mut Piecewise) -> Result<(), CurveError>;

/// The basis of a single-curve family from its global parameters (already validated).
pub fn single_basis(f: &FamilySpec, n: usize, global: &[f64]) -> Result<FamilyBasis, CurveError> {
    match f.id {
        "lambda_mu" => Ok(FamilyBasis::LambdaMu(LambdaMu::new(global[0], global[1]))),
        "gen_bernstein" => Ok(FamilyBasis::GenBernstein(GenBernstein::new(n, global))),
        _ => Err(CurveError::NotSingle { family: f.id }),
    }
}

/// Single-curve families: one segment on all the control points.
pub fn single(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    let basis = single_basis(f, inputs.degree, inputs.global)?;
    out.segments.clear();
    out.spans.clear();
    out.segments.push(BasisBezier::new(basis, inputs.points));
    out.spans.push(1.0);
    out.closed = false;
    Ok(())
}
