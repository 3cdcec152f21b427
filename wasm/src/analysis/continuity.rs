//! Continuity at the joints of a [`Piecewise`] curve: residuals and the C0/C1/C2, G0/G1/G2
//! classification.
//!
//! At the joint from segment S0 (span Δ0) to S1 (span Δ1), with ′ = d/dt of the local
//! parameter and derivatives in the global parameter u given by S⁽ᵏ⁾/Δᵏ
//! ([`Piecewise::eval_global`]):
//!
//! | level | condition                                         | residual (relative to)                          |
//! |-------|---------------------------------------------------|-------------------------------------------------|
//! | C0=G0 | S1(0) = S0(1)                                     | gap / L                                          |
//! | C1    | S1′(0)/Δ1 = S0′(1)/Δ0                             | \|Δr_u\| / max\|r_u\|                            |
//! | C2    | C1 and S1″(0)/Δ1² = S0″(1)/Δ0²                    | \|Δr_uu\| / max(\|r_uu\|, \|r_u\|²/L)            |
//! | G1    | G0 and the unit tangents agree                    | angle ∠(S0′(1), S1′(0)) in radians               |
//! | G2    | G1 and the curvature vectors agree                | \|Δk\| / max(\|k\|, 1/L)                         |
//!
//! k = (r″ − (r″·T)T)/|r′|² is the curvature vector (MATH.md), independent of the
//! parametrization, so G2 is tested on local derivatives. L is the size of the control
//! polygon (the diagonal of the bounding box of all control points of the curve).
//!
//! *Why these scales*: every residual is made unit-free with a quantity of the same
//! dimension — a length for the gap, the joint speed for r_u, for r_uu also |r_u|²/L (the size
//! r_uu has on a bend of radius L, so that a straight joint, where r_uu = 0 up to rounding, is
//! not judged by its rounding noise), for k also 1/L (the curvature of a bend as large as the
//! whole curve).
//!
//! *Why 10⁻⁹* ([`Tolerances::default`]): the end values of every basis here are exact up to a
//! few hundred ulps (binomials up to C(10,5) = 252 and shape parameters of size ≤ 20 enter),
//! and the joint constructions (B-spline, Gamma-, Beta-spline) add a few divisions: residuals
//! of exactly continuous joints are ≤ 10⁻¹³. 10⁻⁹ leaves four orders of magnitude for
//! rounding, yet any deliberate mismatch — even one a millionth of the curve's size, far
//! below a pixel — is reported. The angle uses atan2(|a×b|, a·b), accurate to ~10⁻¹⁶ rad near
//! 0 (acos of the dot product could not resolve angles below ~10⁻⁸).
//!
//! *Consistency*: C^k with non-vanishing tangents implies G^k (the identity is an admissible
//! reparametrization), so the reported G level is never below the C level when the tangents
//! are regular. Where a tangent vanishes the geometric level above G0 is undefined and
//! reported as such, with the reason, and no NaN is produced.

use glam::DVec3;

use super::curvature::curvature_vector;
use super::ParamCurve3;
use crate::curve::Piecewise;

/// Relative tolerances of the classification (see the module doc for the scales).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Position gap relative to the polygon size L.
    pub position: f64,
    /// Tangent angle, radians.
    pub angle: f64,
    /// First and second global-parameter derivative differences, relative (C1, C2).
    pub derivative: f64,
    /// Curvature-vector difference relative to max(|k|, 1/L) (G2).
    pub curvature: f64,
    /// A local tangent |S′| ≤ `regular`·L counts as zero (no tangent direction).
    pub regular: f64,
}

impl Default for Tolerances {
    /// 10⁻⁹ for every residual, 10⁻¹² for a vanishing tangent (see the module doc).
    fn default() -> Self {
        Self {
            position: 1e-9,
            angle: 1e-9,
            derivative: 1e-9,
            curvature: 1e-9,
            regular: 1e-12,
        }
    }
}

/// Why a continuity level could not be decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degeneracy {
    /// A point or derivative at the joint is NaN or infinite.
    NonFinite,
    /// A tangent vanishes at the joint (|S′| ≤ `regular`·L): the tangent direction, hence G1
    /// and G2, is undefined there.
    ZeroTangent {
        /// S0′(1) vanishes (end of the incoming segment).
        incoming: bool,
        /// S1′(0) vanishes (start of the outgoing segment).
        outgoing: bool,
    },
    /// A knot span is not a finite positive number: global-parameter derivatives (C1, C2) are
    /// undefined.
    InvalidSpan,
}

impl Degeneracy {
    /// A short explanation for the UI.
    pub fn reason(&self) -> &'static str {
        match self {
            Degeneracy::NonFinite => "a point or derivative at the joint is not finite",
            Degeneracy::ZeroTangent {
                incoming: true,
                outgoing: true,
            } => "both tangents vanish at the joint",
            Degeneracy::ZeroTangent { incoming: true, .. } => {
                "the tangent of the incoming segment vanishes at the joint"
            }
            Degeneracy::ZeroTangent { .. } => {
                "the tangent of the outgoing segment vanishes at the joint"
            }
            Degeneracy::InvalidSpan => "a knot span is not a positive finite number",
        }
    }
}

/// A residual and its unit-free relative size (the value the tolerance is applied to).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Residual {
    /// The residual in the curve's units.
    pub value: f64,
    /// `value` divided by its scale (module doc).
    pub relative: f64,
}

/// Residuals and classification of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointContinuity {
    /// Index of the incoming segment S0.
    pub incoming: usize,
    /// Index of the outgoing segment S1.
    pub outgoing: usize,
    /// Polygon size L used for the relative residuals.
    pub scale: f64,
    /// |S1(0) − S0(1)|, relative to L.
    pub position: Residual,
    /// ∠(S0′(1), S1′(0)) in [0, π] radians; `None` where a tangent vanishes.
    pub tangent_angle: Option<f64>,
    /// |S1′(0)/Δ1 − S0′(1)/Δ0|; `None` for an invalid span.
    pub d1: Option<Residual>,
    /// |S1″(0)/Δ1² − S0″(1)/Δ0²|; `None` for an invalid span.
    pub d2: Option<Residual>,
    /// |k1 − k0| of the curvature vectors; `None` where a tangent vanishes.
    pub curvature_vector: Option<Residual>,
    /// Highest k with C^k (0..=2); `None` if not even C0 (a gap) or not finite.
    pub c_level: Option<u8>,
    /// Highest k with G^k (0..=2); `None` if not even G0.
    pub g_level: Option<u8>,
    /// Why the parametric level could not be decided beyond `c_level`.
    pub c_undefined: Option<Degeneracy>,
    /// Why the geometric level could not be decided beyond `g_level`.
    pub g_undefined: Option<Degeneracy>,
}

/// The polygon size L: the diagonal of the bounding box of all finite control points.
pub fn polygon_size(curve: &Piecewise) -> f64 {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for p in curve.segments.iter().flat_map(|s| s.points().iter()) {
        if p.is_finite() {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
    }
    let d = (hi - lo).length();
    if d.is_finite() {
        d
    } else {
        0.0
    }
}

/// `value / scale`, 0 when both vanish (equal zero vectors are equal).
fn relative(value: f64, scale: f64) -> f64 {
    if scale > 0.0 {
        value / scale
    } else if value == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// x ≤ limit, false when either is NaN.
fn at_most(x: f64, limit: f64) -> bool {
    x <= limit
}

/// x > limit, false when either is NaN.
fn exceeds(x: f64, limit: f64) -> bool {
    x > limit
}

fn valid_span(d: f64) -> bool {
    d.is_finite() && d > 0.0
}

/// Residuals and classification of the joint from segment `incoming` to `outgoing` (see the
/// module doc); `None` if either index is out of range.
pub fn joint_continuity(
    curve: &Piecewise,
    incoming: usize,
    outgoing: usize,
    tol: &Tolerances,
) -> Option<JointContinuity> {
    let scale = polygon_size(curve);
    joint_with_scale(curve, incoming, outgoing, tol, scale)
}

pub(crate) fn joint_with_scale(
    curve: &Piecewise,
    incoming: usize,
    outgoing: usize,
    tol: &Tolerances,
    scale: f64,
) -> Option<JointContinuity> {
    Some(classify(
        &joint_ends(curve, incoming, outgoing)?,
        tol,
        scale,
    ))
}

/// What a joint's analysis reads of its two segments: the incoming one's point and local
/// derivatives at t = 1, the outgoing one's at t = 0, and their knot spans.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct JointEnds {
    incoming: usize,
    outgoing: usize,
    span0: f64,
    span1: f64,
    p0: DVec3,
    pub(crate) p1: DVec3,
    a1: DVec3,
    b1: DVec3,
    a2: DVec3,
    b2: DVec3,
}

/// The ends of the joint from segment `incoming` to `outgoing`; `None` if either index is out
/// of range.
pub(crate) fn joint_ends(curve: &Piecewise, incoming: usize, outgoing: usize) -> Option<JointEnds> {
    let (s0, s1) = (curve.segments.get(incoming)?, curve.segments.get(outgoing)?);
    Some(JointEnds {
        incoming,
        outgoing,
        span0: curve.spans.get(incoming).copied().unwrap_or(f64::NAN),
        span1: curve.spans.get(outgoing).copied().unwrap_or(f64::NAN),
        p0: s0.point(1.0),
        p1: s1.point(0.0),
        a1: s0.d1(1.0),
        b1: s1.d1(0.0),
        a2: s0.d2(1.0),
        b2: s1.d2(0.0),
    })
}

/// Residuals and classification of a joint from its ends, at polygon size `scale` (see the
/// module doc): arithmetic only, so a changed scale re-classifies every joint cheaply.
pub(crate) fn classify(e: &JointEnds, tol: &Tolerances, scale: f64) -> JointContinuity {
    let JointEnds {
        incoming,
        outgoing,
        span0,
        span1,
        p0,
        p1,
        a1,
        b1,
        a2,
        b2,
    } = *e;
    let l = scale;
    let finite = [p0, p1, a1, b1, a2, b2].iter().all(|v| v.is_finite());

    let gap = (p1 - p0).length();
    let position = Residual {
        value: gap,
        relative: relative(gap, l),
    };

    // Parametric derivatives in the global parameter.
    let spans_ok = valid_span(span0) && valid_span(span1);
    let (d1, d2) = if spans_ok {
        let (ga1, gb1) = (a1 / span0, b1 / span1);
        let (ga2, gb2) = (a2 / (span0 * span0), b2 / (span1 * span1));
        let v1 = (gb1 - ga1).length();
        let s1 = ga1.length().max(gb1.length());
        let mut s2 = ga2.length().max(gb2.length());
        if l > 0.0 {
            s2 = s2
                .max(ga1.length_squared() / l)
                .max(gb1.length_squared() / l);
        }
        let v2 = (gb2 - ga2).length();
        (
            Some(Residual {
                value: v1,
                relative: relative(v1, s1),
            }),
            Some(Residual {
                value: v2,
                relative: relative(v2, s2),
            }),
        )
    } else {
        (None, None)
    };

    // Geometric quantities, defined where both tangents are regular.
    let zero_in = !exceeds(a1.length(), tol.regular * l);
    let zero_out = !exceeds(b1.length(), tol.regular * l);
    let regular = !zero_in && !zero_out;
    let (tangent_angle, curvature_vector_res) = if regular && finite {
        let angle = a1.cross(b1).length().atan2(a1.dot(b1));
        let ka = curvature_vector(a1, a2);
        let kb = curvature_vector(b1, b2);
        let kres = match (ka, kb) {
            (Some(ka), Some(kb)) => {
                let v = (kb - ka).length();
                let mut s = ka.length().max(kb.length());
                if l > 0.0 {
                    s = s.max(1.0 / l);
                }
                Some(Residual {
                    value: v,
                    relative: relative(v, s),
                })
            }
            _ => None,
        };
        (Some(angle), kres)
    } else {
        (None, None)
    };

    let mut out = JointContinuity {
        incoming,
        outgoing,
        scale: l,
        position,
        tangent_angle,
        d1,
        d2,
        curvature_vector: curvature_vector_res,
        c_level: None,
        g_level: None,
        c_undefined: None,
        g_undefined: None,
    };
    if !finite {
        out.c_undefined = Some(Degeneracy::NonFinite);
        out.g_undefined = Some(Degeneracy::NonFinite);
        return out;
    }
    if !at_most(position.relative, tol.position) {
        return out;
    }

    // Parametric level.
    let mut c = 0u8;
    match (d1, d2) {
        (Some(r1), Some(r2)) => {
            if r1.relative <= tol.derivative {
                c = 1;
                if r2.relative <= tol.derivative {
                    c = 2;
                }
            }
        }
        _ => out.c_undefined = Some(Degeneracy::InvalidSpan),
    }
    out.c_level = Some(c);

    // Geometric level.
    if !regular {
        out.g_level = Some(0);
        out.g_undefined = Some(Degeneracy::ZeroTangent {
            incoming: zero_in,
            outgoing: zero_out,
        });
        return out;
    }
    let mut g = 0u8;
    if tangent_angle.is_some_and(|a| a <= tol.angle) {
        g = 1;
        if curvature_vector_res.is_some_and(|k| k.relative <= tol.curvature) {
            g = 2;
        }
    }
    out.g_level = Some(g.max(c));
    out
}

/// [`joint_continuity`] for every joint of the curve, in the order of
/// [`Piecewise::joints`] (including last → first for a closed curve).
pub fn piecewise_continuity(curve: &Piecewise, tol: &Tolerances) -> Vec<JointContinuity> {
    let scale = polygon_size(curve);
    curve
        .joints()
        .into_iter()
        .filter_map(|(i, j)| joint_with_scale(curve, i, j, tol, scale))
        .collect()
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::test_curves::{cubic_bezier, lambda_mu, space_polygon, uniform_bspline};
    use crate::curve::BasisBezier;

    /// The outgoing λ-segment [Q0, Q1, Q2, Q3] with Q0 = `q0` and prescribed local
    /// Q′(0) = `d1`, Q″(0) = `d2` (eq. 2-6: Q′(0) = (3+λ)(Q1−Q0),
    /// Q″(0) = 6[(Q2−Q1) − (1+λ)(Q1−Q0)]).
    fn outgoing(q0: DVec3, d1: DVec3, d2: DVec3, q3: DVec3, l: f64, m: f64) -> BasisBezier {
        let q1 = q0 + d1 / (3.0 + l);
        let q2 = q1 + d2 / 6.0 + (1.0 + l) * (q1 - q0);
        lambda_mu([q0, q1, q2, q3], l, m)
    }

    fn first() -> BasisBezier {
        lambda_mu(
            [
                DVec3::ZERO,
                DVec3::new(1.0, 2.0, 0.5),
                DVec3::new(3.0, 2.5, -0.5),
                DVec3::new(4.0, 0.0, 1.0),
            ],
            0.5,
            -1.25,
        )
    }

    fn classify(segments: Vec<BasisBezier>, spans: Vec<f64>) -> JointContinuity {
        let pw = Piecewise {
            segments,
            spans,
            closed: false,
        };
        let j = piecewise_continuity(&pw, &Tolerances::default());
        assert_eq!(j.len(), 1);
        j[0]
    }

    fn no_nan(j: &JointContinuity) {
        let mut vals = vec![j.scale, j.position.value, j.position.relative];
        vals.extend(j.tangent_angle);
        for r in [j.d1, j.d2, j.curvature_vector].into_iter().flatten() {
            vals.push(r.value);
            vals.push(r.relative);
        }
        assert!(vals.iter().all(|v| !v.is_nan()), "{j:?}");
    }

    #[test]
    fn uniform_bspline_is_c2_at_every_joint() {
        for closed in [false, true] {
            let pw = uniform_bspline(&space_polygon(), closed);
            let joints = piecewise_continuity(&pw, &Tolerances::default());
            assert_eq!(joints.len(), if closed { 7 } else { 3 });
            for j in &joints {
                assert_eq!((j.c_level, j.g_level), (Some(2), Some(2)), "{j:?}");
                assert!(j.position.relative < 1e-15);
                assert!(j.d1.unwrap().relative < 1e-14 && j.d2.unwrap().relative < 1e-14);
                assert!(j.tangent_angle.unwrap() < 1e-14);
                assert!(j.curvature_vector.unwrap().relative < 1e-13, "{j:?}");
                assert_eq!((j.c_undefined, j.g_undefined), (None, None));
            }
        }
    }

    #[test]
    fn c2_in_the_global_parameter_with_unequal_spans() {
        // Local derivatives scaled by the span ratio ρ = Δ1/Δ0: S1′(0) = ρ S0′(1),
        // S1″(0) = ρ² S0″(1) — C2 in u although the local derivatives differ.
        let s0 = first();
        let (span0, span1) = (0.5, 2.0);
        let rho = span1 / span0;
        let s1 = outgoing(
            s0.point(1.0),
            rho * s0.d1(1.0),
            rho * rho * s0.d2(1.0),
            DVec3::new(9.0, 1.0, 0.0),
            -0.7,
            0.3,
        );
        let j = classify(vec![s0.clone(), s1.clone()], vec![span0, span1]);
        assert_eq!((j.c_level, j.g_level), (Some(2), Some(2)), "{j:?}");
        // With unit spans the same pair is only G2.
        let j = classify(vec![s0, s1], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(2)), "{j:?}");
    }

    #[test]
    fn scaled_tangent_is_g1_not_c1() {
        // Q1 − Q0 = 2(P3 − P2) on ordinary cubics: tangent directions agree, lengths do not;
        // Q2 generic, so the curvature vectors differ.
        let p = [
            DVec3::ZERO,
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(2.0, 2.0, 1.0),
            DVec3::new(3.0, 1.0, 1.0),
        ];
        let q0 = p[3];
        let q1 = q0 + 2.0 * (p[3] - p[2]);
        let q = [q0, q1, DVec3::new(6.0, 0.0, 3.0), DVec3::new(7.0, 2.0, 2.0)];
        let j = classify(vec![cubic_bezier(p), cubic_bezier(q)], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(1)), "{j:?}");
        assert!(j.tangent_angle.unwrap() < 1e-15);
        assert!((j.d1.unwrap().relative - 0.5).abs() < 1e-12); // |2v − v| / |2v|
        no_nan(&j);
    }

    #[test]
    fn beta_constraints_are_g2_not_c2() {
        // β1 = 1 (C1) and β2 = 0.8: S1″(0) = S0″(1) + β2 S0′(1) only adds a tangential
        // component, so the curvature vector is unchanged (G2) but r″ is not (not C2).
        let s0 = first();
        let beta2 = 0.8;
        let s1 = outgoing(
            s0.point(1.0),
            s0.d1(1.0),
            s0.d2(1.0) + beta2 * s0.d1(1.0),
            DVec3::new(8.0, -2.0, 1.0),
            0.9,
            -2.0,
        );
        let j = classify(vec![s0.clone(), s1], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(1), Some(2)), "{j:?}");
        // β1 = 1.7 as well: G2 (Beta-constraints, MATH.md 2.2), not even C1.
        let b1 = 1.7;
        let s1 = outgoing(
            s0.point(1.0),
            b1 * s0.d1(1.0),
            b1 * b1 * s0.d2(1.0) + beta2 * s0.d1(1.0),
            DVec3::new(8.0, -2.0, 1.0),
            0.9,
            -2.0,
        );
        let j = classify(vec![s0.clone(), s1], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(2)), "{j:?}");
        // The thesis's misprint β2² in place of β1² breaks G2 (MATH.md): G1 only.
        let s1 = outgoing(
            s0.point(1.0),
            b1 * s0.d1(1.0),
            beta2 * beta2 * s0.d2(1.0) + beta2 * s0.d1(1.0),
            DVec3::new(8.0, -2.0, 1.0),
            0.9,
            -2.0,
        );
        let j = classify(vec![s0, s1], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(1)), "{j:?}");
    }

    #[test]
    fn tiny_mismatches_are_detected() {
        // A gap of 1e-6 of the polygon size and a tangent kink of 1e-6 rad.
        let s0 = first();
        let l = polygon_size(&Piecewise::uniform(vec![s0.clone()], false));
        let end = s0.point(1.0);
        let q = [
            end + DVec3::Y * 1e-6 * l,
            DVec3::new(6.0, 0.0, 3.0),
            DVec3::new(7.0, 2.0, 2.0),
            DVec3::new(8.0, 0.0, 0.0),
        ];
        let j = classify(vec![s0.clone(), cubic_bezier(q)], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (None, None), "{j:?}");
        let d = s0.d1(1.0);
        let axis = d.normalize().any_orthonormal_vector();
        let kink = glam::DQuat::from_axis_angle(axis, 1e-6) * d;
        let s1 = outgoing(end, kink, s0.d2(1.0), DVec3::new(8.0, 0.0, 0.0), 0.0, 0.0);
        let j = classify(vec![s0, s1], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(0)), "{j:?}");
        assert!((j.tangent_angle.unwrap() - 1e-6).abs() < 1e-12);
    }

    #[test]
    fn gap_is_broken() {
        let s0 = first();
        let q = [
            s0.point(1.0) + DVec3::new(0.0, 0.5, 0.0),
            DVec3::new(6.0, 0.0, 3.0),
            DVec3::new(7.0, 2.0, 2.0),
            DVec3::new(8.0, 0.0, 0.0),
        ];
        let j = classify(vec![s0, cubic_bezier(q)], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (None, None));
        assert!((j.position.value - 0.5).abs() < 1e-15);
        no_nan(&j);
    }

    #[test]
    fn zero_tangent_is_undefined_not_nan() {
        // P2 = P3: S0′(1) = 0. The joint is C0, the G level above G0 undefined.
        let p = [
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
        ];
        let q = [
            p[3],
            DVec3::new(3.0, 1.0, 0.0),
            DVec3::new(3.0, 2.0, 1.0),
            DVec3::ONE * 4.0,
        ];
        let j = classify(vec![cubic_bezier(p), cubic_bezier(q)], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(0)), "{j:?}");
        assert_eq!(
            j.g_undefined,
            Some(Degeneracy::ZeroTangent {
                incoming: true,
                outgoing: false
            })
        );
        assert_eq!(j.tangent_angle, None);
        assert_eq!(j.curvature_vector, None);
        no_nan(&j);
        assert!(j.g_undefined.unwrap().reason().contains("incoming"));
        // Both tangents zero: C1 holds trivially (0 = 0); the second derivatives differ.
        let r = [p[3], p[3], DVec3::new(3.0, 2.0, 1.0), DVec3::ONE * 4.0];
        let j = classify(vec![cubic_bezier(p), cubic_bezier(r)], vec![1.0, 1.0]);
        assert_eq!(j.c_level, Some(1), "{j:?}");
        assert_eq!(
            j.g_undefined,
            Some(Degeneracy::ZeroTangent {
                incoming: true,
                outgoing: true
            })
        );
        no_nan(&j);
        // A curve collapsed to a point.
        let dot = cubic_bezier([DVec3::ONE; 4]);
        let j = classify(vec![dot.clone(), dot], vec![1.0, 1.0]);
        assert_eq!((j.c_level, j.g_level), (Some(2), Some(0)), "{j:?}");
        no_nan(&j);
    }

    #[test]
    fn invalid_spans_and_non_finite_points() {
        let pw = uniform_bspline(&space_polygon(), false);
        let mut bad = pw.clone();
        bad.spans[1] = 0.0;
        let j = joint_continuity(&bad, 0, 1, &Tolerances::default()).unwrap();
        assert_eq!((j.c_level, j.g_level), (Some(0), Some(2)));
        assert_eq!(j.c_undefined, Some(Degeneracy::InvalidSpan));
        assert_eq!((j.d1, j.d2), (None, None));
        bad.spans.truncate(1);
        let j = joint_continuity(&bad, 0, 1, &Tolerances::default()).unwrap();
        assert_eq!(j.c_undefined, Some(Degeneracy::InvalidSpan));
        assert!(joint_continuity(&pw, 0, 9, &Tolerances::default()).is_none());

        let mut nan = pw.clone();
        nan.segments[1].set_point(0, DVec3::new(f64::NAN, 0.0, 0.0));
        let j = joint_continuity(&nan, 0, 1, &Tolerances::default()).unwrap();
        assert_eq!((j.c_level, j.g_level), (None, None));
        assert_eq!(j.g_undefined, Some(Degeneracy::NonFinite));
        assert!(j.scale.is_finite());
        // Empty and single-segment curves have no joints.
        assert!(
            piecewise_continuity(&Piecewise::uniform(vec![], true), &Tolerances::default())
                .is_empty()
        );
        let one = Piecewise::uniform(vec![first()], true);
        assert!(piecewise_continuity(&one, &Tolerances::default()).is_empty());
    }
}
