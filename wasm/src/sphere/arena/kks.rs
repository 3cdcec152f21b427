//! The cumulative cubic B-spline quaternion curve of Kim, Kim and Shin (1995, "A general
//! construction scheme for unit quaternion curves with simple high order derivatives",
//! SIGGRAPH '95, §4): with control points p_j = q_j (phantom keyframes p_{−1}, p_{m+1} at
//! the ends, [`super`]), on piece k (k = 0..m−1) at the local parameter u ∈ [0, 1],
//!
//! ```text
//! q(u) = p_{k−1} exp(ω_1 B̃_1(u)) exp(ω_2 B̃_2(u)) exp(ω_3 B̃_3(u)),   ω_j = ln(p_{k+j−2}⁻¹ p_{k+j−1}),
//! B̃_1 = (5 + 3u − 3u² + u³)/6,  B̃_2 = (1 + 3u + 3u² − 2u³)/6,  B̃_3 = u³/6
//! ```
//!
//! (B̃_j = Σ_{l≥j} b_l, the cumulative uniform cubic B-spline basis), and in closed form
//! (E_j = exp(ω_j B̃_j) commutes with ω_j) q′ = p (E1′E2E3 + E1E2′E3 + E1E2E3′), q″ likewise
//! with E_j″ = (ω_j B̃_j″ + ω_j² B̃_j′²) E_j; ω̇ = vec(q⁻¹q″) exactly.
//!
//! *Knots*: uniform, the m pieces dividing [t0, tm] equally (u = (t − b_k)/h, h = (tm − t0)/m):
//! the keyframe times set only the domain. *Continuity*: C² (the basis is C², the
//! construction preserves it). *Approximating*: it passes near, not through, the interior
//! keyframes; with the reflected phantoms it starts at q0 and ends at qm
//! (p_{−1} exp(ω_1) = q0 since B̃_1(0) + B̃_2(0) = 1 along one axis).

use glam::{DQuat, DVec3};

use super::{omega_of, rel_log, sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::quat::{conj, exp_pure, mul, pure, vector_part};

/// The Kim–Kim–Shin cumulative B-spline on a [`Track`].
#[derive(Clone, Debug, PartialEq)]
pub struct KimKimShin {
    breaks: Vec<f64>,
    /// p_{k−1} of each piece.
    base: Vec<DQuat>,
    /// ω_j = ln(p_{j−1}⁻¹ p_j) for j = 0..m+1 (entry j).
    omega: Vec<DVec3>,
}

/// B̃_1..B̃_3 at u (order 0, 1 or 2).
fn basis(u: f64, order: usize) -> [f64; 3] {
    match order {
        0 => [
            (5.0 + u * (3.0 + u * (-3.0 + u))) / 6.0,
            (1.0 + u * (3.0 + u * (3.0 - 2.0 * u))) / 6.0,
            u * u * u / 6.0,
        ],
        1 => [
            0.5 * (1.0 - u) * (1.0 - u),
            0.5 * (1.0 + 2.0 * u - 2.0 * u * u),
            0.5 * u * u,
        ],
        _ => [u - 1.0, 1.0 - 2.0 * u, u],
    }
}

/// q, q′, q″ (in u) of p E1 E2 E3 with E_j = exp(w_j B̃_j(u)) (the cumulative form, also
/// that of [`crate::sphere::cumulative`]).
pub(crate) fn cumulative_eval(p: DQuat, w: [DVec3; 3], b: [[f64; 3]; 3]) -> [DQuat; 3] {
    let mut e = [DQuat::IDENTITY; 3];
    let mut e1 = e;
    let mut e2 = e;
    for j in 0..3 {
        e[j] = exp_pure(w[j] * b[0][j]);
        e1[j] = mul(pure(w[j] * b[1][j]), e[j]);
        // ω² = −‖ω‖² for a pure ω.
        e2[j] =
            mul(pure(w[j] * b[2][j]), e[j]) + e[j] * (-w[j].length_squared() * b[1][j] * b[1][j]);
    }
    let prod = |x: DQuat, y: DQuat, z: DQuat| mul(p, mul(x, mul(y, z)));
    let q = prod(e[0], e[1], e[2]);
    let d1 = prod(e1[0], e[1], e[2]) + prod(e[0], e1[1], e[2]) + prod(e[0], e[1], e1[2]);
    let d2 = prod(e2[0], e[1], e[2])
        + prod(e[0], e2[1], e[2])
        + prod(e[0], e[1], e2[2])
        + (prod(e1[0], e1[1], e[2]) + prod(e1[0], e[1], e1[2]) + prod(e[0], e1[1], e1[2])) * 2.0;
    [q, d1, d2]
}

impl KimKimShin {
    /// The curve of `track`. Errors: [`CurveError::Antipodal`] (an ω_j undefined).
    pub fn new(track: &Track) -> Result<Self, CurveError> {
        let m = track.intervals();
        let omega = (0..=m as isize + 1)
            .map(|j| rel_log(track.key(j - 1), track.key(j), j - 1))
            .collect::<Result<_, _>>()?;
        let (t0, tm) = (track.times()[0], track.times()[m]);
        let h = (tm - t0) / m as f64;
        let mut breaks: Vec<f64> = (0..m).map(|k| t0 + k as f64 * h).collect();
        breaks.push(tm);
        Ok(Self {
            breaks,
            base: (0..m as isize).map(|k| track.key(k - 1)).collect(),
            omega,
        })
    }

    /// q, dq/dt, d²q/dt² on piece k at t.
    pub fn piece_eval2(&self, k: usize, t: f64) -> [DQuat; 3] {
        let h = self.breaks[k + 1] - self.breaks[k];
        let u = (t - self.breaks[k]) / h;
        let w = [self.omega[k], self.omega[k + 1], self.omega[k + 2]];
        let [q, d1, d2] = cumulative_eval(self.base[k], w, [basis(u, 0), basis(u, 1), basis(u, 2)]);
        [q, d1 * (1.0 / h), d2 * (1.0 / (h * h))]
    }
}

impl ArenaCurve for KimKimShin {
    fn id(&self) -> &'static str {
        "kim-kim-shin"
    }

    fn interpolates(&self) -> bool {
        false
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let [q, d, _] = self.piece_eval2(k, t);
        Ok((q, d))
    }

    fn piece_omega(&self, k: usize, t: f64) -> Result<DVec3, CurveError> {
        let [q, d, _] = self.piece_eval2(k, t);
        Ok(omega_of(q, d))
    }

    fn piece_omega_dot(&self, k: usize, t: f64) -> Result<DVec3, CurveError> {
        let [q, _, d2] = self.piece_eval2(k, t);
        Ok(vector_part(mul(conj(q), d2)))
    }
}

sphere_curve_of_pieces!(KimKimShin);
