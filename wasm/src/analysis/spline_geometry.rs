//! A piecewise curve at its global parameter u ([`crate::curve::global_parameter`]): the point,
//! the derivatives r′, r″, r‴ in u, the curvature, the curvature vector and the torsion.
//!
//! On segment i with span Δ_i and local t = (u − u_i)/Δ_i, d/du = (1/Δ_i) d/dt (2.1.2), so
//! r⁽ᵏ⁾(u) = S_i⁽ᵏ⁾(t)/Δ_iᵏ ([`Piecewise::eval_global`]). r′ and r″ come from the segment's
//! basis; r‴ — which the bases do not give — exactly from the segment's ordinary Bézier form
//! Q_0..Q_D ([`bezier_derivative`]: D(D−1)(D−2) Σ Δ³Q_i B_{i,D−3}(t)), never by a difference
//! quotient. Then (MATH.md, "Conventions")
//!
//! ```text
//! κ = |r′×r″|/|r′|³,   k = (r″ − (r″·T)T)/|r′|²  (T = r′/|r′|),   τ = (r′×r″)·r‴/|r′×r″|²
//! ```
//!
//! all three invariant under reparametrization, so they are the same in u and in t; κ and k
//! are `None` where r′ vanishes, τ where r′×r″ does ([`super::torsion::osculating_cross`]).

use glam::DVec3;

use super::{curvature, curvature_vector, torsion};
use crate::curve::bezier_form::{bezier_derivative, bezier_points};
use crate::curve::Piecewise;
use crate::error::CurveError;

/// The local geometry of a piecewise curve at one global parameter value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalGeometry {
    /// The segment u lies on.
    pub segment: usize,
    /// The local parameter t ∈ [0, 1] on it.
    pub t: f64,
    /// r(u).
    pub point: DVec3,
    /// r′(u), r″(u), r‴(u): derivatives in the global parameter.
    pub derivatives: [DVec3; 3],
    /// κ = |r′×r″|/|r′|³.
    pub curvature: Option<f64>,
    /// The curvature vector (length κ, towards the centre of curvature).
    pub curvature_vector: Option<DVec3>,
    /// τ = (r′×r″)·r‴/|r′×r″|².
    pub torsion: Option<f64>,
}

/// The ordinary Bézier points of every segment, each a polynomial of Bernstein degree
/// `degree` (see [`crate::registry::FamilySpec::segment_bezier_degree`]).
pub fn segment_bezier_forms(
    curve: &Piecewise,
    degree: usize,
) -> Result<Vec<Vec<DVec3>>, CurveError> {
    curve
        .segments
        .iter()
        .map(|s| bezier_points(s, degree))
        .collect()
}

/// The geometry at each u of `us` (finite, in [0, u_end]); `forms` from
/// [`segment_bezier_forms`] for the same curve.
pub fn geometry_at(
    curve: &Piecewise,
    forms: &[Vec<DVec3>],
    us: &[f64],
) -> Result<Vec<GlobalGeometry>, CurveError> {
    Ok(curve
        .locate_global(us)?
        .into_iter()
        .map(|(i, t)| {
            let span = curve.spans[i];
            let d1 = curve.eval_global(i, t, 1);
            let d2 = curve.eval_global(i, t, 2);
            let d3 = bezier_derivative(&forms[i], t, 3) / (span * span * span);
            GlobalGeometry {
                segment: i,
                t,
                point: curve.eval_global(i, t, 0),
                derivatives: [d1, d2, d3],
                curvature: curvature(d1, d2),
                curvature_vector: curvature_vector(d1, d2),
                torsion: torsion(d1, d2, d3),
            }
        })
        .collect())
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::LambdaMu;
    use crate::curve::{GammaSpline, ParamCurve3};

    #[test]
    fn derivatives_in_u_are_finite_differences_and_the_geometry_is_invariant() {
        let d: Vec<DVec3> = (0..6)
            .map(|i| {
                let a = i as f64 * 0.9;
                DVec3::new(3.0 * a.cos(), 2.0 * a.sin(), 0.5 * (i * i) as f64 * 0.2)
            })
            .collect();
        let bases = [
            LambdaMu::new(0.5, -1.0),
            LambdaMu::new(2.0, 0.3),
            LambdaMu::new(-1.0, 1.0),
        ];
        let c = GammaSpline::open(&d, &[1.0, 2.5, 0.5], &[0.8, 1.6], &bases)
            .unwrap()
            .piecewise();
        let forms = segment_bezier_forms(&c, 4).unwrap();
        let h = 1e-5;
        for u in [0.3, 1.7, 2.9, 3.7] {
            let g = geometry_at(&c, &forms, &[u - h, u, u + h]).unwrap();
            for k in 0..3 {
                let lower = if k == 0 {
                    g[0].point
                } else {
                    g[0].derivatives[k - 1]
                };
                let upper = if k == 0 {
                    g[2].point
                } else {
                    g[2].derivatives[k - 1]
                };
                let fd = (upper - lower) / (2.0 * h);
                let e = (fd - g[1].derivatives[k]).length();
                assert!(e < 1e-6 * (1.0 + fd.length()), "u {u} order {}: {e}", k + 1);
            }
            // κ and τ in u equal κ and τ in the segment's local t.
            let s = &c.segments[g[1].segment];
            let t = g[1].t;
            let tau = torsion(
                s.d1(t),
                s.d2(t),
                bezier_derivative(&forms[g[1].segment], t, 3),
            );
            assert!(
                (g[1].torsion.unwrap() - tau.unwrap()).abs() < 1e-10 * (1.0 + tau.unwrap().abs())
            );
            assert!((g[1].curvature.unwrap() - curvature(s.d1(t), s.d2(t)).unwrap()).abs() < 1e-12);
        }
    }
}
