//! Wu et al.'s two single-parameter extensions of the quartic Bernstein basis (thesis 1.2.1,
//! after its reference \[12\]), with s = 1 − t:
//!
//! ```text
//! type 1 (WuB)                               type 2 (WuU)
//! b0 = (1 − λt) s⁴                           u0 = (1 − λt) s⁴
//! b1 = (4 + λ − 2λt) s³ t                    u1 = (4 + λ) s³ t
//! b2 = (6 + λ) s² t²                         u2 = (6 − λ) s² t²
//! b3 = (4 − λ + 2λt) s t³                    u3 = (4 + λ) s t³
//! b4 = (1 − λ + λt) t⁴                       u4 = (1 − λ + λt) t⁴
//! ```
//!
//! *Degree*: both families are polynomials of degree 5 (five functions each), not quartic as
//! the section title suggests; the printed u₃,₃ is u₃,₄ (MATH.md, chapter 1 bases).
//! *Partition of unity*: Σ b_i = Σ u_i = 1 for every λ.
//! *Range*: each family is non-negative on [0, 1] exactly for λ ∈ [−4, 1] ([`SHARP_RANGE`]):
//! every function is t^a s^b times a factor linear in t, which is non-negative on [0, 1] iff
//! it is at t = 0 and t = 1, and those end values are 1, 1 − λ, 4 ± λ, 6 ± λ. The thesis
//! states −4 ≤ λ ≤ 1 after type 2 ([`THESIS_RANGE_U`]) and λ ∈ ℝ for type 1
//! ([`THESIS_RANGE_B`]); MATH.md's correction applied here: type 1 needs [−4, 1] too
//! (λ = 2 makes b0 negative near t = 1, λ = −5 makes b1 negative near t = 0: tested).
//! *Reduction*: λ = 0 gives the quartic Bernstein basis in both families. Both are the
//! Wu–Xia basis of degree 4 ([`super::wu_xia`]): type 1 with λ1 = μ1 = λ, λ2 = μ2 = λ/2,
//! type 2 with λ1 = μ1 = λ, λ2 = μ2 = −λ/2 (tested).
//! *Symmetry*: B_i(t) = B_{4−i}(1 − t) for B = b, u.
//! *Ends*: B_i(0) = δ_{i0}, B_i(1) = δ_{i4} exactly (the curve Σ P_i B_i interpolates P0, P4),
//! and P′(0) = (4 + λ)(P1 − P0), P′(1) = (4 + λ)(P4 − P3) for both types.
//!
//! *Evaluation*: every function is t^i s^{4−i} e_i(t) with e_i linear, given by its end values
//! a_i = e_i(0), c_i = e_i(1); elevated to degree 5 that is the two-term [`BernsteinForm`]
//! b_i = a_i/C(5,i) B_{i,5} + c_i/C(5,i+1) B_{i+1,5}, computed once by `new`. The end
//! coefficients a_0 = c_4 = 1 make the end values exact, and for λ in the range every
//! coefficient — hence every value — is exactly ≥ 0.

use super::form::BernsteinForm;
use super::Basis;

/// The sharp non-negativity range of λ, for both families (MATH.md).
pub const SHARP_RANGE: (f64, f64) = (-4.0, 1.0);

/// The range the thesis states for type 1 (λ ∈ ℝ — wrong: see [`SHARP_RANGE`]).
pub const THESIS_RANGE_B: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);

/// The range the thesis states for type 2 (−4 ≤ λ ≤ 1, which is sharp).
pub const THESIS_RANGE_U: (f64, f64) = (-4.0, 1.0);

/// The degree-5 staircase of e_i(t)·t^i s^{4−i}, i = 0..4, with the linear factors e_i given
/// by their end values a_i = e_i(0), c_i = e_i(1): t^i s^{4−i} = B_{i,4}/C(4,i) and
/// B_{i,4}·(a s + c t) = a (5−i)/5 B_{i,5} + c (i+1)/5 B_{i+1,5}, so the row is
/// [a_i/C(5,i), c_i/C(5,i+1)].
fn linear_times_monomials(a: [f64; 5], c: [f64; 5]) -> BernsteinForm<5, 2> {
    const C5: [f64; 6] = [1.0, 5.0, 10.0, 10.0, 5.0, 1.0];
    let coef = core::array::from_fn(|i| [a[i] / C5[i], c[i] / C5[i + 1]]);
    BernsteinForm::staircase(5, coef)
}

/// Wu et al.'s type-1 basis b0..b4 (degree 5) with shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WuB {
    /// λ: pulls the curve towards P1, P2, P3 as it grows (non-negative range [−4, 1]).
    /// Build with [`WuB::new`]: writing the field does not update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<5, 2>,
}

impl WuB {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let l = lambda;
        let a = [1.0, 4.0 + l, 6.0 + l, 4.0 - l, 1.0 - l];
        let c = [1.0 - l, 4.0 - l, 6.0 + l, 4.0 + l, 1.0];
        Self {
            lambda,
            form: linear_times_monomials(a, c),
        }
    }

    /// Values, first or second derivatives of b0..b4 at t.
    pub fn eval5(&self, t: f64, order: usize) -> [f64; 5] {
        let mut out = [0.0; 5];
        self.form.eval_fixed::<5, 1>(t, order, &mut out);
        out
    }
}

impl Basis for WuB {
    fn count(&self) -> usize {
        5
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval_fixed::<5, 1>(t, order, out);
    }
}

/// Wu et al.'s type-2 basis u0..u4 (degree 5) with shape parameter λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WuU {
    /// λ: pulls the curve towards P1 and P3, away from P2, as it grows (range [−4, 1]).
    /// Build with [`WuU::new`]: writing the field does not update the coefficients.
    pub lambda: f64,
    form: BernsteinForm<5, 2>,
}

impl WuU {
    /// The basis for the given λ (any finite value; see the module doc for the range).
    pub fn new(lambda: f64) -> Self {
        let l = lambda;
        let a = [1.0, 4.0 + l, 6.0 - l, 4.0 + l, 1.0 - l];
        let c = [1.0 - l, 4.0 + l, 6.0 - l, 4.0 + l, 1.0];
        Self {
            lambda,
            form: linear_times_monomials(a, c),
        }
    }

    /// Values, first or second derivatives of u0..u4 at t.
    pub fn eval5(&self, t: f64, order: usize) -> [f64; 5] {
        let mut out = [0.0; 5];
        self.form.eval_fixed::<5, 1>(t, order, &mut out);
        out
    }
}

impl Basis for WuU {
    fn count(&self) -> usize {
        5
    }

    fn eval(&self, t: f64, order: usize, out: &mut [f64]) {
        self.form.eval_fixed::<5, 1>(t, order, out);
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::basis::bernstein::bernstein;
    use crate::basis::wu_xia::WuXia;
    use proptest::prelude::*;

    type Eval = Box<dyn Fn(f64, usize) -> [f64; 5]>;

    /// Both families, as (name, evaluator) pairs.
    fn both(l: f64) -> [(&'static str, Eval); 2] {
        [
            ("b", Box::new(move |t, o| WuB::new(l).eval5(t, o))),
            ("u", Box::new(move |t, o| WuU::new(l).eval5(t, o))),
        ]
    }

    /// The thesis's formulas written out literally (with u₃,₃ read as u₃,₄).
    fn printed_b(l: f64, t: f64) -> [f64; 5] {
        let s = 1.0 - t;
        [
            (1.0 - l * t) * s.powi(4),
            (4.0 + l - 2.0 * l * t) * s.powi(3) * t,
            (6.0 + l) * s * s * t * t,
            (4.0 - l + 2.0 * l * t) * s * t.powi(3),
            (1.0 - l + l * t) * t.powi(4),
        ]
    }

    fn printed_u(l: f64, t: f64) -> [f64; 5] {
        let s = 1.0 - t;
        [
            (1.0 - l * t) * s.powi(4),
            (4.0 + l) * s.powi(3) * t,
            (6.0 - l) * s * s * t * t,
            (4.0 + l) * s * t.powi(3),
            (1.0 - l + l * t) * t.powi(4),
        ]
    }

    proptest! {
        #[test]
        fn matches_the_printed_formulas(l in -20.0..20.0f64, t in 0.0..=1.0f64) {
            let (b, pb) = (WuB::new(l).eval5(t, 0), printed_b(l, t));
            let (u, pu) = (WuU::new(l).eval5(t, 0), printed_u(l, t));
            for i in 0..5 {
                prop_assert!((b[i] - pb[i]).abs() < 1e-13 * (1.0 + pb[i].abs()));
                prop_assert!((u[i] - pu[i]).abs() < 1e-13 * (1.0 + pu[i].abs()));
            }
        }

        #[test]
        fn end_values_are_exact(l in -10.0..10.0f64) {
            for (name, f) in both(l) {
                prop_assert_eq!(f(0.0, 0), [1.0, 0.0, 0.0, 0.0, 0.0], "{}", name);
                prop_assert_eq!(f(1.0, 0), [0.0, 0.0, 0.0, 0.0, 1.0], "{}", name);
                // P′(0) = (4 + λ)(P1 − P0), P′(1) = (4 + λ)(P4 − P3).
                let (d0, d1) = (f(0.0, 1), f(1.0, 1));
                let k = 4.0 + l;
                prop_assert!((d0[0] + k).abs() < 1e-12 && (d0[1] - k).abs() < 1e-12, "{name}");
                prop_assert!(d0[2].abs() < 1e-12 && d0[3].abs() < 1e-12 && d0[4].abs() < 1e-12);
                prop_assert!((d1[3] + k).abs() < 1e-12 && (d1[4] - k).abs() < 1e-12, "{name}");
            }
        }

        #[test]
        fn are_wu_xia_of_degree_four(l in -10.0..10.0f64, t in 0.0..=1.0f64) {
            let b = WuXia::new(4, &[l, l / 2.0], &[l, l / 2.0]);
            let u = WuXia::new(4, &[l, -l / 2.0], &[l, -l / 2.0]);
            for order in 0..=2 {
                let (x, y) = (WuB::new(l).eval5(t, order), b.eval_array(t, order));
                let (p, q) = (WuU::new(l).eval5(t, order), u.eval_array(t, order));
                for i in 0..5 {
                    prop_assert!((x[i] - y[i]).abs() < 1e-11 * (1.0 + x[i].abs()), "b{i} order {order}");
                    prop_assert!((p[i] - q[i]).abs() < 1e-11 * (1.0 + p[i].abs()), "u{i} order {order}");
                }
            }
        }
    }

    #[test]
    fn zero_parameter_gives_quartic_bernstein() {
        for j in 0..=50 {
            let t = j as f64 / 50.0;
            for (name, f) in both(0.0) {
                for (i, v) in f(t, 0).iter().enumerate() {
                    assert!((v - bernstein(4, i as i64, t)).abs() < 1e-15, "{name}{i}");
                }
            }
        }
    }

    #[test]
    fn both_are_degree_five() {
        // The fifth finite difference of a polynomial of degree 5 is constant and non-zero;
        // the leading coefficient of b0 = (1 − λt)(1 − t)⁴ is −λ, so Δ⁵b0 = −λ·5!·h⁵.
        let (l, h) = (0.5, 0.1);
        for (name, f) in both(l) {
            let v: Vec<f64> = (0..=5).map(|j| f(j as f64 * h, 0)[0]).collect();
            let d5 = v[5] - 5.0 * v[4] + 10.0 * v[3] - 10.0 * v[2] + 5.0 * v[1] - v[0];
            assert!((d5 + l * 120.0 * h.powi(5)).abs() < 1e-12, "{name}: {d5}");
        }
    }

    #[test]
    fn type_one_is_not_non_negative_for_all_real_lambda() {
        // The thesis gives λ ∈ ℝ for type 1; MATH.md corrects it to [−4, 1].
        assert!(WuB::new(2.0).eval5(0.9, 0)[0] < 0.0);
        assert!(WuB::new(-5.0).eval5(0.05, 0)[1] < 0.0);
        assert!(THESIS_RANGE_B.0 < SHARP_RANGE.0 && THESIS_RANGE_B.1 > SHARP_RANGE.1);
        assert_eq!(THESIS_RANGE_U, SHARP_RANGE);
    }
}
