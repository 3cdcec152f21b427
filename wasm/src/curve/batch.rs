//! Evaluation of an R³ curve at many caller-given t in one call: the basis's own kernel for
//! the points where it has one ([`crate::basis::Basis::points_at`]: the λμ-B cubic of thesis
//! 1.1, [`crate::basis::lambda_mu::points_at`]), [`ParamCurve3::eval`] of the curve built
//! once otherwise and for the derivatives.

use super::BasisBezier;
use crate::basis::MAX_ORDER;
use crate::curve::ParamCurve3;
use crate::error::CurveError;

/// Every t must be finite and lie in the local parameter range [0, 1] (beyond it the
/// polynomials extrapolate and overflow for huge t).
pub fn check_ts(ts: &[f64]) -> Result<(), CurveError> {
    if let Some(index) = ts.iter().position(|t| !t.is_finite()) {
        return Err(CurveError::NotFinite {
            what: "parameter values t",
            index,
        });
    }
    match ts.iter().find(|t| !(0.0..=1.0).contains(*t)) {
        Some(t) => Err(CurveError::ParamOutOfRange {
            param: "t".into(),
            value: *t,
            min: 0.0,
            max: 1.0,
        }),
        None => Ok(()),
    }
}

/// The derivative order, at most [`MAX_ORDER`].
pub fn check_order(order: u32) -> Result<usize, CurveError> {
    if order as usize > MAX_ORDER {
        return Err(CurveError::CountOutOfRange {
            what: "derivative order",
            value: order as i64,
            min: 0,
            max: MAX_ORDER,
        });
    }
    Ok(order as usize)
}

impl BasisBezier {
    /// Points (`order` 0) or derivatives (1, 2) at each t of `ts`, xyz into `out` (3 per t):
    /// the basis's kernel for points where it has one, [`ParamCurve3::eval`] otherwise.
    pub fn values_at(&self, ts: &[f64], order: usize, out: &mut [f64]) {
        if order == 0 && self.basis().points_at(self.points(), ts, out) {
            return;
        }
        for (o, &t) in out.chunks_exact_mut(3).zip(ts) {
            o.copy_from_slice(&self.eval(t, order).to_array());
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::{GenBernstein, LambdaMu};
    use glam::DVec3;

    fn rnd(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn the_lambda_mu_kernel_matches_the_general_path() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..200 {
            let mut r = || rnd(&mut seed);
            let p: Vec<DVec3> = (0..4)
                .map(|_| DVec3::new(r() * 20.0 - 10.0, r() * 20.0 - 10.0, r() * 20.0 - 10.0))
                .collect();
            let (l, m) = (-7.0 + 12.0 * r(), -7.0 + 12.0 * r());
            let c = BasisBezier::new(LambdaMu::new(l, m), &p);
            // Odd lengths exercise the padded last group.
            let n = 1 + (r() * 40.0) as usize;
            let ts: Vec<f64> = (0..n).map(|_| r()).collect();
            let mut out = vec![0.0; 3 * n];
            c.values_at(&ts, 0, &mut out);
            for (i, &t) in ts.iter().enumerate() {
                let e = (DVec3::from_slice(&out[3 * i..]) - c.point(t)).length();
                assert!(e < 1e-13 * (1.0 + c.point(t).length()), "t = {t}: {e}");
            }
            // Ends exactly.
            let mut ends = [0.0; 6];
            c.values_at(&[0.0, 1.0], 0, &mut ends);
            assert_eq!(DVec3::from_slice(&ends[..3]), p[0]);
            assert_eq!(DVec3::from_slice(&ends[3..]), p[3]);
        }
    }

    #[test]
    fn derivatives_and_other_families_are_the_general_path() {
        let p = [DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.5), DVec3::X];
        let c = BasisBezier::new(GenBernstein::new(3, &[0.5, -1.0, 0.2]), &p);
        let ts = [0.0, 0.3, 0.7, 1.0];
        for order in 0..=2 {
            let mut out = [0.0; 12];
            c.values_at(&ts, order, &mut out);
            for (i, &t) in ts.iter().enumerate() {
                assert_eq!(DVec3::from_slice(&out[3 * i..]), c.eval(t, order));
            }
        }
        let c = BasisBezier::new(LambdaMu::new(1.0, -2.0), &p);
        let h = 1e-5;
        let mut d = [0.0; 3];
        c.values_at(&[0.4], 1, &mut d);
        let fd = (c.point(0.4 + h) - c.point(0.4 - h)) / (2.0 * h);
        assert!((DVec3::from_slice(&d) - fd).length() < 1e-8);
    }
}
