//! Builders: from a family's validated [`Inputs`] to the shared [`Piecewise`] representation.
//! Each registry entry names its builder; a builder reuses the allocations of `out`.

use super::{FamilySpec, Inputs};
use glam::DVec3;

use crate::basis::{
    FamilyBasis, GenBernstein, LambdaMu, LiuTanCubic, LiuTanQuartic, WuB, WuU, WuXia, XuWangCubic,
    XuWangQuartic, MAX_FUNCTIONS,
};
use crate::curve::joining::{join_chain, Joint};
use crate::curve::{beta_spline, gamma_spline, BasisBezier, BetaJoint, Piecewise};
use crate::error::CurveError;

/// A builder: fills `out` from inputs the registry has already validated.
pub type Builder = fn(&FamilySpec, &Inputs, &mut Piecewise) -> Result<(), CurveError>;

/// The basis of a single-curve family from its global parameters (already validated).
pub fn single_basis(f: &FamilySpec, n: usize, global: &[f64]) -> Result<FamilyBasis, CurveError> {
    match f.id {
        "lambda_mu" => Ok(FamilyBasis::LambdaMu(LambdaMu::new(global[0], global[1]))),
        "gen_bernstein" => Ok(FamilyBasis::GenBernstein(GenBernstein::new(n, global))),
        "wu_b" => Ok(FamilyBasis::WuB(WuB::new(global[0]))),
        "wu_u" => Ok(FamilyBasis::WuU(WuU::new(global[0]))),
        "wu_xia" => Ok(FamilyBasis::WuXia(WuXia::from_params(n, global))),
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

/// The per-segment basis of a B-spline-like family (1.2.3, 1.2.4) for segment parameter λ.
fn segment_basis(f: &FamilySpec, lambda: f64) -> Result<FamilyBasis, CurveError> {
    match f.id {
        "liu_tan_cubic" => Ok(FamilyBasis::LiuTanCubic(LiuTanCubic::new(lambda))),
        "liu_tan_quartic" => Ok(FamilyBasis::LiuTanQuartic(LiuTanQuartic::new(lambda))),
        "xu_wang_cubic" => Ok(FamilyBasis::XuWangCubic(XuWangCubic::new(lambda))),
        "xu_wang_quartic" => Ok(FamilyBasis::XuWangQuartic(XuWangQuartic::new(lambda))),
        _ => Err(CurveError::NotSingle { family: f.id }),
    }
}

/// B-spline-like families: segment i is Σ_j b_j(t; λ_i) d_{i+j} over the `window`
/// consecutive points from d_i (indices mod N for a closed polygon).
pub fn b_spline_like(
    f: &FamilySpec,
    inputs: &Inputs,
    out: &mut Piecewise,
) -> Result<(), CurveError> {
    let super::Topology::Spline { window, .. } = f.topology else {
        return Err(CurveError::NotSingle { family: f.id });
    };
    let pts = inputs.points;
    let n = pts.len();
    let segments = f.segments(inputs.degree, n, inputs.closed)?;
    out.segments.clear();
    out.spans.clear();
    out.closed = inputs.closed;
    let mut local = [DVec3::ZERO; MAX_FUNCTIONS];
    for i in 0..segments {
        for (j, p) in local.iter_mut().enumerate().take(window) {
            *p = pts[(i + j) % n];
        }
        let basis = segment_basis(f, inputs.segment[i])?;
        out.segments.push(BasisBezier::new(basis, &local[..window]));
        out.spans.push(1.0);
    }
    Ok(())
}

/// The (λ, μ) pair of each segment of a λμ-B spline (segment parameters 0 and 1).
fn segment_bases(inputs: &Inputs, stride: usize, segments: usize) -> Vec<LambdaMu> {
    (0..segments)
        .map(|i| LambdaMu::new(inputs.segment[i * stride], inputs.segment[i * stride + 1]))
        .collect()
}

/// Joined λμ-B segments (2.2.1): G¹ when joints carry β1 only, G² with β1, β2.
pub fn chain(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    let segments = f.segments(inputs.degree, inputs.points.len(), false)?;
    let bases = segment_bases(inputs, 2, segments);
    let per_joint = f.scoped(inputs.degree, super::Scope::Joint).len();
    let joints: Vec<Joint> = (0..segments - 1)
        .map(|j| {
            let beta1 = inputs.joint[j * per_joint];
            if per_joint == 2 {
                Joint::G2 {
                    beta1,
                    beta2: inputs.joint[j * per_joint + 1],
                }
            } else {
                Joint::G1 { beta1 }
            }
        })
        .collect();
    *out = join_chain(inputs.points, &bases, &joints)?;
    Ok(())
}

/// Gamma-spline with λ, μ (2.1.2): segment parameters (λ, μ, Δ), joint parameter r.
pub fn gamma(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    let segments = f.segments(inputs.degree, inputs.points.len(), inputs.closed)?;
    let bases = segment_bases(inputs, 3, segments);
    let spans: Vec<f64> = (0..segments).map(|i| inputs.segment[i * 3 + 2]).collect();
    *out = gamma_spline(inputs.points, &spans, inputs.joint, &bases, inputs.closed)?;
    Ok(())
}

/// Beta-spline with β1, β2, λ, μ (2.2): segment parameters (λ, μ), joint parameters (β1, β2).
pub fn beta(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    let segments = f.segments(inputs.degree, inputs.points.len(), inputs.closed)?;
    let bases = segment_bases(inputs, 2, segments);
    let joints: Vec<BetaJoint> = inputs
        .joint
        .chunks_exact(2)
        .map(|c| BetaJoint {
            beta1: c[0],
            beta2: c[1],
        })
        .collect();
    *out = beta_spline(inputs.points, &joints, &bases, inputs.closed)?;
    Ok(())
}
