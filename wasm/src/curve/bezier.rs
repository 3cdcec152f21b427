//! The Bézier curve of a basis with shape parameters: P(t) = Σ_{i=0}^{n} P_i b_i(t)
//! (thesis eq. 3-2 for the generalized Bernstein basis; 1.1 and 2.1.2 for λμ-B).
//!
//! *Interpolation*: P(0) = P_0, P(1) = P_n (every basis here has b_i(0) = δ_{i0},
//! b_i(1) = δ_{in}). *Tangency*: for λμ-B, P′(0) = (3+λ)(P1−P0), P′(1) = (3+μ)(P3−P2);
//! for the generalized basis, P′(0) = (n+λ1)(P1−P0), P′(1) = (n+λn)(Pn−Pn−1) (n ≥ 2).
//! *Convex hull*: inside the non-negativity range the curve lies in the hull of its polygon.
//!
//! ```
//! use glam::DVec3;
//! use shape_splines::analysis::ParamCurve3;
//! use shape_splines::basis::LambdaMu;
//! use shape_splines::curve::BasisBezier;
//! let pts = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X];
//! let c = BasisBezier::new(LambdaMu::new(1.0, 0.0), &pts);
//! assert_eq!(c.point(1.0), DVec3::X);
//! assert!((c.d1(0.0) - 4.0 * DVec3::Y).length() < 1e-12);
//! ```

use glam::DVec3;

use crate::basis::{combine, shared, Basis, SharedBasis, MAX_FUNCTIONS};
use crate::curve::ParamCurve3;

/// A curve Σ P_i b_i(t) over one basis of at most [`MAX_FUNCTIONS`] functions.
#[derive(Clone)]
pub struct BasisBezier {
    basis: SharedBasis,
    points: [DVec3; MAX_FUNCTIONS],
}

impl BasisBezier {
    /// The curve of `basis` on control points `points` (the caller checks that there are
    /// exactly `basis.count()` of them; missing ones read as the origin).
    pub fn new(basis: impl Basis + 'static, points: &[DVec3]) -> Self {
        Self::with_shared(shared(basis), points)
    }

    /// [`BasisBezier::new`] for a basis already shared (as the registry constructs it).
    pub fn with_shared(basis: SharedBasis, points: &[DVec3]) -> Self {
        let mut p = [DVec3::ZERO; MAX_FUNCTIONS];
        for (dst, src) in p.iter_mut().zip(points.iter().take(basis.count())) {
            *dst = *src;
        }
        Self { basis, points: p }
    }

    /// The basis.
    pub fn basis(&self) -> &dyn Basis {
        &*self.basis
    }

    /// The basis as the shared handle the segment holds (segments of one spline may share it).
    pub fn shared_basis(&self) -> &SharedBasis {
        &self.basis
    }

    /// The points at t = i·`step`, i = 0, 1, …, into `out` (x, y, z per point): the basis's
    /// sampling kernel where it has one ([`Basis::sample_curve`]), else [`ParamCurve3::point`]
    /// at each t — the same values either way.
    pub fn sample_points(&self, step: f64, out: &mut [f64]) {
        if self.basis.sample_curve(self.points(), step, out) {
            return;
        }
        for (i, o) in out.chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&self.point(i as f64 * step).to_array());
        }
    }

    /// The control points P_0..P_n.
    pub fn points(&self) -> &[DVec3] {
        &self.points[..self.basis.count()]
    }

    /// Replaces control point `i` (for dragging; ignored out of range).
    pub fn set_point(&mut self, i: usize, p: DVec3) {
        if i < self.basis.count() {
            self.points[i] = p;
        }
    }
}

/// The control points and the number of functions. (A [`Basis`] is not `Debug`: its vtable
/// would link f64 formatting into every wasm module, see [`crate::text`].)
impl core::fmt::Debug for BasisBezier {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("BasisBezier")
            .field("functions", &self.basis.count())
            .field("points", &self.points())
            .finish()
    }
}

impl ParamCurve3 for BasisBezier {
    fn eval(&self, t: f64, order: usize) -> DVec3 {
        combine(self.points(), &self.basis.eval_array(t, order))
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::{GenBernstein, LambdaMu};
    use proptest::prelude::*;

    fn point() -> impl Strategy<Value = DVec3> {
        (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
    }

    fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
        (a - b).length() <= tol * (1.0 + a.length().max(b.length()))
    }

    proptest! {
        #[test]
        fn lambda_mu_end_conditions_eq_2_6(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64) {
            let c = BasisBezier::new(LambdaMu::new(l, m), &p);
            prop_assert_eq!(c.point(0.0), p[0]);
            prop_assert_eq!(c.point(1.0), p[3]);
            prop_assert!(close(c.d1(0.0), (3.0 + l) * (p[1] - p[0]), 1e-12));
            prop_assert!(close(c.d1(1.0), (3.0 + m) * (p[3] - p[2]), 1e-12));
            prop_assert!(close(c.d2(0.0), 6.0 * ((p[2] - p[1]) - (1.0 + l) * (p[1] - p[0])), 1e-12));
            prop_assert!(close(c.d2(1.0), 6.0 * ((1.0 + m) * (p[3] - p[2]) - (p[2] - p[1])), 1e-12));
        }

        #[test]
        fn lambda_mu_derivatives_match_central_differences(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.01..0.99f64) {
            let c = BasisBezier::new(LambdaMu::new(l, m), &p);
            let h = 1e-5;
            let fd1 = (c.point(t + h) - c.point(t - h)) / (2.0 * h);
            let fd2 = (c.d1(t + h) - c.d1(t - h)) / (2.0 * h);
            prop_assert!(close(fd1, c.d1(t), 1e-7), "{fd1} vs {}", c.d1(t));
            prop_assert!(close(fd2, c.d2(t), 1e-7), "{fd2} vs {}", c.d2(t));
        }

        #[test]
        fn lambda_mu_curve_stays_in_bounding_box(p in prop::array::uniform4(point()), l in -3.0..=1.0f64, m in -3.0..=1.0f64, t in 0.0..=1.0f64) {
            let c = BasisBezier::new(LambdaMu::new(l, m), &p);
            let q = c.point(t);
            let lo = p.iter().fold(DVec3::splat(f64::INFINITY), |a, b| a.min(*b));
            let hi = p.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, b| a.max(*b));
            prop_assert!(q.cmpge(lo - 1e-12).all() && q.cmple(hi + 1e-12).all());
        }

        #[test]
        fn gen_bernstein_end_tangents(n in 1usize..=10, seed in prop::collection::vec(point(), 11), lam in prop::collection::vec(-1.0..1.0f64, 10)) {
            let c = BasisBezier::new(GenBernstein::new(n, &lam), &seed[..=n]);
            let p = &seed[..=n];
            prop_assert_eq!(c.point(0.0), p[0]);
            prop_assert_eq!(c.point(1.0), p[n]);
            let ln = lam[n - 1];
            // P′(1) = (n − s_n λn)(Pn − Pn−1): s_n = −1 for n ≥ 2, +1 for n = 1 (MATH.md, 3.1.1).
            let sn = if n == 1 { 1.0 } else { -1.0 };
            prop_assert!(close(c.d1(0.0), (n as f64 + lam[0]) * (p[1] - p[0]), 1e-11));
            prop_assert!(close(c.d1(1.0), (n as f64 - sn * ln) * (p[n] - p[n - 1]), 1e-11));
        }
    }
}
