//! G¹ and G² joining of cubic λμ-B Bézier segments by the Beta-constraints (thesis 2.2.1,
//! corrected by MATH.md, "Beta-spline with β1, β2, λ, μ (2.2)").
//!
//! Segment S0 has control points P0..P3 and parameters (λ1, μ1); the next segment S1 has
//! P3..P6 and (λ2, μ2). The joint has shape parameters β1 > 0 and β2. With the end derivatives
//! of eq. 2-6 the Beta-constraints
//!
//! ```text
//! S1(0) = S0(1),   S1′(0) = β1 S0′(1),   S1″(0) = β2 S0′(1) + β1² S0″(1)
//! ```
//!
//! are solved by (eq. 2-7 and the direct form of eq. 2-8)
//!
//! ```text
//! P4 = P3 + β1 k (P3 − P2),                          k = (3 + μ1)/(3 + λ2)
//! P5 = P4 + (1 + λ2)(P4 − P3) + β2 (3 + μ1)/6 · (P3 − P2)
//!         + β1² [(1 + μ1)(P3 − P2) − (P2 − P1)]
//! ```
//!
//! *MATH.md correction*: the thesis prints β2² for β1² in the third constraint and in eq. 2-8;
//! with β2² the curvature jumps unless β1² = β2² (test `thesis_beta2_squared_breaks_g2`).
//!
//! *Interpolation*: S1 starts at the joint P3, which it shares with S0.
//! *Continuity*: [`Joint::G1`] fixes P4 only (the first two constraints: a common unit
//! tangent); [`Joint::G2`] fixes P4 and P5 (all three: common unit tangent and curvature
//! vector). The free points of the next segment (P5 and P6 for G¹, P6 for G²) are the
//! caller's, or [`default_free_points`]. λ2 enters through 3 + λ2, which must not vanish;
//! λ2 = −3 is reported as [`CurveError::ZeroDenominator`]. λ1 and μ2 do not enter at all.
//! *Parametrization*: each segment keeps its own t ∈ [0, 1]; [`join_chain`] gives unit spans,
//! so the global derivative jumps by the factor β1 (geometric, not parametric, continuity).
//! *Range*: λ, μ ∈ [−3, 5] (the λμ-B non-negativity range [−3, 1] and the registry's hard
//! upper end 5: the thesis plots λ = 3), β1 > 0 finite, β2 finite.
//!
//! *Usage*:
//! ```
//! use glam::DVec3;
//! use shape_splines::analysis::ParamCurve3;
//! use shape_splines::basis::LambdaMu;
//! use shape_splines::curve::joining::{join_chain, Joint};
//! let pts = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X, DVec3::new(3.0, 0.0, 0.0)];
//! let bases = [LambdaMu::new(0.0, 1.0), LambdaMu::new(-1.0, 0.0)];
//! let c = join_chain(&pts, &bases, &[Joint::G2 { beta1: 2.0, beta2: 1.0 }]).unwrap();
//! let (s0, s1) = (&c.segments[0], &c.segments[1]);
//! assert!((s1.d1(0.0) - 2.0 * s0.d1(1.0)).length() < 1e-12);
//! assert!((s1.d2(0.0) - (s0.d1(1.0) + 4.0 * s0.d2(1.0))).length() < 1e-12);
//! ```

use glam::DVec3;

use super::{BasisBezier, Piecewise};
use crate::basis::LambdaMu;
use crate::error::CurveError;

/// Smallest λ or μ the spline constructions accept: below it 3 + λ < 0 reverses the end
/// tangent of a segment against its polygon leg.
pub const SHAPE_MIN: f64 = -3.0;
/// Largest λ or μ the spline constructions accept (the registry's hard upper end).
pub const SHAPE_MAX: f64 = 5.0;

/// A denominator counts as zero when it is at most this fraction of the sum of the
/// magnitudes of its terms (cancellation leaves nothing but rounding).
const ZERO_REL: f64 = 1e-12;

/// The continuity of one joint between consecutive λμ-B segments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Joint {
    /// G¹: S1′(0) = β1 S0′(1), β1 > 0. Fixes P4; P5 and P6 are free.
    G1 {
        /// Ratio of the speeds at the joint.
        beta1: f64,
    },
    /// G²: also S1″(0) = β2 S0′(1) + β1² S0″(1). Fixes P4 and P5; P6 is free.
    G2 {
        /// Ratio of the speeds at the joint (> 0).
        beta1: f64,
        /// Tangential part of the second-derivative jump (any finite value).
        beta2: f64,
    },
}

impl Joint {
    /// How many control points of the next segment the caller supplies (2 for G¹, 1 for G²).
    pub fn free_points(&self) -> usize {
        match self {
            Joint::G1 { .. } => 2,
            Joint::G2 { .. } => 1,
        }
    }
}

// ---------------------------------------------------------------------------------------
// Validation shared by the joining and the spline constructions.

/// `NotFinite` for the first non-finite point.
pub(crate) fn check_points(what: &'static str, points: &[DVec3]) -> Result<(), CurveError> {
    match points.iter().position(|p| !p.is_finite()) {
        Some(index) => Err(CurveError::NotFinite { what, index }),
        None => Ok(()),
    }
}

/// `NotFinite` for the first non-finite value.
pub(crate) fn check_finite(what: &'static str, values: &[f64]) -> Result<(), CurveError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(CurveError::NotFinite { what, index }),
        None => Ok(()),
    }
}

/// `NotPositive` unless `value > 0` (finite values only; check finiteness first).
pub(crate) fn check_positive(param: impl FnOnce() -> String, value: f64) -> Result<(), CurveError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(CurveError::NotPositive {
            param: param(),
            value,
        })
    }
}

/// `ParamOutOfRange` unless λ and μ of segment `index` lie in [[`SHAPE_MIN`], [`SHAPE_MAX`]].
pub(crate) fn check_shape(index: usize, basis: &LambdaMu) -> Result<(), CurveError> {
    for (name, value) in [("λ", basis.lambda), ("μ", basis.mu)] {
        if !(SHAPE_MIN..=SHAPE_MAX).contains(&value) {
            return Err(CurveError::ParamOutOfRange {
                param: format!("{name}{index}"),
                value,
                min: SHAPE_MIN,
                max: SHAPE_MAX,
            });
        }
    }
    Ok(())
}

/// The value, unless it is not finite or at most [`ZERO_REL`]·`scale` in magnitude, where
/// `scale` is the sum of the magnitudes of the terms it was summed from.
pub(crate) fn nonzero(
    what: impl FnOnce() -> String,
    value: f64,
    scale: f64,
) -> Result<f64, CurveError> {
    if value.is_finite() && value.abs() > ZERO_REL * scale {
        Ok(value)
    } else {
        Err(CurveError::ZeroDenominator {
            what: what(),
            value,
        })
    }
}

/// `num / den` after [`nonzero`] on `den`, and an error too if the quotient overflows.
pub(crate) fn quotient(
    what: impl Fn() -> String,
    num: f64,
    den: f64,
    den_scale: f64,
) -> Result<f64, CurveError> {
    let den = nonzero(&what, den, den_scale)?;
    let q = num / den;
    if q.is_finite() {
        Ok(q)
    } else {
        Err(CurveError::ZeroDenominator {
            what: what(),
            value: den,
        })
    }
}

/// `NotFinite` if the construction overflowed somewhere (every input was finite).
pub(crate) fn check_output(points: &[DVec3]) -> Result<(), CurveError> {
    check_points("Bézier points (the construction overflowed)", points)
}

/// The λμ-B segments on `points` (segment j on P_{3j}..P_{3j+3}) as the shared
/// [`Piecewise`] representation.
pub(crate) fn lambda_mu_piecewise(
    points: &[DVec3],
    bases: &[LambdaMu],
    spans: Vec<f64>,
    closed: bool,
) -> Piecewise {
    let segments = bases
        .iter()
        .enumerate()
        .map(|(j, b)| BasisBezier::new(*b, &points[3 * j..3 * j + 4]))
        .collect();
    Piecewise {
        segments,
        spans,
        closed,
    }
}

// ---------------------------------------------------------------------------------------
// One joint.

fn check_joint(
    prev: &[DVec3; 4],
    prev_basis: &LambdaMu,
    beta1: f64,
    beta2: f64,
    next: &LambdaMu,
) -> Result<(), CurveError> {
    check_points("control points", prev)?;
    check_shape(0, prev_basis)?;
    check_shape(1, next)?;
    check_finite("β1", &[beta1])?;
    check_finite("β2", &[beta2])?;
    check_positive(|| "β1".to_owned(), beta1)
}

/// k = (3 + μ1)/(3 + λ2): P4 − P3 = β1 k (P3 − P2).
fn speed_ratio(prev_mu: f64, next_lambda: f64) -> Result<f64, CurveError> {
    quotient(
        || "3 + λ2 (denominator of k = (3 + μ1)/(3 + λ2))".to_owned(),
        3.0 + prev_mu,
        3.0 + next_lambda,
        3.0 + next_lambda.abs(),
    )
}

/// P4 of a G¹ joint (eq. 2-7): P4 = P3 + β1 (3 + μ1)/(3 + λ2) · (P3 − P2).
///
/// `prev` is P0..P3 of the incoming segment with its parameters `prev_basis` (only μ1
/// enters), `next` the outgoing segment's parameters (only λ2 enters).
pub fn g1_point(
    prev: &[DVec3; 4],
    prev_basis: LambdaMu,
    beta1: f64,
    next: LambdaMu,
) -> Result<DVec3, CurveError> {
    check_joint(prev, &prev_basis, beta1, 0.0, &next)?;
    let k = speed_ratio(prev_basis.mu, next.lambda)?;
    let p4 = prev[3] + beta1 * k * (prev[3] - prev[2]);
    check_output(&[p4])?;
    Ok(p4)
}

/// P4 and P5 of a G² joint (eq. 2-7 and the direct form of eq. 2-8 with β1², MATH.md).
pub fn g2_points(
    prev: &[DVec3; 4],
    prev_basis: LambdaMu,
    beta1: f64,
    beta2: f64,
    next: LambdaMu,
) -> Result<[DVec3; 2], CurveError> {
    check_joint(prev, &prev_basis, beta1, beta2, &next)?;
    let [_, p1, p2, p3] = *prev;
    let (mu1, lambda2) = (prev_basis.mu, next.lambda);
    let k = speed_ratio(mu1, lambda2)?;
    let p4 = p3 + beta1 * k * (p3 - p2);
    let p5 = p4
        + (1.0 + lambda2) * (p4 - p3)
        + beta2 * (3.0 + mu1) / 6.0 * (p3 - p2)
        + beta1 * beta1 * ((1.0 + mu1) * (p3 - p2) - (p2 - p1));
    check_output(&[p4, p5])?;
    Ok([p4, p5])
}

/// Default free points of the next segment: P2 and P3 of `prev` translated by P3 − P0, i.e.
/// [P5, P6] = [P2 + (P3 − P0), 2 P3 − P0] (a G² joint uses only the second).
pub fn default_free_points(prev: &[DVec3; 4]) -> [DVec3; 2] {
    let shift = prev[3] - prev[0];
    [prev[2] + shift, prev[3] + shift]
}

/// The next segment P3..P6 joined to `prev` with G¹: P4 from [`g1_point`], P5 and P6 from
/// `free` or [`default_free_points`].
pub fn append_g1(
    prev: &[DVec3; 4],
    prev_basis: LambdaMu,
    beta1: f64,
    next: LambdaMu,
    free: Option<[DVec3; 2]>,
) -> Result<[DVec3; 4], CurveError> {
    let p4 = g1_point(prev, prev_basis, beta1, next)?;
    let [p5, p6] = free.unwrap_or_else(|| default_free_points(prev));
    check_points("free points P5, P6", &[p5, p6])?;
    Ok([prev[3], p4, p5, p6])
}

/// The next segment P3..P6 joined to `prev` with G²: P4, P5 from [`g2_points`], P6 from
/// `free` or [`default_free_points`].
pub fn append_g2(
    prev: &[DVec3; 4],
    prev_basis: LambdaMu,
    beta1: f64,
    beta2: f64,
    next: LambdaMu,
    free: Option<DVec3>,
) -> Result<[DVec3; 4], CurveError> {
    let [p4, p5] = g2_points(prev, prev_basis, beta1, beta2, next)?;
    let p6 = free.unwrap_or_else(|| default_free_points(prev)[1]);
    check_points("free point P6", &[p6])?;
    Ok([prev[3], p4, p5, p6])
}

/// A chain of λμ-B segments, joint i (between segment i and i + 1) by `joints[i]`, with unit
/// spans.
///
/// `points` holds only the free points, in order: P0..P3 of segment 0, then for each joint
/// the free points of the next segment (its last two for G¹, its last one for G²), so
/// `points.len() = 4 + Σ joints[i].free_points()`. `bases[i]` is segment i's (λ, μ), so
/// `bases.len() = joints.len() + 1`.
pub fn join_chain(
    points: &[DVec3],
    bases: &[LambdaMu],
    joints: &[Joint],
) -> Result<Piecewise, CurveError> {
    if bases.len() != joints.len() + 1 {
        return Err(CurveError::WrongLength {
            what: "segment shape parameters (λ, μ) of a joined chain",
            expected: joints.len() + 1,
            given: bases.len(),
        });
    }
    let expected = 4 + joints.iter().map(Joint::free_points).sum::<usize>();
    if points.len() != expected {
        return Err(CurveError::PointCount {
            family: "joined λμ-B segments",
            given: points.len(),
            expected: format!(
                "{expected}: 4 for the first segment, then 2 per G¹ and 1 per G² joint"
            ),
        });
    }
    check_points("control points", points)?;
    for (i, b) in bases.iter().enumerate() {
        check_shape(i, b)?;
    }
    let mut seg = [points[0], points[1], points[2], points[3]];
    let mut next_free = 4;
    let mut segments = Vec::with_capacity(bases.len());
    segments.push(BasisBezier::new(bases[0], &seg));
    for (i, joint) in joints.iter().enumerate() {
        let (prev_basis, next) = (bases[i], bases[i + 1]);
        seg = match *joint {
            Joint::G1 { beta1 } => {
                let free = [points[next_free], points[next_free + 1]];
                append_g1(&seg, prev_basis, beta1, next, Some(free))
            }
            Joint::G2 { beta1, beta2 } => append_g2(
                &seg,
                prev_basis,
                beta1,
                beta2,
                next,
                Some(points[next_free]),
            ),
        }
        .map_err(|e| at_joint(e, i))?;
        next_free += joint.free_points();
        segments.push(BasisBezier::new(next, &seg));
    }
    Ok(Piecewise::uniform(segments, false))
}

/// Names the joint in a parameter error from one joint of a chain.
fn at_joint(e: CurveError, joint: usize) -> CurveError {
    match e {
        CurveError::NotPositive { param, value } => CurveError::NotPositive {
            param: format!("{param} at joint {joint}"),
            value,
        },
        CurveError::ZeroDenominator { what, value } => CurveError::ZeroDenominator {
            what: format!("{what} at joint {joint}"),
            value,
        },
        other => other,
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::curve::curvature::curvature_vector;
    use crate::curve::ParamCurve3;
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn shape() -> impl Strategy<Value = LambdaMu> {
        (-2.99..=SHAPE_MAX, -2.99..=SHAPE_MAX).prop_map(|(l, m)| LambdaMu::new(l, m))
    }

    fn seg(p: &[DVec3; 4], b: LambdaMu) -> BasisBezier {
        BasisBezier::new(b, p)
    }

    /// |a − b| relative to `scale` (the sum of the magnitudes the residual is made of).
    fn rel(a: DVec3, b: DVec3, scale: f64) -> f64 {
        (a - b).length() / scale.max(f64::MIN_POSITIVE)
    }

    /// Residuals of the three Beta-constraints at the joint s0 → s1, each relative to the sum
    /// of the magnitudes of the terms it compares.
    fn constraint_residuals(s0: &BasisBezier, s1: &BasisBezier, b1: f64, b2: f64) -> [f64; 3] {
        let (d0, dd0) = (s0.d1(1.0), s0.d2(1.0));
        let (d1, dd1) = (s1.d1(0.0), s1.d2(0.0));
        let p = s0.point(1.0);
        let pos = rel(s1.point(0.0), p, p.length());
        let first = rel(d1, b1 * d0, d1.length() + b1 * d0.length());
        let second = rel(
            dd1,
            b2 * d0 + b1 * b1 * dd0,
            dd1.length() + (b2 * d0).length() + (b1 * b1 * dd0).length(),
        );
        [pos, first, second]
    }

    /// Legs of the polygon at least `min` long (the residuals are relative to derivatives made
    /// of these legs; rounding of the coordinates is relative to the coordinates).
    fn legs_at_least(p: &[DVec3], min: f64) -> bool {
        p.windows(2).all(|w| (w[1] - w[0]).length() >= min)
    }

    proptest! {
        #[test]
        fn g2_joint_satisfies_beta_constraints(
            p in prop::array::uniform4(point()), b0 in shape(), b1n in shape(),
            beta1 in 0.05..20.0f64, beta2 in -20.0..20.0f64, p6 in point(),
        ) {
            prop_assume!(legs_at_least(&p, 0.5));
            let next = append_g2(&p, b0, beta1, beta2, b1n, Some(p6)).unwrap();
            let (s0, s1) = (seg(&p, b0), seg(&next, b1n));
            prop_assert_eq!(s1.point(0.0), s0.point(1.0));
            let r = constraint_residuals(&s0, &s1, beta1, beta2);
            prop_assert!(r[1] <= 1e-12 && r[2] <= 1e-12, "residuals {r:?}");
        }

        #[test]
        fn g1_joint_satisfies_first_two_constraints(
            p in prop::array::uniform4(point()), b0 in shape(), b1n in shape(),
            beta1 in 0.05..20.0f64, free in prop::array::uniform2(point()),
        ) {
            prop_assume!(legs_at_least(&p, 0.5));
            let next = append_g1(&p, b0, beta1, b1n, Some(free)).unwrap();
            prop_assert_eq!([next[2], next[3]], free);
            let (s0, s1) = (seg(&p, b0), seg(&next, b1n));
            prop_assert_eq!(s1.point(0.0), s0.point(1.0));
            let r = constraint_residuals(&s0, &s1, beta1, 0.0);
            prop_assert!(r[1] <= 1e-12, "residuals {r:?}");
        }

        #[test]
        fn g2_joint_has_common_curvature_vector(
            p in prop::array::uniform4(point()), b0 in shape(), b1n in shape(),
            beta1 in 0.2..5.0f64, beta2 in -5.0..5.0f64,
        ) {
            let next = append_g2(&p, b0, beta1, beta2, b1n, None).unwrap();
            let (s0, s1) = (seg(&p, b0), seg(&next, b1n));
            prop_assume!(s0.d1(1.0).length() > 0.1);
            let (k0, k1) = (
                curvature_vector(s0.d1(1.0), s0.d2(1.0)).unwrap(),
                curvature_vector(s1.d1(0.0), s1.d2(0.0)).unwrap(),
            );
            let t0 = s0.d1(1.0).normalize();
            let t1 = s1.d1(0.0).normalize();
            prop_assert!((t0 - t1).length() <= 1e-12);
            prop_assert!(rel(k0, k1, k0.length().max(k1.length()).max(1e-3)) <= 1e-9, "{k0} vs {k1}");
        }

        #[test]
        fn chain_of_mixed_joints_meets_its_constraints(
            pts in prop::collection::vec(point(), 14),
            bases in prop::collection::vec(shape(), 6),
            kinds in prop::collection::vec(any::<bool>(), 5),
            b1s in prop::collection::vec(0.1..10.0f64, 5),
            b2s in prop::collection::vec(-10.0..10.0f64, 5),
        ) {
            let joints: Vec<Joint> = (0..5)
                .map(|i| if kinds[i] { Joint::G2 { beta1: b1s[i], beta2: b2s[i] } } else { Joint::G1 { beta1: b1s[i] } })
                .collect();
            let count = 4 + joints.iter().map(Joint::free_points).sum::<usize>();
            prop_assume!(legs_at_least(&pts[..4], 0.5));
            let c = join_chain(&pts[..count], &bases, &joints).unwrap();
            prop_assert_eq!(c.len(), 6);
            prop_assert!(c.spans.iter().all(|s| *s == 1.0) && !c.closed);
            for (i, j) in joints.iter().enumerate() {
                let (s0, s1) = (&c.segments[i], &c.segments[i + 1]);
                let (b1, b2) = match *j { Joint::G1 { beta1 } => (beta1, None), Joint::G2 { beta1, beta2 } => (beta1, Some(beta2)) };
                let r = constraint_residuals(s0, s1, b1, b2.unwrap_or(0.0));
                prop_assert_eq!(s1.point(0.0), s0.point(1.0));
                prop_assert!(r[1] <= 1e-12, "joint {i}: {r:?}");
                if b2.is_some() {
                    prop_assert!(r[2] <= 1e-12, "joint {i}: {r:?}");
                }
                // The free points are where the caller put them.
                prop_assert_eq!(s1.points()[3], pts[3 + joints[..=i].iter().map(Joint::free_points).sum::<usize>()]);
            }
        }

        /// The thesis prints β2² instead of β1² in eq. 2-8. With it the third constraint fails,
        /// and so does the common curvature vector, unless β1² = β2².
        #[test]
        fn thesis_beta2_squared_breaks_g2(
            p in prop::array::uniform4(point()), b0 in shape(), b1n in shape(),
            beta1 in 0.2..5.0f64, beta2 in 0.2..5.0f64,
        ) {
            prop_assume!((beta1 * beta1 - beta2 * beta2).abs() > 0.5);
            let s0 = seg(&p, b0);
            let (mu1, l2) = (b0.mu, b1n.lambda);
            prop_assume!((s0.d1(1.0)).cross(s0.d2(1.0)).length() > 1.0);
            let [p4, _] = g2_points(&p, b0, beta1, beta2, b1n).unwrap();
            let printed = p4 + (1.0 + l2) * (p4 - p[3]) + beta2 * (3.0 + mu1) / 6.0 * (p[3] - p[2])
                + beta2 * beta2 * ((1.0 + mu1) * (p[3] - p[2]) - (p[2] - p[1]));
            let s1 = seg(&[p[3], p4, printed, p[3]], b1n);
            let r = constraint_residuals(&s0, &s1, beta1, beta2);
            prop_assert!(r[2] > 1e-3, "{r:?}");
            let k0 = curvature_vector(s0.d1(1.0), s0.d2(1.0)).unwrap();
            let k1 = curvature_vector(s1.d1(0.0), s1.d2(0.0)).unwrap();
            prop_assert!((k0 - k1).length() > 1e-3 * k0.length());
        }
    }

    #[test]
    fn defaults_translate_the_previous_segment() {
        let p = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X];
        assert_eq!(
            default_free_points(&p),
            [DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 0.0, 0.0)]
        );
        let b = LambdaMu::new(0.0, 0.0);
        let g1 = append_g1(&p, b, 1.0, b, None).unwrap();
        assert_eq!(
            g1,
            [
                DVec3::X,
                DVec3::new(1.0, -1.0, 0.0),
                DVec3::new(2.0, 1.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0)
            ]
        );
        let g2 = append_g2(&p, b, 1.0, 0.0, b, None).unwrap();
        // Cubic Bézier C² joint: P5 = P1 + 4(P3 − P2).
        assert_eq!(
            g2[2],
            DVec3::Y + 4.0 * (DVec3::X - DVec3::new(1.0, 1.0, 0.0))
        );
        assert_eq!(g2[3], DVec3::new(2.0, 0.0, 0.0));
    }

    #[test]
    fn degenerate_inputs_are_typed_errors() {
        let p = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X];
        let b = LambdaMu::new(0.0, 0.0);
        assert!(matches!(
            g1_point(&p, b, 0.0, b),
            Err(CurveError::NotPositive { .. })
        ));
        assert!(matches!(
            g1_point(&p, b, -1.0, b),
            Err(CurveError::NotPositive { .. })
        ));
        assert!(matches!(
            g2_points(&p, b, f64::NAN, 0.0, b),
            Err(CurveError::NotFinite { .. })
        ));
        assert!(matches!(
            g2_points(&p, b, 1.0, f64::INFINITY, b),
            Err(CurveError::NotFinite { .. })
        ));
        let bad = LambdaMu::new(-3.0, 0.0);
        assert!(matches!(
            g2_points(&p, b, 1.0, 0.0, bad),
            Err(CurveError::ZeroDenominator { .. })
        ));
        assert!(matches!(
            g2_points(&p, b, 1.0, 0.0, LambdaMu::new(-3.5, 0.0)),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        let mut nan = p;
        nan[1].y = f64::NAN;
        assert!(matches!(
            g2_points(&nan, b, 1.0, 0.0, b),
            Err(CurveError::NotFinite { index: 1, .. })
        ));
        // β1 → 0: P4 → P3, P5 finite.
        let [p4, p5] = g2_points(&p, b, 1e-300, 0.0, b).unwrap();
        assert!((p4 - p[3]).length() <= 1e-299);
        assert!(p5.is_finite());
        // Overflow is reported, not returned as infinity.
        assert!(g2_points(&p, b, 1e200, 0.0, b).is_err());
        // Coincident points: finite.
        let c = [DVec3::ONE; 4];
        assert_eq!(g2_points(&c, b, 2.0, 3.0, b).unwrap(), [DVec3::ONE; 2]);
    }

    #[test]
    fn chain_lengths_are_checked() {
        let b = LambdaMu::new(0.0, 0.0);
        let pts = vec![DVec3::X; 6];
        let g2 = Joint::G2 {
            beta1: 1.0,
            beta2: 0.0,
        };
        assert!(matches!(
            join_chain(&pts, &[b], &[g2]),
            Err(CurveError::WrongLength { .. })
        ));
        assert!(matches!(
            join_chain(&pts, &[b, b], &[g2]),
            Err(CurveError::PointCount { .. })
        ));
        assert!(join_chain(&pts[..5], &[b, b], &[g2]).is_ok());
        assert!(join_chain(&pts, &[b, b], &[Joint::G1 { beta1: 1.0 }]).is_ok());
        let e = join_chain(
            &pts[..5],
            &[b, b],
            &[Joint::G2 {
                beta1: 0.0,
                beta2: 0.0,
            }],
        )
        .unwrap_err();
        assert_eq!(e.to_string(), "β1 at joint 0 = 0 must be a positive number");
    }
}
