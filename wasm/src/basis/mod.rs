//! Blending functions with shape parameters, one file per family.
//!
//! A [`Basis`] of degree n has n + 1 functions b_0..b_n on t ∈ [0, 1]; [`Basis::eval`] writes
//! the values (order 0) or the first or second derivatives (orders 1, 2) of all of them.

pub mod bernstein;
pub mod form;
pub mod gen_bernstein;
pub mod lambda_mu;
pub mod liu_tan;
pub mod wu;
pub mod wu_xia;
pub mod xu_wang;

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
}

/// The basis of a curve family, as one value the curve code can hold.
#[derive(Clone, Debug, PartialEq)]
pub enum FamilyBasis {
    /// Cubic λμ-B basis (1.1).
    LambdaMu(LambdaMu),
    /// Generalized Bernstein basis of degree n (3.1.1).
    GenBernstein(GenBernstein),
    /// Wu et al.'s type-1 quartic extension, degree 5 (1.2.1).
    WuB(WuB),
    /// Wu et al.'s type-2 quartic extension, degree 5 (1.2.1).
    WuU(WuU),
    /// Wu–Xia blending functions of degree n with λ_i, μ_i (1.2.2).
    WuXia(WuXia),
    /// Liu–Tan cubic, 3 functions per B-spline-like segment (1.2.3).
    LiuTanCubic(LiuTanCubic),
    /// Liu–Tan quartic, 3 functions per B-spline-like segment (1.2.3).
    LiuTanQuartic(LiuTanQuartic),
    /// Xu–Wang cubic, 4 functions per B-spline-like segment (1.2.4).
    XuWangCubic(XuWangCubic),
    /// Xu–Wang quartic, 4 functions per B-spline-like segment (1.2.4).
    XuWangQuartic(XuWangQuartic),
}

impl Basis for FamilyBasis {
    fn count(&self) -> usize {
        match self {
            FamilyBasis::LambdaMu(b) => b.count(),
            FamilyBasis::GenBernstein(b) => b.count(),
            FamilyBasis::WuB(b) => b.count(),
            FamilyBasis::WuU(b) => b.count(),
            FamilyBasis::WuXia(b) => b.count(),
            FamilyBasis::LiuTanCubic(b) => b.count(),
            FamilyBasis::LiuTanQuartic(b) => b.count(),
            FamilyBasis::XuWangCubic(b) => b.count(),
            FamilyBasis::XuWangQuartic(b) => b.count(),
        }
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        match self {
            FamilyBasis::LambdaMu(b) => b.eval(t, order, out),
            FamilyBasis::GenBernstein(b) => b.eval(t, order, out),
            FamilyBasis::WuB(b) => b.eval(t, order, out),
            FamilyBasis::WuU(b) => b.eval(t, order, out),
            FamilyBasis::WuXia(b) => b.eval(t, order, out),
            FamilyBasis::LiuTanCubic(b) => b.eval(t, order, out),
            FamilyBasis::LiuTanQuartic(b) => b.eval(t, order, out),
            FamilyBasis::XuWangCubic(b) => b.eval(t, order, out),
            FamilyBasis::XuWangQuartic(b) => b.eval(t, order, out),
        }
    }
}
