//! Tests of [`crate::curve::third_derivative`] on the analysis layer's closed-form test curves.

use glam::DVec3;

use crate::analysis::test_curves::{cubic_bezier, rel_err, Helix, NumericHelix};
use crate::analysis::ParamCurve3;
use crate::basis::{GenBernstein, LambdaMu};
use crate::curve::{elevate, BasisBezier};
use proptest::prelude::*;

fn point() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    #[test]
    fn exact_on_cubic_bezier(p in prop::array::uniform4(point()), t in 0.0..=1.0f64) {
        // λ = μ = 0: ordinary cubic Bézier, r‴ = 6(P3 − 3P2 + 3P1 − P0) everywhere.
        let c = cubic_bezier(p);
        let exact = 6.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
        let num = c.d3(t).unwrap();
        let scale = p.iter().map(|q| q.length()).fold(1.0, f64::max);
        prop_assert!((num - exact).length() <= 1e-10 * scale, "{num} vs {exact}");
    }

    #[test]
    fn exact_on_lambda_mu_quartic(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.0..=1.0f64) {
        // A λμ-B curve is an ordinary quartic Bézier on the elevated points Q (3.1.1):
        // r‴(t) = 24[(1 − t) Δ³Q0 + t Δ³Q1].
        let q = elevate(&GenBernstein::new(3, &[l, 0.0, m]), &p);
        let d3q = |i: usize| q[i + 3] - 3.0 * q[i + 2] + 3.0 * q[i + 1] - q[i];
        let exact = 24.0 * ((1.0 - t) * d3q(0) + t * d3q(1));
        let c = BasisBezier::new(LambdaMu::new(l, m), &p);
        let num = c.d3(t).unwrap();
        let scale = p.iter().map(|q| q.length()).fold(1.0, f64::max);
        prop_assert!((num - exact).length() <= 1e-10 * scale, "{num} vs {exact}");
    }
}

#[test]
fn cubic_accuracy_at_the_ends_and_centre() {
    let p = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 2.0, 0.5),
        DVec3::new(3.0, -1.0, 2.0),
        DVec3::new(4.0, 1.0, -1.0),
    ];
    let c = cubic_bezier(p);
    let exact = 6.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
    let mut worst: f64 = 0.0;
    for t in [0.0, 1e-4, 0.001, 0.002, 0.3, 0.5, 0.998, 0.9995, 1.0] {
        worst = worst.max(rel_err(c.d3(t).unwrap(), exact));
    }
    // Measured: 6e-13, all rounding (r″ is linear), largest at the one-sided ends.
    assert!(worst < 5e-12, "worst relative error {worst:e}");
}

#[test]
fn helix_accuracy() {
    // Two turns over [0, 1]: r‴ = ω³ (a sin ωt, −a cos ωt, 0) exactly; the default d3
    // (via NumericHelix, which does not override it) against the exact one.
    let exact = Helix::new(1.5, 0.7, 2.0);
    let numeric = NumericHelix(exact);
    let mut worst: f64 = 0.0;
    for j in 0..=200 {
        let t = j as f64 / 200.0;
        worst = worst.max(rel_err(numeric.d3(t).unwrap(), exact.d3(t).unwrap()));
    }
    // Measured: about 3e-10 at the ends (one-sided, h⁴ω⁴/5), 5e-11 in the centre.
    assert!(worst < 1e-9, "worst relative error {worst:e}");
}

#[test]
fn non_finite_input_gives_none() {
    let c = cubic_bezier([DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z]);
    assert_eq!(c.d3(f64::NAN), None);
    assert_eq!(c.d3(f64::INFINITY), None);
    let bad = cubic_bezier([DVec3::ZERO, DVec3::X * f64::NAN, DVec3::Y, DVec3::Z]);
    assert_eq!(bad.d3(0.5), None);
}
