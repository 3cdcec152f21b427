//! The Barry–Goldman pyramid of slerps (Barry, Goldman 1988, "A recursive evaluation
//! algorithm for a class of Catmull–Rom splines", SIGGRAPH '88, with slerp in place of the
//! affine combination; Geier, `splines` documentation, "Barry–Goldman algorithm" on S³):
//! on [t_i, t_{i+1}] with P_j = q_{i−1+j} and s_j = t_{i−1+j} (j = 0..3, phantom keyframes and
//! times at the ends, [`super`]),
//!
//! ```text
//! A_j = Slerp(P_{j−1}, P_j, (t − s_{j−1})/(s_j − s_{j−1})),          j = 1, 2, 3,
//! B_j = Slerp(A_j, A_{j+1}, (t − s_{j−1})/(s_{j+1} − s_{j−1})),      j = 1, 2,
//! q(t) = Slerp(B_1, B_2, (t − s_1)/(s_2 − s_1)),
//! ```
//!
//! q′ by the chain rule through every level ([`GreatArc::moving`]).
//!
//! This is the *non-uniform* Catmull–Rom of the keyframe times, and **a different curve**
//! from [`super::hermite::CatmullRom`]: its tangent at q_i weights the two chords by the
//! times (in R³ it is (Δ_i/(Δ_{i−1}+Δ_i)) a_i/Δ_{i−1} + (Δ_{i−1}/(Δ_{i−1}+Δ_i)) b_i/Δ_i, per
//! unit time), and on S³ even with uniform times its pyramid of slerps differs from the
//! Bézier form. Interpolates every keyframe; C¹ (both pieces meeting at q_i share the
//! pyramid's tangent there), not C².

use glam::DQuat;

use super::{sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::slerp::GreatArc;

const WHAT: &str = "arena keyframes (Barry–Goldman pyramid)";

/// The Barry–Goldman spline on a [`Track`].
#[derive(Clone, Debug, PartialEq)]
pub struct BarryGoldman {
    breaks: Vec<f64>,
    /// t_{−1}..t_{m+1}.
    times: Vec<f64>,
    /// The arcs q_{j−1} → q_j for j = 0..m+1 (entry j).
    arcs: Vec<GreatArc>,
}

impl BarryGoldman {
    /// The spline through `track`. Errors: [`CurveError::Antipodal`].
    pub fn new(track: &Track) -> Result<Self, CurveError> {
        let m = track.intervals() as isize;
        let arcs = (0..=m + 1)
            .map(|j| {
                GreatArc::new_unit(track.key(j - 1), track.key(j), WHAT, j.max(1) as usize - 1)
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            breaks: track.times().to_vec(),
            times: (-1..=m + 1).map(|j| track.time(j)).collect(),
            arcs,
        })
    }
}

impl ArenaCurve for BarryGoldman {
    fn id(&self) -> &'static str {
        "barry-goldman"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        // s_j = times[k + j] (times[0] = t_{−1}); A_j runs along arcs[k + j − 1], from
        // q_{k+j−2} to q_{k+j−1} (arcs[x] is q_{x−1} → q_x).
        let s = |j: usize| self.times[k + j];
        let mut a = [(DQuat::IDENTITY, DQuat::IDENTITY); 3];
        for j in 1..=3 {
            let span = s(j) - s(j - 1);
            let u = (t - s(j - 1)) / span;
            let arc = &self.arcs[k + j - 1];
            a[j - 1] = (arc.point(u), arc.tangent(u) * (1.0 / span));
        }
        let mut b = [(DQuat::IDENTITY, DQuat::IDENTITY); 2];
        for j in 1..=2 {
            let span = s(j + 1) - s(j - 1);
            let (p, dp) = a[j - 1];
            let (q, dq) = a[j];
            b[j - 1] = GreatArc::new_unit(p, q, WHAT, k)?.moving(
                (t - s(j - 1)) / span,
                dp,
                dq,
                1.0 / span,
            );
        }
        let span = s(2) - s(1);
        let top = GreatArc::new_unit(b[0].0, b[1].0, WHAT, k)?;
        Ok(top.moving((t - s(1)) / span, b[0].1, b[1].1, 1.0 / span))
    }
}

sphere_curve_of_pieces!(BarryGoldman);
