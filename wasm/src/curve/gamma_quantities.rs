//! The Gamma-spline's own quantities (thesis 2.1.2; MATH.md "Gamma-spline with λ, μ (2.1)"):
//! the knots, and per joint its shape parameter r read back from the constructed Bézier points
//! on both edges at the joint's vertex, and the C¹ ratio a1 : a2 of eq. 2-1.
//!
//! Joint i (where segment i ends and segment j = i + 1 begins, next to the vertex d_{i+2};
//! [`super::gamma_spline`](mod@super::gamma_spline)) has the edges d_{j} d_{j+1} (segment j − 1's inner points) and
//! d_{j+1} d_{j+2} (segment j's), divided in the ratios r_{j−1}Δ_{j−2} : Δ_{j−1} : r_jΔ_j and
//! r_jΔ_{j−1} : Δ_j : r_{j+1}Δ_{j+1}. So r_j is measured on either side:
//!
//! ```text
//! r (incoming edge) = |b_{3j−1} d_{j+1}| / |b_{3j−2} b_{3j−1}| · Δ_{j−1}/Δ_j
//! r (outgoing edge) = |d_{j+1} b_{3j+1}| / |b_{3j+1} b_{3j+2}| · Δ_j/Δ_{j−1}
//! ```
//!
//! and the joint b_{3j} divides b_{3j−1} b_{3j+1} in the ratio of eq. 2-1,
//! a1 : a2 = |b_{3j} − b_{3j−1}| : |b_{3j+1} − b_{3j}| = (3 + λ_j)Δ_{j−1} : (3 + μ_{j−1})Δ_j.
//! Lengths that vanish make a measured ratio NaN.

use super::gamma_spline::GammaSpline;

/// The quantities of one joint of a Gamma-spline (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GammaJointQuantities {
    /// The joint index i (between segments i and i + 1, mod N when closed).
    pub joint: usize,
    /// The polygon vertex d_{i+2} (mod N) the joint is next to.
    pub vertex: usize,
    /// r as given.
    pub r: f64,
    /// r measured on the incoming segment's edge.
    pub r_incoming_edge: f64,
    /// r measured on the outgoing segment's edge.
    pub r_outgoing_edge: f64,
    /// a1/a2 by eq. 2-1: (3 + λ_j)Δ_{j−1} / ((3 + μ_{j−1})Δ_j).
    pub c1_ratio: f64,
    /// a1/a2 measured on the Bézier points.
    pub c1_ratio_measured: f64,
}

impl GammaSpline {
    /// The quantities of every joint, for the polygon `d` and the r it was built with.
    pub fn joint_quantities(&self, d: &[glam::DVec3], r: &[f64]) -> Vec<GammaJointQuantities> {
        let n = self.bases.len();
        let m = d.len().max(1);
        let b = &self.points;
        let dist = |a: glam::DVec3, c: glam::DVec3| (c - a).length();
        r.iter()
            .enumerate()
            .map(|(i, &ri)| {
                let j = (i + 1) % n;
                let (din, dout) = (self.spans[i], self.spans[j]);
                let vertex = d[(i + 2) % m];
                let (bm2, bm1) = (b[3 * i + 1], b[3 * i + 2]);
                let (b0, bp1, bp2) = (b[3 * j], b[3 * j + 1], b[3 * j + 2]);
                let (lam, mu) = (self.bases[j].lambda, self.bases[i].mu);
                GammaJointQuantities {
                    joint: i,
                    vertex: (i + 2) % m,
                    r: ri,
                    r_incoming_edge: dist(bm1, vertex) / dist(bm2, bm1) * din / dout,
                    r_outgoing_edge: dist(vertex, bp1) / dist(bp1, bp2) * dout / din,
                    c1_ratio: (3.0 + lam) * din / ((3.0 + mu) * dout),
                    c1_ratio_measured: dist(bm1, b0) / dist(b0, bp1),
                }
            })
            .collect()
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::basis::LambdaMu;
    use glam::DVec3;

    #[test]
    fn measured_ratios_are_the_given_ones() {
        let d: Vec<DVec3> = (0..7)
            .map(|i| {
                let a = i as f64 * 0.9;
                DVec3::new(3.0 * a.cos(), 2.0 * a.sin(), 0.3 * i as f64)
            })
            .collect();
        let bases: Vec<LambdaMu> = (0..4)
            .map(|i| LambdaMu::new(0.5 - 0.7 * i as f64, 0.2 * i as f64))
            .collect();
        let spans = [1.0, 2.0, 0.5, 1.5];
        let r = [0.7, 1.3, 2.0];
        let s = GammaSpline::open(&d, &spans, &r, &bases).unwrap();
        for q in s.joint_quantities(&d, &r) {
            for v in [q.r_incoming_edge, q.r_outgoing_edge] {
                assert!((v - q.r).abs() < 1e-13 * q.r, "{q:?}");
            }
            assert!(
                (q.c1_ratio - q.c1_ratio_measured).abs() < 1e-13 * q.c1_ratio,
                "{q:?}"
            );
        }
    }
}
