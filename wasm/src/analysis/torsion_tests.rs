//! Tests of [`crate::curve::torsion`] on the analysis layer's closed-form test curves.

use glam::DVec3;

use crate::analysis::test_curves::{cubic_bezier, lambda_mu, Helix, NumericHelix};
use crate::analysis::{CurveAnalysis, ParamCurve3};
use crate::curve::torsion::*;
use proptest::prelude::*;

#[test]
fn helix_curvature_and_torsion_exact_d3() {
    for (a, b) in [(1.0, 0.5), (2.0, -1.0), (0.3, 3.0)] {
        let h = Helix::new(a, b, 1.0);
        for j in 0..=100 {
            let t = j as f64 / 100.0;
            let k = h.curvature(t).unwrap();
            let tau = h.torsion(t).unwrap();
            assert!((k - h.kappa()).abs() <= 1e-12 * h.kappa(), "κ {k}");
            assert!((tau - h.tau()).abs() <= 1e-12 * h.tau().abs(), "τ {tau}");
        }
    }
}

#[test]
fn helix_torsion_with_numerical_d3() {
    // One turn over [0, 1] (ω = 2π): r⁽⁷⁾/r‴ = ω⁴, so the one-sided stencil's truncation
    // h⁴ω⁴/5 ≈ 2e-11 dominates at the ends. Measured worst relative error: about 2e-11.
    let mut worst: f64 = 0.0;
    for (a, b) in [(1.0, 0.5), (2.0, -1.0), (0.3, 3.0)] {
        let h = NumericHelix(Helix::new(a, b, 1.0));
        for j in 0..=400 {
            let t = j as f64 / 400.0;
            let tau = h.torsion(t).unwrap();
            let rel = (tau - h.0.tau()).abs() / h.0.tau().abs();
            worst = worst.max(rel);
        }
    }
    assert!(worst < 1e-9, "worst relative torsion error {worst:e}");
}

#[test]
fn left_handed_helix_has_negative_torsion() {
    let h = NumericHelix(Helix::new(1.0, -0.25, 0.5));
    assert!(h.torsion(0.5).unwrap() < 0.0);
}

fn point() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y)| DVec3::new(x, y, 0.0))
}

proptest! {
    #[test]
    fn planar_curves_have_zero_torsion(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.0..=1.0f64, tilt in 0.0..3.0f64) {
        // A λμ-B curve in a tilted plane: τ = 0 wherever it is defined.
        let rot = glam::DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 0.5).normalize(), tilt);
        let q = p.map(|v| rot * v + DVec3::new(0.5, -1.0, 2.0));
        let c = lambda_mu(q, l, m);
        if let Some(tau) = c.torsion(t) {
            // τ |r′×r″| = r‴·B: the sine of the angle between r‴ and the plane, times |r‴|,
            // which is rounding only (τ itself grows like 1/|r′×r″| near inflections).
            let cross = c.d1(t).cross(c.d2(t)).length();
            let scale = c.d3(t).unwrap().length() + c.d2(t).length();
            prop_assert!(tau.abs() * cross <= 1e-11 * scale, "τ = {tau}");
        }
    }
}

#[test]
fn planar_cubic_torsion_is_tiny() {
    let c = cubic_bezier([
        DVec3::ZERO,
        DVec3::new(1.0, 2.0, 0.0),
        DVec3::new(3.0, -1.0, 0.0),
        DVec3::new(4.0, 1.0, 0.0),
    ]);
    for j in 0..=20 {
        let t = j as f64 / 20.0;
        if let Some(tau) = c.torsion(t) {
            // z-components of r′, r″ are exactly 0, so r′×r″ ∥ z and r‴·z = 0 exactly.
            assert_eq!(tau, 0.0);
        }
    }
}

#[test]
fn undefined_on_straight_lines_and_cusps() {
    // Collinear control points with non-uniform speed: r″ ∥ r′.
    let line = cubic_bezier([DVec3::ZERO, DVec3::X * 0.1, DVec3::X * 0.2, DVec3::X]);
    for t in [0.0, 0.3, 0.7, 1.0] {
        assert_eq!(line.torsion(t), None);
        assert_eq!(line.frenet_frame(t), None);
    }
    // Uniform-speed line: r″ = 0 up to rounding in an arbitrary direction.
    let uniform = cubic_bezier([
        DVec3::ZERO,
        DVec3::splat(1.0 / 3.0),
        DVec3::splat(2.0 / 3.0),
        DVec3::ONE,
    ]);
    for t in [0.1, 0.37, 0.5] {
        assert_eq!(uniform.torsion(t), None);
    }
    assert_eq!(torsion(DVec3::ZERO, DVec3::X, DVec3::Y), None);
    assert_eq!(torsion(DVec3::X * f64::NAN, DVec3::Y, DVec3::Z), None);
    assert_eq!(torsion(DVec3::X, DVec3::Y, DVec3::Z * f64::NAN), None);
}
