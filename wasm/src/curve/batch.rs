//! Evaluation of an R³ curve at many caller-given t in one call.
//!
//! The λμ-B cubic (thesis 1.1) has its own kernel: with s = 1 − t,
//!
//! ```text
//! P(t) = (1 − λt)s³ P0 + (3 + λs)s²t P1 + (3 + μt)st² P2 + (1 − μs)t³ P3,
//! ```
//!
//! the factored basis of [`crate::basis::LambdaMu::eval4`] with the control points hoisted,
//! over [`Lanes`] (two t per `simd128` register in the wasm build, [`Register`]), the same
//! IEEE operations per lane as the scalar code. Every other family, and the derivatives,
//! go through [`ParamCurve3::eval`] of the curve built once.

use glam::DVec3;

use super::BasisBezier;
use crate::analysis::ParamCurve3;
use crate::basis::FamilyBasis;
use crate::sphere::lanes::{Chains, Lanes, Register};

/// Two independent chains of registers (instruction-level parallelism).
type Batch = Chains<Register, 2>;

/// P(t_i) of the λμ-B curve on `p` with (λ, μ) at each t of `ts`, xyz into `out`
/// (`out.len() ≥ 3·ts.len()`).
pub fn lambda_mu_points_at(p: &[DVec3; 4], lambda: f64, mu: f64, ts: &[f64], out: &mut [f64]) {
    let (one, three) = (Batch::splat(1.0), Batch::splat(3.0));
    let (l, m) = (Batch::splat(lambda), Batch::splat(mu));
    let c: [[Batch; 3]; 4] = core::array::from_fn(|i| p[i].to_array().map(Batch::splat));
    let point = |t: Batch| -> [Batch; 3] {
        let s = one - t;
        let (ss, tt) = (s * s, t * t);
        let b = [
            (one - l * t) * (ss * s),
            (three + l * s) * (ss * t),
            (three + m * t) * (s * tt),
            (one - m * s) * (tt * t),
        ];
        core::array::from_fn(|d| {
            (b[0] * c[0][d] + b[1] * c[1][d]) + (b[2] * c[2][d] + b[3] * c[3][d])
        })
    };
    const W: usize = Batch::LANES;
    let full = ts.len() / W * W;
    for (tc, oc) in ts[..full].chunks_exact(W).zip(out.chunks_exact_mut(3 * W)) {
        let v = point(Batch::from_fn(|k| tc[k]));
        for (k, o) in oc.chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&[v[0].lane(k), v[1].lane(k), v[2].lane(k)]);
        }
    }
    // The last partial group: its missing lanes repeat the last t (computed, never written).
    if let Some(&last) = ts.last() {
        let rest = &ts[full..];
        let v = point(Batch::from_fn(|k| rest.get(k).copied().unwrap_or(last)));
        for (k, o) in out[3 * full..3 * ts.len()].chunks_exact_mut(3).enumerate() {
            o.copy_from_slice(&[v[0].lane(k), v[1].lane(k), v[2].lane(k)]);
        }
    }
}

impl BasisBezier {
    /// Points (`order` 0) or derivatives (1, 2) at each t of `ts`, xyz into `out` (3 per t):
    /// the λμ-B kernel above for λμ-B points, [`ParamCurve3::eval`] otherwise.
    pub fn values_at(&self, ts: &[f64], order: usize, out: &mut [f64]) {
        if let (FamilyBasis::LambdaMu(b), 0) = (self.basis(), order) {
            let p = self.points();
            return lambda_mu_points_at(&[p[0], p[1], p[2], p[3]], b.lambda, b.mu, ts, out);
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
            let c = BasisBezier::new(FamilyBasis::LambdaMu(LambdaMu::new(l, m)), &p);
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
        let c = BasisBezier::new(
            FamilyBasis::GenBernstein(GenBernstein::new(3, &[0.5, -1.0, 0.2])),
            &p,
        );
        let ts = [0.0, 0.3, 0.7, 1.0];
        for order in 0..=2 {
            let mut out = [0.0; 12];
            c.values_at(&ts, order, &mut out);
            for (i, &t) in ts.iter().enumerate() {
                assert_eq!(DVec3::from_slice(&out[3 * i..]), c.eval(t, order));
            }
        }
        let c = BasisBezier::new(FamilyBasis::LambdaMu(LambdaMu::new(1.0, -2.0)), &p);
        let h = 1e-5;
        let mut d = [0.0; 3];
        c.values_at(&[0.4], 1, &mut d);
        let fd = (c.point(0.4 + h) - c.point(0.4 - h)) / (2.0 * h);
        assert!((DVec3::from_slice(&d) - fd).length() < 1e-8);
    }
}
