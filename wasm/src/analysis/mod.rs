//! Analysis written once for every R³ curve, against the [`ParamCurve3`] trait: a curve type
//! supplies its point and derivatives, and gets curvature for free.

pub mod curvature;

pub use curvature::{curvature, curvature_vector};

use glam::DVec3;

/// A parametric curve in R³ on its local parameter t ∈ [0, 1].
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

    /// Curvature κ(t) = |r′×r″| / |r′|³; `None` where r′ vanishes (a cusp or a degenerate
    /// polygon), where κ is undefined.
    fn curvature(&self, t: f64) -> Option<f64> {
        curvature(self.d1(t), self.d2(t))
    }
}
