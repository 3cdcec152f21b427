//! Moving frames along a curve: the Frenet frame and the rotation-minimizing frame.
//!
//! *Frenet frame* (where the osculating plane is defined, see
//! [`super::torsion::OSCULATING_EPS`]):
//!
//! ```text
//! T = r′/|r′|,   B = (r′ × r″)/|r′ × r″|,   N = B × T,
//! T′ = κN,   N′ = −κT + τB,   B′ = −τN          (′ = d/ds)
//! ```
//!
//! It is undefined at inflections and on straight parts, and it twists about T at rate τ.
//!
//! *Rotation-minimizing frame* (RMF, "Bishop frame"): T with a normal r whose derivative has no
//! component about T, r′ = −(r·T′)T; relative to Frenet it turns by φ′ = −τ (writing
//! r = cos φ N + sin φ B). It exists wherever T does, so it is the frame to sweep a tube or a
//! rigid body along a sampled curve. Computed by the double reflection method of Wang,
//! Jüttler, Zheng and Liu, "Computation of rotation minimizing frames", ACM TOG 27(1), 2008:
//! from (x_i, t_i, r_i) to x_{i+1}, t_{i+1}:
//!
//! ```text
//! v1 = x_{i+1} − x_i,   c1 = v1·v1,
//! r_iᴸ = r_i − (2/c1)(v1·r_i) v1,   t_iᴸ = t_i − (2/c1)(v1·t_i) v1    (reflect in the bisector plane)
//! v2 = t_{i+1} − t_iᴸ,  c2 = v2·v2,
//! r_{i+1} = r_iᴸ − (2/c2)(v2·r_iᴸ) v2,   s_{i+1} = t_{i+1} × r_{i+1}
//! ```
//!
//! Its global error is O(h⁴) in the sample spacing h.

use glam::{DQuat, DVec3};

use super::torsion::osculating_cross;
use super::ParamCurve3;

/// A right-handed orthonormal frame (tangent, normal, binormal = tangent × normal).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Unit tangent T.
    pub tangent: DVec3,
    /// Unit normal (the principal normal N for Frenet, the rotation-minimizing r for an RMF).
    pub normal: DVec3,
    /// Unit binormal, tangent × normal.
    pub binormal: DVec3,
}

impl Default for Frame {
    /// The standard basis (X, Y, Z), for initialising buffers.
    fn default() -> Self {
        Self {
            tangent: DVec3::X,
            normal: DVec3::Y,
            binormal: DVec3::Z,
        }
    }
}

impl Frame {
    /// The frame with unit tangent `tangent` and normal `normal` projected orthogonally to it
    /// and normalized; when `normal` is (nearly) parallel to the tangent, zero or not finite,
    /// an arbitrary unit normal is chosen. `tangent` must be a unit vector.
    fn from_tangent_normal(tangent: DVec3, normal: DVec3) -> Self {
        let projected = normal - normal.dot(tangent) * tangent;
        let normal = if projected.length() > 1e-9 * normal.length() {
            projected
                .try_normalize()
                .unwrap_or_else(|| tangent.any_orthonormal_vector())
        } else {
            tangent.any_orthonormal_vector()
        };
        Self {
            tangent,
            normal,
            binormal: tangent.cross(normal),
        }
    }
}

/// The Frenet frame (T, N, B) from r′ and r″ (see the module doc), or `None` where r′ × r″
/// vanishes (inflections, straight parts, cusps) or the input is not finite.
pub fn frenet_frame(d1: DVec3, d2: DVec3) -> Option<Frame> {
    let c = osculating_cross(d1, d2)?;
    let tangent = d1.try_normalize()?;
    let binormal = c.try_normalize()?;
    Some(Frame {
        tangent,
        normal: binormal.cross(tangent),
        binormal,
    })
}

/// Incremental rotation-minimizing frames by double reflection (see the module doc): feed
/// the samples of a curve in order with [`RotationMinimizingFrames::push`].
///
/// Degenerate input never produces NaN: a zero or non-finite tangent is replaced by the chord
/// direction from the previous sample (or the previous tangent, or X at the very first
/// sample); a repeated point (zero chord) is bridged by the smallest rotation taking the old
/// tangent to the new one; the normal is re-orthonormalized at every step, so it stays
/// orthonormal to rounding however many samples are pushed.
#[derive(Clone, Copy, Debug)]
pub struct RotationMinimizingFrames {
    initial_normal: DVec3,
    last: Option<(DVec3, Frame)>,
}

impl RotationMinimizingFrames {
    /// Starts a frame sequence whose first normal is `initial_normal` projected orthogonally
    /// to the first tangent (an arbitrary normal if that projection vanishes).
    pub fn new(initial_normal: DVec3) -> Self {
        Self {
            initial_normal,
            last: None,
        }
    }

    /// The frame at the next sample, with point `point` and tangent direction `tangent`
    /// (any length).
    pub fn push(&mut self, point: DVec3, tangent: DVec3) -> Frame {
        let frame = match self.last {
            None => {
                let t = tangent.try_normalize().unwrap_or(DVec3::X);
                Frame::from_tangent_normal(t, self.initial_normal)
            }
            Some((x0, f0)) => {
                let t1 = tangent
                    .try_normalize()
                    .or_else(|| (point - x0).try_normalize())
                    .unwrap_or(f0.tangent);
                double_reflection(x0, f0, point, t1)
            }
        };
        if point.is_finite() {
            self.last = Some((point, frame));
        } else if let Some((x0, _)) = self.last {
            self.last = Some((x0, frame));
        } else {
            self.last = Some((DVec3::ZERO, frame));
        }
        frame
    }
}

/// One double-reflection step from frame `f0` at `x0` to the point `x1` with unit tangent `t1`.
fn double_reflection(x0: DVec3, f0: Frame, x1: DVec3, t1: DVec3) -> Frame {
    let v1 = x1 - x0;
    let c1 = v1.length_squared();
    let r = if c1 > 0.0 && c1.is_finite() {
        let rl = f0.normal - (2.0 / c1) * v1.dot(f0.normal) * v1;
        let tl = f0.tangent - (2.0 / c1) * v1.dot(f0.tangent) * v1;
        let v2 = t1 - tl;
        let c2 = v2.length_squared();
        if c2 > 0.0 {
            rl - (2.0 / c2) * v2.dot(rl) * v2
        } else {
            rl
        }
    } else {
        // No chord to reflect in: the smallest rotation taking the old tangent to the new.
        DQuat::from_rotation_arc(f0.tangent, t1) * f0.normal
    };
    Frame::from_tangent_normal(t1, r)
}

/// Rotation-minimizing frames at the samples `points[i]` with tangent directions
/// `tangents[i]`, starting from `initial_normal` (see [`RotationMinimizingFrames`]). Writes
/// `min(points.len(), tangents.len(), out.len())` frames into `out` and returns that count.
pub fn rotation_minimizing_frames(
    points: &[DVec3],
    tangents: &[DVec3],
    initial_normal: DVec3,
    out: &mut [Frame],
) -> usize {
    let mut rmf = RotationMinimizingFrames::new(initial_normal);
    let mut n = 0;
    for ((p, t), o) in points.iter().zip(tangents).zip(out.iter_mut()) {
        *o = rmf.push(*p, *t);
        n += 1;
    }
    n
}

/// Rotation-minimizing frames of `curve` at `out.len()` parameters equally spaced over
/// [t0, t1] (both ends included; one sample at t0 if `out.len() == 1`), from
/// `initial_normal`. Returns the number of frames written.
pub fn rmf_along<C: ParamCurve3 + ?Sized>(
    curve: &C,
    t0: f64,
    t1: f64,
    initial_normal: DVec3,
    out: &mut [Frame],
) -> usize {
    let n = out.len();
    let mut rmf = RotationMinimizingFrames::new(initial_normal);
    for (j, o) in out.iter_mut().enumerate() {
        let t = if n > 1 {
            t0 + (t1 - t0) * (j as f64 / (n - 1) as f64)
        } else {
            t0
        };
        *o = rmf.push(curve.point(t), curve.d1(t));
    }
    n
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::test_curves::{cubic_bezier, lambda_mu, Helix};
    use crate::analysis::CurveAnalysis;
    use proptest::prelude::*;

    /// Largest deviation from orthonormality and right-handedness.
    fn orthonormality_error(f: &Frame) -> f64 {
        let (t, n, b) = (f.tangent, f.normal, f.binormal);
        [
            (t.length() - 1.0).abs(),
            (n.length() - 1.0).abs(),
            (b.length() - 1.0).abs(),
            t.dot(n).abs(),
            t.dot(b).abs(),
            n.dot(b).abs(),
            (t.cross(n) - b).length(),
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }

    #[test]
    fn frenet_frame_of_helix() {
        let h = Helix::new(1.5, 0.6, 1.0);
        let w = (h.a * h.a + h.b * h.b).sqrt();
        for j in 0..=50 {
            let t = j as f64 / 50.0;
            let f = h.frenet_frame(t).unwrap();
            let (s, c) = (h.omega * t).sin_cos();
            let tt = DVec3::new(-h.a * s, h.a * c, h.b) / w;
            let nn = DVec3::new(-c, -s, 0.0);
            assert!(orthonormality_error(&f) < 1e-12);
            assert!((f.tangent - tt).length() < 1e-12);
            assert!((f.normal - nn).length() < 1e-12);
            assert!((f.binormal - tt.cross(nn)).length() < 1e-12);
        }
    }

    #[test]
    fn frenet_frame_undefined_on_a_line() {
        assert_eq!(frenet_frame(DVec3::X, DVec3::X * 2.0), None);
        assert_eq!(frenet_frame(DVec3::ZERO, DVec3::Y), None);
        assert_eq!(frenet_frame(DVec3::X, DVec3::Y * f64::NAN), None);
    }

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn rmf_stays_orthonormal(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, n0 in point()) {
            let c = lambda_mu(p, l, m);
            let mut out = vec![Frame::default(); 1000];
            prop_assert_eq!(rmf_along(&c, 0.0, 1.0, n0, &mut out), 1000);
            for f in &out {
                prop_assert!(orthonormality_error(f) < 1e-12, "{f:?}");
            }
        }

        #[test]
        fn frenet_frames_are_orthonormal(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.0..=1.0f64) {
            let c = lambda_mu(p, l, m);
            if let Some(f) = c.frenet_frame(t) {
                prop_assert!(orthonormality_error(&f) < 1e-12, "{f:?}");
            }
        }
    }

    /// Angle of the RMF normal in the Frenet (N, B) plane of the helix.
    fn frenet_angle(h: &Helix, t: f64, f: &Frame) -> f64 {
        let fr = h.frenet_frame(t).unwrap();
        f.normal.dot(fr.binormal).atan2(f.normal.dot(fr.normal))
    }

    #[test]
    fn rmf_turns_against_frenet_at_rate_tau_on_a_helix() {
        // φ′ = −τ (module doc): φ(t) = φ(0) − τ s(t), s(t) = |r′| t.
        let h = Helix::new(1.0, 0.8, 1.5);
        let n = 2001;
        let mut out = vec![Frame::default(); n];
        let n0 = h.frenet_frame(0.0).unwrap().normal;
        rmf_along(&h, 0.0, 1.0, n0, &mut out);
        let mut worst: f64 = 0.0;
        let mut unwrapped = 0.0;
        let mut prev = 0.0;
        for (j, f) in out.iter().enumerate() {
            let t = j as f64 / (n - 1) as f64;
            let phi = frenet_angle(&h, t, f);
            // Unwrap the angle (steps are tiny, so the nearest branch is the right one).
            let mut d = phi - prev;
            d -= (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
            unwrapped += d;
            prev = phi;
            let expect = -h.tau() * h.speed() * t;
            worst = worst.max((unwrapped - expect).abs());
        }
        // Total turn −τ·L ≈ −5.7 rad; measured deviation 1e-12 rad at 2001 samples, and
        // 1.5e-7 → 9.6e-9 from 101 to 201 samples (the method is O(h⁴)).
        assert!(worst < 1e-9, "worst phase error {worst:e} rad");
        assert!((unwrapped + h.tau() * h.speed()).abs() < 1e-9);
    }

    /// Largest discrete angular velocity about T, (r_{i+1} − r_i)·(s_i + s_{i+1})/2 / Δs
    /// (s = T × r), of `frames` sampled at spacing `ds`, minus `expect`.
    fn twist_rate_error(frames: &[Frame], ds: f64, expect: f64) -> f64 {
        frames
            .windows(2)
            .map(|w| {
                let rate = (w[1].normal - w[0].normal).dot((w[0].binormal + w[1].binormal) / 2.0);
                (rate / ds - expect).abs()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn rmf_normal_has_no_twist_where_frenet_twists_at_tau() {
        // The angular velocity about T is r′·s. For the RMF it vanishes: the discrete
        // estimate is O(Δs²) (the O(Δs) term is ½Δs (r′·s)′ = 0) and drops 4× when Δs halves.
        // For the Frenet frame the same estimate converges to N′·B = τ instead.
        let h = Helix::new(2.0, 1.0, 1.0);
        let mut errs = Vec::new();
        for n in [1001, 2001] {
            let mut rmf = vec![Frame::default(); n];
            rmf_along(&h, 0.0, 1.0, DVec3::new(0.3, 1.0, -0.2), &mut rmf);
            let ds = h.speed() / (n - 1) as f64;
            errs.push(twist_rate_error(&rmf, ds, 0.0));
            let frenet: Vec<Frame> = (0..n)
                .map(|j| h.frenet_frame(j as f64 / (n - 1) as f64).unwrap())
                .collect();
            assert!(twist_rate_error(&frenet, ds, h.tau()) < 1e-5);
            assert!(twist_rate_error(&frenet, ds, 0.0) > 0.19); // τ = 0.2
        }
        // Measured: 5.3e-7 and 1.3e-7.
        assert!(errs[0] < 1e-6, "{errs:?}");
        assert!((errs[0] / errs[1] - 4.0).abs() < 0.1, "{errs:?}");
    }

    #[test]
    fn rmf_on_a_planar_curve_keeps_the_plane_normal() {
        // In a plane the binormal ±n is rotation-minimizing: starting from the plane normal
        // the RMF normal stays the plane normal; starting in the plane it stays in the plane.
        let rot = DQuat::from_axis_angle(DVec3::new(1.0, -2.0, 0.7).normalize(), 0.9);
        let plane_normal = rot * DVec3::Z;
        let p = [
            DVec3::ZERO,
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(3.0, -1.0, 0.0),
            DVec3::new(4.0, 1.0, 0.0),
        ]
        .map(|v| rot * v);
        let c = lambda_mu(p, -1.5, 0.5);
        let mut out = vec![Frame::default(); 500];
        rmf_along(&c, 0.0, 1.0, plane_normal, &mut out);
        for f in &out {
            assert!((f.normal - plane_normal).length() < 1e-12, "{f:?}");
        }
        let in_plane = c.d1(0.0).cross(plane_normal);
        rmf_along(&c, 0.0, 1.0, in_plane, &mut out);
        for f in &out {
            assert!(f.normal.dot(plane_normal).abs() < 1e-12, "{f:?}");
            assert!(f.binormal.cross(plane_normal).length() < 1e-12, "{f:?}");
        }
    }

    #[test]
    fn rmf_survives_degenerate_input() {
        let mut out = vec![Frame::default(); 6];
        let pts = [
            DVec3::ZERO,
            DVec3::ZERO,
            DVec3::X,
            DVec3::X,
            DVec3::new(f64::NAN, 0.0, 0.0),
            DVec3::Y,
        ];
        let tans = [
            DVec3::ZERO,
            DVec3::Y,
            DVec3::ZERO,
            DVec3::Z,
            DVec3::X,
            DVec3::ZERO,
        ];
        // Initial normal parallel to the (fallback) tangent.
        assert_eq!(
            rotation_minimizing_frames(&pts, &tans, DVec3::X, &mut out),
            6
        );
        for f in &out {
            assert!(orthonormality_error(f) < 1e-12, "{f:?}");
        }
        assert_eq!(rotation_minimizing_frames(&[], &[], DVec3::Y, &mut out), 0);
        // A cusp: r′(0) = 0 when P1 = P0.
        let c = cubic_bezier([DVec3::ZERO, DVec3::ZERO, DVec3::X, DVec3::ONE]);
        rmf_along(&c, 0.0, 1.0, DVec3::Z, &mut out);
        for f in &out {
            assert!(orthonormality_error(f) < 1e-12, "{f:?}");
        }
    }
}
