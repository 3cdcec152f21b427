//! Blending functions with shape parameters, one file per family.
//!
//! A [`Basis`] of degree n has n + 1 functions b_0..b_n on t ∈ [0, 1]; [`Basis::eval`] writes
//! the values (order 0) or the first or second derivatives (orders 1, 2) of all of them.

pub mod bernstein;
pub mod gen_bernstein;
pub mod lambda_mu;

pub use gen_bernstein::GenBernstein;
pub use lambda_mu::LambdaMu;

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
}

impl Basis for FamilyBasis {
    fn count(&self) -> usize {
        match self {
            FamilyBasis::LambdaMu(b) => b.count(),
            FamilyBasis::GenBernstein(b) => b.count(),
        }
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        match self {
            FamilyBasis::LambdaMu(b) => b.eval(t, order, out),
            FamilyBasis::GenBernstein(b) => b.eval(t, order, out),
        }
    }
}
