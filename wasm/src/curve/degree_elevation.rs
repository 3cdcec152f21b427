//! Degree elevation of a generalized Bernstein curve (3.1.1) to an ordinary Bézier curve of
//! degree n+1 — the identity behind the spherical Algorithm 1 (3.1.2, MATH.md):
//!
//! ```text
//! Q_0 = P_0,   Q_{n+1} = P_n,   Q_k = (1 − w_k) P_{k−1} + w_k P_k,
//! w_k = (C(n,k) + s_k λ_k) / C(n+1,k),   s_k = +1 (k ≤ ⌈n/2⌉), −1 (k > ⌈n/2⌉).
//! ```
//!
//! For n = 3: w = ((3+λ1)/4, (3+λ2)/6, (1−λ3)/4), and
//! P(t) = Q0(1−t)⁴ + 4Q1 t(1−t)³ + 6Q2 t²(1−t)² + 4Q3 t³(1−t) + Q4 t⁴.

use glam::DVec3;

use crate::basis::GenBernstein;

/// The n+2 control points Q_0..Q_{n+1} of the ordinary Bézier curve of degree n+1 equal to
/// the generalized Bernstein curve on `points` (n+1 of them).
pub fn elevate(basis: &GenBernstein, points: &[DVec3]) -> Vec<DVec3> {
    let n = basis.degree();
    let mut q = Vec::with_capacity(n + 2);
    q.push(points[0]);
    for k in 1..=n {
        let w = basis.weight(k);
        q.push(points[k - 1].lerp(points[k], w));
    }
    q.push(points[n]);
    q
}

/// The ordinary Bézier curve on `points` at t, by de Casteljau's algorithm (a reference
/// evaluator independent of the basis code; used to check [`elevate`]).
pub fn de_casteljau(points: &[DVec3], t: f64) -> DVec3 {
    let mut level: Vec<DVec3> = points.to_vec();
    while level.len() > 1 {
        for i in 0..level.len() - 1 {
            level[i] = level[i].lerp(level[i + 1], t);
        }
        level.pop();
    }
    level.first().copied().unwrap_or(DVec3::ZERO)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::gen_bernstein::range;
    use crate::curve::BasisBezier;
    use crate::curve::ParamCurve3;
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn elevated_curve_equals_original(n in 1usize..=10, pts in prop::collection::vec(point(), 11), u in prop::collection::vec(0.0..=1.0f64, 10), t in 0.0..=1.0f64) {
            // Parameters anywhere in each λ_i's box.
            let lam: Vec<f64> = (1..=n).map(|i| { let (lo, hi) = range(n, i); lo + (hi - lo) * u[i - 1] }).collect();
            let basis = GenBernstein::new(n, &lam);
            let q = elevate(&basis, &pts[..=n]);
            prop_assert_eq!(q.len(), n + 2);
            let c = BasisBezier::new(basis, &pts[..=n]);
            let (a, b) = (c.point(t), de_casteljau(&q, t));
            prop_assert!((a - b).length() <= 1e-12 * (1.0 + a.length()), "{a} vs {b}");
        }
    }

    proptest! {
        /// For points in the unit cube the elevated curve agrees to an absolute 1e-12 (with
        /// λ in the box every basis value lies in [0, 1], so rounding is a few ε).
        #[test]
        fn elevated_curve_equals_original_in_the_unit_cube(
            n in 1usize..=10,
            pts in prop::collection::vec((0.0..=1.0f64, 0.0..=1.0f64, 0.0..=1.0f64), 11),
            u in prop::collection::vec(0.0..=1.0f64, 10),
            t in 0.0..=1.0f64,
        ) {
            let pts: Vec<DVec3> = pts.iter().map(|&(x, y, z)| DVec3::new(x, y, z)).collect();
            let lam: Vec<f64> = (1..=n).map(|i| { let (lo, hi) = range(n, i); lo + (hi - lo) * u[i - 1] }).collect();
            let basis = GenBernstein::new(n, &lam);
            let q = elevate(&basis, &pts[..=n]);
            let c = BasisBezier::new(basis, &pts[..=n]);
            let (a, b) = (c.point(t), de_casteljau(&q, t));
            prop_assert!((a - b).length() <= 1e-12, "{a} vs {b}: {:e}", (a - b).length());
        }
    }

    #[test]
    fn cubic_weights_are_the_thesis_q1_q2_q3() {
        let p = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        let (l1, l2, l3) = (0.5, -1.5, 0.25);
        let q = elevate(&GenBernstein::new(3, &[l1, l2, l3]), &p);
        assert!((q[1] - p[0].lerp(p[1], (3.0 + l1) / 4.0)).length() < 1e-15);
        assert!((q[2] - p[1].lerp(p[2], (3.0 + l2) / 6.0)).length() < 1e-15);
        assert!((q[3] - p[2].lerp(p[3], (1.0 - l3) / 4.0)).length() < 1e-15);
    }
}
