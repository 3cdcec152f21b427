//! The cumulative-basis quaternion curve with the λμ-B basis (thesis 3.4, MATH.md):
//!
//! ```text
//! Q(t) = q0 E1(t) E2(t) E3(t),   E_i = exp(ω_i B̃_i(t)),   ω_i = ln(q_{i−1}⁻¹ q_i),
//! B̃_i = Σ_{j=i}^{3} b_j   (b_j the cubic λμ-B basis of 1.1: B̃1 = 1 − b0, B̃2 = b2 + b3, B̃3 = b3).
//! ```
//!
//! *Derivatives* (E_i commutes with ω_i): E_i′ = ω_i B̃_i′ E_i, E_i″ = (ω_i B̃_i″ + ω_i² B̃_i′²) E_i,
//!
//! ```text
//! Q′ = q0 (E1′E2E3 + E1E2′E3 + E1E2E3′),
//! Q″ = q0 (E1″E2E3 + E1E2″E3 + E1E2E3″ + 2E1′E2′E3 + 2E1′E2E3′ + 2E1E2′E3′).
//! ```
//!
//! The thesis's q′(t) = q0 Σ ω_i B̃_i′(t) drops the exponential factors and is wrong for
//! t > 0 (so are its q″, q⁽ⁿ⁾; tested below against finite differences).
//!
//! *Interpolation*: Q(0) = q0, Q(1) = q3 (B̃_i(0) = 0, B̃_i(1) = 1). *Tangency*:
//! Q′(0) = (3+λ) q0 ln(q0⁻¹q1), Q′(1) = (3+μ) q3 ln(q2⁻¹q3) (the thesis's end tangents are
//! right). *On S³*: a product of unit quaternions. Unlike Algorithm 1 it does *not* stay in
//! the span of its control points: for Example 1's points (z = 0) it leaves the z = 0
//! 2-sphere (max |z| = 0.079 at λ = μ = 0, as MATH.md says, and 0.205 at λ = μ = −3;
//! measured in the tests), so the drop-z view is not exact for it.

use glam::{DQuat, DVec3};

use super::quat::{conj, exp_pure, log_unit, mul, normalize_all, pure};
use super::slerp::check_parameter;
use super::SphereCurve;
use crate::basis::LambdaMu;
use crate::error::CurveError;

/// The cumulative-basis curve on four control points q0..q3 with shape parameters λ, μ.
#[derive(Clone, Debug, PartialEq)]
pub struct CumulativeCurve {
    q: [DQuat; 4],
    omega: [DVec3; 3],
    basis: LambdaMu,
}

/// B̃_1..B̃_3 (or their derivatives) from b0..b3 (or theirs).
fn cumulative(b: [f64; 4], order: usize) -> [f64; 3] {
    // B̃1 = 1 − b0 exactly (partition of unity) for values; b1+b2+b3 for derivatives.
    let first = if order == 0 {
        1.0 - b[0]
    } else {
        b[1] + b[2] + b[3]
    };
    [first, b[2] + b[3], b[3]]
}

impl CumulativeCurve {
    /// The curve on `points` (exactly 4, normalised on entry) with λ, μ (any finite values;
    /// the basis is non-negative for λ, μ ∈ [−3, 1]).
    ///
    /// Errors: [`CurveError::WrongLength`], [`CurveError::ParamOutOfRange`] (non-finite λ, μ),
    /// [`CurveError::NotFinite`] / [`CurveError::ZeroNorm`] (a point),
    /// [`CurveError::Antipodal`] (q_{i−1}, q_i antipodal: ω_i undefined).
    pub fn new(points: &[DQuat], lambda: f64, mu: f64) -> Result<Self, CurveError> {
        if points.len() != 4 {
            return Err(CurveError::WrongLength {
                what: "cumulative curve control points",
                expected: 4,
                given: points.len(),
            });
        }
        for (name, v) in [("λ", lambda), ("μ", mu)] {
            if !v.is_finite() {
                return Err(CurveError::ParamOutOfRange {
                    param: name.to_owned(),
                    value: v,
                    min: -3.0,
                    max: 1.0,
                });
            }
        }
        let p = normalize_all(points, "cumulative curve control points")?;
        let q = [p[0], p[1], p[2], p[3]];
        let mut omega = [DVec3::ZERO; 3];
        for i in 1..4 {
            omega[i - 1] = log_unit(mul(conj(q[i - 1]), q[i])).ok_or(CurveError::Antipodal {
                what: "cumulative curve control points",
                first: i - 1,
                second: i,
            })?;
        }
        Ok(Self {
            q,
            omega,
            basis: LambdaMu::new(lambda, mu),
        })
    }

    /// The (normalised) control points q0..q3.
    pub fn control_points(&self) -> &[DQuat; 4] {
        &self.q
    }

    /// The angular velocities ω_i = ln(q_{i−1}⁻¹ q_i), i = 1..3.
    pub fn omegas(&self) -> &[DVec3; 3] {
        &self.omega
    }

    /// The basis (λ, μ).
    pub fn basis(&self) -> LambdaMu {
        self.basis
    }

    /// Q(t), Q′(t), Q″(t) (orders 0, 1, 2; any finite t).
    pub fn eval(&self, t: f64) -> Result<[DQuat; 3], CurveError> {
        check_parameter(t, "curve parameter t")?;
        let b = [0, 1, 2].map(|o| cumulative(self.basis.eval4(t, o), o));
        let mut e = [DQuat::IDENTITY; 3];
        let mut e1 = [DQuat::IDENTITY; 3];
        let mut e2 = [DQuat::IDENTITY; 3];
        for i in 0..3 {
            let w = self.omega[i];
            let ei = exp_pure(w * b[0][i]);
            e[i] = ei;
            e1[i] = mul(pure(w * b[1][i]), ei);
            // ω² = −‖ω‖² for a pure ω.
            let w2 = -w.length_squared();
            let coeff = mul(pure(w * b[2][i]), ei) + ei * (w2 * b[1][i] * b[1][i]);
            e2[i] = coeff;
        }
        let prod = |x: DQuat, y: DQuat, z: DQuat| mul(self.q[0], mul(x, mul(y, z)));
        let (a, b_, c) = (e[0], e[1], e[2]);
        let (da, db, dc) = (e1[0], e1[1], e1[2]);
        let (dda, ddb, ddc) = (e2[0], e2[1], e2[2]);
        let q = prod(a, b_, c);
        let d1 = prod(da, b_, c) + prod(a, db, c) + prod(a, b_, dc);
        let d2 = prod(dda, b_, c)
            + prod(a, ddb, c)
            + prod(a, b_, ddc)
            + (prod(da, db, c) + prod(da, b_, dc) + prod(a, db, dc)) * 2.0;
        Ok([q, d1, d2])
    }

    /// Q(t).
    pub fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.eval(t)?[0])
    }

    /// Q′(t).
    pub fn first_derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.eval(t)?[1])
    }

    /// Q″(t).
    pub fn second_derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.eval(t)?[2])
    }

    /// Q′(0) = (3+λ) q0 ln(q0⁻¹q1).
    pub fn start_tangent(&self) -> DQuat {
        mul(self.q[0], pure(self.omega[0])) * (3.0 + self.basis.lambda)
    }

    /// Q′(1) = (3+μ) q3 ln(q2⁻¹q3).
    pub fn end_tangent(&self) -> DQuat {
        mul(self.q[3], pure(self.omega[2])) * (3.0 + self.basis.mu)
    }

    /// The thesis's printed first derivative q0 Σ ω_i B̃_i′(t) — wrong for t > 0; kept
    /// only so that the comparison can be shown (and is tested).
    pub fn thesis_printed_derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        check_parameter(t, "curve parameter t")?;
        let b1 = cumulative(self.basis.eval4(t, 1), 1);
        let s = (0..3).fold(DVec3::ZERO, |acc, i| acc + self.omega[i] * b1[i]);
        Ok(mul(self.q[0], pure(s)))
    }
}

impl SphereCurve for CumulativeCurve {
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        CumulativeCurve::point(self, t)
    }

    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        self.first_derivative(t)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::bezier::tests::unit_quat;
    use crate::sphere::examples::EXAMPLE1_POINTS;
    use crate::sphere::quat::{from_wxyz, try_normalize};
    use crate::sphere::slerp::angle_between;
    use proptest::prelude::*;

    fn example1() -> Vec<DQuat> {
        EXAMPLE1_POINTS.iter().map(|p| from_wxyz(*p)).collect()
    }

    fn input() -> impl Strategy<Value = (Vec<DQuat>, f64, f64)> {
        (
            prop::collection::vec(unit_quat(), 4),
            -3.0..=1.0f64,
            -3.0..=1.0f64,
        )
            .prop_filter("not near-antipodal", |(q, _, _)| {
                (1..4).all(|i| angle_between(q[i - 1], q[i]) < 3.0)
            })
    }

    proptest! {
        #[test]
        fn unit_interpolating_with_exact_derivatives((q, l, m) in input(), t in 0.0..=1.0f64) {
            let c = CumulativeCurve::new(&q, l, m).unwrap();
            let [p, d1, d2] = c.eval(t).unwrap();
            prop_assert!((p.length() - 1.0).abs() < 1e-12);
            prop_assert!((c.point(0.0).unwrap() - q[0]).length() < 1e-15);
            prop_assert!((c.point(1.0).unwrap() - q[3]).length() < 1e-12);
            let h = 1e-5;
            let [pp, dp, _] = c.eval(t + h).unwrap();
            let [pm, dm, _] = c.eval(t - h).unwrap();
            let fd1 = (pp - pm) * (0.5 / h);
            let fd2 = (dp - dm) * (0.5 / h);
            let fd2b = (pp - p * 2.0 + pm) * (1.0 / (h * h));
            prop_assert!((fd1 - d1).length() < 1e-7 * (1.0 + d1.length()), "Q′ {fd1} vs {d1}");
            prop_assert!((fd2 - d2).length() < 1e-6 * (1.0 + d2.length()), "Q″ {fd2} vs {d2}");
            prop_assert!((fd2b - d2).length() < 1e-3 * (1.0 + d2.length()), "Q″ {fd2b} vs {d2}");
            // Q·Q′ = 0 (tangent) and Q·Q″ = −‖Q′‖² (differentiate ‖Q‖² = 1 twice).
            prop_assert!(p.dot(d1).abs() < 1e-12 * (1.0 + d1.length()));
            prop_assert!((p.dot(d2) + d1.length_squared()).abs() < 1e-11 * (1.0 + d2.length()));
        }

        #[test]
        fn end_tangents((q, l, m) in input()) {
            let c = CumulativeCurve::new(&q, l, m).unwrap();
            let scale = 1.0 + c.start_tangent().length().max(c.end_tangent().length());
            prop_assert!((c.first_derivative(0.0).unwrap() - c.start_tangent()).length() < 1e-13 * scale);
            prop_assert!((c.first_derivative(1.0).unwrap() - c.end_tangent()).length() < 1e-12 * scale);
            let h = 1e-5;
            let fd0 = (c.point(h).unwrap() - c.point(-h).unwrap()) * (0.5 / h);
            let fd1 = (c.point(1.0 + h).unwrap() - c.point(1.0 - h).unwrap()) * (0.5 / h);
            prop_assert!((fd0 - c.start_tangent()).length() < 1e-7 * scale);
            prop_assert!((fd1 - c.end_tangent()).length() < 1e-7 * scale);
        }
    }

    #[test]
    fn the_printed_derivative_is_wrong_inside() {
        // Example 1's control points, λ = μ = 0: the thesis's q′ agrees at t = 0 only.
        let c = CumulativeCurve::new(&example1(), 0.0, 0.0).unwrap();
        assert!(
            (c.thesis_printed_derivative(0.0).unwrap() - c.first_derivative(0.0).unwrap()).length()
                < 1e-14
        );
        let worst = (1..=100)
            .map(|j| {
                let t = j as f64 / 100.0;
                (c.thesis_printed_derivative(t).unwrap() - c.first_derivative(t).unwrap()).length()
            })
            .fold(0.0, f64::max);
        assert!(worst > 0.5, "printed vs exact differ by {worst}");
        // ... and it is not even tangent to S³ at Q(t).
        let t = 0.5;
        let p = c.point(t).unwrap();
        assert!(p.dot(c.thesis_printed_derivative(t).unwrap()).abs() > 1e-3);
    }

    #[test]
    fn example_1_data_leave_the_z_zero_two_sphere() {
        // MATH.md: the cumulative curve of Example 1's points leaves z = 0 (by up to 0.08 —
        // that is λ = μ = 0; measured 0.0793), so the drop-z view is exact for Algorithm 1 but
        // not for 3.4. Other parameters leave it by more (0.205 at λ = μ = −3).
        let q = example1();
        let max_z = |l: f64, m: f64| {
            let c = CumulativeCurve::new(&q, l, m).unwrap();
            (0..=1000)
                .map(|j| c.point(j as f64 / 1000.0).unwrap().z.abs())
                .fold(0.0, f64::max)
        };
        let z0 = max_z(0.0, 0.0);
        assert!((0.075..0.085).contains(&z0), "max |z| = {z0}");
        for (l, m) in [(-3.0, -3.0), (1.0, 1.0), (-2.8, -2.6), (1.0, -3.0)] {
            let z = max_z(l, m);
            assert!((0.03..0.25).contains(&z), "λ={l} μ={m}: max |z| = {z}");
        }
    }

    #[test]
    fn typed_errors() {
        let q = example1();
        assert!(matches!(
            CumulativeCurve::new(&q[..3], 0.0, 0.0),
            Err(CurveError::WrongLength { .. })
        ));
        assert!(matches!(
            CumulativeCurve::new(&q, f64::NAN, 0.0),
            Err(CurveError::ParamOutOfRange { .. })
        ));
        let mut bad = q.clone();
        bad[2] = -try_normalize(bad[1]).unwrap();
        assert_eq!(
            CumulativeCurve::new(&bad, 0.0, 0.0),
            Err(CurveError::Antipodal {
                what: "cumulative curve control points",
                first: 1,
                second: 2
            })
        );
        let c = CumulativeCurve::new(&q, 0.0, 0.0).unwrap();
        assert!(c.eval(f64::NAN).is_err());
    }
}
