//! Spherical linear interpolation (thesis 3.1.2, eqs. 3-3, 3-4) and the great-circle helpers
//! of 3.2.2.
//!
//! ```text
//! Slerp(a, b, t) = a (a⁻¹b)ᵗ = [sin((1−t)θ) a + sin(tθ) b] / sin θ,   θ = ∠(a, b)
//! ```
//!
//! (the thesis's (3-3) prints sin θ where sin(tθ) is meant). Two slerps, clearly apart:
//!
//! - [`slerp_points`] — for *points of S³* (curves on the sphere): q and −q are different
//!   points, so there is **no hemisphere flip**; antipodal end points are a typed error
//!   ([`CurveError::Antipodal`]); t outside [0, 1] extrapolates along the great circle.
//! - [`slerp_orientations`] — for *rotations* (q ≡ −q): the shortest path, flipping b to −b
//!   when a·b < 0.
//!
//! *Accuracy*: θ = 2 atan2(‖a−b‖, ‖a+b‖) and π − θ = 2 atan2(‖a+b‖, ‖a−b‖) are both accurate
//! (no arccos). For θ < 0.1 the coefficients are t·sinc(tθ)/sinc(θ) with sinc by its series:
//! exact to rounding at θ = 1e-12. Near π, sin(tθ) for tθ > π/2 is evaluated as
//! sin((1−t)π + t(π−θ)), so Slerp(a, b, 1) = b exactly; but the great circle itself is
//! ill-determined there, and the result is only good to about ε/sin θ
//! ([`GreatArc::error_estimate`]; measured 2.5e-10 at π − 1e-6 — MATH.md's "about 1e-11" is
//! optimistic for the sine-ratio form).
//! Points within [`ANTIPODAL_TOLERANCE`] of antipodal are refused.
//!
//! *Derivatives*: [`GreatArc`] also gives ∂/∂t and — for the differentiated de Casteljau
//! recursion of Algorithm 1 — the derivative when the end points move too (see
//! [`GreatArc::moving`]).

use std::f64::consts::{FRAC_PI_2, PI};

use glam::DQuat;

use super::quat::{sinc, try_normalize};
use super::ANTIPODAL_TOLERANCE;
use crate::error::CurveError;

/// Below this angle the coefficients use the sinc form t·sinc(tθ)/sinc θ.
const SMALL_ANGLE: f64 = 0.1;

/// The angle θ ∈ [0, π] between the unit quaternions a and b as points of S³ (no flip):
/// θ = 2 atan2(‖a−b‖, ‖a+b‖), accurate at 0 and at π.
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    2.0 * (a - b).length().atan2((a + b).length())
}

/// Double(p, q) = 2(p·q)q − p (3.2.2): the reflection of p through q along their great
/// circle — the point as far beyond q as p is before it. Unit when p and q are.
pub fn double(p: DQuat, q: DQuat) -> DQuat {
    q * (2.0 * p.dot(q)) - p
}

/// Bisect(p, q) = (p+q)/‖p+q‖ (3.2.2): the midpoint of the great-circle arc from p to q.
/// Errors: [`CurveError::Antipodal`] when ‖p+q‖ < [`ANTIPODAL_TOLERANCE`] (no midpoint), or
/// non-finite input.
pub fn bisect(p: DQuat, q: DQuat) -> Result<DQuat, CurveError> {
    let s = p + q;
    if !s.is_finite() {
        return Err(CurveError::NotFinite {
            what: "bisect arguments",
            index: 0,
        });
    }
    if s.length() < ANTIPODAL_TOLERANCE {
        return Err(CurveError::Antipodal {
            what: "bisect arguments",
            first: 0,
            second: 1,
        });
    }
    try_normalize(s).ok_or(CurveError::Antipodal {
        what: "bisect arguments",
        first: 0,
        second: 1,
    })
}

/// Slerp(a, b, t) for points of S³ (no hemisphere flip). a and b are normalised first;
/// t may lie outside [0, 1] (extrapolation along the great circle).
///
/// Errors: [`CurveError::Antipodal`] (a ≈ −b), [`CurveError::ZeroNorm`] /
/// [`CurveError::NotFinite`] for bad end points or t.
pub fn slerp_points(a: DQuat, b: DQuat, t: f64) -> Result<DQuat, CurveError> {
    check_parameter(t, "slerp parameter t")?;
    Ok(GreatArc::new(a, b)?.point(t))
}

/// Slerp for orientations (q ≡ −q): the shortest rotation path, b replaced by −b when
/// a·b < 0, so the angle is at most π/2 and never antipodal. a and b are normalised first.
pub fn slerp_orientations(a: DQuat, b: DQuat, t: f64) -> Result<DQuat, CurveError> {
    check_parameter(t, "slerp parameter t")?;
    let a = super::quat::normalize(a, "slerp end points", 0)?;
    let b = super::quat::normalize(b, "slerp end points", 1)?;
    let b = if a.dot(b) < 0.0 { -b } else { b };
    Ok(GreatArc::new_unit(a, b, "slerp end points", 0)?.point(t))
}

/// An error unless `t` is finite.
pub(crate) fn check_parameter(t: f64, what: &'static str) -> Result<(), CurveError> {
    if t.is_finite() {
        Ok(())
    } else {
        Err(CurveError::NotFinite { what, index: 0 })
    }
}

/// The great-circle arc from a to b on S³ with its constants hoisted (θ, π − θ, sin θ,
/// sinc θ), so that sampling Slerp(a, b, t) at many t costs two sines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GreatArc {
    a: DQuat,
    b: DQuat,
    /// b − a (exact for nearby points: no cancellation later).
    diff: DQuat,
    theta: f64,
    /// π − θ, computed directly (accurate near π).
    comp: f64,
    /// sin θ, evaluated as `sin_mul(1)` so that the coefficients are exact at t = 0, 1.
    sin_theta: f64,
    /// sin θ / θ.
    sinc_theta: f64,
}

/// The values and derivatives of the two slerp coefficients at one t:
/// Slerp = c0 a + c1 b with c0 = sin((1−t)θ)/sin θ, c1 = sin(tθ)/sin θ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlerpCoefficients {
    /// c0(t).
    pub c0: f64,
    /// c1(t).
    pub c1: f64,
    /// ∂c0/∂t = −θ cos((1−t)θ)/sin θ.
    pub dc0: f64,
    /// ∂c1/∂t = θ cos(tθ)/sin θ.
    pub dc1: f64,
    /// (∂c0/∂θ)/sin θ, finite at θ = 0 (see [`GreatArc::moving`]).
    pub g0: f64,
    /// (∂c1/∂θ)/sin θ, finite at θ = 0.
    pub g1: f64,
}

impl GreatArc {
    /// The arc from a to b (normalised first). Errors as [`slerp_points`].
    pub fn new(a: DQuat, b: DQuat) -> Result<Self, CurveError> {
        let a = super::quat::normalize(a, "slerp end points", 0)?;
        let b = super::quat::normalize(b, "slerp end points", 1)?;
        Self::new_unit(a, b, "slerp end points", 0)
    }

    /// The arc between two points already on S³; an antipodal pair is reported as entries
    /// `index`, `index + 1` of `what`.
    pub fn new_unit(
        a: DQuat,
        b: DQuat,
        what: &'static str,
        index: usize,
    ) -> Result<Self, CurveError> {
        let (d, s) = ((a - b).length(), (a + b).length());
        if !(d.is_finite() && s.is_finite()) {
            return Err(CurveError::NotFinite { what, index });
        }
        let theta = 2.0 * d.atan2(s);
        let comp = 2.0 * s.atan2(d);
        if comp < ANTIPODAL_TOLERANCE {
            return Err(CurveError::Antipodal {
                what,
                first: index,
                second: index + 1,
            });
        }
        let sin_theta = if theta <= FRAC_PI_2 {
            theta.sin()
        } else {
            comp.sin()
        };
        let sinc_theta = if theta < SMALL_ANGLE {
            sinc(theta)
        } else {
            sin_theta / theta
        };
        Ok(Self {
            a,
            b,
            diff: b - a,
            theta,
            comp,
            sin_theta,
            sinc_theta,
        })
    }

    /// The start point a.
    pub fn start(&self) -> DQuat {
        self.a
    }

    /// The end point b.
    pub fn end(&self) -> DQuat {
        self.b
    }

    /// The angle θ ∈ [0, π) of the arc.
    pub fn angle(&self) -> f64 {
        self.theta
    }

    /// An estimate of the absolute error of [`GreatArc::point`] for t ∈ [0, 1]:
    /// 4ε for θ ≤ π/2, growing like 4ε/sin θ towards π (where the circle is ill-determined).
    pub fn error_estimate(&self) -> f64 {
        let e = 4.0 * f64::EPSILON;
        if self.theta <= FRAC_PI_2 {
            e
        } else {
            e / self.sin_theta
        }
    }

    /// sin(sθ), via sin((1−s)π + s(π−θ)) when sθ > π/2 so that it stays accurate near π.
    fn sin_mul(&self, s: f64) -> f64 {
        let x = s * self.theta;
        if x <= FRAC_PI_2 {
            x.sin()
        } else {
            ((1.0 - s) * PI + s * self.comp).sin()
        }
    }

    /// c(s) = sin(sθ)/sin θ.
    fn ratio(&self, s: f64) -> f64 {
        if self.theta < SMALL_ANGLE {
            s * sinc(s * self.theta) / self.sinc_theta
        } else {
            self.sin_mul(s) / self.sin_theta
        }
    }

    /// g(s) = (∂/∂θ)[sin(sθ)/sin θ] / sin θ = [s cos(sθ) sin θ − sin(sθ) cos θ] / sin³θ.
    ///
    /// Near θ = 0 by its series: writing the numerator as ((s−1)/2) sin((1+s)θ) +
    /// ((s+1)/2) sin((1−s)θ),
    /// g = (1−s²)/2 · Σ_{k≥1} (−1)ᵏ θ^{2k−2} [(1−s)^{2k} − (1+s)^{2k}]/(2k+1)! / sinc³θ,
    /// whose limit at θ = 0 is s(1−s²)/3.
    fn g(&self, s: f64) -> f64 {
        let th = self.theta;
        if th * (1.0 + s.abs()) < 0.5 {
            let (a2, b2, t2) = ((1.0 - s) * (1.0 - s), (1.0 + s) * (1.0 + s), th * th);
            let (mut a, mut b, mut tp, mut fact, mut sum) = (a2, b2, 1.0, 6.0, 0.0);
            let mut sign = -1.0;
            for k in 1..=10 {
                sum += sign * tp * (a - b) / fact;
                a *= a2;
                b *= b2;
                tp *= t2;
                fact *= ((2 * k + 2) * (2 * k + 3)) as f64;
                sign = -sign;
            }
            0.5 * (1.0 - s * s) * sum / (self.sinc_theta * self.sinc_theta * self.sinc_theta)
        } else {
            let cos_theta = if th <= FRAC_PI_2 {
                th.cos()
            } else {
                -self.comp.cos()
            };
            let st = self.sin_theta;
            (s * (s * th).cos() * st - self.sin_mul(s) * cos_theta) / (st * st * st)
        }
    }

    /// The coefficients of Slerp(a, b, t) = c0 a + c1 b and their derivatives at t.
    pub fn coefficients(&self, t: f64) -> SlerpCoefficients {
        let u = 1.0 - t;
        SlerpCoefficients {
            c0: self.ratio(u),
            c1: self.ratio(t),
            dc0: -(u * self.theta).cos() / self.sinc_theta,
            dc1: (t * self.theta).cos() / self.sinc_theta,
            g0: self.g(u),
            g1: self.g(t),
        }
    }

    /// Slerp(a, b, t), renormalised (so unit to rounding even near π); exactly a at t = 0
    /// and b at t = 1.
    pub fn point(&self, t: f64) -> DQuat {
        self.combine(t, self.ratio(1.0 - t), self.ratio(t))
    }

    fn combine(&self, t: f64, c0: f64, c1: f64) -> DQuat {
        if t == 0.0 {
            self.a
        } else if t == 1.0 {
            self.b
        } else {
            unit(self.a * c0 + self.b * c1)
        }
    }

    /// ∂/∂t Slerp(a, b, t) = [cos(tθ) b − cos((1−t)θ) a] / sinc θ; at t = 0 it is
    /// a ln(a⁻¹b).
    pub fn tangent(&self, t: f64) -> DQuat {
        self.velocity(t, (t * self.theta).cos() / self.sinc_theta)
    }

    /// ċ0 a + ċ1 b, evaluated as ċ1 (b − a) + (ċ0 + ċ1) a with
    /// ċ0 + ċ1 = −2 sin(θ/2) sin((2t−1)θ/2)/sinc θ, which keeps its relative accuracy when
    /// a and b are close (the direct sum cancels to an absolute error of ε).
    fn velocity(&self, t: f64, dc1: f64) -> DQuat {
        let th = self.theta;
        let sum = -2.0 * (0.5 * th).sin() * ((t - 0.5) * th).sin() / self.sinc_theta;
        self.diff * dc1 + self.a * sum
    }

    /// Slerp(a(τ), b(τ), t(τ)) and its τ-derivative when the end points move on S³ with
    /// velocities `da`, `db` (tangent: a·da = b·db = 0) and t moves at rate `dt`:
    ///
    /// ```text
    /// S′ = c0 a′ + c1 b′ + t′(ċ0 a + ċ1 b) − [(a′ − b′)·(b − a)] (g0 a + g1 b),
    /// ```
    ///
    /// from S = c0(θ, t) a + c1(θ, t) b, θ′ = −(a·b)′/sin θ and, for tangent a′, b′,
    /// (a·b)′ = a′·b + a·b′ = (a′ − b′)·(b − a) — a form without cancellation at θ → 0,
    /// where g_k = (∂c_k/∂θ)/sin θ stays finite. This is the step of the differentiated
    /// de Casteljau recursion of Algorithm 1.
    pub fn moving(&self, t: f64, da: DQuat, db: DQuat, dt: f64) -> (DQuat, DQuat) {
        let c = self.coefficients(t);
        let (a, b) = (self.a, self.b);
        let point = self.combine(t, c.c0, c.c1);
        let dot = (da - db).dot(self.diff);
        let d = da * c.c0 + db * c.c1 + self.velocity(t, c.dc1) * dt - (a * c.g0 + b * c.g1) * dot;
        (point, d)
    }
}

/// q/‖q‖ for a q that is unit up to rounding.
fn unit(q: DQuat) -> DQuat {
    q * (1.0 / q.length())
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::quat::{conj, exp_pure, from_wxyz, log_unit, mul, pow_unit};
    use glam::DVec3;
    use proptest::prelude::*;

    fn unit_quat() -> impl Strategy<Value = DQuat> {
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
            .prop_filter_map("non-zero", |(w, x, y, z)| {
                try_normalize(from_wxyz([w, x, y, z])).filter(|q| q.length() > 0.5)
            })
    }

    /// a (a⁻¹b)ᵗ, the quaternion form (3-4), as an independent reference.
    fn reference(a: DQuat, b: DQuat, t: f64) -> DQuat {
        mul(a, pow_unit(mul(conj(a), b), t).unwrap())
    }

    /// A point at angle `theta` from `a` along a fixed direction orthogonal to it.
    fn at_angle(theta: f64) -> (DQuat, DQuat) {
        let a = try_normalize(from_wxyz([0.5, -0.1, 0.3, 0.8])).unwrap();
        let v = from_wxyz([0.2, 0.9, -0.4, 0.1]);
        let u = try_normalize(v - a * v.dot(a)).unwrap();
        (a, a * theta.cos() + u * theta.sin())
    }

    proptest! {
        #[test]
        fn matches_the_quaternion_form(a in unit_quat(), b in unit_quat(), t in -1.0..2.0f64) {
            prop_assume!(angle_between(a, b) < 3.0);
            let s = slerp_points(a, b, t).unwrap();
            prop_assert!((s.length() - 1.0).abs() < 1e-15);
            prop_assert!((s - reference(a, b, t)).length() < 1e-13, "{s} vs {}", reference(a, b, t));
        }

        #[test]
        fn interpolates_and_moves_at_constant_speed(a in unit_quat(), b in unit_quat(), t in 0.0..=1.0f64) {
            prop_assume!(angle_between(a, b) < 3.1);
            let arc = GreatArc::new(a, b).unwrap();
            prop_assert!((arc.point(0.0) - a).length() < 1e-15);
            prop_assert!((arc.point(1.0) - b).length() < 1e-15);
            let th = arc.angle();
            prop_assert!((angle_between(a, arc.point(t)) - t * th).abs() < 1e-13);
            prop_assert!((arc.tangent(t).length() - th).abs() < 1e-13);
            // The tangent at 0 is a ln(a⁻¹b).
            let l = log_unit(mul(conj(a), b)).unwrap();
            let v = mul(a, DQuat::from_xyzw(l.x, l.y, l.z, 0.0));
            prop_assert!((arc.tangent(0.0) - v).length() < 1e-13);
        }

        #[test]
        fn tangent_matches_central_differences(a in unit_quat(), b in unit_quat(), t in -0.5..1.5f64) {
            prop_assume!(angle_between(a, b) < 3.0);
            let arc = GreatArc::new(a, b).unwrap();
            let h = 1e-6;
            let fd = (arc.point(t + h) - arc.point(t - h)) * (0.5 / h);
            prop_assert!((fd - arc.tangent(t)).length() < 1e-8);
        }

        #[test]
        fn moving_end_points_match_central_differences(
            a in unit_quat(), b in unit_quat(), va in unit_quat(), vb in unit_quat(),
            t in -0.5..1.5f64, dt in -2.0..2.0f64, log_theta in -9.0..0.49f64,
        ) {
            // End points a(τ) = exp-map of a along va, b(τ) likewise, at any separation
            // (down to 1e-9) — exercising both the series and the direct branch of g.
            let theta = 10f64.powf(log_theta);
            prop_assume!((b - a * b.dot(a)).length() > 1e-3);
            let dir = try_normalize(b - a * b.dot(a)).unwrap();
            let b = a * theta.cos() + dir * theta.sin();
            prop_assume!((va - a * va.dot(a)).length() > 1e-3 && (vb - b * vb.dot(b)).length() > 1e-3);
            let ta = try_normalize(va - a * va.dot(a)).unwrap();
            let tb = try_normalize(vb - b * vb.dot(b)).unwrap();
            let path = |p: DQuat, v: DQuat, s: f64| p * s.cos() + v * s.sin();
            let eval = |s: f64| GreatArc::new_unit(path(a, ta, s * theta), path(b, tb, s * theta), "", 0).unwrap().point(t + dt * s);
            let (_, d) = GreatArc::new_unit(a, b, "", 0).unwrap().moving(t, ta * theta, tb * theta, dt);
            // Fourth-order central differences with a small step: near π the higher
            // derivatives grow like powers of 1/sin θ (h = 1e-4 is too coarse at π − 0.06).
            let h = 1e-5;
            let fd = (eval(-2.0 * h) - eval(2.0 * h) + (eval(h) - eval(-h)) * 8.0) * (1.0 / (12.0 * h));
            prop_assert!((fd - d).length() < 1e-8 * (1.0 + d.length()), "θ={theta}: {fd} vs {d}");
        }

        #[test]
        fn orientation_slerp_takes_the_short_way(a in unit_quat(), b in unit_quat(), t in 0.0..=1.0f64) {
            let s = slerp_orientations(a, b, t).unwrap();
            let b2 = if a.dot(b) < 0.0 { -b } else { b };
            prop_assert!((s - slerp_points(a, b2, t).unwrap()).length() < 1e-15);
            prop_assert!(angle_between(a, s) <= FRAC_PI_2 + 1e-12);
            prop_assert!((s.length() - 1.0).abs() < 1e-15);
        }

        #[test]
        fn double_and_bisect(p in unit_quat(), v in unit_quat(), theta in 0.0..1.5f64) {
            // Double(p, q) is 2θ from p: bisecting p with it needs 2θ < π.
            let u = try_normalize(v - p * v.dot(p));
            prop_assume!(u.is_some());
            let q = p * theta.cos() + u.unwrap() * theta.sin();
            let d = double(p, q);
            prop_assert!((d.length() - 1.0).abs() < 1e-14);
            // q is the arc midpoint of p and Double(p, q), and Double is Slerp(p, q, 2).
            prop_assert!((bisect(p, d).unwrap() - q).length() < 1e-12);
            prop_assert!((d - slerp_points(p, q, 2.0).unwrap()).length() < 1e-13);
            prop_assert!((bisect(p, q).unwrap() - slerp_points(p, q, 0.5).unwrap()).length() < 1e-14);
        }
    }

    #[test]
    fn tiny_angles_are_exact() {
        for th in [0.0, 1e-300, 1e-16, 1e-12, 1e-8, 1e-4, 0.0999, 0.1001] {
            let (a, b) = at_angle(th);
            let arc = GreatArc::new_unit(a, b, "", 0).unwrap();
            for k in -4..=8 {
                let t = k as f64 / 4.0;
                let s = arc.point(t);
                assert!(s.is_finite() && (s.length() - 1.0).abs() <= 2.0 * f64::EPSILON);
                // Exact: cos(tθ) a + sin(tθ) u with u the unit direction from a to b.
                let (ra, rb) = at_angle(t * th);
                assert!((ra - a).length() == 0.0);
                assert!(
                    (s - rb).length() <= 1e-15 * (1.0 + t.abs()),
                    "θ={th} t={t}: {}",
                    (s - rb).length()
                );
            }
            // At 1e-12 the linear and spherical interpolants agree to 1e-24: the slerp is
            // the chord to rounding, and its speed is θ.
            if th <= 1e-12 {
                let s = arc.point(0.3);
                assert!((s - (a * 0.7 + b * 0.3)).length() <= 2e-16);
            }
            // The speed is the angle between the (rounded) end points.
            let speed = arc.tangent(0.5).length();
            assert!(
                (speed - arc.angle()).abs() <= 4e-15 * arc.angle(),
                "θ={th}: {speed} vs {}",
                arc.angle()
            );
        }
    }

    #[test]
    fn near_pi_is_finite_unit_continuous_and_within_its_estimate() {
        // In the (1, i) plane the exact slerp of the rounded end points is known:
        // (cos tθ*, sin tθ*) with θ* = atan2(b_x, b_w).
        for d in [1e-1, 1e-3, 1e-5, 1e-6, 1e-7, 2e-8] {
            let th = PI - d;
            let a = from_wxyz([1.0, 0.0, 0.0, 0.0]);
            let b = from_wxyz([th.cos(), th.sin(), 0.0, 0.0]);
            let exact = b.x.atan2(b.w);
            let arc = GreatArc::new(a, b).unwrap();
            let mut worst: f64 = 0.0;
            let mut prev = arc.point(0.0);
            for k in 0..=1000 {
                let t = k as f64 / 1000.0;
                let s = arc.point(t);
                assert!(s.is_finite() && (s.length() - 1.0).abs() <= 2.0 * f64::EPSILON);
                let r = from_wxyz([(t * exact).cos(), (t * exact).sin(), 0.0, 0.0]);
                worst = worst.max((s - r).length());
                // Continuity: consecutive samples are one step θ/1000 apart.
                let step = (s - prev).length() - 2.0 * (th / 2000.0).sin();
                assert!(
                    k == 0 || step.abs() < 4.0 * arc.error_estimate(),
                    "d={d}: {step:e}"
                );
                prev = s;
            }
            assert!(
                worst <= arc.error_estimate(),
                "d={d}: error {worst:e} > estimate {:e}",
                arc.error_estimate()
            );
            assert!(
                (arc.point(1.0) - b).length() <= 2.0 * f64::EPSILON,
                "exact at t = 1"
            );
            if d == 1e-6 {
                // Measured 2.5e-10 (the condition number of the great circle is 1/sin θ = 1e6).
                assert!(worst < 5e-10, "at π − 1e-6: {worst:e}");
            }
        }
    }

    #[test]
    fn antipodal_points_are_a_typed_error() {
        let a = from_wxyz([0.5, 0.5, -0.5, 0.5]);
        let err = CurveError::Antipodal {
            what: "slerp end points",
            first: 0,
            second: 1,
        };
        assert_eq!(slerp_points(a, -a, 0.5), Err(err.clone()));
        assert_eq!(err.code(), "antipodal");
        let n = DVec3::new(0.0, 0.6, 0.8);
        let nearly = mul(a, exp_pure(n * (PI - 1e-9)));
        assert!(slerp_points(a, nearly, 0.5).is_err());
        assert!(bisect(a, -a).is_err());
        // ... but orientations are never antipodal: −a is the same rotation as a.
        assert!((slerp_orientations(a, -a, 0.5).unwrap() - a).length() < 1e-15);
        assert!(slerp_points(a, a, f64::INFINITY).is_err());
        assert_eq!(
            slerp_points(a, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5),
            Err(CurveError::ZeroNorm {
                what: "slerp end points",
                index: 1
            })
        );
    }

    #[test]
    fn no_hemisphere_flip_for_points() {
        // a·b < 0: the point slerp goes the long way round (through the obtuse angle).
        let a = from_wxyz([1.0, 0.0, 0.0, 0.0]);
        let b = from_wxyz([-0.6, 0.8, 0.0, 0.0]);
        let m = slerp_points(a, b, 0.5).unwrap();
        assert!((angle_between(a, m) - 0.5 * angle_between(a, b)).abs() < 1e-15);
        assert!(angle_between(a, b) > FRAC_PI_2);
        assert!((m - bisect(a, b).unwrap()).length() < 1e-15);
    }
}
