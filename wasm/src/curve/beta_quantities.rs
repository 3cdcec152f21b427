//! The Beta-spline's own quantities (thesis 2.2.2, MATH.md "Beta-spline with β1, β2, λ, μ"):
//! per joint its γ̃ (= g), k, the point E and the residuals of the three Beta-constraints,
//! and the labelling that relates our indices to the thesis's.
//!
//! *Labelling* (our indices, 0-based, mod N when closed; [`super::beta_spline`](mod@super::beta_spline)): segment j
//! reads d_j..d_{j+3} and its inner points P_{3j+1}, P_{3j+2} lie on the edge d_{j+1} d_{j+2}.
//! Joint i is where segment i ends and segment i + 1 (mod N) begins, at P_{3i+3}, next to the
//! vertex d_{i+2}; `joints[i]` (β1, β2) belongs to it. The thesis indexes the joint by the
//! segment that *begins* there: its γ̃_{i+1}, β_{1,i+1}, β_{2,i+1} are our joint i (step (3) of
//! 2.2.2: P_{3i} uses β_{1,i}). So **our joint i = the thesis's joint i + 1** (mod N closed),
//! and segment j and the edge E_{j+1}E_{j+2} = d_{j+1}d_{j+2} have the same index in both.
//!
//! *E*: at joint i the lines of the two inner legs, P_{3i+1}P_{3i+2} and P_{3i+5}P_{3i+4}, meet at
//! E = P_{3i+2} + β1² γ̃ (P_{3i+2} − P_{3i+1}) (figure 2-12), which is the polygon vertex
//! d_{i+2}: the construction divides the edges so (tested).
//!
//! *Residuals* of the constraints at joint i, S0 = segment i, S1 = segment i + 1, absolute and
//! relative to the sum of the magnitudes of their terms:
//! |S1(0) − S0(1)|, |S1′(0) − β1 S0′(1)|, |S1″(0) − β2 S0′(1) − β1² S0″(1)|.

use glam::DVec3;

use super::beta_spline::{BetaJoint, BetaSpline};
use super::ParamCurve3;

/// A residual in the curve's units and relative to the size of what it compares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AbsoluteResidual {
    /// The norm of the difference.
    pub value: f64,
    /// `value` / (sum of the norms of the terms compared); 0 when both vanish.
    pub relative: f64,
}

impl AbsoluteResidual {
    /// |a − b| and its size relative to `scale`.
    pub fn of(a: DVec3, b: DVec3, scale: f64) -> Self {
        let value = (a - b).length();
        let relative = if scale > 0.0 {
            value / scale
        } else if value == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        Self { value, relative }
    }
}

/// Where a segment of a Beta-spline comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BetaSegmentLabel {
    /// The segment j.
    pub segment: usize,
    /// The polygon points it reads, d_j..d_{j+3} (indices mod N when closed).
    pub polygon: [usize; 4],
    /// The edge d_{j+1} d_{j+2} its inner Bézier points lie on.
    pub edge: [usize; 2],
}

/// The quantities of one joint (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BetaJointQuantities {
    /// Our joint index i.
    pub joint: usize,
    /// The thesis's index of the same joint, i + 1 (mod N when closed).
    pub thesis_index: usize,
    /// The incoming segment i.
    pub incoming: usize,
    /// The outgoing segment i + 1 (mod N).
    pub outgoing: usize,
    /// The polygon vertex d_{i+2} (mod N) the joint is next to.
    pub vertex: usize,
    /// β1, β2 of the joint.
    pub beta: BetaJoint,
    /// μ of the incoming segment.
    pub mu_in: f64,
    /// λ of the outgoing segment.
    pub lambda_out: f64,
    /// γ̃ = g of the joint.
    pub gamma_tilde: f64,
    /// k of the joint.
    pub k: f64,
    /// The joint point P_{3i+3}.
    pub point: DVec3,
    /// E = P_{3i+2} + β1² γ̃ (P_{3i+2} − P_{3i+1}).
    pub e: DVec3,
    /// Residuals of the three Beta-constraints (position, first, second derivative).
    pub constraints: [AbsoluteResidual; 3],
}

impl BetaSpline {
    /// Segment j's polygon points and edge (module doc), for a polygon of `points` points.
    pub fn segment_labels(&self, points: usize) -> Vec<BetaSegmentLabel> {
        let m = points.max(1);
        (0..self.bases.len())
            .map(|j| BetaSegmentLabel {
                segment: j,
                polygon: [j % m, (j + 1) % m, (j + 2) % m, (j + 3) % m],
                edge: [(j + 1) % m, (j + 2) % m],
            })
            .collect()
    }

    /// The quantities of every joint, in the order of `joints` (the construction's input),
    /// for a polygon of `points` points.
    pub fn joint_quantities(
        &self,
        joints: &[BetaJoint],
        points: usize,
    ) -> Vec<BetaJointQuantities> {
        let n = self.bases.len();
        let pw = self.piecewise();
        let m = points.max(1);
        joints
            .iter()
            .enumerate()
            .map(|(i, bj)| {
                let out = (i + 1) % n;
                let (s0, s1) = (&pw.segments[i], &pw.segments[out]);
                let (b1, b2) = (bj.beta1, bj.beta2);
                let (v0, a0, v1, a1) = (s0.d1(1.0), s0.d2(1.0), s1.d1(0.0), s1.d2(0.0));
                let (p0, p1) = (s0.point(1.0), s1.point(0.0));
                let first = AbsoluteResidual::of(v1, b1 * v0, v1.length() + b1 * v0.length());
                let target = b2 * v0 + b1 * b1 * a0;
                let second = AbsoluteResidual::of(
                    a1,
                    target,
                    a1.length() + (b2 * v0).length() + (b1 * b1 * a0).length(),
                );
                let position = AbsoluteResidual::of(p1, p0, p0.length() + p1.length());
                let (q1, q2) = (self.points[3 * i + 1], self.points[3 * i + 2]);
                BetaJointQuantities {
                    joint: i,
                    thesis_index: if self.closed { (i + 1) % n } else { i + 1 },
                    incoming: i,
                    outgoing: out,
                    vertex: (i + 2) % m,
                    beta: *bj,
                    mu_in: self.bases[i].mu,
                    lambda_out: self.bases[out].lambda,
                    gamma_tilde: self.g[i],
                    k: self.k[i],
                    point: self.points[3 * i + 3],
                    e: q2 + b1 * b1 * self.g[i] * (q2 - q1),
                    constraints: [position, first, second],
                }
            })
            .collect()
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::LambdaMu;

    #[test]
    fn e_is_the_polygon_vertex_and_the_constraints_hold() {
        let d: Vec<DVec3> = (0..6)
            .map(|i| {
                let a = i as f64 * 1.05;
                DVec3::new(3.0 * a.cos(), 2.0 * a.sin(), 0.4 * i as f64)
            })
            .collect();
        let joints: Vec<BetaJoint> = (0..6)
            .map(|i| BetaJoint {
                beta1: 0.6 + 0.3 * i as f64,
                beta2: 2.0 - i as f64,
            })
            .collect();
        let bases: Vec<LambdaMu> = (0..6)
            .map(|i| LambdaMu::new(0.5 - 0.4 * i as f64, -0.2 * i as f64))
            .collect();
        for closed in [true, false] {
            let (joints, bases) = if closed {
                (&joints[..], &bases[..])
            } else {
                (&joints[..2], &bases[..3])
            };
            let s = BetaSpline::new(&d, joints, bases, closed).unwrap();
            for q in s.joint_quantities(joints, d.len()) {
                assert!((q.e - d[q.vertex]).length() < 1e-12, "{q:?}");
                assert!(q.constraints.iter().all(|r| r.relative < 1e-13), "{q:?}");
            }
            let labels = s.segment_labels(d.len());
            assert_eq!(labels[0].edge, [1, 2]);
        }
    }
}
