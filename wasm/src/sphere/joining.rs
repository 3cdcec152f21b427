//! Theorem 1 (thesis 3.2.1, (3-10)..(3-12)): the G¹ joining of two spherical Bézier curves of
//! Algorithm 1, generalised from cubics to any degrees n (first curve P) and n′ (second Q).
//!
//! *Construction*: G⁰ is Q0 = Pn (3-10); G¹ with ratio μ > 0 is Q′(0) = μ P′(1) (3-11). With
//! the end tangents (3-8), (3-9) in any degree, P′(1) = a Pn ln(P_{n−1}⁻¹Pn) and
//! Q′(0) = b Q0 ln(Q0⁻¹Q1), where
//!
//! ```text
//! a = (n+1)(1 − w_n^P) = n − s_n λn^P    (3 + λ3 for n = 3; 1 − λ1 for n = 1),
//! b = (n′+1) w_1^Q     = n′ + λ1^Q       (3 + λ1 for n′ = 3),
//! ```
//!
//! (w the elevation weights of [`crate::basis::GenBernstein::weight`]), so (3-12) reads
//! P_n⁻¹Q1 = (P_{n−1}⁻¹P_n)^{μa/b}, i.e.
//!
//! ```text
//! Q1 = Pn (P_{n−1}⁻¹Pn)^{μa/b} = Slerp(P_{n−1}, Pn, 1 + μa/b),
//! ```
//!
//! equivalently the thesis's Pn = Q1 (Q1⁻¹P_{n−1})^{μa/(μa+b)}: P_{n−1}, Pn = Q0, Q1 on one
//! great circle (its "geometric meaning"), with arc(Pn, Q1) = (μa/b)·arc(P_{n−1}, Pn).
//!
//! *Where it holds*: a, b > 0 (λ3^P, λ1^Q > −3 for cubics: otherwise a tangent reverses), and
//! every leg that a logarithm measures shorter than π — the first curve's elevated end leg
//! a/(n+1)·θ, the arc μaθ/b from Pn to Q1, and the second curve's elevated leg w_1^Q·μaθ/b
//! (θ = ∠(P_{n−1}, Pn)); past π the slerp goes the other way round and the tangent reverses.
//! [`theorem1_join`] refuses those cases with typed errors; [`g1_joint`] measures any pair.

use std::f64::consts::PI;

use glam::DQuat;

use super::bezier::{SphereBezier, FAMILY, MAX_DEGREE};
use super::slerp::{angle_between, check_parameter, GreatArc};
use crate::basis::gen_bernstein::range;
use crate::basis::GenBernstein;
use crate::error::CurveError;

/// The second curve's first two control points [Q0, Q1] that join it G¹ with ratio μ to the
/// end of `first` by Theorem 1: Q0 = Pn, Q1 = Slerp(P_{n−1}, Pn, 1 + μa/b) (module doc). Its
/// degree n′ is `second_lambdas.len()`; of its parameters only λ1 enters (through b); Q2..Qn′
/// are free.
///
/// Errors: [`CurveError::DegreeOutOfRange`] (n′ ∉ 1..=10), [`CurveError::ParamOutOfRange`]
/// (a λ or μ not finite; μ so large that a leg reaches π — `max` is the bound),
/// [`CurveError::NotPositive`] (μ ≤ 0, a ≤ 0 or b ≤ 0), [`CurveError::ZeroNorm`]
/// (P_{n−1} = Pn: the first curve's end tangent vanishes, the great circle is undetermined),
/// [`CurveError::Antipodal`] (a leg of the first curve reaches π).
pub fn theorem1_join(
    first: &SphereBezier,
    second_lambdas: &[f64],
    mu: f64,
) -> Result<[DQuat; 2], CurveError> {
    let n2 = second_lambdas.len();
    if !(1..=MAX_DEGREE).contains(&n2) {
        return Err(CurveError::DegreeOutOfRange {
            family: FAMILY,
            degree: n2 as i64,
            min: 1,
            max: MAX_DEGREE,
        });
    }
    for (k, &l) in second_lambdas.iter().enumerate() {
        if !l.is_finite() {
            let (min, max) = range(n2, k + 1);
            return Err(CurveError::ParamOutOfRange {
                param: format!("second curve λ{}", k + 1),
                value: l,
                min,
                max,
            });
        }
    }
    check_parameter(mu, "tangent ratio μ of Theorem 1")?;
    if mu <= 0.0 {
        return Err(CurveError::NotPositive {
            param: "tangent ratio μ of Theorem 1".into(),
            value: mu,
        });
    }
    let n = first.degree();
    let p = first.control_points();
    let (prev, end) = (p[n - 1], p[n]);
    let a = (n + 1) as f64 * (1.0 - first.basis().weight(n));
    let w1 = GenBernstein::new(n2, second_lambdas).weight(1);
    let b = (n2 + 1) as f64 * w1;
    if a <= 0.0 {
        return Err(CurveError::NotPositive {
            param: format!(
                "n − s_n λn = (n+1)(1 − w_n) of the first curve (n = {n}; 3 + λ3 for n = 3)"
            ),
            value: a,
        });
    }
    if b <= 0.0 {
        return Err(CurveError::NotPositive {
            param: format!("n′ + λ1 of the second curve (n′ = {n2}; 3 + λ1 for n′ = 3)"),
            value: b,
        });
    }
    let arc = GreatArc::new_unit(prev, end, "first curve's control points", n - 1)?;
    let theta = arc.angle();
    if theta == 0.0 {
        return Err(CurveError::ZeroNorm {
            what: "first curve's end tangent (P_{n−1} = P_n: Theorem 1's great circle is undetermined)",
            index: n,
        });
    }
    if a / (n + 1) as f64 * theta >= PI {
        return Err(CurveError::Antipodal {
            what: "first curve's elevated end leg (its end tangent reverses)",
            first: n,
            second: n + 1,
        });
    }
    // arc(Pn, Q1) = μaθ/b and the second curve's elevated leg w1·μaθ/b, both below π.
    let max_mu = PI * b / (a * theta * w1.max(1.0));
    if mu >= max_mu {
        return Err(CurveError::ParamOutOfRange {
            param: "tangent ratio μ of Theorem 1 (the arc from P_n to Q1, or the second curve's elevated leg, reaches π)".into(),
            value: mu,
            min: 0.0,
            max: max_mu,
        });
    }
    Ok([end, arc.point(1.0 + mu * a / b)])
}

/// What [`g1_joint`] measures at the joint of two curves: P(1) with Q(0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointCheck {
    /// ‖Pn − Q0‖: zero for G⁰ (3-10).
    pub g0_gap: f64,
    /// The angle (radians) between P′(1) and Q′(0), both projected into the tangent space at
    /// Pn: zero for G¹, π where a tangent reverses; NaN where either vanishes.
    pub tangent_angle: f64,
    /// The measured ratio μ = ⟨Q′(0), P′(1)⟩/‖P′(1)‖² (Q′(0) = μ P′(1) under G¹; negative if
    /// reversed); NaN where P′(1) vanishes.
    pub mu: f64,
    /// The distance of Q1 from the great circle through P_{n−1} and Pn (Theorem 1's geometric
    /// meaning: zero under G¹); NaN where P_{n−1} = Pn.
    pub off_circle: f64,
}

/// Measures the joint of `first` (P) with `second` (Q): the G⁰ gap, the tangent angle and
/// ratio from the differentiated de Casteljau recursion (not from Theorem 1's formula, so the
/// check is independent of it), and Q1's distance from the great circle of P_{n−1}, Pn.
///
/// Errors: as [`SphereBezier::point_and_derivative`].
pub fn g1_joint(first: &SphereBezier, second: &SphereBezier) -> Result<JointCheck, CurveError> {
    let p = first.control_points();
    let n = p.len() - 1;
    let q = second.control_points();
    let (end, d_p) = first.point_and_derivative(1.0)?;
    let (_, d_q) = second.point_and_derivative(0.0)?;
    let tangent = |d: DQuat| d - end * d.dot(end);
    let (tp, tq) = (tangent(d_p), tangent(d_q));
    let (lp, lq) = (tp.length(), tq.length());
    let tangent_angle = if lp > 0.0 && lq > 0.0 {
        angle_between(tp * (1.0 / lp), tq * (1.0 / lq))
    } else {
        f64::NAN
    };
    let dd = d_p.dot(d_p);
    let mu = if dd > 0.0 {
        d_q.dot(d_p) / dd
    } else {
        f64::NAN
    };
    // The great circle through P_{n−1}, Pn spans {Pn, u}, u the unit direction from Pn.
    let u = p[n - 1] - p[n] * p[n - 1].dot(p[n]);
    let off_circle = match super::quat::try_normalize(u) {
        Some(u) if u.length() > 0.0 && angle_between(p[n - 1], p[n]) > 0.0 => {
            let x = q[1];
            (x - p[n] * x.dot(p[n]) - u * x.dot(u)).length()
        }
        _ => f64::NAN,
    };
    Ok(JointCheck {
        g0_gap: (p[n] - q[0]).length(),
        tangent_angle,
        mu,
        off_circle,
    })
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::bezier::tests::unit_quat;
    use crate::sphere::quat::{conj, from_wxyz, mul, pow_unit, try_normalize};
    use proptest::prelude::*;

    /// A cubic whose consecutive control points are 0.2..1.0 rad apart.
    fn cubic(start: DQuat, dirs: &[DQuat], steps: &[f64]) -> Vec<DQuat> {
        let mut pts = vec![start];
        for (v, a) in dirs.iter().zip(steps) {
            let c = *pts.last().unwrap();
            let d = try_normalize(*v - c * v.dot(c)).unwrap_or(c);
            pts.push(c * a.cos() + d * a.sin());
        }
        pts
    }

    proptest! {
        #[test]
        fn theorem1_joins_g1_with_ratio_mu(
            start in unit_quat(), dirs in prop::collection::vec(unit_quat(), 6),
            steps in prop::collection::vec(0.2..1.0f64, 6),
            l1 in prop::collection::vec(-2.5..1.0f64, 3), l2 in prop::collection::vec(-2.5..1.0f64, 3),
            mu in 0.2..3.0f64,
        ) {
            let p = cubic(start, &dirs[..3], &steps[..3]);
            let first = SphereBezier::new(&p, &l1).unwrap();
            let Ok([q0, q1]) = theorem1_join(&first, &l2, mu) else { return Ok(()) };
            // (3-12) by the quaternion power, independently of the slerp.
            let rhs = mul(p[3], pow_unit(mul(conj(p[2]), p[3]), mu * (3.0 + l1[2]) / (3.0 + l2[0])).unwrap());
            prop_assert!((q1 - rhs).length() < 1e-12);
            // The rest of the second curve is free.
            let rest = cubic(q1, &dirs[4..], &steps[4..]);
            let second = SphereBezier::new(&[q0, q1, rest[1], rest[2]], &l2).unwrap();
            let c = g1_joint(&first, &second).unwrap();
            prop_assert!(c.g0_gap < 1e-15);
            prop_assert!(c.tangent_angle < 1e-9, "{}", c.tangent_angle);
            prop_assert!((c.mu - mu).abs() < 1e-9 * mu);
            prop_assert!(c.off_circle < 1e-12);
        }
    }

    #[test]
    fn a_second_point_off_the_great_circle_breaks_g1() {
        let p = [
            from_wxyz([1.0, 0.0, 0.0, 0.0]),
            from_wxyz([0.8, 0.6, 0.0, 0.0]),
            from_wxyz([0.6, 0.0, 0.8, 0.0]),
            from_wxyz([0.0, 0.0, 1.0, 0.0]),
        ];
        let first = SphereBezier::new(&p, &[0.5, -1.0, 0.25]).unwrap();
        let [q0, q1] = theorem1_join(&first, &[0.0; 3], 1.0).unwrap();
        let bent = try_normalize(q1 + from_wxyz([0.0, 0.0, 0.0, 0.3])).unwrap();
        let second = SphereBezier::new(&[q0, bent, p[0], p[1]], &[0.0; 3]).unwrap();
        let c = g1_joint(&first, &second).unwrap();
        assert!(c.tangent_angle > 0.1 && c.off_circle > 0.1, "{c:?}");
    }

    #[test]
    fn typed_errors() {
        let p = [
            from_wxyz([1.0, 0.0, 0.0, 0.0]),
            from_wxyz([0.8, 0.6, 0.0, 0.0]),
            from_wxyz([0.6, 0.0, 0.8, 0.0]),
            from_wxyz([0.0, 0.0, 1.0, 0.0]),
        ];
        let first = SphereBezier::new(&p, &[0.0; 3]).unwrap();
        assert!(matches!(
            theorem1_join(&first, &[], 1.0),
            Err(CurveError::DegreeOutOfRange { .. })
        ));
        assert!(matches!(
            theorem1_join(&first, &[0.0; 3], 0.0),
            Err(CurveError::NotPositive { .. })
        ));
        assert!(matches!(
            theorem1_join(&first, &[0.0; 3], f64::NAN),
            Err(CurveError::NotFinite { .. })
        ));
        assert!(matches!(
            theorem1_join(&first, &[-3.0, 0.0, 0.0], 1.0),
            Err(CurveError::NotPositive { .. })
        ));
        assert!(matches!(
            theorem1_join(&first, &[0.0, f64::NAN, 0.0], 1.0),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        // λ = 0: a = b = 3, so the arc μθ from P3 to Q1 must stay below π.
        let theta = angle_between(p[2], p[3]);
        match theorem1_join(&first, &[0.0; 3], PI / theta) {
            Err(CurveError::ParamOutOfRange { max, .. }) => {
                assert!((max - PI / theta).abs() < 1e-12)
            }
            other => panic!("{other:?}"),
        }
        let bad = SphereBezier::new(&p, &[0.0, 0.0, -3.0]).unwrap();
        assert!(matches!(
            theorem1_join(&bad, &[0.0; 3], 1.0),
            Err(CurveError::NotPositive { .. })
        ));
        let flat = SphereBezier::new(&[p[0], p[1], p[3], p[3]], &[0.0; 3]).unwrap();
        assert!(matches!(
            theorem1_join(&flat, &[0.0; 3], 1.0),
            Err(CurveError::ZeroNorm { .. })
        ));
    }
}
