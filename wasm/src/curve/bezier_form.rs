//! The ordinary Bézier form of a polynomial segment: its points Q_0..Q_D in the Bernstein
//! basis of degree D, P(t) = Σ_j Q_j B_{j,D}(t), read off the segment's ends, and the exact
//! derivatives of that form (the third among them, which the bases do not offer).
//!
//! Every segment of every spline family is a polynomial of low degree for fixed shape
//! parameters (README, "Layout": each basis gives Bernstein coefficients to one evaluator):
//! D = 4 for a λμ-B segment (the staircase of degree n + 1 = 4, 1.1 and 3.1.1) and D = 3 or 4
//! for the Liu–Tan (1.2.3) and Xu–Wang (1.2.4) segments. With B′_{j,D} = D(B_{j−1,D−1} −
//! B_{j,D−1}) the ends give
//!
//! ```text
//! Q_0 = P(0),   Q_1 = Q_0 + P′(0)/D,   Q_2 = 2Q_1 − Q_0 + P″(0)/(D(D−1))
//! Q_D = P(1),   Q_{D−1} = Q_D − P′(1)/D,   Q_{D−2} = 2Q_{D−1} − Q_D + P″(1)/(D(D−1))
//! ```
//!
//! which for D ≤ [`MAX_END_DEGREE`] = 5 is every point (the left formulas for j ≤ D/2, the
//! right ones beyond): exact up to the rounding of the end values, no fitting. The derivatives
//! of the form are
//!
//! ```text
//! P⁽ʳ⁾(t) = D!/(D−r)! Σ_{i=0}^{D−r} Δʳ Q_i B_{i,D−r}(t)        (Δ Q_i = Q_{i+1} − Q_i)
//! ```
//!
//! evaluated by de Casteljau's algorithm on the differences.
//!
//! *Usage*:
//! ```
//! use glam::DVec3;
//! use shape_splines::basis::LambdaMu;
//! use shape_splines::curve::bezier_form::{bezier_derivative, bezier_points};
//! use shape_splines::curve::{BasisBezier, ParamCurve3};
//! let p = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X];
//! let c = BasisBezier::new(LambdaMu::new(1.0, -1.0), &p);
//! let q = bezier_points(&c, 4).unwrap();
//! // The degree elevation of 3.1.1: Q1 = P0 + (3+λ)/4 (P1 − P0).
//! assert!((q[1] - DVec3::Y).length() < 1e-15);
//! assert!((bezier_derivative(&q, 0.3, 1) - c.d1(0.3)).length() < 1e-13);
//! ```

use glam::DVec3;

use super::ParamCurve3;
use crate::error::CurveError;

/// Largest degree D whose Bézier points the first two derivatives at both ends determine.
pub const MAX_END_DEGREE: usize = 5;

/// The Bézier points Q_0..Q_D of the polynomial segment `curve` of degree ≤ D (module doc).
/// D must lie in 1..=[`MAX_END_DEGREE`]; the result is the segment only if it is a polynomial
/// of degree ≤ D (every spline segment here is, at its family's degree).
pub fn bezier_points<C: ParamCurve3 + ?Sized>(
    curve: &C,
    degree: usize,
) -> Result<Vec<DVec3>, CurveError> {
    if !(1..=MAX_END_DEGREE).contains(&degree) {
        return Err(CurveError::CountOutOfRange {
            what: "Bézier degree",
            value: degree as i64,
            min: 1,
            max: MAX_END_DEGREE,
        });
    }
    let d = degree as f64;
    let mut q = vec![DVec3::ZERO; degree + 1];
    // Left end: Q_0, Q_1, Q_2 (as far as j ≤ D/2).
    let (l0, l1, l2) = (curve.point(0.0), curve.d1(0.0), curve.d2(0.0));
    let (r0, r1, r2) = (curve.point(1.0), curve.d1(1.0), curve.d2(1.0));
    for (j, qj) in q.iter_mut().enumerate() {
        let from_left = 2 * j <= degree;
        let k = if from_left { j } else { degree - j };
        let (p0, p1, p2, sign) = if from_left {
            (l0, l1, l2, 1.0)
        } else {
            (r0, r1, r2, -1.0)
        };
        let q1 = p0 + sign * p1 / d;
        *qj = match k {
            0 => p0,
            1 => q1,
            _ => 2.0 * q1 - p0 + p2 / (d * (d - 1.0)),
        };
    }
    Ok(q)
}

/// The `order`-th derivative at t of the Bézier curve on `q` (degree D = q.len() − 1):
/// D!/(D−r)! Σ Δʳ Q_i B_{i,D−r}(t) (module doc); zero for order > D.
pub fn bezier_derivative(q: &[DVec3], t: f64, order: usize) -> DVec3 {
    let Some(degree) = q.len().checked_sub(1) else {
        return DVec3::ZERO;
    };
    if order > degree {
        return DVec3::ZERO;
    }
    let mut w: Vec<DVec3> = q.to_vec();
    let mut factor = 1.0;
    for r in 0..order {
        factor *= (degree - r) as f64;
        for i in 0..w.len() - 1 {
            w[i] = w[i + 1] - w[i];
        }
        w.pop();
    }
    // de Casteljau on the r-th differences.
    let s = 1.0 - t;
    while w.len() > 1 {
        for i in 0..w.len() - 1 {
            w[i] = s * w[i] + t * w[i + 1];
        }
        w.pop();
    }
    factor * w[0]
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::bernstein::bernstein;
    use crate::basis::{LiuTanQuartic, XuWangCubic};
    use crate::curve::BasisBezier;

    fn pts(n: usize) -> Vec<DVec3> {
        (0..n)
            .map(|i| {
                let a = i as f64 * 1.1;
                DVec3::new(a.cos() * 2.0, a.sin(), 0.3 * (i * i) as f64)
            })
            .collect()
    }

    #[test]
    fn recovers_the_bernstein_points_of_a_bezier_curve() {
        // An ordinary Bézier curve of each degree 1..=5, written as a sum of Bernstein
        // polynomials in the test: its points come back.
        for degree in 1..=MAX_END_DEGREE {
            let q = pts(degree + 1);
            struct Bez(Vec<DVec3>);
            impl ParamCurve3 for Bez {
                fn eval(&self, t: f64, order: usize) -> DVec3 {
                    bezier_derivative(&self.0, t, order)
                }
            }
            let back = bezier_points(&Bez(q.clone()), degree).unwrap();
            for (a, b) in back.iter().zip(&q) {
                assert!((*a - *b).length() < 1e-13, "degree {degree}");
            }
            // The form itself against the Bernstein sum.
            for k in 0..=10 {
                let t = k as f64 / 10.0;
                let sum: DVec3 = q
                    .iter()
                    .enumerate()
                    .map(|(j, p)| *p * bernstein(degree, j as i64, t))
                    .sum();
                assert!((bezier_derivative(&q, t, 0) - sum).length() < 1e-13);
            }
        }
        assert!(bezier_points(&Bezless, 6).is_err());
        assert!(bezier_points(&Bezless, 0).is_err());
    }

    struct Bezless;
    impl ParamCurve3 for Bezless {
        fn eval(&self, _: f64, _: usize) -> DVec3 {
            DVec3::ZERO
        }
    }

    #[test]
    fn segments_of_the_spline_bases_equal_their_bezier_form() {
        let d = pts(4);
        let cases: Vec<(BasisBezier, usize)> = vec![
            (BasisBezier::new(XuWangCubic::new(-1.5), &d), 3),
            (BasisBezier::new(LiuTanQuartic::new(0.7), &d[..3]), 4),
        ];
        for (c, degree) in cases {
            let q = bezier_points(&c, degree).unwrap();
            for k in 0..=20 {
                let t = k as f64 / 20.0;
                for order in 0..=2 {
                    let e = (bezier_derivative(&q, t, order) - c.eval(t, order)).length();
                    assert!(e < 1e-12 * (1.0 + c.eval(t, order).length()), "{order} {t}");
                }
                // The third derivative against a central difference of the second.
                if (0.1..=0.9).contains(&t) {
                    let h = 1e-4;
                    let fd = (c.d2(t + h) - c.d2(t - h)) / (2.0 * h);
                    assert!(
                        (bezier_derivative(&q, t, 3) - fd).length() < 1e-6 * (1.0 + fd.length())
                    );
                }
            }
        }
    }
}
