//! Shoemake's squad, "spherical and quadrangle" (Shoemake 1987, "Quaternion calculus and
//! fast animation", SIGGRAPH course notes; Dam, Koch, Lillholm 1998, "Quaternions,
//! interpolation and animation", §6.2), with its standard intermediate points:
//!
//! ```text
//! s_i = q_i exp(−(ln(q_i⁻¹q_{i+1}) + ln(q_i⁻¹q_{i−1}))/4),
//! q(t) = Squad(q_i, q_{i+1}, s_i, s_{i+1}; h)
//!      = Slerp(Slerp(q_i, q_{i+1}, h), Slerp(s_i, s_{i+1}, h), 2h(1 − h)),  h = (t − t_i)/Δ_i,
//! ```
//!
//! with the phantom keyframes of [`super`] at the ends (which give s_0 = q_0, s_m = q_m).
//! q′ by the chain rule through the moving slerps ([`GreatArc::moving`]).
//!
//! Interpolates every keyframe. Continuity: at q_i both sides have the local tangent
//! q_i (ln(q_i⁻¹q_{i+1}) − ln(q_i⁻¹q_{i−1}))/2, so squad is C¹ in h — C¹ in t with uniform
//! times, only G¹ with non-uniform ones (the s_i ignore the times); never C².

use glam::DQuat;

use super::{rel_log, sphere_curve_of_pieces, ArenaCurve, Track};
use crate::error::CurveError;
use crate::sphere::quat::{exp_pure, mul};
use crate::sphere::slerp::GreatArc;

/// Squad on a [`Track`].
#[derive(Clone, Debug, PartialEq)]
pub struct Squad {
    breaks: Vec<f64>,
    arcs: Vec<GreatArc>,
    inner: Vec<GreatArc>,
}

impl Squad {
    /// Squad through `track`'s keyframes. Errors: [`CurveError::Antipodal`] where an arc
    /// of the construction is antipodal.
    pub fn new(track: &Track) -> Result<Self, CurveError> {
        let m = track.intervals();
        let mut s = Vec::with_capacity(m + 1);
        for i in 0..=m as isize {
            let qi = track.key(i);
            let l = rel_log(qi, track.key(i + 1), i)? + rel_log(qi, track.key(i - 1), i - 1)?;
            s.push(mul(qi, exp_pure(l * -0.25)));
        }
        let q = track.keys();
        let arc = |a, b, i| GreatArc::new_unit(a, b, "arena keyframes (squad)", i);
        Ok(Self {
            breaks: track.times().to_vec(),
            arcs: (0..m)
                .map(|i| arc(q[i], q[i + 1], i))
                .collect::<Result<_, _>>()?,
            inner: (0..m)
                .map(|i| arc(s[i], s[i + 1], i))
                .collect::<Result<_, _>>()?,
        })
    }
}

impl ArenaCurve for Squad {
    fn id(&self) -> &'static str {
        "squad"
    }

    fn interpolates(&self) -> bool {
        true
    }

    fn breaks(&self) -> &[f64] {
        &self.breaks
    }

    fn piece_eval(&self, k: usize, t: f64) -> Result<(DQuat, DQuat), CurveError> {
        let span = self.breaks[k + 1] - self.breaks[k];
        let h = (t - self.breaks[k]) / span;
        let (a, s) = (&self.arcs[k], &self.inner[k]);
        let (pa, da, ps, ds) = (a.point(h), a.tangent(h), s.point(h), s.tangent(h));
        let outer = GreatArc::new_unit(pa, ps, "arena keyframes (squad)", k)?;
        let (q, d) = outer.moving(2.0 * h * (1.0 - h), da, ds, 2.0 - 4.0 * h);
        Ok((q, d * (1.0 / span)))
    }
}

sphere_curve_of_pieces!(Squad);
