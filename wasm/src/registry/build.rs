//! How a family's curve is made: each registry entry carries a [`Construction`] — a
//! constructor of its basis from the parameters, or a builder of its whole piecewise curve —
//! and the builders here turn validated [`Inputs`] into the shared [`Piecewise`]
//! representation (reusing the allocations of `out` where they can). Nothing here names a
//! family: a new one brings its own constructor in its registry entry.

use super::{FamilySpec, Inputs};
use glam::DVec3;

use crate::basis::{LambdaMu, SharedBasis, MAX_FUNCTIONS};
use crate::curve::joining::{join_chain, Joint};
use crate::curve::{BasisBezier, BetaJoint, BetaSpline, GammaSpline, Piecewise};
use crate::error::CurveError;

/// A builder: fills `out` from inputs the registry has already validated.
pub type Builder = fn(&FamilySpec, &Inputs, &mut Piecewise) -> Result<(), CurveError>;

/// How a registry entry makes its curve.
#[derive(Clone, Copy, Debug)]
pub enum Construction {
    /// One curve on all n + 1 control points; its basis from the degree n and the global
    /// parameters (in registry order, already validated).
    Single(fn(usize, &[f64]) -> SharedBasis),
    /// A B-spline-like spline (topology [`super::Topology::Spline`]): segment i is
    /// Σ_j b_j(t) d_{i+j} over the `window` points from d_i, its basis from segment i's
    /// parameters.
    Segments(fn(&[f64]) -> SharedBasis),
    /// Any other piecewise curve, built from the inputs.
    Curve(Builder),
}

/// Builds the curve of `f` by its construction.
pub fn build(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    match f.construction {
        Construction::Single(basis) => {
            single(basis(inputs.degree, inputs.global), inputs, out);
            Ok(())
        }
        Construction::Segments(basis) => b_spline_like(f, basis, inputs, out),
        Construction::Curve(builder) => builder(f, inputs, out),
    }
}

/// Single-curve families: one segment on all the control points.
fn single(basis: SharedBasis, inputs: &Inputs, out: &mut Piecewise) {
    out.segments.clear();
    out.spans.clear();
    out.segments
        .push(BasisBezier::with_shared(basis, inputs.points));
    out.spans.push(1.0);
    out.closed = false;
}

/// B-spline-like families: segment i is Σ_j b_j(t; p_i) d_{i+j} over the `window`
/// consecutive points from d_i (indices mod N for a closed polygon), p_i the segment's
/// parameters.
fn b_spline_like(
    f: &FamilySpec,
    basis: fn(&[f64]) -> SharedBasis,
    inputs: &Inputs,
    out: &mut Piecewise,
) -> Result<(), CurveError> {
    let super::Topology::Spline { window, .. } = f.topology else {
        return Err(CurveError::NotSingle { family: f.id });
    };
    let pts = inputs.points;
    let n = pts.len();
    let segments = f.segments(inputs.degree, n, inputs.closed)?;
    let k = inputs.segment.len() / segments.max(1);
    out.segments.clear();
    out.spans.clear();
    out.closed = inputs.closed;
    let mut local = [DVec3::ZERO; MAX_FUNCTIONS];
    for i in 0..segments {
        for (j, p) in local.iter_mut().enumerate().take(window) {
            *p = pts[(i + j) % n];
        }
        let b = basis(&inputs.segment[i * k..(i + 1) * k]);
        out.segments
            .push(BasisBezier::with_shared(b, &local[..window]));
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
    *out = gamma_construction(f, inputs)?.piecewise();
    Ok(())
}

/// The Gamma-spline of validated registry inputs (segment parameters (λ, μ, Δ), joint
/// parameter r) as its construction, with its Bézier points and spans.
pub fn gamma_construction(f: &FamilySpec, inputs: &Inputs) -> Result<GammaSpline, CurveError> {
    let segments = f.segments(inputs.degree, inputs.points.len(), inputs.closed)?;
    let bases = segment_bases(inputs, 3, segments);
    let spans: Vec<f64> = (0..segments).map(|i| inputs.segment[i * 3 + 2]).collect();
    GammaSpline::new(inputs.points, &spans, inputs.joint, &bases, inputs.closed)
}

/// Beta-spline with β1, β2, λ, μ (2.2): segment parameters (λ, μ), joint parameters (β1, β2).
pub fn beta(f: &FamilySpec, inputs: &Inputs, out: &mut Piecewise) -> Result<(), CurveError> {
    *out = beta_construction(f, inputs)?.0.piecewise();
    Ok(())
}

/// The Beta-spline of validated registry inputs (segment parameters (λ, μ), joint parameters
/// (β1, β2)) as its construction, with its g, k, and the joints it was built with.
pub fn beta_construction(
    f: &FamilySpec,
    inputs: &Inputs,
) -> Result<(BetaSpline, Vec<BetaJoint>), CurveError> {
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
    let s = BetaSpline::new(inputs.points, &joints, &bases, inputs.closed)?;
    Ok((s, joints))
}
