//! The curve trait: a parametric curve in R³ supplies its point and first and second
//! derivatives, and gets its third derivative, curvature and torsion from them (kurbo's
//! `ParamCurve` idea). The analysis layer ([`crate::analysis`]) is written against it.

use glam::DVec3;

/// A parametric curve in R³ on its local parameter t ∈ [0, 1].
///
/// Implement [`ParamCurve3::eval`] (orders 0, 1, 2); everything else has a default. A type
/// that knows its third derivative exactly should also override [`ParamCurve3::d3`].
pub trait ParamCurve3 {
    /// The `order`-th derivative r⁽ᵒʳᵈᵉʳ⁾(t), order 0 (the point), 1 or 2.
    fn eval(&self, t: f64, order: usize) -> DVec3;

    /// The point r(t).
    fn point(&self, t: f64) -> DVec3 {
        self.eval(t, 0)
    }

    /// The first derivative r′(t).
    fn d1(&self, t: f64) -> DVec3 {
        self.eval(t, 1)
    }

    /// The second derivative r″(t).
    fn d2(&self, t: f64) -> DVec3 {
        self.eval(t, 2)
    }

    /// The third derivative r‴(t), or `None` where it cannot be computed (non-finite `t` or
    /// non-finite derivatives).
    ///
    /// The default differentiates [`ParamCurve3::d2`] numerically with the five-point stencil
    /// of [`numerical_d3`](super::third_derivative::numerical_d3) (step h = 5·10⁻⁴, centred inside [2h, 1 − 2h], shifted to one side
    /// near t = 0 and t = 1 so that r″ is only evaluated on [0, 1]): truncation error
    /// O(h⁴ r⁽⁷⁾), rounding error about 1.5–11 ε |r″| / h. It is exact up to rounding when r″
    /// is a polynomial of degree ≤ 4 (every cubic and quartic segment: measured 6·10⁻¹³
    /// relative on a cubic); on a one-turn helix over [0, 1] the measured relative error is
    /// 4·10⁻¹² inside and 2·10⁻¹¹ at the ends.
    /// The basis layer stops at order 2 today ([`crate::basis::MAX_ORDER`]); once it offers
    /// order 3, curve types should override this with the exact value.
    fn d3(&self, t: f64) -> Option<DVec3> {
        super::third_derivative::numerical_d3(self, t)
    }

    /// Curvature κ(t) = |r′×r″| / |r′|³; `None` where r′ vanishes (a cusp or a degenerate
    /// polygon), where κ is undefined.
    fn curvature(&self, t: f64) -> Option<f64> {
        super::curvature::curvature(self.d1(t), self.d2(t))
    }

    /// Torsion τ(t) = (r′×r″)·r‴ / |r′×r″|²; `None` where r′×r″ vanishes (inflections,
    /// straight parts, cusps), where τ is undefined. See [`torsion()`](super::torsion::torsion).
    fn torsion(&self, t: f64) -> Option<f64> {
        super::torsion::torsion(self.d1(t), self.d2(t), self.d3(t)?)
    }
}
