//! One G² joint by the Beta-constraints (thesis 2.2.1, eqs. 2-7, 2-8 and figure 2-12, with
//! MATH.md's β1² in place of the printed β2²): from the incoming segment's P1, P2, P3 and μ1,
//! the outgoing segment's λ2 and the joint's β1 > 0, β2, the outgoing segment's P4, P5 and
//! the point E where the lines P1P2 and P5P4 meet.
//!
//! ```text
//! P4 = P3 + β1 k (P3 − P2),        k = (3 + μ1)/(3 + λ2)                              (2-7)
//! P5 = P4 + (1 + λ2)(P4 − P3) + β2 (3 + μ1)/6 · (P3 − P2)
//!         + β1² [(1 + μ1)(P3 − P2) − (P2 − P1)]                                        (2-8)
//! γ̃ = 6[3 + λ2 + β1(3 + μ1)]
//!     / [6β1²(3 + λ2)(1 + μ1) + 6β1(1 + λ2)(3 + μ1) + β2(3 + λ2)(3 + μ1)]
//! E = P2 + β1² γ̃ (P2 − P1)   (P1P2 : P2E = 1 : β1²γ̃, t0 − 1 = β1²γ̃ in (2-9)),
//!   and then E = P4 + γ̃ (P4 − P5)   (P5P4 : P4E = 1 : γ̃, figure 2-12)
//! ```
//!
//! γ̃ is used unsimplified (the thesis's rearranged form divides by 1 + μ1 and fails at
//! μ1 = −1, MATH.md). λ1 and μ2 do not enter. Errors: β1 ≤ 0, a λ2 or μ1 outside [−3, 5],
//! non-finite input, and a vanishing 3 + λ2 or denominator of γ̃ (there E is at infinity: the
//! lines P1P2 and P5P4 are parallel).

use glam::DVec3;

use super::beta_spline::{joint_ratios, BetaJoint};
use super::joining::{check_output, g2_points};
use crate::basis::LambdaMu;
use crate::error::CurveError;

/// The points and ratios of one G² joint (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BetaJointConstruction {
    /// P4 (eq. 2-7).
    pub p4: DVec3,
    /// P5 (eq. 2-8 with β1²).
    pub p5: DVec3,
    /// E, the intersection of the lines P1P2 and P5P4 (figure 2-12).
    pub e: DVec3,
    /// γ̃ (2.2.1, unsimplified).
    pub gamma_tilde: f64,
    /// k = β1 (3 + μ1)/(3 + λ2): P2P3 : P3P4 = 1 : k.
    pub k: f64,
}

/// P4, P5, E, γ̃ and k of the joint after P1, P2, P3 (module doc).
pub fn beta_joint(
    p: [DVec3; 3],
    mu1: f64,
    lambda2: f64,
    beta1: f64,
    beta2: f64,
) -> Result<BetaJointConstruction, CurveError> {
    let [p1, p2, p3] = p;
    // P0 does not enter eq. 2-7 or 2-8; λ1 and μ2 do not either.
    let [p4, p5] = g2_points(
        &[p1, p1, p2, p3],
        LambdaMu::new(0.0, mu1),
        beta1,
        beta2,
        LambdaMu::new(lambda2, 0.0),
    )?;
    let (gamma_tilde, k) = joint_ratios(BetaJoint { beta1, beta2 }, mu1, lambda2)?;
    let e = p2 + beta1 * beta1 * gamma_tilde * (p2 - p1);
    check_output(&[e])?;
    Ok(BetaJointConstruction {
        p4,
        p5,
        e,
        gamma_tilde,
        k,
    })
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn e_lies_on_both_lines() {
        let p = [
            DVec3::new(1.0, 2.0, 0.5),
            DVec3::new(3.0, 2.5, -1.0),
            DVec3::new(4.0, 0.0, 1.0),
        ];
        for (mu1, l2, b1, b2) in [
            (0.0, 0.0, 1.0, 0.0),
            (-1.0, 2.0, 1.7, -3.0),
            (4.0, -2.5, 0.3, 9.0),
        ] {
            let j = beta_joint(p, mu1, l2, b1, b2).unwrap();
            // E − P4 = γ̃ (P4 − P5): on the line P5P4 too.
            let other = j.p4 + j.gamma_tilde * (j.p4 - j.p5);
            assert!(
                (j.e - other).length() < 1e-12 * (1.0 + j.e.length()),
                "{:?}",
                j
            );
        }
        assert_eq!(
            beta_joint(p, 0.0, 0.0, 0.0, 0.0).unwrap_err().code(),
            "not-positive"
        );
        // β1 = 1, λ = μ = 0, β2 = −4: the denominator of γ̃ vanishes (E at infinity).
        assert_eq!(
            beta_joint(p, 0.0, 0.0, 1.0, -4.0).unwrap_err().code(),
            "zero-denominator"
        );
    }
}
