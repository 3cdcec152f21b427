//! The end curvatures of a cubic λμ-B Bézier segment by the thesis's formulas (2.1.2, from
//! the end derivatives of eq. 2-6), beside the curvature measured from its derivatives.
//!
//! With ΔP_i = P_{i+1} − P_i, eq. 2-6 gives P′(0) = (3+λ)ΔP_0, P″(0) = 6[ΔP_1 − (1+λ)ΔP_0],
//! so P′(0) × P″(0) = 6(3+λ) ΔP_0 × ΔP_1 and, mirrored at t = 1,
//!
//! ```text
//! κ(0) = 6/(3+λ)² · |ΔP_0 × ΔP_1| / |ΔP_0|³ = 6/(3+λ)² · h_2/a_2²
//! κ(1) = 6/(3+μ)² · |ΔP_1 × ΔP_2| / |ΔP_2|³ = 6/(3+μ)² · h_1/a_1²
//! ```
//!
//! (a = the length of the end leg, h = the distance of the next point from the end tangent —
//! MATH.md: of P1 and Q2, not of b0, b3 as printed). Where the end leg vanishes or 3 + λ = 0
//! (3 + μ = 0) the end tangent vanishes and κ is undefined: `None`. The measured value is
//! κ = |r′×r″|/|r′|³ of [`super::curvature`] on the segment's own derivatives.

use glam::DVec3;

use super::{curvature::curvature, BasisBezier, ParamCurve3};
use crate::basis::LambdaMu;

/// The end curvatures of one segment: by the formulas of 2.1.2 and as measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndCurvatures {
    /// [κ(0), κ(1)] by the formulas (module doc); `None` where undefined.
    pub formula: [Option<f64>; 2],
    /// [κ(0), κ(1)] = |r′×r″|/|r′|³ from the segment's derivatives; `None` where r′ = 0.
    pub measured: [Option<f64>; 2],
}

/// 6/(3+s)² · |leg × next| / |leg|³, `None` when the tangent (3+s)·leg vanishes.
fn end_formula(shape: f64, leg: DVec3, next: DVec3) -> Option<f64> {
    let a = leg.length();
    let f = 3.0 + shape;
    if a == 0.0 || f == 0.0 {
        return None;
    }
    let k = 6.0 / (f * f) * leg.cross(next).length() / (a * a * a);
    k.is_finite().then_some(k)
}

/// κ(0), κ(1) of the λμ-B segment on `p` with `shape`'s λ, μ: the formulas and the measure.
pub fn end_curvatures(p: &[DVec3; 4], shape: LambdaMu) -> EndCurvatures {
    let (d0, d1, d2) = (p[1] - p[0], p[2] - p[1], p[3] - p[2]);
    let seg = BasisBezier::new(shape, p);
    let measured = [0.0, 1.0].map(|t| curvature(seg.d1(t), seg.d2(t)));
    EndCurvatures {
        formula: [
            end_formula(shape.lambda, d0, d1),
            end_formula(shape.mu, d2, d1),
        ],
        measured,
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn formula_equals_measure() {
        let p = [
            DVec3::ZERO,
            DVec3::new(1.0, 2.0, 0.5),
            DVec3::new(3.0, 2.5, -1.0),
            DVec3::new(4.0, 0.0, 1.0),
        ];
        for (l, m) in [(0.0, 0.0), (1.0, -2.0), (3.0, 4.5), (-2.9, 0.3)] {
            let e = end_curvatures(&p, LambdaMu::new(l, m));
            for k in 0..2 {
                let (f, g) = (e.formula[k].unwrap(), e.measured[k].unwrap());
                assert!((f - g).abs() < 1e-13 * f, "{l} {m} end {k}: {f} vs {g}");
            }
        }
        // A circle-free check: λ = μ = 0, P = (0,0,0), (1,0,0), (1,1,0): κ(0) = (6/9)·1/1.
        let q = [
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
        ];
        let e = end_curvatures(&q, LambdaMu::new(0.0, 0.0));
        assert!((e.formula[0].unwrap() - 2.0 / 3.0).abs() < 1e-15);
        // Undefined where the tangent vanishes.
        let e = end_curvatures(&q, LambdaMu::new(-3.0, 0.0));
        assert_eq!(e.formula[0], None);
        assert_eq!(e.measured[0], None);
    }
}
