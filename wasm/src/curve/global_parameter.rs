//! The global parameter of a [`Piecewise`] curve: segment i spans [u_i, u_i + Δ_i] with
//! knots u_0 = 0, u_{i+1} = u_i + Δ_i (2.1.2: p̃(u) = P_i((u − u_i)/Δ_i); the Gamma-spline has
//! its spacings Δ, every other spline unit spans, so there u_i = i), and d/du = (1/Δ_i) d/dt.
//!
//! *Convention at a joint*: u = u_i (0 < i < segment count) belongs to the outgoing segment i
//! at its t = 0 (right-continuous); u = u_end belongs to the last segment at t = 1. At a joint
//! that is G² but not C², r′ and r″ in u jump there, while the point, the curvature vector and
//! the torsion (invariant under reparametrization) do not.

use super::Piecewise;
use crate::error::CurveError;

impl Piecewise {
    /// The knots u_0 = 0, u_{i+1} = u_i + Δ_i (one more than the segments).
    pub fn knots(&self) -> Vec<f64> {
        let mut u = Vec::with_capacity(self.spans.len() + 1);
        u.push(0.0);
        for d in &self.spans {
            u.push(u.last().copied().unwrap_or(0.0) + d);
        }
        u
    }

    /// The segment i and local t = (u − u_i)/Δ_i of each global parameter u (module doc for
    /// the joints). Every u must be finite and lie in [0, u_end].
    pub fn locate_global(&self, us: &[f64]) -> Result<Vec<(usize, f64)>, CurveError> {
        let knots = self.knots();
        let end = knots.last().copied().unwrap_or(0.0);
        let last = self.segments.len().saturating_sub(1);
        us.iter()
            .enumerate()
            .map(|(index, &u)| {
                if !u.is_finite() {
                    return Err(CurveError::NotFinite {
                        what: "global parameter values u",
                        index,
                    });
                }
                if !(0.0..=end).contains(&u) || self.segments.is_empty() {
                    return Err(CurveError::ParamOutOfRange {
                        param: "u".into(),
                        value: u,
                        min: 0.0,
                        max: end,
                    });
                }
                // The last knot u_i ≤ u, among u_0..u_last.
                let i = knots[1..=last].partition_point(|k| *k <= u);
                let t = ((u - knots[i]) / self.spans[i]).clamp(0.0, 1.0);
                Ok((i, t))
            })
            .collect()
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::LambdaMu;
    use crate::curve::BasisBezier;
    use glam::DVec3;

    #[test]
    fn knots_and_locations() {
        let seg = BasisBezier::new(LambdaMu::new(0.0, 0.0), &[DVec3::ZERO; 4]);
        let c = Piecewise {
            segments: vec![seg.clone(), seg.clone(), seg],
            spans: vec![1.0, 2.0, 0.5],
            closed: false,
        };
        assert_eq!(c.knots(), vec![0.0, 1.0, 3.0, 3.5]);
        let at = c.locate_global(&[0.0, 0.5, 1.0, 2.0, 3.0, 3.5]).unwrap();
        assert_eq!(
            at,
            vec![(0, 0.0), (0, 0.5), (1, 0.0), (1, 0.5), (2, 0.0), (2, 1.0)]
        );
        assert_eq!(
            c.locate_global(&[3.6]).unwrap_err().code(),
            "param-out-of-range"
        );
        assert_eq!(
            c.locate_global(&[f64::NAN]).unwrap_err().code(),
            "not-finite"
        );
    }
}
