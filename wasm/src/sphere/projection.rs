//! Views of S³ in R³ (MATH.md, "Conventions"): projections, a 4D rotation applied first, and
//! adaptive sampling of a projected curve into polylines.
//!
//! *Projections* of a unit q = (w, x, y, z) (normalised first):
//! - [`Projection::StereographicFromMinusOne`] (the default): p = (x, y, z)/(1 + w), from the
//!   pole −1 = (−1, 0, 0, 0); the identity maps to the origin, −1 to infinity. Inverse:
//!   q = ((1 − r²)/(1 + r²), 2p/(1 + r²)), r = ‖p‖, defined on all of R³.
//! - [`Projection::StereographicFromOne`]: p = (x, y, z)/(1 − w), from the pole +1;
//!   inverse q = ((r² − 1)/(r² + 1), 2p/(1 + r²)).
//! - [`Projection::DropFourth`] — the UI's "w=0 projection", i.e. the thesis's figures: the
//!   thesis's control points have fourth component z = 0 (3.3: "取控制顶点的第四维分量为0"), and
//!   it draws (w, x, y). So p = (w, x, y): drop z. For Algorithm 1 curves and splines of
//!   such points this is exact (they stay in the span, z ≡ 0, and ‖p‖ = 1); for the
//!   cumulative curve of 3.4 it is not. Its inverse lifts p (‖p‖ ≤ 1) to the hemisphere
//!   z = √(1 − ‖p‖²) ≥ 0 — for thesis data (‖p‖ = 1) back to z = 0.
//!
//! - Stereographic from a chosen unit pole P: the default projection after the 4D rotation
//!   p ↦ −P̄p ([`Rotation4::pole_to_minus_one`]), which sends P to −1 (so P goes to
//!   infinity) and −P to 1 (so the point opposite the pole is drawn at the origin):
//!   q ↦ (−P̄q)_{xyz} / (1 + (−P̄q)_w). It is not a variant of its own: a caller folds that
//!   rotation into its 4D rotation with [`Rotation4::with_pole`] and projects from −1.
//!   P = −1 gives the default projection exactly; P = +1 the stereographic projection from
//!   +1 mirrored through the origin (a rotation cannot undo that mirror: stereographic from
//!   +1 is the default after the reflection w ↦ −w).
//!
//! Near the pole, (x, y, z)/(1 ± w) is evaluated as (x, y, z)(1 ∓ w)/‖(x, y, z)‖² (equal
//! on S³, since (1+w)(1−w) = x² + y² + z²), which has no cancellation.
//!
//! *4D rotation* ([`Rotation4`]): every rotation of R⁴ = ℍ is p ↦ l p r for two unit
//! quaternions l, r (unique up to (l, r) ↦ (−l, −r)); it is applied before projecting.
//! [`Rotation4::plane`] builds the rotation in one coordinate plane, [`Rotation4::matrix`]
//! gives the 4×4 matrix in scalar-first coordinates.
//!
//! *Sampling* of a projected curve into polylines that break where it nears the projection
//! pole: [`super::sampling`] (re-exported here: [`sample_projected`], [`SampleOptions`]).

use glam::{DQuat, DVec3};

use super::quat::{conj, from_wxyz, mul, normalize, to_wxyz, try_normalize, vector_part};
pub use super::sampling::{sample_projected, SampleOptions};
use crate::error::CurveError;

/// A map from S³ to R³ (see the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Projection {
    /// The "w=0 projection" of the thesis's figures: (w, x, y, z) ↦ (w, x, y).
    DropFourth,
    /// Stereographic from (−1, 0, 0, 0): (x, y, z)/(1 + w); identity ↦ origin. The default.
    #[default]
    StereographicFromMinusOne,
    /// Stereographic from (1, 0, 0, 0): (x, y, z)/(1 − w); −1 ↦ origin.
    StereographicFromOne,
}

impl Projection {
    /// All projections, the default first.
    pub const ALL: [Projection; 3] = [
        Projection::StereographicFromMinusOne,
        Projection::StereographicFromOne,
        Projection::DropFourth,
    ];

    /// A stable id for URLs and the facade: `stereo-neg`, `stereo-pos`, `w0`.
    pub fn id(self) -> &'static str {
        match self {
            Projection::StereographicFromMinusOne => "stereo-neg",
            Projection::StereographicFromOne => "stereo-pos",
            Projection::DropFourth => "w0",
        }
    }

    /// The projection with that [`Projection::id`].
    pub fn from_id(id: &str) -> Option<Projection> {
        Projection::ALL.into_iter().find(|p| p.id() == id)
    }

    /// The image of q/‖q‖; `None` for q zero or not finite, or at the projection pole.
    pub fn project(self, q: DQuat) -> Option<DVec3> {
        let u = try_normalize(q)?;
        let v = vector_part(u);
        match self {
            Projection::DropFourth => Some(DVec3::new(u.w, u.x, u.y)),
            Projection::StereographicFromMinusOne => stereographic(v, u.w),
            Projection::StereographicFromOne => stereographic(v, -u.w),
        }
    }

    /// The inverse where defined: every p ∈ R³ for the stereographic projections; ‖p‖ ≤ 1
    /// (to 1e-12) for [`Projection::DropFourth`], lifted to z = √(1 − ‖p‖²) ≥ 0.
    pub fn unproject(self, p: DVec3) -> Option<DQuat> {
        if !p.is_finite() {
            return None;
        }
        let r2 = p.length_squared();
        match self {
            Projection::DropFourth => {
                if r2 > 1.0 + 1e-12 {
                    return None;
                }
                try_normalize(from_wxyz([p.x, p.y, p.z, (1.0 - r2).max(0.0).sqrt()]))
            }
            Projection::StereographicFromMinusOne | Projection::StereographicFromOne => {
                if !r2.is_finite() {
                    return None;
                }
                let d = 1.0 + r2;
                let w = if self == Projection::StereographicFromOne {
                    (r2 - 1.0) / d
                } else {
                    (1.0 - r2) / d
                };
                let v = p * (2.0 / d);
                Some(from_wxyz([w, v.x, v.y, v.z]))
            }
        }
    }
}

/// v/(1 + w) for a unit (w, v), without cancellation near w = −1; `None` at the pole.
fn stereographic(v: DVec3, w: f64) -> Option<DVec3> {
    if w >= 0.0 {
        Some(v / (1.0 + w))
    } else {
        let s = v.length_squared();
        if s == 0.0 {
            None
        } else {
            let p = v * ((1.0 - w) / s);
            p.is_finite().then_some(p)
        }
    }
}

/// A rotation of R⁴ = ℍ, p ↦ l p r with unit quaternions l (left) and r (right).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation4 {
    left: DQuat,
    right: DQuat,
}

impl Default for Rotation4 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Rotation4 {
    /// The identity.
    pub const IDENTITY: Rotation4 = Rotation4 {
        left: DQuat::IDENTITY,
        right: DQuat::IDENTITY,
    };

    /// p ↦ l p r, with l and r normalised (errors: [`CurveError::NotFinite`],
    /// [`CurveError::ZeroNorm`]; index 0 is l, 1 is r).
    pub fn new(left: DQuat, right: DQuat) -> Result<Self, CurveError> {
        Ok(Self {
            left: normalize(left, "4D rotation quaternions (l, r)", 0)?,
            right: normalize(right, "4D rotation quaternions (l, r)", 1)?,
        })
    }

    /// From scalar-first `[w, x, y, z]` arrays of l and r.
    pub fn from_wxyz(left: [f64; 4], right: [f64; 4]) -> Result<Self, CurveError> {
        Self::new(from_wxyz(left), from_wxyz(right))
    }

    /// The rotation by `angle` (radians) in the coordinate plane of axes a, b (0 = w, 1 = x,
    /// 2 = y, 3 = z), turning e_a towards e_b and fixing the other two axes.
    ///
    /// Plane (0, k): l = r = exp(e_k angle/2). Plane (j, k) of imaginary axes: conjugation
    /// l = exp(σ e_m angle/2), r = l*, with m the third axis and σ = ±1 the orientation of
    /// (j, k, m). Errors: [`CurveError::CountOutOfRange`] for an axis > 3 or a = b,
    /// [`CurveError::NotFinite`] for the angle.
    pub fn plane(a: usize, b: usize, angle: f64) -> Result<Self, CurveError> {
        if !angle.is_finite() {
            return Err(CurveError::NotFinite {
                what: "4D rotation angle",
                index: 0,
            });
        }
        if a > 3 || b > 3 || a == b {
            return Err(CurveError::CountOutOfRange {
                what: "4D rotation plane axis",
                value: if a > 3 || a == b { a as i64 } else { b as i64 },
                min: 0,
                max: 3,
            });
        }
        let half = |k: usize, s: f64| {
            let mut c = [(0.5 * angle).cos(), 0.0, 0.0, 0.0];
            c[k] = s * (0.5 * angle).sin();
            from_wxyz(c)
        };
        let (lo, hi, flip) = if a < b { (a, b, 1.0) } else { (b, a, -1.0) };
        if lo == 0 {
            let q = half(hi, flip);
            return Ok(Self { left: q, right: q });
        }
        // lo, hi ∈ {1, 2, 3}: m is the third; (1,2,3), (2,3,1), (3,1,2) are positive, so
        // (lo, hi) = (1,2) → m = 3, (2,3) → m = 1 are positive, (1,3) → m = 2 negative.
        let (m, sigma) = match (lo, hi) {
            (1, 2) => (3, 1.0),
            (2, 3) => (1, 1.0),
            _ => (2, -1.0),
        };
        let l = half(m, sigma * flip);
        Ok(Self {
            left: l,
            right: conj(l),
        })
    }

    /// p ↦ −P̄p for the unit pole P (normalised here; errors [`CurveError::NotFinite`],
    /// [`CurveError::ZeroNorm`]): a left multiplication, so a rotation of R⁴, sending P to
    /// −1 and −P to 1. It depends continuously on P and is the identity for P = −1.
    pub fn pole_to_minus_one(pole: DQuat) -> Result<Self, CurveError> {
        let p = normalize(pole, "projection pole", 0)?;
        Ok(Self {
            left: -conj(p),
            right: DQuat::IDENTITY,
        })
    }

    /// `self`, then the rotation that sends the image of `pole` to −1: the 4D rotation of
    /// the stereographic projection from `pole` (module doc), with `pole` given in the curve's
    /// own coordinates (before `self`), so that it stays at infinity whatever `self` is.
    /// With P̂ = pole/|pole| and q = l P̂ r: p ↦ (−q̄ l) p r.
    pub fn with_pole(&self, pole: DQuat) -> Result<Self, CurveError> {
        let p = normalize(pole, "projection pole", 0)?;
        Ok(Self {
            left: mul(-conj(self.apply(p)), self.left),
            right: self.right,
        })
    }

    /// l.
    pub fn left(&self) -> DQuat {
        self.left
    }

    /// r.
    pub fn right(&self) -> DQuat {
        self.right
    }

    /// l p r.
    pub fn apply(&self, p: DQuat) -> DQuat {
        mul(mul(self.left, p), self.right)
    }

    /// `self` after `first`: p ↦ l₁(l₂ p r₂)r₁.
    pub fn after(&self, first: &Rotation4) -> Rotation4 {
        Rotation4 {
            left: mul(self.left, first.left),
            right: mul(first.right, self.right),
        }
    }

    /// The inverse p ↦ l* p r*.
    pub fn inverse(&self) -> Rotation4 {
        Rotation4 {
            left: conj(self.left),
            right: conj(self.right),
        }
    }

    /// The 4×4 matrix in scalar-first coordinates, row-major: `m[i][j]` is component i of
    /// the image of e_j.
    pub fn matrix(&self) -> [[f64; 4]; 4] {
        let mut m = [[0.0; 4]; 4];
        for j in 0..4 {
            let mut e = [0.0; 4];
            e[j] = 1.0;
            let c = to_wxyz(self.apply(from_wxyz(e)));
            for i in 0..4 {
                m[i][j] = c[i];
            }
        }
        m
    }
}

/// The rotation of R⁴ by angles (radians) in the coordinate planes wx, wy, wz, xy, xz, yz,
/// applied in that order (wx first): R = R_yz ∘ … ∘ R_wx, each [`Rotation4::plane`].
pub fn rotation_from_angles(angles: &[f64; 6]) -> Result<Rotation4, CurveError> {
    const PLANES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    let mut r = Rotation4::IDENTITY;
    for (&(a, b), &angle) in PLANES.iter().zip(angles) {
        if angle != 0.0 {
            r = Rotation4::plane(a, b, angle)?.after(&r);
        } else {
            Rotation4::plane(a, b, angle)?;
        }
    }
    Ok(r)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::sphere::bezier::tests::unit_quat;
    use crate::sphere::bezier::SphereBezier;
    use crate::sphere::cumulative::CumulativeCurve;
    use crate::sphere::examples::*;
    use crate::sphere::spline::SphereSpline;
    use crate::sphere::SphereCurve;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    /// The great circle through 1 and i, shifted by `offset` towards j: passes through the
    /// pole −1 for offset 0, within about `offset` of it otherwise.
    struct Circle {
        offset: f64,
    }

    impl SphereCurve for Circle {
        fn domain(&self) -> (f64, f64) {
            (0.0, 1.0)
        }
        fn point(&self, t: f64) -> Result<DQuat, CurveError> {
            let a = 2.0 * PI * t;
            let q = from_wxyz([a.cos(), a.sin(), self.offset, 0.0]);
            Ok(try_normalize(q).unwrap_or(q))
        }
        fn derivative(&self, _t: f64) -> Result<DQuat, CurveError> {
            Ok(DQuat::IDENTITY)
        }
    }

    fn check_runs(runs: &[Vec<DVec3>], o: &SampleOptions) {
        for run in runs {
            assert!(run.len() >= 2);
            for w in run.windows(2) {
                assert!(
                    (w[1] - w[0]).length() <= o.max_chord,
                    "segment {}",
                    (w[1] - w[0]).length()
                );
            }
            for p in run {
                assert!(p.length() <= o.clip_radius && p.is_finite());
            }
        }
    }

    proptest! {
        #[test]
        fn stereographic_round_trips(q in unit_quat(), x in -50.0..50.0f64, y in -50.0..50.0f64, z in -50.0..50.0f64) {
            for pr in [Projection::StereographicFromMinusOne, Projection::StereographicFromOne] {
                let pole_dist = if pr == Projection::StereographicFromMinusOne { (q.w + 1.0).abs() } else { (q.w - 1.0).abs() };
                prop_assume!(pole_dist > 1e-6);
                let p = pr.project(q).unwrap();
                let back = pr.unproject(p).unwrap();
                prop_assert!((back - q).length() < 1e-12 * (1.0 + p.length()), "{pr:?}: {back} vs {q}");
                prop_assert!((back.length() - 1.0).abs() < 1e-15);
                let p = DVec3::new(x, y, z);
                let r = pr.project(pr.unproject(p).unwrap()).unwrap();
                prop_assert!((r - p).length() < 1e-12 * (1.0 + p.length_squared()));
            }
        }

        #[test]
        fn rotations_are_orthogonal(l in unit_quat(), r in unit_quat(), q in unit_quat()) {
            let rot = Rotation4::new(l, r).unwrap();
            let m = rot.matrix();
            for i in 0..4 {
                for j in 0..4 {
                    let dot: f64 = (0..4).map(|k| m[k][i] * m[k][j]).sum();
                    let kronecker = if i == j { 1.0 } else { 0.0 };
                    prop_assert!((dot - kronecker).abs() < 1e-14);
                }
            }
            let p = rot.apply(q);
            prop_assert!((p.length() - 1.0).abs() < 1e-14);
            prop_assert!((rot.inverse().apply(p) - q).length() < 1e-14);
            let c = to_wxyz(q);
            let mq: Vec<f64> = (0..4).map(|i| (0..4).map(|j| m[i][j] * c[j]).sum()).collect();
            prop_assert!((from_wxyz([mq[0], mq[1], mq[2], mq[3]]) - p).length() < 1e-14);
            let rot2 = Rotation4::new(r, l).unwrap();
            prop_assert!((rot2.after(&rot).apply(q) - rot2.apply(rot.apply(q))).length() < 1e-14);
        }
    }

    /// A curve through a chosen point: the great circle through `a` and `b` (a ⊥ b).
    struct GreatCircle {
        a: DQuat,
        b: DQuat,
    }

    impl SphereCurve for GreatCircle {
        fn domain(&self) -> (f64, f64) {
            (0.0, 1.0)
        }
        fn point(&self, t: f64) -> Result<DQuat, CurveError> {
            let (s, c) = (2.0 * PI * t).sin_cos();
            Ok(self.a * c + self.b * s)
        }
        fn derivative(&self, _t: f64) -> Result<DQuat, CurveError> {
            Ok(DQuat::IDENTITY)
        }
    }

    proptest! {
        /// From a random pole P, after a random 4D rotation: the pole has no image, −P maps to
        /// the origin, the rotation sends P to −1, and projecting then unprojecting (with the
        /// inverse rotation) returns every point not near P.
        #[test]
        fn arbitrary_pole_round_trips(pole in unit_quat(), q in unit_quat(), l in unit_quat(), r in unit_quat()) {
            let pr = Projection::StereographicFromMinusOne;
            for user in [Rotation4::IDENTITY, Rotation4::new(l, r).unwrap()] {
                let rot = user.with_pole(pole).unwrap();
                prop_assert!((rot.apply(pole) + DQuat::IDENTITY).length() < 1e-14);
                prop_assert!((rot.apply(-pole) - DQuat::IDENTITY).length() < 1e-14);
                // At infinity: no image, or (rounding leaves a vector part of ~1e-17) one
                // beyond any clip radius.
                prop_assert!(pr.project(rot.apply(pole)).is_none_or(|p| p.length() > 1e12));
                prop_assert!(pr.project(rot.apply(-pole)).unwrap().length() < 1e-14);
                prop_assume!((q - pole).length() > 1e-3);
                let p = pr.project(rot.apply(q)).unwrap();
                let back = rot.inverse().apply(pr.unproject(p).unwrap());
                prop_assert!((back - q).length() < 1e-12 * (1.0 + p.length()), "{back} vs {q}");
                // The image of q is the default projection of −P̄q (module doc), or of its
                // user-rotated counterpart.
                let u = user.apply(q);
                let expected = Projection::default().project(mul(-conj(user.apply(pole)), u)).unwrap();
                prop_assert!((p - expected).length() < 1e-12 * (1.0 + p.length_squared()));
            }
        }
    }

    #[test]
    fn pole_minus_one_is_the_default_projection() {
        let minus_one = from_wxyz([-1.0, 0.0, 0.0, 0.0]);
        let rot = Rotation4::IDENTITY.with_pole(minus_one).unwrap();
        assert_eq!(rot, Rotation4::IDENTITY);
        let q = from_wxyz([0.3, -0.5, 0.7, 0.1]);
        assert_eq!(
            Projection::StereographicFromMinusOne.project(rot.apply(q)),
            Projection::default().project(q)
        );
        // +1: stereographic from +1 mirrored through the origin.
        let rot = Rotation4::pole_to_minus_one(DQuat::IDENTITY).unwrap();
        let a = Projection::StereographicFromMinusOne
            .project(rot.apply(q))
            .unwrap();
        let b = Projection::StereographicFromOne.project(q).unwrap();
        assert!((a + b).length() < 1e-15, "{a} vs {b}");
        // A bad pole is a typed error.
        assert!(matches!(
            Rotation4::pole_to_minus_one(from_wxyz([0.0; 4])),
            Err(CurveError::ZeroNorm { .. })
        ));
        assert!(matches!(
            Rotation4::IDENTITY.with_pole(from_wxyz([f64::NAN, 0.0, 0.0, 0.0])),
            Err(CurveError::NotFinite { .. })
        ));
    }

    /// A great circle through the chosen pole goes to infinity there: sampled as two runs,
    /// clipped, never across infinity; the same circle seen from a pole off it is one closed
    /// run through the origin's neighbourhood when it passes −P.
    #[test]
    fn sampling_from_a_chosen_pole_clips_at_the_pole() {
        let o = SampleOptions::default();
        let pole = try_normalize(from_wxyz([0.2, -0.4, 0.5, 0.7])).unwrap();
        let other = try_normalize(from_wxyz([0.1, 0.9, 0.3, -0.2])).unwrap();
        let b = try_normalize(other - pole * other.dot(pole)).unwrap();
        let rot = Rotation4::plane(1, 2, 0.7)
            .unwrap()
            .with_pole(pole)
            .unwrap();
        // t = 0 is the pole, t = ½ is −P.
        let through = GreatCircle { a: pole, b };
        let runs =
            sample_projected(&through, Projection::StereographicFromMinusOne, &rot, &o).unwrap();
        check_runs(&runs, &o);
        assert_eq!(runs.len(), 1, "{} runs", runs.len());
        let run = &runs[0];
        assert!(
            run[0].length() > 0.5 * o.clip_radius
                && run.last().unwrap().length() > 0.5 * o.clip_radius
        );
        let nearest = run.iter().map(|p| p.length()).fold(f64::INFINITY, f64::min);
        assert!(nearest < 1e-3, "−P is drawn at the origin: {nearest}");
        // Shifted by a quarter turn the circle passes the pole at t = ¾: two runs.
        let shifted = GreatCircle { a: b, b: -pole };
        let runs =
            sample_projected(&shifted, Projection::StereographicFromMinusOne, &rot, &o).unwrap();
        check_runs(&runs, &o);
        assert_eq!(runs.len(), 2);
        // A circle orthogonal to P and −P is a bounded closed loop (a circle of radius 1).
        let c = try_normalize(from_wxyz([0.5, 0.5, -0.5, 0.5])).unwrap();
        let c = try_normalize(c - pole * c.dot(pole) - b * c.dot(b)).unwrap();
        let loop_ = GreatCircle { a: b, b: c };
        let runs =
            sample_projected(&loop_, Projection::StereographicFromMinusOne, &rot, &o).unwrap();
        assert_eq!(runs.len(), 1);
        assert!(runs[0].iter().all(|p| (p.length() - 1.0).abs() < 1e-12));
    }

    #[test]
    fn stereographic_poles_and_origin() {
        let one = from_wxyz([1.0, 0.0, 0.0, 0.0]);
        let p = Projection::default();
        assert_eq!(p, Projection::StereographicFromMinusOne);
        assert_eq!(p.project(one), Some(DVec3::ZERO));
        assert_eq!(p.project(-one), None);
        assert_eq!(
            Projection::StereographicFromOne.project(-one),
            Some(DVec3::ZERO)
        );
        assert_eq!(Projection::StereographicFromOne.project(one), None);
        // (x, y, z)/(1 + w) on an explicit point, and the accurate form near the pole.
        let q = try_normalize(from_wxyz([0.5, 0.1, -0.2, 0.3])).unwrap();
        let expect = DVec3::new(q.x, q.y, q.z) / (1.0 + q.w);
        assert!((p.project(q).unwrap() - expect).length() < 1e-15);
        // q = (−√(1 − s²), 0, 0, s), s = 1e-9: 1 + w rounds to 0, yet
        // (x, y, z)/(1 + w) = (0, 0, s)(1 − w)/s² = (0, 0, ≈2/s) is found to full accuracy.
        let s: f64 = 1e-9;
        let near = from_wxyz([-(1.0 - s * s).sqrt(), 0.0, 0.0, s]);
        assert_eq!(1.0 + near.w, 0.0);
        let r = p.project(near).unwrap();
        assert!(
            (r.z / (2.0 / s) - 1.0).abs() < 1e-15 && r.x == 0.0 && r.y == 0.0,
            "{r}"
        );
        assert!(p.project(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_none());
        assert!(p.unproject(DVec3::new(f64::NAN, 0.0, 0.0)).is_none());
        for pr in Projection::ALL {
            assert_eq!(Projection::from_id(pr.id()), Some(pr));
        }
    }

    #[test]
    fn drop_fourth_is_the_thesis_view() {
        // MATH.md: the thesis's figures drop z and show (w, x, y); exact for Algorithm 1
        // curves of z = 0 points: the image lies on the unit sphere of R³ and lifts back.
        let pts: Vec<DQuat> = EXAMPLE1_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let c = SphereBezier::new(&pts, &EXAMPLE1_D.lambdas).unwrap();
        for j in 0..=100 {
            let q = c.point(j as f64 / 100.0).unwrap();
            let p = Projection::DropFourth.project(q).unwrap();
            assert!((p - DVec3::new(q.w, q.x, q.y)).length() < 1e-15);
            assert!((p.length() - 1.0).abs() < 1e-15);
            assert!((Projection::DropFourth.unproject(p).unwrap() - q).length() < 1e-7);
        }
        // Not exact for the cumulative curve: its image leaves the unit sphere of R³.
        let cum = CumulativeCurve::new(&pts, 0.0, 0.0).unwrap();
        let off = (0..=100)
            .map(|j| {
                1.0 - Projection::DropFourth
                    .project(cum.point(j as f64 / 100.0).unwrap())
                    .unwrap()
                    .length()
            })
            .fold(0.0, f64::max);
        assert!(off > 1e-4, "{off}");
        // Lifting: z = +√(1 − ‖p‖²); outside the unit ball there is no preimage.
        let q = Projection::DropFourth
            .unproject(DVec3::new(0.6, 0.0, 0.0))
            .unwrap();
        assert!((q - from_wxyz([0.6, 0.0, 0.0, 0.8])).length() < 1e-15);
        assert!(Projection::DropFourth
            .unproject(DVec3::new(0.8, 0.8, 0.0))
            .is_none());
    }

    #[test]
    fn plane_rotations() {
        let a = 0.3f64;
        for i in 0..4 {
            for j in 0..4 {
                if i == j {
                    assert!(Rotation4::plane(i, j, a).is_err());
                    continue;
                }
                let m = Rotation4::plane(i, j, a).unwrap().matrix();
                for r in 0..4 {
                    for c in 0..4 {
                        let expect = if (r, c) == (i, i) || (r, c) == (j, j) {
                            a.cos()
                        } else if (r, c) == (j, i) {
                            a.sin()
                        } else if (r, c) == (i, j) {
                            -a.sin()
                        } else if r == c {
                            1.0
                        } else {
                            0.0
                        };
                        assert!(
                            (m[r][c] - expect).abs() < 1e-15,
                            "plane ({i},{j}) m[{r}][{c}] = {}",
                            m[r][c]
                        );
                    }
                }
            }
        }
        assert!(Rotation4::plane(0, 4, a).is_err());
        assert!(Rotation4::plane(0, 1, f64::NAN).is_err());
        // Rotating by π/2 in the (w, z) plane takes the identity to k = (0, 0, 0, 1).
        let r = Rotation4::plane(0, 3, FRAC_PI_2).unwrap();
        assert!((r.apply(DQuat::IDENTITY) - from_wxyz([0.0, 0.0, 0.0, 1.0])).length() < 1e-15);
    }

    #[test]
    fn sampling_splits_at_the_pole() {
        let o = SampleOptions::default();
        for offset in [0.0, 1e-9, 1e-4] {
            let runs = sample_projected(
                &Circle { offset },
                Projection::default(),
                &Rotation4::IDENTITY,
                &o,
            )
            .unwrap();
            check_runs(&runs, &o);
            // The circle goes out to infinity at t = 1/2 and comes back: two runs, one on
            // each side, never joined across infinity.
            assert_eq!(runs.len(), 2, "offset {offset}: {} runs", runs.len());
            let (first, second) = (&runs[0], &runs[1]);
            assert!(first.last().unwrap().x > 0.0 && second[0].x < 0.0);
            assert!(first.last().unwrap().length() > 0.5 * o.clip_radius);
            assert!(second[0].length() > 0.5 * o.clip_radius);
            assert!(first[0].length() < 1e-3 && second.last().unwrap().length() < 1e-3);
        }
        // A huge clip radius: the curve is visible almost to the pole, and still split.
        let big = SampleOptions {
            clip_radius: 1e12,
            ..o
        };
        let runs = sample_projected(
            &Circle { offset: 0.0 },
            Projection::default(),
            &Rotation4::IDENTITY,
            &big,
        )
        .unwrap();
        check_runs(&runs, &big);
        assert!(runs.len() >= 2);
        // From the other pole +1 the shifted circle is hidden near its ends t = 0, 1 (close
        // to +1) and visible, in one piece, around t = 1/2.
        let runs = sample_projected(
            &Circle { offset: 1e-4 },
            Projection::StereographicFromOne,
            &Rotation4::IDENTITY,
            &o,
        )
        .unwrap();
        check_runs(&runs, &o);
        assert_eq!(runs.len(), 1);
    }

    #[test]
    fn sampling_a_thesis_spline_is_one_fine_run() {
        let q: Vec<DQuat> = EXAMPLE3_POINTS.iter().map(|p| from_wxyz(*p)).collect();
        let sp = SphereSpline::new(&q, &EXAMPLE3_C, 1.0).unwrap();
        for projection in Projection::ALL {
            let o = SampleOptions {
                max_chord: 0.01,
                ..SampleOptions::default()
            };
            let runs = sample_projected(&sp, projection, &Rotation4::IDENTITY, &o).unwrap();
            check_runs(&runs, &o);
            if projection != Projection::StereographicFromMinusOne {
                continue;
            }
            // Example 3 stays away from −1: one run from q0 to q5.
            assert_eq!(runs.len(), 1);
            let run = &runs[0];
            assert!((run[0] - projection.project(sp.data_points()[0]).unwrap()).length() < 1e-15);
            assert!(
                (*run.last().unwrap() - projection.project(sp.data_points()[5]).unwrap()).length()
                    < 1e-15
            );
        }
        // With a rotation the whole curve moves: the first point is the rotated q0.
        let rot = Rotation4::plane(0, 1, 0.7).unwrap();
        let runs =
            sample_projected(&sp, Projection::DropFourth, &rot, &SampleOptions::default()).unwrap();
        let expect = Projection::DropFourth
            .project(rot.apply(sp.data_points()[0]))
            .unwrap();
        assert!((runs[0][0] - expect).length() < 1e-15);
    }

    #[test]
    fn sampling_options_are_validated() {
        let c = Circle { offset: 0.5 };
        let r = Rotation4::IDENTITY;
        let p = Projection::default();
        let d = SampleOptions::default();
        assert!(sample_projected(
            &c,
            p,
            &r,
            &SampleOptions {
                initial_samples: 0,
                ..d
            }
        )
        .is_err());
        assert!(sample_projected(
            &c,
            p,
            &r,
            &SampleOptions {
                max_chord: 0.0,
                ..d
            }
        )
        .is_err());
        assert!(sample_projected(
            &c,
            p,
            &r,
            &SampleOptions {
                clip_radius: f64::NAN,
                ..d
            }
        )
        .is_err());
        assert!(sample_projected(&c, p, &r, &SampleOptions { max_depth: 31, ..d }).is_err());
        assert!(sample_projected(
            &c,
            p,
            &r,
            &SampleOptions {
                max_evaluations: 10,
                ..d
            }
        )
        .is_err());
        // A tight evaluation budget still never draws a too-long segment.
        let tight = SampleOptions {
            max_evaluations: 100,
            ..d
        };
        let runs = sample_projected(&Circle { offset: 0.0 }, p, &r, &tight).unwrap();
        check_runs(&runs, &tight);
    }
}
