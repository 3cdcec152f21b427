//! The one shared form of the bases: every family here is, for fixed shape parameters, a set
//! of polynomials in t, and each supplies them once, at construction, as coefficients in the
//! Bernstein basis of one degree D,
//!
//! ```text
//! b_i(t) = Σ_j c_{ij} B_{j,D}(t),     B_{j,D}(t) = C(D,j) tʲ (1−t)ᴰ⁻ʲ,
//! ```
//!
//! and one evaluator gives the values and the first and second derivatives (entered through
//! [`BernsteinForm::eval`], or [`BernsteinForm::eval_fixed`] where the degree is a constant and
//! the loops unroll), through
//!
//! ```text
//! B′_{j,D}  = D (B_{j−1,D−1} − B_{j,D−1}),
//! B″_{j,D}  = D(D−1) (B_{j−2,D−2} − 2B_{j−1,D−2} + B_{j,D−2})      (B_{k,·} = 0 outside 0..)
//! ```
//!
//! *Why Bernstein coefficients*: the B_{j,D} are evaluated in factored form tʲ(1−t)ᴰ⁻ʲ (the
//! power basis loses up to 1e-12 by degree 9: MATH.md, "Conventions"); B_{j,D}(0) = δ_{j0} and
//! B_{j,D}(1) = δ_{jD} exactly, so a family whose end coefficients are 0 and 1 interpolates its
//! end points exactly; and where every c_{ij} ≥ 0 every value is ≥ 0 exactly (a sum of
//! products of non-negative numbers), which is how the two-term families below are
//! non-negative on their whole box.
//!
//! *Shapes of the coefficient matrix* (stored without its zeros):
//! - **staircase** (two-term) — b_i = c_{i,0} B_{i,D} + c_{i,1} B_{i+1,D}, D = n + 1: the
//!   degree elevation of a linear factor times a Bernstein polynomial, t^i (1−t)^{n−i}(a + c t).
//!   λμ-B (1.1), the generalized Bernstein basis (3.1.1), Wu et al. (1.2.1) and Wu–Xia (1.2.2)
//!   are all of this shape; c_{i,0} = w_i and c_{i,1} = 1 − w_{i+1} are the elevation weights.
//! - **dense** — every b_i is a full row of degree D: Liu–Tan (1.2.3), Xu–Wang (1.2.4).
//!
//! No family here needs its own evaluation: for fixed shape parameters every one of them is a
//! polynomial in t (none has trigonometric or rational functions).
//!
//! *Laws*: partition of unity, derivatives, end values, symmetry, non-negativity on the box
//! and the tightness of its faces are checked once, for every registry entry, by
//! `wasm/tests/basis_laws.rs`; the family files keep their closed forms and the thesis's
//! examples and corrections.

use super::MAX_FUNCTIONS;

/// Largest Bernstein degree any family here needs: the generalized Bernstein basis of degree
/// 10 is a staircase of degree 11.
pub const MAX_FORM_DEGREE: usize = MAX_FUNCTIONS;

/// Up to `F` functions, each a row of `W` consecutive Bernstein coefficients of degree D.
///
/// Row i holds the coefficients of B_{first(i)+k, D}, k = 0..W−1, with first(i) = 0 (dense) or
/// i (staircase); all other coefficients are 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BernsteinForm<const F: usize, const W: usize> {
    degree: usize,
    count: usize,
    /// first(i) = step · i: 0 for a dense form, 1 for a staircase.
    step: usize,
    coef: [[f64; W]; F],
}

impl<const F: usize, const W: usize> BernsteinForm<F, W> {
    /// `F` functions of degree W − 1, row i = [c_{i0}, …, c_{i,W−1}].
    pub const fn dense(coef: [[f64; W]; F]) -> Self {
        Self {
            degree: W - 1,
            count: F,
            step: 0,
            coef,
        }
    }

    /// The first `count` rows of `coef` (2 ≤ count + W − 1, count ≤ F) as a staircase of
    /// degree D = count + W − 2: row i holds the coefficients of B_{i,D}, …, B_{i+W−1,D}.
    pub fn staircase(count: usize, coef: [[f64; W]; F]) -> Self {
        let count = count.min(F);
        Self {
            degree: count + W - 2,
            count,
            step: 1,
            coef,
        }
    }

    /// The number of functions.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The Bernstein degree D of the form (not necessarily the family's nominal degree).
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The coefficient c_{ij} of B_{j,D} in b_i (0 outside the stored band).
    pub fn coefficient(&self, i: usize, j: usize) -> f64 {
        let first = self.step * i;
        if i >= self.count || j < first || j - first >= W {
            return 0.0;
        }
        self.coef[i][j - first]
    }

    /// Writes b_i⁽ᵒʳᵈᵉʳ⁾(t), order 0, 1 or 2 (higher orders give 0), into `out[..count]`.
    pub fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        eval_rows(
            &self.coef,
            self.degree,
            self.count,
            self.step,
            t,
            order,
            out,
        );
    }

    /// [`BernsteinForm::eval`] for a form whose degree `D`, count `F` and row step `STEP` are
    /// known where it is called (the families of fixed degree): the same evaluator with every
    /// loop bound a constant, so that it unrolls (the λμ-B basis is on the viewer's hot path).
    #[inline(always)]
    pub fn eval_fixed<const D: usize, const STEP: usize>(
        &self,
        t: f64,
        order: usize,
        out: &mut [f64],
    ) {
        debug_assert!(self.degree == D && self.count == F && self.step == STEP);
        match order {
            0 => eval_rows(&self.coef, D, F, STEP, t, 0, out),
            1 => eval_rows(&self.coef, D, F, STEP, t, 1, out),
            2 => eval_rows(&self.coef, D, F, STEP, t, 2, out),
            _ => out[..F].iter_mut().for_each(|o| *o = 0.0),
        }
    }
}

/// The evaluator: b_i⁽ʳ⁾(t) = Σ_k c_{ik} B⁽ʳ⁾_{first(i)+k, d}(t) for i < count, r = `order`,
/// with first(i) = step·i and B⁽ʳ⁾_{j,d} from the Bernstein polynomials of degree m = d − r
/// in factored form, C(m,j) tʲ (1−t)ᵐ⁻ʲ (module doc). Orders above 2 or above d give 0.
#[inline(always)]
fn eval_rows<const F: usize, const W: usize>(
    coef: &[[f64; W]; F],
    d: usize,
    count: usize,
    step: usize,
    t: f64,
    order: usize,
    out: &mut [f64],
) {
    // `out[..count]`: the loop bound is `count` (a constant for the fixed-degree families).
    let out = &mut out[..count];
    if order > 2 || order > d {
        out.iter_mut().for_each(|o| *o = 0.0);
        return;
    }
    let m = d - order;
    let s = 1.0 - t;
    // b[j + 2] = B_{j,m}(t) = C(m,j) tʲ sᵐ⁻ʲ; the zeros on either side stand for B_{−2,m},
    // B_{−1,m}, B_{m+1,m}, … . tʲ ascending, then sᵐ⁻ʲ and C(m,j) descending
    // (C(m, j−1) = C(m, j)·j/(m−j+1): integers, exact in f64).
    let mut b = [0.0; MAX_FORM_DEGREE + 5];
    let mut tj = 1.0;
    for bj in b[2..m + 3].iter_mut() {
        *bj = tj;
        tj *= t;
    }
    let (mut sj, mut binom) = (1.0, 1.0);
    for r in 0..m + 1 {
        let j = m - r;
        b[j + 2] *= binom * sj;
        sj *= s;
        binom = binom * j as f64 / (m - j + 1) as f64;
    }
    // B⁽ʳ⁾_{j,d}: B′_{j,d} = d (B_{j−1,m} − B_{j,m}),
    // B″_{j,d} = d(d−1) (B_{j−2,m} − 2B_{j−1,m} + B_{j,m}).
    let df = d as f64;
    let mut db = [0.0; MAX_FORM_DEGREE + 1];
    for (j, o) in db.iter_mut().enumerate().take(d + 1) {
        *o = match order {
            0 => b[j + 2],
            1 => df * (b[j + 1] - b[j + 2]),
            _ => df * (df - 1.0) * (b[j] - 2.0 * b[j + 1] + b[j + 2]),
        };
    }
    for (i, (o, row)) in out.iter_mut().zip(coef).enumerate() {
        let first = step * i;
        let mut v = 0.0;
        for (k, c) in row.iter().enumerate() {
            v += c * db[first + k];
        }
        *o = v;
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::bernstein::bernstein_derivative;

    #[test]
    fn the_identity_form_is_the_bernstein_basis_with_its_derivatives() {
        // b_i = B_{i,D}: a staircase of one-coefficient rows [1], values and derivatives against the
        // closed form C(D,j) tʲ(1−t)ᴰ⁻ʲ and its derivative rule, every degree.
        for d in 1..=MAX_FORM_DEGREE {
            let form = BernsteinForm::<{ MAX_FORM_DEGREE + 1 }, 1>::staircase(
                d + 1,
                [[1.0]; MAX_FORM_DEGREE + 1],
            );
            assert_eq!(form.degree(), d);
            for k in 0..=20 {
                let t = k as f64 / 20.0;
                for order in 0..=2 {
                    let mut out = [0.0; MAX_FORM_DEGREE + 1];
                    form.eval(t, order, &mut out);
                    for (j, v) in out.iter().enumerate().take(d + 1) {
                        let e = bernstein_derivative(d, j as i64, t, order);
                        assert!(
                            (v - e).abs() < 1e-12 * (1.0 + e.abs()),
                            "d={d} j={j} {order}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn dense_rows_and_coefficients() {
        // b = 2B_{0,2} − B_{1,2} + 3B_{2,2} = 2(1−t)² − 2t(1−t) + 3t².
        let form = BernsteinForm::<1, 3>::dense([[2.0, -1.0, 3.0]]);
        let t = 0.3;
        let mut v = [0.0];
        form.eval(t, 0, &mut v);
        let s = 1.0 - t;
        assert!((v[0] - (2.0 * s * s - 2.0 * t * s + 3.0 * t * t)).abs() < 1e-15);
        form.eval(t, 2, &mut v);
        assert!((v[0] - (4.0 + 4.0 + 6.0)).abs() < 1e-13);
        assert_eq!(form.coefficient(0, 1), -1.0);
        assert_eq!(form.coefficient(1, 0), 0.0);
    }
}
