//! Blending functions with shape parameters, one file per family.
//!
//! A [`Basis`] of degree n has n + 1 functions b_0..b_n on t ∈ [0, 1]; [`Basis::eval`] writes
//! the values (order 0) or the first or second derivatives (orders 1, 2) of all of them.
//! Curves hold any basis as a [`SharedBasis`] (`Rc<dyn Basis>`), so a new family is one new
//! module here and one registry entry that constructs it (README, "Adding a family"): nothing
//! in this file or in the curve code lists the families.

pub mod bernstein;
pub mod form;
pub mod gen_bernstein;
pub mod lambda_mu;
pub mod liu_tan;
pub mod wu;
pub mod wu_xia;
pub mod xu_wang;

use std::rc::Rc;

use glam::DVec3;

pub use gen_bernstein::GenBernstein;
pub use lambda_mu::LambdaMu;
pub use liu_tan::{LiuTanCubic, LiuTanQuartic};
pub use wu::{WuB, WuU};
pub use wu_xia::WuXia;
pub use xu_wang::{XuWangCubic, XuWangQuartic};

/// Largest number of functions any basis here has (degree 10 + 1), so that evaluation can
/// use fixed-size stack buffers and never allocate.
pub const MAX_FUNCTIONS: usize = 11;

/// Highest derivative order [`Basis::eval`] supports.
pub const MAX_ORDER: usize = 2;

/// A finite family of blending functions on t ∈ [0, 1].
pub trait Basis {
    /// The number of functions (degree + 1), at most [`MAX_FUNCTIONS`].
    fn count(&self) -> usize;

    /// Writes the `order`-th derivative (0 ≤ order ≤ [`MAX_ORDER`]) of every function at `t`
    /// into `out[..self.count()]`.
    fn eval(&self, t: f64, order: usize, out: &mut [f64]);

    /// The values or derivatives as a fixed array (entries past [`Basis::count`] are zero).
    fn eval_array(&self, t: f64, order: usize) -> [f64; MAX_FUNCTIONS] {
        let mut out = [0.0; MAX_FUNCTIONS];
        self.eval(t, order, &mut out);
        out
    }

    /// Writes the points P(t) = Σ_i P_i b_i(t) of the curve on `points` at t = i·`step`,
    /// i = 0, 1, …, into `out` (x, y, z per point, `out.len() / 3` points) by a kernel of the
    /// basis's own, with the rounding of [`combine`] over [`Basis::eval`], and returns true;
    /// or returns false (the default: no kernel) — then the caller evaluates point by point
    /// ([`crate::curve::BasisBezier::sample_points`]). The λμ-B basis has one
    /// ([`lambda_mu::sample_curve`]).
    fn sample_curve(&self, _points: &[DVec3], _step: f64, _out: &mut [f64]) -> bool {
        false
    }

    /// Writes the points Σ P_i b_i(t) of the curve on `points` at every t of `ts` into `out`
    /// (x, y, z per t) with a kernel of the basis's own and returns true, or returns false
    /// (the default: no kernel) — then the caller evaluates point by point
    /// ([`crate::curve::BasisBezier::values_at`]). The λμ-B basis has one
    /// ([`lambda_mu::points_at`]).
    fn points_at(&self, _points: &[DVec3], _ts: &[f64], _out: &mut [f64]) -> bool {
        false
    }
}

/// A basis as curves hold it: any [`Basis`], shared between clones of a curve.
pub type SharedBasis = Rc<dyn Basis>;

/// `basis` as a [`SharedBasis`].
pub fn shared(basis: impl Basis + 'static) -> SharedBasis {
    Rc::new(basis)
}

/// Σ_i P_i w_i, summed in index order from P_0: the one combination of control points and
/// basis values (or derivatives) every curve evaluation uses.
#[inline]
pub fn combine(points: &[DVec3], w: &[f64]) -> DVec3 {
    points
        .iter()
        .zip(w)
        .fold(DVec3::ZERO, |acc, (p, w)| acc + *p * *w)
}
