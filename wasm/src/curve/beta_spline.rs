//! The Beta-spline with shape parameters β1, β2 per joint and λ, μ per segment (thesis 2.2.2,
//! corrected and completed by MATH.md, "Beta-spline with β1, β2, λ, μ (2.2)"): a G² chain of
//! cubic λμ-B Bézier segments built from a control polygon by edge ratios.
//!
//! At the joint where segment j − 1 (with μ_{j−1}) meets segment j (with λ_j), with that
//! joint's β1 > 0 and β2:
//!
//! ```text
//! g_j = 6[3 + λ_j + β1(3 + μ_{j−1})]
//!       / [6β1²(3 + λ_j)(1 + μ_{j−1}) + 6β1(1 + λ_j)(3 + μ_{j−1}) + β2(3 + λ_j)(3 + μ_{j−1})]
//! k_j = β1 (3 + μ_{j−1})/(3 + λ_j)
//! ```
//!
//! Segment j's inner points P_{3j+1}, P_{3j+2} divide its polygon edge in the ratios
//! g_j : 1 : β1_{j+1}² g_{j+1}, and the joint is P_{3j} = (P_{3j+1} + k_j P_{3j−1})/(1 + k_j).
//! g_j is the thesis's γ̃ (the ratio P_{3j+2}P_{3j+1} : P_{3j+1}E = 1 : γ̃ of figure 2-12, E the
//! polygon vertex), k_j the ratio P_{3j−1}P_{3j} : P_{3j}P_{3j+1} = 1 : k_j.
//!
//! *MATH.md corrections*: the third Beta-constraint reads β1² (the thesis prints β2², see
//! [`super::joining`]); g_j is used in the unsimplified form above: the thesis's rearranged
//! γ̃ divides by 1 + μ and fails at μ = −1, which is in range (test
//! `mu_minus_one_works_where_the_rearranged_form_fails`); the end conditions are MATH.md's.
//!
//! *Index convention*: segment j is governed by d_j..d_{j+3}; its inner points lie on the
//! edge d_{j+1} d_{j+2} (MATH.md's E_j E_{j+1} with E_j = d_{j+1}). The joint where segment i
//! ends and segment i + 1 begins is P_{3i+3}, next to d_{i+2}. Per-joint inputs are listed in
//! the order of [`Piecewise::joints`]: `joints[i]` belongs to the joint between segments i and
//! i + 1 (mod N when closed), so at that joint μ is segment i's and λ segment i + 1's.
//! - *Open* (clamped), d_0..d_{n+2}, n ≥ 1 segments, n − 1 joints: P_0 = d_0, P_{3n} = d_{n+2},
//!   g = 0 on the left of the first edge and 0 on the right of the last (so P_1 = d_1,
//!   P_{3n−1} = d_{n+1}).
//! - *Closed*, d_0..d_{N−1}, N ≥ 3: N segments and N joints, every index mod N; the point
//!   list ends with P_{3N} = P_0.
//!
//! *Interpolation*: the open spline starts at d_0 tangent to d_0 d_1 and ends at d_{n+2}
//! tangent to d_{n+1} d_{n+2}.
//! *Continuity*: the Beta-constraints S_j(0) = S_{j−1}(1), S_j′(0) = β1 S_{j−1}′(1),
//! S_j″(0) = β2 S_{j−1}′(1) + β1² S_{j−1}″(1) hold at every joint: G² (common unit tangent and
//! curvature vector). They are the joining formulas of [`super::joining`] read off the polygon.
//! *Parametrization*: unit spans; by the constraints the global parameter is C¹ at a joint
//! with β1 = 1 and C² at one with β1 = 1, β2 = 0, whatever λ, μ.
//! *Reduction*: β1 = 1, β2 = 0, λ = μ = 0 give g = k = 1 (edges in thirds, joints at the
//! midpoints): the uniform cubic B-spline
//! (closed: every segment; open: the segments not touching the clamped ends).
//! *Errors*: λ_j = −3 at a joint makes k_j infinite, and some (β1, β2, λ, μ) make the
//! denominator of g_j or an edge's ratio sum g_j + 1 + β1_{j+1}² g_{j+1} vanish (e.g. β1 = 1,
//! λ = μ = 0 and β2 = −4, or β2 = −12 everywhere on a closed polygon): those are
//! [`CurveError::ZeroDenominator`], naming the joint.
//! *Range*: λ, μ ∈ [−3, 5], β1 > 0 finite, β2 finite.
//!
//! *Usage*:
//! ```
//! use glam::DVec3;
//! use shape_splines::analysis::ParamCurve3;
//! use shape_splines::basis::LambdaMu;
//! use shape_splines::curve::beta_spline::{BetaJoint, BetaSpline};
//! let d = [DVec3::ZERO, DVec3::Y, DVec3::ONE, DVec3::X];
//! let j = BetaJoint { beta1: 2.0, beta2: 1.0 };
//! let s = BetaSpline::closed(&d, &[j; 4], &[LambdaMu::new(0.5, -1.0); 4]).unwrap();
//! let c = s.piecewise();
//! let (s0, s1) = (&c.segments[0], &c.segments[1]);
//! assert!((s1.d1(0.0) - 2.0 * s0.d1(1.0)).length() < 1e-12);
//! assert!((s1.d2(0.0) - (s0.d1(1.0) + 4.0 * s0.d2(1.0))).length() < 1e-12);
//! ```

use glam::DVec3;

use super::joining::{
    check_finite, check_output, check_points, check_positive, check_shape, lambda_mu_piecewise,
    quotient,
};
use super::Piecewise;
use crate::basis::LambdaMu;
use crate::error::CurveError;

/// The shape parameters of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BetaJoint {
    /// β1 > 0: ratio of the speeds at the joint.
    pub beta1: f64,
    /// β2: tangential part of the second-derivative jump.
    pub beta2: f64,
}

impl Default for BetaJoint {
    /// β1 = 1, β2 = 0 (with λ = μ = 0: the uniform cubic B-spline).
    fn default() -> Self {
        Self {
            beta1: 1.0,
            beta2: 0.0,
        }
    }
}

/// The ratios (g, k) of one joint, from its β1, β2, the incoming segment's μ and the outgoing
/// segment's λ (see the module doc; the unsimplified g of MATH.md).
pub fn joint_ratios(
    joint: BetaJoint,
    mu_in: f64,
    lambda_out: f64,
) -> Result<(f64, f64), CurveError> {
    joint_ratios_at(joint, mu_in, lambda_out, None)
}

fn joint_ratios_at(
    joint: BetaJoint,
    mu: f64,
    lambda: f64,
    index: Option<usize>,
) -> Result<(f64, f64), CurveError> {
    let BetaJoint {
        beta1: b1,
        beta2: b2,
    } = joint;
    let at = || index.map_or(String::new(), |i| format!(" at joint {i}"));
    let (a, m) = (3.0 + lambda, 3.0 + mu);
    let terms = [
        6.0 * b1 * b1 * a * (1.0 + mu),
        6.0 * b1 * (1.0 + lambda) * m,
        b2 * a * m,
    ];
    let g = quotient(
        || format!("the denominator of g{}", at()),
        6.0 * (a + b1 * m),
        terms.iter().sum(),
        terms.iter().map(|t| t.abs()).sum(),
    )?;
    let k = quotient(
        || format!("3 + λ (the denominator of k){}", at()),
        b1 * m,
        a,
        3.0 + lambda.abs(),
    )?;
    Ok((g, k))
}

/// A Beta-spline as piecewise λμ-B Bézier control points.
#[derive(Clone, Debug, PartialEq)]
pub struct BetaSpline {
    /// P_0..P_{3n}; segment j is P_{3j}..P_{3j+3}. Closed: P_{3N} = P_0.
    pub points: Vec<DVec3>,
    /// (λ_j, μ_j) of each segment.
    pub bases: Vec<LambdaMu>,
    /// g of each joint, in the order of the `joints` input.
    pub g: Vec<f64>,
    /// k of each joint, in the same order.
    pub k: Vec<f64>,
    /// Whether the polygon was closed.
    pub closed: bool,
}

impl BetaSpline {
    /// The open (clamped) spline on d_0..d_{n+2}, n ≥ 1: `bases` has n entries, `joints` n − 1.
    pub fn open(d: &[DVec3], joints: &[BetaJoint], bases: &[LambdaMu]) -> Result<Self, CurveError> {
        Self::new(d, joints, bases, false)
    }

    /// The closed spline on d_0..d_{N−1}, N ≥ 3: `bases` and `joints` have N entries.
    pub fn closed(
        d: &[DVec3],
        joints: &[BetaJoint],
        bases: &[LambdaMu],
    ) -> Result<Self, CurveError> {
        Self::new(d, joints, bases, true)
    }

    /// [`BetaSpline::open`] or [`BetaSpline::closed`].
    pub fn new(
        d: &[DVec3],
        joints: &[BetaJoint],
        bases: &[LambdaMu],
        closed: bool,
    ) -> Result<Self, CurveError> {
        let n = validate(d, joints, bases, closed)?;
        let m = d.len();
        // (g, k) of each joint: joints[i] is where segment i ends and segment i + 1 begins.
        let mut g = Vec::with_capacity(joints.len());
        let mut k = Vec::with_capacity(joints.len());
        for (i, joint) in joints.iter().enumerate() {
            let (gi, ki) =
                joint_ratios_at(*joint, bases[i].mu, bases[(i + 1) % n].lambda, Some(i))?;
            g.push(gi);
            k.push(ki);
        }
        // The joint at the start (end) of segment j, if there is one.
        let start = |j: usize| -> Option<usize> {
            if closed {
                Some((j + n - 1) % n)
            } else {
                j.checked_sub(1)
            }
        };
        let end = |j: usize| -> Option<usize> { (closed || j + 1 < n).then_some(j) };
        let mut p = vec![DVec3::ZERO; 3 * n + 1];
        for j in 0..n {
            let (a, e) = (d[(j + 1) % m], d[(j + 2) % m]);
            let left = start(j).map_or(0.0, |i| g[i]);
            let right = end(j).map_or(0.0, |i| joints[i].beta1 * joints[i].beta1 * g[i]);
            let what = || format!("the ratio sum g + 1 + β1² g of segment {j}'s edge");
            let sum_scale = left.abs() + 1.0 + right.abs();
            let tl = quotient(what, left, left + 1.0 + right, sum_scale)?;
            let tr = quotient(what, right, left + 1.0 + right, sum_scale)?;
            p[3 * j + 1] = a + tl * (e - a);
            p[3 * j + 2] = e - tr * (e - a);
        }
        for j in 0..n {
            let Some(i) = start(j) else { continue };
            let before = if j == 0 { 3 * n - 1 } else { 3 * j - 1 };
            // P_{3j} = (P_{3j+1} + k P_{3j−1})/(1 + k).
            let w = quotient(
                || format!("1 + k at joint {i}"),
                k[i],
                1.0 + k[i],
                1.0 + k[i].abs(),
            )?;
            p[3 * j] = p[3 * j + 1] + w * (p[before] - p[3 * j + 1]);
        }
        if closed {
            p[3 * n] = p[0];
        } else {
            p[0] = d[0];
            p[3 * n] = d[m - 1];
        }
        check_output(&p)?;
        Ok(Self {
            points: p,
            bases: bases.to_vec(),
            g,
            k,
            closed,
        })
    }

    /// The spline in the shared representation: segment j on P_{3j}..P_{3j+3}, unit spans.
    pub fn piecewise(&self) -> Piecewise {
        let spans = vec![1.0; self.bases.len()];
        lambda_mu_piecewise(&self.points, &self.bases, spans, self.closed)
    }
}

/// The Beta-spline as a [`Piecewise`] (see [`BetaSpline::new`] for the inputs).
pub fn beta_spline(
    d: &[DVec3],
    joints: &[BetaJoint],
    bases: &[LambdaMu],
    closed: bool,
) -> Result<Piecewise, CurveError> {
    BetaSpline::new(d, joints, bases, closed).map(|s| s.piecewise())
}

/// Checks counts, lengths, finiteness, positivity and ranges; returns the segment count.
fn validate(
    d: &[DVec3],
    joints: &[BetaJoint],
    bases: &[LambdaMu],
    closed: bool,
) -> Result<usize, CurveError> {
    let (n, joint_count) = if closed {
        if d.len() < 3 {
            return Err(CurveError::PointCount {
                family: "Beta-spline (closed)",
                given: d.len(),
                expected: "at least 3".to_owned(),
            });
        }
        (d.len(), d.len())
    } else {
        if d.len() < 4 {
            return Err(CurveError::PointCount {
                family: "Beta-spline (open)",
                given: d.len(),
                expected: "at least 4 (n + 3 for n segments)".to_owned(),
            });
        }
        (d.len() - 3, d.len() - 4)
    };
    if bases.len() != n {
        return Err(CurveError::WrongLength {
            what: "shape parameters (λ, μ) (one pair per segment)",
            expected: n,
            given: bases.len(),
        });
    }
    if joints.len() != joint_count {
        return Err(CurveError::WrongLength {
            what: "shape parameters (β1, β2) (one pair per joint)",
            expected: joint_count,
            given: joints.len(),
        });
    }
    check_points("control points", d)?;
    let b1: Vec<f64> = joints.iter().map(|j| j.beta1).collect();
    let b2: Vec<f64> = joints.iter().map(|j| j.beta2).collect();
    check_finite("β1 (one per joint)", &b1)?;
    check_finite("β2 (one per joint)", &b2)?;
    for (i, v) in b1.iter().enumerate() {
        check_positive(|| format!("β1 at joint {i}"), *v)?;
    }
    for (j, b) in bases.iter().enumerate() {
        check_shape(j, b)?;
    }
    Ok(n)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::curve::curvature::curvature_vector;
    use crate::curve::joining::{g2_points, SHAPE_MAX, SHAPE_MIN};
    use crate::curve::ParamCurve3;
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn shape() -> impl Strategy<Value = LambdaMu> {
        (-2.9..=1.0f64, -2.9..=1.0f64).prop_map(|(l, m)| LambdaMu::new(l, m))
    }

    fn joint() -> impl Strategy<Value = BetaJoint> {
        (0.2..5.0f64, -2.0..10.0f64).prop_map(|(beta1, beta2)| BetaJoint { beta1, beta2 })
    }

    /// Edges at least 0.5 long and consecutive edges at least ~6° from parallel.
    fn non_degenerate(d: &[DVec3], closed: bool) -> bool {
        let m = d.len();
        let count = if closed { m } else { m - 2 };
        (0..if closed { m } else { m - 1 }).all(|i| (d[(i + 1) % m] - d[i]).length() >= 0.5)
            && (0..count).all(|i| {
                let a = d[(i + 1) % m] - d[i];
                let b = d[(i + 2) % m] - d[(i + 1) % m];
                a.cross(b).length() >= 0.1 * a.length() * b.length()
            })
    }

    /// Bézier legs not tiny and Bézier points not far outside the polygon's box [−10, 10]³
    /// (far out means an edge's ratio sum g + 1 + β1² g is near zero), so that relative
    /// measures at the joints are well conditioned. g < 0 (inner points outside their edge)
    /// is allowed.
    fn well_conditioned(s: &BetaSpline) -> bool {
        s.points.windows(2).all(|w| (w[1] - w[0]).length() >= 1e-3)
            && s.points.iter().all(|p| p.length() <= 100.0)
    }

    /// [position gap, unit-tangent jump, curvature-vector jump, first Beta-constraint,
    /// second Beta-constraint] at every joint, all relative.
    fn joint_measures(c: &Piecewise, joints: &[BetaJoint]) -> Vec<[f64; 5]> {
        c.joints()
            .into_iter()
            .zip(joints)
            .map(|((i, k), bj)| {
                let (s0, s1) = (&c.segments[i], &c.segments[k]);
                let (p0, p1) = (s0.point(1.0), s1.point(0.0));
                let gap = (p1 - p0).length() / (1.0 + p0.length());
                let (v0, v1, a0, a1) = (s0.d1(1.0), s1.d1(0.0), s0.d2(1.0), s1.d2(0.0));
                let tan = (v1.normalize() - v0.normalize()).length();
                let k0 = curvature_vector(v0, a0).unwrap_or(DVec3::NAN);
                let k1 = curvature_vector(v1, a1).unwrap_or(DVec3::NAN);
                let curv = (k1 - k0).length() / k0.length().max(k1.length());
                let (b1, b2) = (bj.beta1, bj.beta2);
                let first = (v1 - b1 * v0).length() / (v1.length() + b1 * v0.length());
                let second = (a1 - b2 * v0 - b1 * b1 * a0).length()
                    / (a1.length() + (b2 * v0).length() + (b1 * b1 * a0).length());
                [gap, tan, curv, first, second]
            })
            .collect()
    }

    fn spline_inputs(
        closed: bool,
    ) -> impl Strategy<Value = (Vec<DVec3>, Vec<BetaJoint>, Vec<LambdaMu>)> {
        inputs_from(closed, joint().boxed(), shape().boxed())
    }

    fn inputs_from(
        closed: bool,
        joint: BoxedStrategy<BetaJoint>,
        shape: BoxedStrategy<LambdaMu>,
    ) -> impl Strategy<Value = (Vec<DVec3>, Vec<BetaJoint>, Vec<LambdaMu>)> {
        (3usize..9).prop_flat_map(move |n| {
            let points = if closed { n } else { n + 3 };
            let joints = if closed { n } else { n - 1 };
            (
                prop::collection::vec(point(), points),
                prop::collection::vec(joint.clone(), joints),
                prop::collection::vec(shape.clone(), n),
            )
        })
    }

    /// λ, μ over the whole accepted range [−3, 5] ([`SHAPE_MIN`], [`SHAPE_MAX`]), its ends
    /// and μ = −1 included.
    fn wide_shape() -> BoxedStrategy<LambdaMu> {
        let v = || prop_oneof![6 => SHAPE_MIN..=SHAPE_MAX, 1 => Just(SHAPE_MIN), 1 => Just(SHAPE_MAX), 1 => Just(-1.0)];
        (v(), v()).prop_map(|(l, m)| LambdaMu::new(l, m)).boxed()
    }

    /// β1, β2 over the registry's whole ranges ([0.05, 10] and [−40, 40]), with their ends and
    /// the β2 values that make a denominator vanish for λ = μ = 0 (−4, −12).
    fn wide_joint() -> BoxedStrategy<BetaJoint> {
        let b1 = prop_oneof![6 => 0.05..=10.0f64, 1 => Just(0.05), 1 => Just(10.0), 1 => Just(1.0)];
        let b2 = prop_oneof![6 => -40.0..=40.0f64, 1 => Just(-40.0), 1 => Just(40.0), 1 => Just(-4.0), 1 => Just(-12.0)];
        (b1, b2)
            .prop_map(|(beta1, beta2)| BetaJoint { beta1, beta2 })
            .boxed()
    }

    /// Over the hard ranges: a typed [`CurveError::ZeroDenominator`] where the construction
    /// is undefined, else finite points, and G² at every joint whenever the joint is measurable
    /// (legs not vanishing: μ = −3 collapses P_{3j−1} onto the joint, λ = −3 of a first
    /// segment its leg P_0P_1 — no tangent to compare; and not ill-conditioned).
    fn check_wide(
        d: &[DVec3],
        joints: &[BetaJoint],
        bases: &[LambdaMu],
        closed: bool,
    ) -> Result<(), TestCaseError> {
        prop_assume!(non_degenerate(d, closed));
        let s = match BetaSpline::new(d, joints, bases, closed) {
            Ok(s) => s,
            Err(CurveError::ZeroDenominator { what, value }) => {
                prop_assert!(!what.is_empty() && value.is_finite(), "{what} = {value}");
                return Ok(());
            }
            Err(e) => return Err(TestCaseError::fail(e.to_string())),
        };
        prop_assert!(s.points.iter().all(|p| p.is_finite()));
        prop_assert!(s.g.iter().chain(&s.k).all(|x| x.is_finite()));
        let c = s.piecewise();
        for seg in &c.segments {
            for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
                prop_assert!(
                    seg.point(t).is_finite() && seg.d1(t).is_finite() && seg.d2(t).is_finite()
                );
            }
        }
        if !well_conditioned(&s) {
            return Ok(());
        }
        for (j, (m, cond)) in joint_measures(&c, joints)
            .iter()
            .zip(curvature_conditions(&c))
            .enumerate()
        {
            // The curvature vector's rounding grows with how tangential the acceleration is
            // (β2 large against β1², e.g. β1 = 0.05, β2 = 13): its tolerance scales with
            // 1/sin∠(r′, r″); the other measures keep 1e-9.
            let tol = [1e-9, 1e-9, 1e-9 + 1e-12 * cond, 1e-9, 1e-9];
            prop_assert!(
                m.iter().zip(tol).all(|(x, t)| *x <= t),
                "joint {j}: {m:?} (cond {cond:e})"
            );
        }
        Ok(())
    }

    /// At every joint, max over both sides of |r′||r″| / |r′ × r″| = 1/sin∠(r′, r″): the
    /// condition number of the curvature vector computed from r′ and r″.
    fn curvature_conditions(c: &Piecewise) -> Vec<f64> {
        let cond = |v: DVec3, a: DVec3| v.length() * a.length() / v.cross(a).length();
        c.joints()
            .into_iter()
            .map(|(i, k)| {
                let (s0, s1) = (&c.segments[i], &c.segments[k]);
                cond(s0.d1(1.0), s0.d2(1.0)).max(cond(s1.d1(0.0), s1.d2(0.0)))
            })
            .collect()
    }

    fn check_g2(
        d: &[DVec3],
        joints: &[BetaJoint],
        bases: &[LambdaMu],
        closed: bool,
    ) -> Result<(), TestCaseError> {
        prop_assume!(non_degenerate(d, closed));
        let s = match BetaSpline::new(d, joints, bases, closed) {
            Ok(s) => s,
            // Parameter sets near a vanishing denominator are rejected, not tested.
            Err(CurveError::ZeroDenominator { .. }) => {
                return Err(TestCaseError::reject("zero denominator"))
            }
            Err(e) => return Err(TestCaseError::fail(e.to_string())),
        };
        prop_assume!(well_conditioned(&s));
        let c = s.piecewise();
        prop_assert_eq!(c.closed, closed);
        prop_assert!(c.spans.iter().all(|x| *x == 1.0));
        prop_assert_eq!(c.joints().len(), joints.len());
        for (j, m) in joint_measures(&c, joints).iter().enumerate() {
            prop_assert!(m.iter().all(|x| *x <= 1e-9), "joint {j}: {m:?}");
        }
        Ok(())
    }

    proptest! {
        #[test]
        fn open_spline_is_g2((d, joints, bases) in spline_inputs(false)) {
            check_g2(&d, &joints, &bases, false)?;
            let s = BetaSpline::open(&d, &joints, &bases).unwrap();
            let last = s.points.len() - 1;
            prop_assert_eq!([s.points[0], s.points[1], s.points[last - 1], s.points[last]],
                [d[0], d[1], d[d.len() - 2], d[d.len() - 1]]);
        }

        #[test]
        fn closed_spline_is_g2((d, joints, bases) in spline_inputs(true)) {
            check_g2(&d, &joints, &bases, true)?;
        }

        /// The wide-range variant of the two above (see [`check_wide`]).
        #[test]
        fn wide_parameters_open_are_g2_or_a_typed_error(
            (d, joints, bases) in inputs_from(false, wide_joint(), wide_shape()),
        ) {
            check_wide(&d, &joints, &bases, false)?;
        }

        #[test]
        fn wide_parameters_closed_are_g2_or_a_typed_error(
            (d, joints, bases) in inputs_from(true, wide_joint(), wide_shape()),
        ) {
            check_wide(&d, &joints, &bases, true)?;
        }

        /// Each joint is the G² joining of [`super::super::joining`]: P_{3j+1}, P_{3j+2} are
        /// the P4, P5 that segment j − 1 and the joint's β1, β2, λ_j determine.
        #[test]
        fn joints_are_the_joining_formulas((d, joints, bases) in spline_inputs(true)) {
            prop_assume!(non_degenerate(&d, true));
            let Ok(s) = BetaSpline::closed(&d, &joints, &bases) else { return Err(TestCaseError::reject("zero denominator")) };
            let n = bases.len();
            for (i, bj) in joints.iter().enumerate() {
                let prev: [DVec3; 4] = s.points[3 * i..3 * i + 4].try_into().unwrap();
                let next = (i + 1) % n;
                let [p4, p5] = g2_points(&prev, bases[i], bj.beta1, bj.beta2, bases[next]).unwrap();
                let size = prev.iter().map(|p| p.length()).fold(1.0, f64::max);
                prop_assert!((p4 - s.points[3 * next + 1]).length() <= 1e-9 * size);
                prop_assert!((p5 - s.points[3 * next + 2]).length() <= 1e-9 * size * (1.0 + bj.beta1 * bj.beta1));
            }
        }

        /// β1 = 1, β2 = 0, λ = μ = 0: the uniform cubic B-spline, closed (every segment) and
        /// open (the segments away from the clamped ends).
        #[test]
        fn reduces_to_the_uniform_cubic_b_spline(
            d in prop::collection::vec(point(), 3..12), closed in any::<bool>(), t in 0.0..=1.0f64,
        ) {
            let m = d.len();
            let n = if closed { m } else { m.saturating_sub(3) };
            prop_assume!(n >= 1);
            let joints = vec![BetaJoint::default(); if closed { n } else { n - 1 }];
            let s = BetaSpline::new(&d, &joints, &vec![LambdaMu::new(0.0, 0.0); n], closed).unwrap();
            prop_assert!(s.g.iter().all(|g| *g == 1.0));
            prop_assert!(s.k.iter().all(|k| *k == 1.0));
            let c = s.piecewise();
            let uniform = if closed { 0..n } else { 2..n.saturating_sub(2) };
            for j in uniform {
                let q = |i: usize| d[(j + i) % m];
                let expected = [
                    (q(0) + 4.0 * q(1) + q(2)) / 6.0,
                    (2.0 * q(1) + q(2)) / 3.0,
                    (q(1) + 2.0 * q(2)) / 3.0,
                    (q(1) + 4.0 * q(2) + q(3)) / 6.0,
                ];
                for (i, e) in expected.iter().enumerate() {
                    prop_assert!((s.points[3 * j + i] - *e).length() <= 1e-13 * (1.0 + e.length()));
                }
                let u = 1.0 - t;
                let b = (u * u * u * q(0) + (3.0 * t * t * t - 6.0 * t * t + 4.0) * q(1)
                    + (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) * q(2) + t * t * t * q(3)) / 6.0;
                let p = c.segments[j].point(t);
                prop_assert!((p - b).length() <= 1e-12 * (1.0 + b.length()), "{p} vs {b}");
            }
        }

        /// β1 = 1, β2 = 0 makes the joint C² in the (unit-span) global parameter, whatever λ, μ.
        #[test]
        fn unit_beta1_zero_beta2_is_c2((d, _, bases) in spline_inputs(true)) {
            let joints = vec![BetaJoint::default(); bases.len()];
            let Ok(s) = BetaSpline::closed(&d, &joints, &bases) else { return Err(TestCaseError::reject("zero denominator")) };
            prop_assume!(well_conditioned(&s));
            let c = s.piecewise();
            for (i, k) in c.joints() {
                for order in 1..=2 {
                    let (a, b) = (c.eval_global(i, 1.0, order), c.eval_global(k, 0.0, order));
                    prop_assert!((a - b).length() <= 1e-9 * (a.length() + b.length()), "order {order}: {a} vs {b}");
                }
            }
        }

        /// Whatever the values, a typed error or finite points: never a panic or NaN.
        #[test]
        fn arbitrary_inputs_never_panic(
            (d, joints, shapes, closed) in (1usize..7, any::<bool>()).prop_flat_map(|(n, closed)| {
                let n = if closed { n.max(3) } else { n };
                let pt = prop_oneof![4 => point(), 1 => Just(DVec3::ZERO), 1 => Just(DVec3::NAN), 1 => Just(DVec3::splat(1e300))];
                let b1 = prop_oneof![4 => 0.0..5.0f64, 1 => Just(0.0), 1 => Just(-1.0), 1 => Just(1e-300), 1 => Just(1e-160), 1 => Just(1e300), 1 => Just(f64::NAN)];
                let b2 = prop_oneof![4 => -20.0..20.0f64, 1 => Just(-4.0), 1 => Just(-12.0), 1 => Just(1e300), 1 => Just(f64::INFINITY)];
                let sh = prop_oneof![4 => -4.0..6.0f64, 1 => Just(-3.0), 1 => Just(-1.0), 1 => Just(f64::NAN)];
                (
                    prop::collection::vec(pt, if closed { n } else { n + 3 }),
                    prop::collection::vec((b1, b2).prop_map(|(beta1, beta2)| BetaJoint { beta1, beta2 }), if closed { n } else { n - 1 }),
                    prop::collection::vec((sh.clone(), sh), n),
                    Just(closed),
                )
            }),
        ) {
            let bases: Vec<LambdaMu> = shapes.iter().map(|(l, m)| LambdaMu::new(*l, *m)).collect();
            if let Ok(s) = BetaSpline::new(&d, &joints, &bases, closed) {
                prop_assert!(s.points.iter().all(|p| p.is_finite()));
                prop_assert!(s.piecewise().segments.iter().all(|g| g.point(0.5).is_finite()));
            }
        }
    }

    /// μ = −1 is in range. The unsimplified g is finite there and the spline is G²; the
    /// thesis's rearranged γ̃ (2.2.1, step (1) of 2.2.2) divides by 1 + μ and is 0/0.
    #[test]
    fn mu_minus_one_works_where_the_rearranged_form_fails() {
        let d = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(3.0, 2.5, 1.0),
            DVec3::new(4.0, 0.0, 0.5),
            DVec3::new(6.0, -1.0, 0.0),
            DVec3::new(7.0, 1.0, 2.0),
        ];
        let bases = [
            LambdaMu::new(0.5, -1.0),
            LambdaMu::new(0.0, -1.0),
            LambdaMu::new(-1.0, 0.0),
        ];
        let joints = [
            BetaJoint {
                beta1: 1.5,
                beta2: 0.0,
            },
            BetaJoint {
                beta1: 0.7,
                beta2: 2.0,
            },
        ];
        let s = BetaSpline::open(&d, &joints, &bases).unwrap();
        // g at joint 0: 6[3 + 0 + 1.5·2] / [0 + 6·1.5·1·2 + 0] = 36/18 = 2.
        assert!((s.g[0] - 2.0).abs() < 1e-15);
        for m in joint_measures(&s.piecewise(), &joints) {
            assert!(m.iter().all(|x| *x <= 1e-12), "{m:?}");
        }
        let rearranged = |b1: f64, b2: f64, l2: f64, m1: f64| {
            (6.0 / (3.0 + l2) * ((3.0 + l2) / (3.0 + m1) + b1))
                / (b2
                    + b1 * 6.0 * (1.0 + m1) / (3.0 + m1)
                        * ((1.0 + l2) * (3.0 + m1) / ((3.0 + l2) * (1.0 + m1)) + b1))
        };
        assert!(rearranged(1.5, 0.0, 0.0, -1.0).is_nan());
        // Away from μ = −1 the two forms agree.
        let (g, _) = joint_ratios(
            BetaJoint {
                beta1: 1.5,
                beta2: 0.3,
            },
            -0.5,
            0.2,
        )
        .unwrap();
        assert!((g - rearranged(1.5, 0.3, 0.2, -0.5)).abs() < 1e-14);
    }

    #[test]
    fn vanishing_denominators_are_typed_errors() {
        let d: Vec<DVec3> = (0..6)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.1 * i as f64))
            .collect();
        let b = LambdaMu::new(0.0, 0.0);
        // Denominator of g: 18 + 18 + 9β2 = 0 at β2 = −4.
        let j = |beta2| BetaJoint { beta1: 1.0, beta2 };
        let e = BetaSpline::open(&d, &[j(0.0), j(-4.0)], &[b; 3]).unwrap_err();
        assert_eq!(e.code(), "zero-denominator");
        assert!(e.to_string().contains("g at joint 1"), "{e}");
        // Ratio sum: g = −1/2 on both sides of every edge of a closed polygon at β2 = −12.
        let e = BetaSpline::closed(&d, &[j(-12.0); 6], &[b; 6]).unwrap_err();
        assert!(e.to_string().contains("ratio sum"), "{e}");
        // 3 + λ = 0 at a joint (λ of the outgoing segment 1).
        let e = BetaSpline::open(&d, &[j(0.0); 2], &[b, LambdaMu::new(-3.0, 0.0), b]).unwrap_err();
        assert!(e.to_string().contains("3 + λ"), "{e}");
        // ... but λ = −3 on the first segment of an open spline enters no joint.
        assert!(BetaSpline::open(&d, &[j(0.0); 2], &[LambdaMu::new(-3.0, 0.0), b, b]).is_ok());
        // 3 + μ = 0: k = 0, the joint is singular but finite.
        let s = BetaSpline::open(&d, &[j(0.0); 2], &[LambdaMu::new(0.0, -3.0), b, b]).unwrap();
        assert_eq!(s.points[3], s.points[4]);
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let d: Vec<DVec3> = (0..5)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0))
            .collect();
        let b = LambdaMu::new(0.0, 0.0);
        let j = BetaJoint::default();
        assert!(BetaSpline::open(&d, &[j], &[b, b]).is_ok());
        assert!(matches!(
            BetaSpline::open(&d, &[], &[b, b]),
            Err(CurveError::WrongLength {
                expected: 1,
                given: 0,
                ..
            })
        ));
        assert!(matches!(
            BetaSpline::open(&d, &[j], &[b]),
            Err(CurveError::WrongLength { .. })
        ));
        assert!(matches!(
            BetaSpline::closed(&d, &[j; 4], &[b; 5]),
            Err(CurveError::WrongLength { .. })
        ));
        let zero = BetaJoint {
            beta1: 0.0,
            beta2: 0.0,
        };
        assert_eq!(
            BetaSpline::open(&d, &[zero], &[b, b])
                .unwrap_err()
                .to_string(),
            "β1 at joint 0 = 0 must be a positive number"
        );
        let nan = BetaJoint {
            beta1: 1.0,
            beta2: f64::NAN,
        };
        assert!(matches!(
            BetaSpline::open(&d, &[nan], &[b, b]),
            Err(CurveError::NotFinite { .. })
        ));
        assert!(matches!(
            BetaSpline::open(&d, &[j], &[b, LambdaMu::new(0.0, 5.5)]),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        assert!(matches!(
            BetaSpline::open(&d[..3], &[], &[]),
            Err(CurveError::PointCount { .. })
        ));
        assert!(matches!(
            BetaSpline::closed(&d[..2], &[j; 2], &[b; 2]),
            Err(CurveError::PointCount { .. })
        ));
    }

    #[test]
    fn degenerate_but_valid_inputs_give_finite_points() {
        let b = LambdaMu::new(0.3, -0.4);
        // Coincident points.
        let same = vec![DVec3::ONE; 5];
        let s = BetaSpline::closed(&same, &[BetaJoint::default(); 5], &[b; 5]).unwrap();
        assert!(s.points.iter().all(|p| *p == DVec3::ONE));
        // β1 → 0: the joint moves onto P_{3j+1}, everything stays finite.
        let d: Vec<DVec3> = (0..6)
            .map(|i| DVec3::new(i as f64, (i % 2) as f64, 0.0))
            .collect();
        for beta1 in [1e-3, 1e-9, 1e-100, 1e-300, f64::MIN_POSITIVE] {
            let j = BetaJoint { beta1, beta2: 0.0 };
            match BetaSpline::closed(&d, &[j; 6], &[b; 6]) {
                Ok(s) => assert!(s.points.iter().all(|p| p.is_finite()), "β1 = {beta1}"),
                Err(e) => assert_eq!(e.code(), "zero-denominator", "β1 = {beta1}: {e}"),
            }
        }
        // Small β1 still satisfies the constraints.
        let joints = [BetaJoint {
            beta1: 1e-3,
            beta2: 1.0,
        }; 6];
        let s = BetaSpline::closed(&d, &joints, &[b; 6]).unwrap();
        for m in joint_measures(&s.piecewise(), &joints) {
            assert!(m[0] <= 1e-15 && m[3] <= 1e-9 && m[4] <= 1e-9, "{m:?}");
        }
    }
}
