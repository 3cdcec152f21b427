//! Quaternion algebra on glam's [`DQuat`] (thesis 1.3.2), in the conventions of MATH.md.
//!
//! *Storage*: we compute on `DQuat` directly (no wrapper type) so that the rest of the crate
//! and glam's vector operations (`+`, `−`, `* f64`, `dot`, `length`) apply unchanged; glam
//! stores (x, y, z, w). The scalar-first order q = (w, x, y, z) = w + xi + yj + zk of the
//! thesis and of the public API is used only at the boundary, through [`from_wxyz`],
//! [`to_wxyz`] and [`unit_points_from_wxyz`]. Pure quaternions (0, v) are `DVec3`s.
//! Non-unit 4-vectors — the derivatives dq/dt of curves on S³ — are `DQuat`s too.
//!
//! *Product*: Hamilton's, written out as in 1.3.2:
//!
//! ```text
//! (a,b,c,d)(a′,b′,c′,d′) = (aa′ − bb′ − cc′ − dd′,  ab′ + ba′ + cd′ − dc′,
//!                           ac′ + ca′ + db′ − bd′,  ad′ + da′ + bc′ − cb′),
//! ```
//!
//! i.e. ij = k, jk = i, ki = j, ji = −k. Conjugate q* = (w, −v), inverse q⁻¹ = q*/‖q‖².
//!
//! *Exp/log*: exp(v) = (cos‖v‖, sinc(‖v‖) v) for pure v; the principal log of a unit
//! q = (cos θ, n sin θ), θ ∈ [0, π), is θ n with θ = atan2(‖v‖, w) — accurate at both ends
//! (no arccos) — and sinc evaluated by its series near 0. q^t = exp(t ln q) (1.3.2 (5)).
//! The log is undefined at q = −1, and within [`ANTIPODAL_TOLERANCE`] of it we report so
//! rather than return an arbitrary axis.
//!
//! *Any quaternion* (the `*_checked` functions: [`product_checked`], [`conjugate_checked`],
//! [`inverse_checked`], [`norm_checked`], [`log_checked`], [`exp_checked`],
//! [`power_checked`], [`double_checked`], [`bisect_checked`]): the same algebra on the whole
//! of ℍ, nothing normalised, ln q = (ln‖q‖, v̂ atan2(‖v‖, w)) and q^t = exp(t ln q), with
//! typed errors where it is undefined (see the section comment above them).

use glam::{DQuat, DVec3};

use super::ANTIPODAL_TOLERANCE;
use crate::error::CurveError;

/// The quaternion w + xi + yj + zk from its scalar-first components `[w, x, y, z]`.
pub fn from_wxyz(a: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(a[1], a[2], a[3], a[0])
}

/// The scalar-first components `[w, x, y, z]` of q.
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// Unit quaternions from a flat scalar-first array `[w0, x0, y0, z0, w1, …]`, each normalised
/// (MATH.md: inputs are normalised on entry).
///
/// Errors: [`CurveError::WrongLength`] if the length is not a multiple of 4,
/// [`CurveError::NotFinite`] (index of the quaternion) and [`CurveError::ZeroNorm`].
pub fn unit_points_from_wxyz(flat: &[f64], what: &'static str) -> Result<Vec<DQuat>, CurveError> {
    if !flat.len().is_multiple_of(4) {
        return Err(CurveError::WrongLength {
            what,
            expected: flat.len().div_ceil(4) * 4,
            given: flat.len(),
        });
    }
    flat.chunks_exact(4)
        .enumerate()
        .map(|(i, c)| normalize(from_wxyz([c[0], c[1], c[2], c[3]]), what, i))
        .collect()
}

/// The flat scalar-first array `[w0, x0, y0, z0, w1, …]` of `points`.
pub fn points_to_wxyz(points: &[DQuat]) -> Vec<f64> {
    points.iter().flat_map(|q| to_wxyz(*q)).collect()
}

/// The pure quaternion (0, v).
pub fn pure(v: DVec3) -> DQuat {
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

/// The vector part (x, y, z) of q.
pub fn vector_part(q: DQuat) -> DVec3 {
    DVec3::new(q.x, q.y, q.z)
}

/// The Hamilton product a b (thesis 1.3.2), written out scalar-first.
pub fn mul(a: DQuat, b: DQuat) -> DQuat {
    let (a0, a1, a2, a3) = (a.w, a.x, a.y, a.z);
    let (b0, b1, b2, b3) = (b.w, b.x, b.y, b.z);
    from_wxyz([
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 + a2 * b0 + a3 * b1 - a1 * b3,
        a0 * b3 + a3 * b0 + a1 * b2 - a2 * b1,
    ])
}

/// The conjugate q* = (w, −x, −y, −z).
pub fn conj(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, -q.z, q.w)
}

/// The norm ‖q‖ = √(w² + x² + y² + z²), without overflow or underflow for any finite q.
pub fn norm(q: DQuat) -> f64 {
    let m = max_abs(q);
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    (q * (1.0 / m)).length() * m
}

fn max_abs(q: DQuat) -> f64 {
    q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs())
}

/// The inverse q⁻¹ = q*/‖q‖²; `None` for q = 0 or non-finite q.
pub fn inverse(q: DQuat) -> Option<DQuat> {
    let u = try_normalize(q)?;
    // q⁻¹ = u* / ‖q‖, computed without squaring ‖q‖ (which could overflow).
    Some(conj(u) * (1.0 / norm(q)))
}

/// q/‖q‖, or `None` if q is zero or not finite.
pub fn try_normalize(q: DQuat) -> Option<DQuat> {
    if !q.is_finite() {
        return None;
    }
    let m = max_abs(q);
    if m == 0.0 {
        return None;
    }
    // Scale first so that tiny (1e-200) and huge quaternions normalise exactly as well.
    let s = q * (1.0 / m);
    Some(s * (1.0 / s.length()))
}

/// q/‖q‖ with a typed error naming `what[index]`: [`CurveError::NotFinite`] or
/// [`CurveError::ZeroNorm`].
pub fn normalize(q: DQuat, what: &'static str, index: usize) -> Result<DQuat, CurveError> {
    if !q.is_finite() {
        return Err(CurveError::NotFinite { what, index });
    }
    try_normalize(q).ok_or(CurveError::ZeroNorm { what, index })
}

/// Every point normalised, errors naming the first bad index.
pub fn normalize_all(points: &[DQuat], what: &'static str) -> Result<Vec<DQuat>, CurveError> {
    points
        .iter()
        .enumerate()
        .map(|(i, q)| normalize(*q, what, i))
        .collect()
}

/// sinc x = sin x / x (1 at 0), by its Taylor series for |x| < 0.1 (truncation < 3e-18
/// relative) so that it is exact to rounding near 0.
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)))
    } else {
        x.sin() / x
    }
}

/// exp(v) = (cos‖v‖, sinc(‖v‖) v) of the pure quaternion v (thesis 1.3.2 (5)); a unit
/// quaternion, exact to rounding near v = 0.
pub fn exp_pure(v: DVec3) -> DQuat {
    let a = v.length();
    let s = sinc(a);
    DQuat::from_xyzw(s * v.x, s * v.y, s * v.z, a.cos())
}

/// The principal log of the unit quaternion q/‖q‖: the pure v = θ n with
/// q/‖q‖ = (cos θ, n sin θ), θ = atan2(‖vec q‖, w) ∈ [0, π).
///
/// `None` where it is undefined: q zero or not finite, or q/‖q‖ within
/// [`ANTIPODAL_TOLERANCE`] (in angle) of −1, where the axis n is not determined.
pub fn log_unit(q: DQuat) -> Option<DVec3> {
    let u = try_normalize(q)?;
    let v = vector_part(u);
    let s = v.length();
    // π − θ = atan2(s, −w), accurate when θ is near π.
    if s.atan2(-u.w) < ANTIPODAL_TOLERANCE {
        return None;
    }
    if s == 0.0 {
        return Some(DVec3::ZERO);
    }
    let theta = s.atan2(u.w);
    Some(v * (theta / s))
}

/// The power q^t = exp(t ln q) of a unit quaternion (thesis 1.3.2 (5)); `None` where
/// [`log_unit`] is.
pub fn pow_unit(q: DQuat, t: f64) -> Option<DQuat> {
    if !t.is_finite() {
        return None;
    }
    Some(exp_pure(log_unit(q)? * t))
}

// ---------------------------------------------------------------------------------------
// Any quaternion, unit or not (issue 13: the algebra of 1.3.2 on the whole of ℍ)
// ---------------------------------------------------------------------------------------
//
// The functions below take any finite quaternion and normalise nothing. Where the unit-only
// forms above and these agree (unit q), they agree to rounding. Definitions (principal
// branch, q = (w, v), v = (x, y, z) its vector part):
//
// ```text
// ln q   = (ln‖q‖, v̂ θ),              θ = atan2(‖v‖, w) ∈ [0, π],  v̂ = v/‖v‖   (q ≠ 0)
// exp q  = e^w (cos‖v‖, sinc(‖v‖) v)                                         (every q)
// q^t    = exp(t ln q)                                                       (q ≠ 0)
// ```
//
// so exp(ln q) = q, ‖exp q‖ = e^w, ln of a unit q is the pure θ n of [`log_unit`], and q^t of
// a unit q is [`pow_unit`]. ln q is undefined at q = 0 ([`CurveError::ZeroNorm`]) and on the
// negative real axis (v = 0, w < 0: θ = π, but v̂ has no direction — reported as the
// [`CurveError::ZeroNorm`] of the vector part); there q^t is still defined for integer t
// (q^t = wᵗ, real), and nowhere else. Unlike [`log_unit`] no tolerance is applied: for any
// v ≠ 0 the axis is determined by the data, however close q is to the negative real axis.

/// An error unless every component of q is finite.
fn finite(q: DQuat, what: &'static str, index: usize) -> Result<DQuat, CurveError> {
    if q.is_finite() {
        Ok(q)
    } else {
        Err(CurveError::NotFinite { what, index })
    }
}

/// The Hamilton product p q of any finite p, q (1.3.2); errors: [`CurveError::NotFinite`]
/// (argument 0 or 1, or a product that overflows, index 2).
pub fn product_checked(p: DQuat, q: DQuat) -> Result<DQuat, CurveError> {
    let (p, q) = (finite(p, ARGS, 0)?, finite(q, ARGS, 1)?);
    finite(mul(p, q), ARGS, 2)
}

const ARGS: &str = "quaternion arguments";

/// The conjugate q* = (w, −v) of any finite q (1.3.2).
pub fn conjugate_checked(q: DQuat) -> Result<DQuat, CurveError> {
    Ok(conj(finite(q, ARGS, 0)?))
}

/// The norm ‖q‖ = √(w² + x² + y² + z²) of any finite q (1.3.2), without overflow.
pub fn norm_checked(q: DQuat) -> Result<f64, CurveError> {
    Ok(norm(finite(q, ARGS, 0)?))
}

/// The inverse q⁻¹ = q*/‖q‖² of any finite q ≠ 0 (1.3.2), so that q q⁻¹ = q⁻¹ q = 1;
/// errors: [`CurveError::NotFinite`], [`CurveError::ZeroNorm`] (q = 0), and
/// [`CurveError::NotFinite`] (index 1) where ‖q‖ is so small that q⁻¹ overflows.
pub fn inverse_checked(q: DQuat) -> Result<DQuat, CurveError> {
    let q = finite(q, ARGS, 0)?;
    let inv = inverse(q).ok_or(CurveError::ZeroNorm {
        what: "quaternion to invert",
        index: 0,
    })?;
    finite(inv, "quaternion inverse (overflows)", 1)
}

/// The principal logarithm ln q = (ln‖q‖, v̂ θ), θ = atan2(‖v‖, w), of any finite q (see
/// the section comment above), with exp(ln q) = q.
///
/// Errors: [`CurveError::NotFinite`]; [`CurveError::ZeroNorm`] for q = 0 (index 0) and for a
/// negative real q (index 1: its vector part is zero, so the axis v̂ is undefined).
pub fn log_checked(q: DQuat) -> Result<DQuat, CurveError> {
    let q = finite(q, ARGS, 0)?;
    let m = max_abs(q);
    if m == 0.0 {
        return Err(CurveError::ZeroNorm {
            what: "argument of ln q (q = 0)",
            index: 0,
        });
    }
    // Scaled by the largest component first: no overflow or underflow in ‖v‖ and θ.
    let u = q * (1.0 / m);
    let v = vector_part(u);
    // ‖v‖ scaled too: v may be 1e-300 beside w = 1.
    let mv = v.abs().max_element();
    let s = if mv == 0.0 {
        0.0
    } else {
        (v / mv).length() * mv
    };
    if s == 0.0 && u.w < 0.0 {
        return Err(CurveError::ZeroNorm {
            what: "vector part of ln q (q is a negative real: the axis v/‖v‖ is undefined)",
            index: 1,
        });
    }
    let theta = s.atan2(u.w);
    let vec = if s == 0.0 {
        DVec3::ZERO
    } else {
        v * (theta / s)
    };
    Ok(DQuat::from_xyzw(vec.x, vec.y, vec.z, norm(q).ln()))
}

/// exp q = e^w (cos‖v‖, sinc(‖v‖) v) of any finite q (see the section comment above); for a
/// pure q it is [`exp_pure`]. Errors: [`CurveError::NotFinite`] for the argument (index 0)
/// and where the result overflows (index 1: e^w for w > ln(f64::MAX) ≈ 709.78, or ‖v‖
/// beyond 1e154).
pub fn exp_checked(q: DQuat) -> Result<DQuat, CurveError> {
    let q = finite(q, ARGS, 0)?;
    let e = exp_pure(vector_part(q)) * q.w.exp();
    finite(e, "exp q (e^w overflows)", 1)
}

/// The power q^t = exp(t ln q) of any finite q ≠ 0 and finite t (thesis 1.3.2 (5), extended
/// to non-unit q: ‖q^t‖ = ‖q‖ᵗ, the angle θ scaled by t, the axis kept). For a negative
/// real q and integer t, q^t = wᵗ; for other t it is undefined there.
///
/// Errors: as [`log_checked`]; [`CurveError::NotFinite`] for t (index 2) or an overflowing
/// result (index 3).
pub fn power_checked(q: DQuat, t: f64) -> Result<DQuat, CurveError> {
    if !t.is_finite() {
        return Err(CurveError::NotFinite {
            what: "exponent t of q^t",
            index: 2,
        });
    }
    let q = finite(q, ARGS, 0)?;
    if vector_part(q) == DVec3::ZERO && q.w < 0.0 && t.fract() == 0.0 {
        return finite(
            DQuat::from_xyzw(0.0, 0.0, 0.0, q.w.powf(t)),
            "q^t (overflows)",
            3,
        );
    }
    let l = log_checked(q)?;
    finite(exp_checked(l * t)?, "q^t (overflows)", 3)
}

/// Double(p, q) = 2(p·q)q − p (thesis 3.2.2) of any finite p, q, as printed. For unit p, q
/// it is the reflection of p through q along their great circle ([`super::slerp::double`]).
pub fn double_checked(p: DQuat, q: DQuat) -> Result<DQuat, CurveError> {
    let (p, q) = (finite(p, ARGS, 0)?, finite(q, ARGS, 1)?);
    finite(super::slerp::double(p, q), "Double(p, q) (overflows)", 2)
}

/// Bisect(p, q) = (p+q)/‖p+q‖ (thesis 3.2.2) of any finite p, q, as printed: a unit
/// quaternion, the arc midpoint of p and q when both are unit. Errors:
/// [`CurveError::NotFinite`] and [`CurveError::ZeroNorm`] (p + q = 0 exactly, index 2; the
/// spline's own construction, [`super::slerp::bisect`], also refuses unit pairs within
/// [`ANTIPODAL_TOLERANCE`] of antipodal).
pub fn bisect_checked(p: DQuat, q: DQuat) -> Result<DQuat, CurveError> {
    let (p, q) = (finite(p, ARGS, 0)?, finite(q, ARGS, 1)?);
    // Halved first: p + q cannot overflow.
    try_normalize(p * 0.5 + q * 0.5).ok_or(CurveError::ZeroNorm {
        what: "p + q of Bisect(p, q)",
        index: 2,
    })
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    fn quat() -> impl Strategy<Value = DQuat> {
        (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64)
            .prop_map(|(w, x, y, z)| from_wxyz([w, x, y, z]))
    }

    fn unit() -> impl Strategy<Value = DQuat> {
        quat().prop_filter_map("non-zero", try_normalize)
    }

    fn close(a: DQuat, b: DQuat, tol: f64) -> bool {
        (a - b).length() <= tol
    }

    #[test]
    fn basis_products_are_hamilton() {
        let (one, i, j, k) = (
            from_wxyz([1.0, 0.0, 0.0, 0.0]),
            from_wxyz([0.0, 1.0, 0.0, 0.0]),
            from_wxyz([0.0, 0.0, 1.0, 0.0]),
            from_wxyz([0.0, 0.0, 0.0, 1.0]),
        );
        assert_eq!(mul(i, j), k);
        assert_eq!(mul(j, k), i);
        assert_eq!(mul(k, i), j);
        assert_eq!(mul(j, i), -k);
        assert_eq!(mul(i, i), -one);
        assert_eq!(mul(mul(i, j), k), -one);
    }

    #[test]
    fn scalar_first_conversion() {
        let q = from_wxyz([1.0, 2.0, 3.0, 4.0]);
        assert_eq!((q.w, q.x, q.y, q.z), (1.0, 2.0, 3.0, 4.0));
        assert_eq!(to_wxyz(q), [1.0, 2.0, 3.0, 4.0]);
        let flat = [3.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 2.0];
        let p = unit_points_from_wxyz(&flat, "points").unwrap();
        let back = points_to_wxyz(&p);
        let expect = [0.6, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 1.0];
        assert!(
            back.iter().zip(expect).all(|(a, b)| (a - b).abs() < 2e-16),
            "{back:?}"
        );
    }

    #[test]
    fn input_errors_are_typed() {
        assert_eq!(
            unit_points_from_wxyz(&[1.0, 0.0, 0.0], "p"),
            Err(CurveError::WrongLength {
                what: "p",
                expected: 4,
                given: 3
            })
        );
        assert_eq!(
            unit_points_from_wxyz(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], "p"),
            Err(CurveError::ZeroNorm {
                what: "p",
                index: 1
            })
        );
        assert_eq!(
            unit_points_from_wxyz(&[f64::NAN, 0.0, 0.0, 0.0], "p"),
            Err(CurveError::NotFinite {
                what: "p",
                index: 0
            })
        );
        assert_eq!(inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
        assert_eq!(log_unit(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
        assert_eq!(log_unit(from_wxyz([-1.0, 0.0, 0.0, 0.0])), None);
        assert_eq!(pow_unit(from_wxyz([1.0, 0.0, 0.0, 0.0]), f64::NAN), None);
    }

    #[test]
    fn normalisation_of_extreme_magnitudes() {
        for s in [1e-300, 1e-200, 1.0, 1e200, 1e300] {
            let q = normalize(from_wxyz([3.0 * s, 0.0, 0.0, 4.0 * s]), "q", 0).unwrap();
            assert!(close(q, from_wxyz([0.6, 0.0, 0.0, 0.8]), 4e-16), "{s}: {q}");
        }
    }

    proptest! {
        #[test]
        fn product_matches_glam_and_the_vector_form(a in quat(), b in quat()) {
            prop_assert!(close(mul(a, b), a * b, 1e-14));
            // q1 q2 = [a1 a2 − v1·v2, v1×v2 + a1 v2 + a2 v1] (1.3.2).
            let (v1, v2) = (vector_part(a), vector_part(b));
            let s = a.w * b.w - v1.dot(v2);
            let v = v1.cross(v2) + a.w * v2 + b.w * v1;
            prop_assert!(close(mul(a, b), DQuat::from_xyzw(v.x, v.y, v.z, s), 1e-14));
        }

        #[test]
        fn algebra_laws(a in quat(), b in quat(), c in quat()) {
            prop_assert!(close(mul(mul(a, b), c), mul(a, mul(b, c)), 1e-13));
            prop_assert!((norm(mul(a, b)) - norm(a) * norm(b)).abs() < 1e-13);
            prop_assert!(close(conj(mul(a, b)), mul(conj(b), conj(a)), 1e-14));
            if let (Some(ia), Some(ib)) = (inverse(a), inverse(b)) {
                prop_assume!(norm(a) > 1e-3 && norm(b) > 1e-3);
                let one = from_wxyz([1.0, 0.0, 0.0, 0.0]);
                prop_assert!(close(mul(a, ia), one, 1e-12));
                if let Some(iab) = inverse(mul(a, b)) {
                    prop_assert!(close(iab, mul(ib, ia), 1e-9 * (1.0 + iab.length())));
                }
            }
        }

        #[test]
        fn exp_is_unit_and_log_inverts_it(axis in unit(), angle in 0.0..(PI - 1e-6)) {
            let n = vector_part(axis).normalize_or_zero();
            prop_assume!(n != DVec3::ZERO);
            let q = exp_pure(n * angle);
            prop_assert!((q.length() - 1.0).abs() < 1e-15);
            let v = log_unit(q).unwrap();
            prop_assert!((v - n * angle).length() < 1e-15 / (PI - angle).min(1.0) * 4.0, "{v} vs {}", n * angle);
            prop_assert!(close(exp_pure(v), q, 2e-15));
        }

        #[test]
        fn exp_of_log_is_identity(q in unit()) {
            if let Some(v) = log_unit(q) {
                prop_assert!(v.length() <= PI);
                prop_assert!(close(exp_pure(v), q, 2e-15));
            }
        }

        #[test]
        fn powers(q in unit(), s in -3.0..3.0f64, t in -3.0..3.0f64) {
            prop_assume!(log_unit(q).is_some_and(|v| v.length() < 3.0));
            let (ps, pt) = (pow_unit(q, s).unwrap(), pow_unit(q, t).unwrap());
            // Powers of one quaternion commute and add exponents.
            prop_assert!(close(mul(ps, pt), exp_pure(log_unit(q).unwrap() * (s + t)), 1e-14));
            prop_assert!(close(pow_unit(q, 1.0).unwrap(), q, 2e-15));
            prop_assert!(close(pow_unit(q, 0.0).unwrap(), from_wxyz([1.0, 0.0, 0.0, 0.0]), 0.0));
        }
    }

    #[test]
    fn log_exp_near_identity() {
        let n = DVec3::new(1.0, -2.0, 2.0) / 3.0;
        for a in [0.0, 1e-300, 1e-16, 1e-12, 1e-8, 1e-4, 0.05, 0.09, 0.1, 0.11] {
            let q = exp_pure(n * a);
            assert!((q.length() - 1.0).abs() <= f64::EPSILON, "a = {a}");
            // The vector part is sin(a) n, exactly to rounding (no cancellation).
            assert!((vector_part(q) - n * a.sin()).length() <= 2e-16 * a.max(1e-300));
            let v = log_unit(q).unwrap();
            assert!((v - n * a).length() <= 4e-16 * a, "a = {a}: {v}");
        }
        assert!((sinc(0.1 - 1e-17) - sinc(0.1 + 1e-17)).abs() < 1e-16);
    }

    #[test]
    fn log_exp_near_pi() {
        let n = DVec3::new(2.0, 3.0, 6.0) / 7.0;
        for d in [1e-1, 1e-3, 1e-5, 1e-6, 1e-7, 2e-8] {
            let q = exp_pure(n * (PI - d));
            let v = log_unit(q).expect("defined away from −1");
            // The axis of q is determined to about ε/d, the round trip to rounding.
            assert!((v.length() - (PI - d)).abs() < 4e-15, "d = {d}");
            let err = (exp_pure(v) - q).length();
            assert!(err < 1e-15, "d = {d}: {err:e}");
        }
        // Within the tolerance of −1 the log is reported undefined, not guessed.
        assert_eq!(log_unit(exp_pure(n * (PI - 1e-9))), None);
    }

    fn any_quat() -> impl Strategy<Value = DQuat> {
        (
            -3.0..3.0f64,
            -3.0..3.0f64,
            -3.0..3.0f64,
            -3.0..3.0f64,
            -3.0..3.0f64,
        )
            .prop_map(|(w, x, y, z, e)| from_wxyz([w, x, y, z]) * 10f64.powf(e))
    }

    proptest! {
        #[test]
        fn algebra_of_any_quaternion(p in any_quat(), q in any_quat(), t in -3.0..3.0f64) {
            let one = from_wxyz([1.0, 0.0, 0.0, 0.0]);
            let (np, nq) = (norm_checked(p).unwrap(), norm_checked(q).unwrap());
            prop_assume!(np > 0.0 && nq > 0.0);
            // ‖pq‖ = ‖p‖‖q‖, q q⁻¹ = q⁻¹ q = 1, (pq)* = q* p*.
            let pq = product_checked(p, q).unwrap();
            prop_assert!((norm(pq) - np * nq).abs() <= 1e-14 * np * nq);
            let iq = inverse_checked(q).unwrap();
            prop_assert!(close(mul(q, iq), one, 1e-14) && close(mul(iq, q), one, 1e-14));
            prop_assert!(close(conjugate_checked(pq).unwrap(), mul(conj(q), conj(p)), 1e-14 * np * nq));
            // exp(ln q) = q, ‖exp q‖ = e^w, ln of a unit q is log_unit.
            let l = log_checked(q).unwrap();
            prop_assert!(close(exp_checked(l).unwrap(), q, 1e-14 * nq));
            prop_assert!((l.w - nq.ln()).abs() < 1e-15 * (1.0 + nq.ln().abs()));
            prop_assert!((norm(exp_checked(p * 0.01).unwrap()) - (0.01 * p.w).exp()).abs() < 1e-14 * (0.01 * p.w).exp());
            if let Some(v) = log_unit(q) {
                prop_assert!((vector_part(l) - v).length() < 1e-14);
            }
            // q^t: ‖q^t‖ = ‖q‖ᵗ, q^s q^t = q^(s+t), q^1 = q, q^(-1) = q⁻¹.
            let qt = power_checked(q, t).unwrap();
            prop_assert!((norm(qt) / nq.powf(t) - 1.0).abs() < 1e-13);
            prop_assert!(close(mul(qt, power_checked(q, 1.0 - t).unwrap()), q, 1e-13 * nq));
            prop_assert!(close(power_checked(q, -1.0).unwrap(), iq, 1e-14 / nq));
            if let Some(u) = try_normalize(q) {
                prop_assert!(close(power_checked(u, t).unwrap(), pow_unit(u, t).unwrap_or(u), 1e-14) || log_unit(u).is_none());
            }
            // Double and Bisect as printed.
            prop_assert!(close(double_checked(p, q).unwrap(), q * (2.0 * p.dot(q)) - p, 0.0));
            if let Some(b) = try_normalize(p + q) {
                prop_assert!(close(bisect_checked(p, q).unwrap(), b, 1e-15));
            }
        }
    }

    #[test]
    fn where_the_algebra_is_undefined() {
        let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            inverse_checked(zero),
            Err(CurveError::ZeroNorm { .. })
        ));
        assert!(matches!(
            log_checked(zero),
            Err(CurveError::ZeroNorm { index: 0, .. })
        ));
        assert!(matches!(
            power_checked(zero, 0.5),
            Err(CurveError::ZeroNorm { .. })
        ));
        let neg = from_wxyz([-2.0, 0.0, 0.0, 0.0]);
        assert!(matches!(
            log_checked(neg),
            Err(CurveError::ZeroNorm { index: 1, .. })
        ));
        assert!(matches!(
            power_checked(neg, 0.5),
            Err(CurveError::ZeroNorm { index: 1, .. })
        ));
        assert_eq!(
            power_checked(neg, 3.0).unwrap(),
            from_wxyz([-8.0, 0.0, 0.0, 0.0])
        );
        assert_eq!(
            power_checked(neg, -2.0).unwrap(),
            from_wxyz([0.25, 0.0, 0.0, 0.0])
        );
        // Arbitrarily close to the negative real axis the axis is still the data's.
        let near = from_wxyz([-1.0, 1e-300, 0.0, 0.0]);
        let l = log_checked(near).unwrap();
        assert!((l.x - PI).abs() < 1e-15 && l.y == 0.0 && l.z == 0.0);
        // Positive reals: ln q = (ln w, 0).
        assert_eq!(log_checked(from_wxyz([1.0, 0.0, 0.0, 0.0])).unwrap(), zero);
        assert!(matches!(
            bisect_checked(neg, -neg),
            Err(CurveError::ZeroNorm { index: 2, .. })
        ));
        assert!(matches!(
            exp_checked(from_wxyz([800.0, 0.0, 0.0, 0.0])),
            Err(CurveError::NotFinite { index: 1, .. })
        ));
        assert!(matches!(
            product_checked(from_wxyz([f64::NAN, 0.0, 0.0, 0.0]), neg),
            Err(CurveError::NotFinite { index: 0, .. })
        ));
        assert!(matches!(
            power_checked(neg, f64::INFINITY),
            Err(CurveError::NotFinite { index: 2, .. })
        ));
        assert!(matches!(
            product_checked(
                from_wxyz([1e300, 0.0, 0.0, 0.0]),
                from_wxyz([1e300, 0.0, 0.0, 0.0])
            ),
            Err(CurveError::NotFinite { index: 2, .. })
        ));
    }
}
