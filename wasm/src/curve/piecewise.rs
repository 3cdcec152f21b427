//! A piecewise curve: a sequence of segments, each a [`BasisBezier`] on its own local
//! parameter t ∈ [0, 1], with a knot span Δ_i per segment (the global parameter runs
//! u ∈ [u_i, u_i + Δ_i] over segment i; d/du = (1/Δ_i) d/dt). Gamma-splines, Beta-splines,
//! joined λμ-B segments and the B-spline-like Liu–Tan / Xu–Wang curves all reduce to this one
//! representation, so evaluation, sampling and the joint analysis are written once.

use glam::DVec3;

use super::BasisBezier;
use crate::curve::ParamCurve3;

/// Segments with knot spans; `closed` when the last segment ends where the first begins.
#[derive(Clone, Debug)]
pub struct Piecewise {
    /// The segments, in order.
    pub segments: Vec<BasisBezier>,
    /// Knot span Δ_i > 0 of each segment (same length as `segments`).
    pub spans: Vec<f64>,
    /// Whether the curve is closed (a joint between the last and the first segment).
    pub closed: bool,
}

impl Piecewise {
    /// Segments with unit spans.
    pub fn uniform(segments: Vec<BasisBezier>, closed: bool) -> Self {
        let spans = vec![1.0; segments.len()];
        Self {
            segments,
            spans,
            closed,
        }
    }

    /// Number of segments.
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Whether there are no segments.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The joints as (incoming segment, outgoing segment) index pairs: i → i+1, and for a
    /// closed curve also last → first.
    pub fn joints(&self) -> Vec<(usize, usize)> {
        let n = self.segments.len();
        let mut j: Vec<(usize, usize)> = (1..n).map(|i| (i - 1, i)).collect();
        if self.closed && n > 1 {
            j.push((n - 1, 0));
        }
        j
    }

    /// Total length of the global parameter range, Σ Δ_i.
    pub fn total_span(&self) -> f64 {
        self.spans.iter().sum()
    }

    /// The segment and local t of global parameter s ∈ [0, 1] of the whole curve
    /// (uniform in segment index: s·len lands in segment ⌊s·len⌋).
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.segments.len().max(1);
        let x = (s.clamp(0.0, 1.0)) * n as f64;
        let i = (x.floor() as usize).min(n - 1);
        (i, x - i as f64)
    }

    /// The `order`-th derivative of segment `i` at local t with respect to the *global*
    /// parameter u (divided by Δ_i^order).
    pub fn eval_global(&self, i: usize, t: f64, order: usize) -> DVec3 {
        let d = self.segments[i].eval(t, order);
        d / self.spans[i].powi(order as i32)
    }
}
