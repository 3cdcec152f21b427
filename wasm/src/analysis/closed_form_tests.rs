//! Curvature and torsion against closed forms, through the analysis code the app uses: the
//! [`ParamCurve3`] defaults (κ, τ with exact and numerical r‴, Frenet frame, arc length) on a
//! circle, and [`sample_curvature_torsion`] on the Beta-spline builder's uniform cubic
//! B-spline of a regular n-gon.

use std::f64::consts::TAU;

use glam::DVec3;

use super::test_curves::Circle;
use super::{sample_curvature_torsion, CurveAnalysis, ParamCurve3, Spacing};
use crate::basis::LambdaMu;
use crate::curve::beta_spline::{BetaJoint, BetaSpline};

/// A curve that hides the exact r‴ of the curve it wraps, so the trait's numerical default
/// (the one every Bézier segment of the app uses) is exercised.
struct NumericD3<C>(C);

impl<C: ParamCurve3> ParamCurve3 for NumericD3<C> {
    fn eval(&self, t: f64, order: usize) -> DVec3 {
        self.0.eval(t, order)
    }
}

fn circles() -> Vec<Circle> {
    vec![
        Circle::new(DVec3::ZERO, 2.0, DVec3::Z, 1.0),
        Circle::new(
            DVec3::new(1.0, -2.0, 3.0),
            0.3,
            DVec3::new(1.0, 1.0, 1.0),
            0.75,
        ),
        Circle::new(
            DVec3::new(-4.0, 0.5, 0.0),
            7.5,
            DVec3::new(0.2, -1.0, 0.4),
            2.0,
        ),
    ]
}

/// κ = 1/R and τ = 0 at 1001 parameters along the whole curve, with the exact and the
/// numerical third derivative; the Frenet normal points at the centre and the binormal is
/// the plane's normal; the arc length is 2πR·turns.
#[test]
fn circle_has_curvature_one_over_r_and_zero_torsion_everywhere() {
    for c in circles() {
        let numeric = NumericD3(c);
        let plane = c.u.cross(c.v);
        for j in 0..=1000 {
            let t = j as f64 / 1000.0;
            for k in [c.curvature(t).unwrap(), numeric.curvature(t).unwrap()] {
                assert!(
                    (k * c.r - 1.0).abs() <= 1e-14,
                    "κR = {} at t = {t}",
                    k * c.r
                );
            }
            // τ = (r′×r″)·r‴/|r′×r″|²: exactly in-plane r‴ up to rounding; the numerical r‴
            // has a relative error of about 1e-11 (third_derivative.rs), of which only the
            // out-of-plane part enters τ, in units of κ.
            let tau = c.torsion(t).unwrap();
            assert!(tau.abs() * c.r <= 1e-14, "τ = {tau:e} at t = {t}");
            let tau = numeric.torsion(t).unwrap();
            assert!(tau.abs() * c.r <= 1e-10, "numerical τ = {tau:e} at t = {t}");
            let f = c.frenet_frame(t).unwrap();
            let to_centre = (c.centre - c.point(t)) / c.r;
            assert!((f.normal - to_centre).length() <= 1e-14);
            assert!((f.binormal - plane).length() <= 1e-14);
        }
        let turns = c.omega / TAU;
        let length = c.arclength(0.0, 1.0, 1e-13);
        assert!(
            (length - TAU * c.r * turns).abs() <= 1e-12 * length,
            "{length}"
        );
    }
}

/// The closed uniform cubic B-spline (Beta-spline with β1 = 1, β2 = 0, λ = μ = 0) on the
/// regular n-gon of circumradius R, θ = 2π/n, has by symmetry (segment on d0..d3, r at the
/// joint t = 0 from r′ = (d2 − d0)/2, r″ = d0 − 2d1 + d2, and at t = ½ from
/// r′ = (−d0 − 5d1 + 5d2 + d3)/8, r″ = (d0 − d1 − d2 + d3)/2):
///
/// ```text
/// κ(joint) = 2/(R(1 + cos θ)) = sec²(θ/2)/R,
/// κ(mid)   = 16(cos(θ/2) − cos(3θ/2)) / (R (sin(3θ/2) + 5 sin(θ/2))²),
/// ```
///
/// and κ runs monotonically between them, so they bound κ along the whole curve and squeeze
/// it to 1/R: κR − 1 = tan²(θ/2) at the joints. τ = 0 (the polygon is planar; its plane is
/// tilted and off the origin, so τ is not zero by construction but up to rounding).
#[test]
fn b_spline_of_a_regular_polygon_meets_its_closed_form_curvature_bounds() {
    let normal = DVec3::new(0.3, -0.5, 1.0).normalize();
    let (u, v) = normal.any_orthonormal_pair();
    let centre = DVec3::new(0.5, 1.0, -2.0);
    let mut previous_excess = f64::INFINITY;
    for n in [3usize, 4, 5, 6, 8, 12, 24, 64] {
        let r = 1.7;
        let theta = TAU / n as f64;
        let d: Vec<DVec3> = (0..n)
            .map(|k| {
                let (s, c) = (k as f64 * theta).sin_cos();
                centre + r * (c * u + s * v)
            })
            .collect();
        let spline = BetaSpline::closed(
            &d,
            &vec![BetaJoint::default(); n],
            &vec![LambdaMu::new(0.0, 0.0); n],
        )
        .unwrap();
        let curve = spline.piecewise();
        let k_joint = 2.0 / (r * (1.0 + theta.cos()));
        let k_mid = 16.0 * ((0.5 * theta).cos() - (1.5 * theta).cos())
            / (r * ((1.5 * theta).sin() + 5.0 * (0.5 * theta).sin()).powi(2));
        assert!((k_joint * r - 1.0 - (0.5 * theta).tan().powi(2)).abs() <= 1e-14);
        let tau_tol = 3e-11 * (centre.length() + r) / (r * r * theta.powi(3)).min(1.0);
        // 2n·20 + 1 samples: every joint (u = i) and every midpoint (u = i + ½) is a sample.
        let count = 40 * n + 1;
        let (mut a, mut k, mut tau) = (vec![0.0; count], vec![0.0; count], vec![0.0; count]);
        let sum = sample_curvature_torsion(&curve, Spacing::Parameter, &mut a, &mut k, &mut tau);
        assert_eq!((sum.undefined_curvature, sum.undefined_torsion), (0, 0));
        for j in 0..count {
            assert!(
                k[j] >= k_mid * (1.0 - 1e-12) && k[j] <= k_joint * (1.0 + 1e-12),
                "n = {n}, u = {}: κ = {} outside [{k_mid}, {k_joint}]",
                a[j],
                k[j]
            );
            // τ uses the numerical r‴ of the Bézier segments: rounding of about ε|P|/h in r‴
            // against |r′ × r″| ~ R²θ³, i.e. growing like (|c| + R)/(R²θ³) as the segments
            // shrink (measured 1.1e-9 at n = 24, 1.4e-8 at n = 64; bound 2–3 times that).
            assert!(
                tau[j].abs() <= tau_tol,
                "n = {n}: τ = {:e} > {tau_tol:e}",
                tau[j]
            );
            let expected = match j % 20 {
                0 if j % 40 == 0 => Some(k_joint),
                0 => Some(k_mid),
                _ => None,
            };
            if let Some(e) = expected {
                assert!(
                    (k[j] - e).abs() <= 1e-12 * e,
                    "n = {n}, u = {}: {} vs {e}",
                    a[j],
                    k[j]
                );
            }
        }
        assert!((sum.max_curvature - k_joint).abs() <= 1e-12 * k_joint);
        let min = k.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!((min - k_mid).abs() <= 1e-12 * k_mid);
        // The bounds squeeze κ towards 1/R as n grows, the excess like θ²/4.
        let excess = (k_joint - k_mid) * r;
        assert!(excess < previous_excess, "n = {n}");
        previous_excess = excess;
        if n >= 12 {
            assert!((k_joint * r - 1.0) <= 0.27 * theta * theta, "n = {n}");
        }
    }
    // n = 64: the whole band is within 0.2 % of 1/R.
    assert!(previous_excess < 2e-3, "{previous_excess}");
}
