//! The third derivative r‴ by numerical differentiation of r″, for curve types whose basis
//! stops at order 2 (the default of [`super::ParamCurve3::d3`]).
//!
//! Five nodes x_j = c + (j − 2)h, j = 0..4, with h = [`STEP`]; r‴(t) is the derivative at t of
//! the quartic interpolating r″ at the nodes, Σ_j L_j′(t) r″(x_j) (Lagrange form). Inside
//! [2h, 1 − 2h] the stencil is centred, c = t, and the weights are the classical
//! (1, −8, 0, 8, −1)/(12h): truncation error h⁴ r⁽⁷⁾/30. Near the ends the stencil is shifted
//! into [0, 1] (c = 2h or 1 − 2h), so a segment is never evaluated outside its domain; at
//! t = 0 the weights are (−25, 48, −36, 16, −3)/(12h), truncation error h⁴ r⁽⁷⁾/5.
//!
//! *Step*: the rounding error is about Σ|w_j| ε |r″| / h (Σ|w_j| = 1.5 centred, 10.7 at the
//! ends), the truncation error about h⁴ |r⁽⁷⁾|/30 centred and h⁴ |r⁽⁷⁾|/5 at the ends. For a
//! curve whose derivatives grow by a factor g per order over t ∈ [0, 1] (g ≈ 2π for one turn
//! of a helix, g ≲ 10 for the degree-10 bases here) the sum is smallest near h ≈ 3·10⁻⁴;
//! h = 5·10⁻⁴ is taken, a little larger because r″ itself carries a few ulps of rounding.
//! Measured relative errors of r‴: 4·10⁻¹² (centre) and 2·10⁻¹¹ (ends) on a one-turn helix,
//! 5·10⁻¹¹ and 3·10⁻¹⁰ on a two-turn helix, 6·10⁻¹³ on a cubic. When r″ is a polynomial of
//! degree ≤ 4 (cubic and quartic segments, which includes every λμ-B segment) the formula is
//! exact and only rounding remains.

use glam::DVec3;

use super::ParamCurve3;

/// The differentiation step h.
pub const STEP: f64 = 5e-4;

/// Centred weights L_j′(c) of the five-point stencil, in units of 1/h.
const CENTRAL: [f64; 5] = [1.0 / 12.0, -2.0 / 3.0, 0.0, 2.0 / 3.0, -1.0 / 12.0];

/// r‴(t) ≈ Σ_j L_j′(t) r″(x_j) (see the module doc); `None` for non-finite `t` or a
/// non-finite result. For t inside [0, 1] only r″ on [0, 1] is used; for t outside (an
/// extrapolation the caller asked for) the stencil is centred on t.
pub fn numerical_d3<C: ParamCurve3 + ?Sized>(curve: &C, t: f64) -> Option<DVec3> {
    if !t.is_finite() {
        return None;
    }
    let inside = (0.0..=1.0).contains(&t);
    let c = if inside {
        t.clamp(2.0 * STEP, 1.0 - 2.0 * STEP)
    } else {
        t
    };
    // Offset of t from the centre in units of h, in [−2, 2].
    let s = (t - c) / STEP;
    let w = if s == 0.0 { CENTRAL } else { weights(s) };
    let mut acc = DVec3::ZERO;
    for (j, wj) in w.iter().enumerate() {
        if *wj == 0.0 {
            continue;
        }
        let mut x = c + (j as f64 - 2.0) * STEP;
        if inside {
            x = x.clamp(0.0, 1.0);
        }
        acc += curve.d2(x) * *wj;
    }
    let d3 = acc / STEP;
    d3.is_finite().then_some(d3)
}

/// L_j′(s) for the nodes −2, −1, 0, 1, 2:
/// L_j′(s) = Σ_{m≠j} Π_{k≠j,m} (s − x_k) / Π_{k≠j} (x_j − x_k).
fn weights(s: f64) -> [f64; 5] {
    let x = [-2.0, -1.0, 0.0, 1.0, 2.0];
    let mut w = [0.0; 5];
    for j in 0..5 {
        let denom: f64 = (0..5).filter(|&k| k != j).map(|k| x[j] - x[k]).product();
        let mut num = 0.0;
        for m in (0..5).filter(|&m| m != j) {
            num += (0..5)
                .filter(|&k| k != j && k != m)
                .map(|k| s - x[k])
                .product::<f64>();
        }
        w[j] = num / denom;
    }
    w
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn weights_are_the_classical_stencils() {
        let c = weights(0.0);
        for (a, b) in c.iter().zip(CENTRAL.iter()) {
            assert!((a - b).abs() < 1e-15);
        }
        // One-sided at t = 0 (s = −2): (−25, 48, −36, 16, −3)/12.
        let f = weights(-2.0);
        let expect = [-25.0, 48.0, -36.0, 16.0, -3.0].map(|v| v / 12.0);
        for (a, b) in f.iter().zip(expect.iter()) {
            assert!((a - b).abs() < 1e-14, "{f:?}");
        }
        // Weights of a derivative sum to zero (constants have zero derivative).
        for s in [-2.0, -1.3, 0.4, 2.0] {
            assert!(weights(s).iter().sum::<f64>().abs() < 1e-14);
        }
    }
}
