//! What the viewer draws besides the curve: great-circle arcs (control polygons and nets) and
//! the reference grid, each adaptively sampled by [`super::sampling`] into segment buffers.

use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

use super::projection::Projection;
use super::quat::from_wxyz;
use super::sampling::{sample_line, LineStats, Projector};
use super::slerp::GreatArc;
use super::SphereCurve;
use crate::display::push_segment;
use crate::error::CurveError;

/// Initial samples of one arc of a control polygon or net.
pub const ARC_SAMPLES: usize = 24;
/// Initial samples of one reference great circle.
pub const CIRCLE_SAMPLES: usize = 96;
/// Segments of one circle of the w = 0 wireframe sphere (each 2π/216 ≈ 0.029 long: shorter
/// than the default chord, like every other drawn line).
pub const WIREFRAME_SEGMENTS: usize = 216;

/// A great-circle arc as a curve on [0, 1] (for control polygons and nets).
struct Arc(GreatArc);

impl SphereCurve for Arc {
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.0.point(t))
    }
    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        Ok(self.0.tangent(t))
    }
}

/// The great circle cos θ e_a + sin θ e_b (θ ∈ [0, 2π]) of a coordinate plane of R⁴.
struct PlaneCircle {
    a: usize,
    b: usize,
}

impl SphereCurve for PlaneCircle {
    fn domain(&self) -> (f64, f64) {
        (0.0, TAU)
    }
    fn point(&self, t: f64) -> Result<DQuat, CurveError> {
        let mut c = [0.0; 4];
        c[self.a] = t.cos();
        c[self.b] = t.sin();
        Ok(from_wxyz(c))
    }
    fn derivative(&self, t: f64) -> Result<DQuat, CurveError> {
        let mut c = [0.0; 4];
        c[self.a] = -t.sin();
        c[self.b] = t.cos();
        Ok(from_wxyz(c))
    }
}

/// Appends the great arcs between consecutive unit `points` in segment layout; antipodal
/// neighbours are an `antipodal` error naming `what` and `index` (or, for `None`, the arc's
/// own index).
pub fn arcs(
    points: &[DQuat],
    what: &'static str,
    index: Option<usize>,
    projector: &Projector,
    out: &mut Vec<f32>,
    stats: &mut LineStats,
) -> Result<(), CurveError> {
    for (i, w) in points.windows(2).enumerate() {
        let arc = Arc(GreatArc::new_unit(w[0], w[1], what, index.unwrap_or(i))?);
        sample_line(&arc, ARC_SAMPLES, None, projector, out, stats)?;
    }
    Ok(())
}

/// Writes the reference grid into `out` (cleared first): for the w = 0 view the unit sphere S²
/// of R³ (where the thesis's data lie) as latitude circles every 30° and meridians every 30°;
/// for the stereographic projections the six great circles of the coordinate planes of R⁴,
/// rotated and projected — without rotation, those through the pole are the three axes and
/// the others the unit circles of the coordinate planes of R³.
pub fn reference_grid(projector: &Projector, out: &mut Vec<f32>) -> Result<(), CurveError> {
    out.clear();
    if projector.projection == Projection::DropFourth {
        let step = TAU / WIREFRAME_SEGMENTS as f64;
        for lat in [-60.0f64, -30.0, 0.0, 30.0, 60.0] {
            let (s, c) = lat.to_radians().sin_cos();
            for k in 0..WIREFRAME_SEGMENTS {
                let (a, b) = (k as f64 * step, (k + 1) as f64 * step);
                let p = |u: f64| DVec3::new(c * u.cos(), s, c * u.sin());
                push_segment(out, p(a), p(b));
            }
        }
        for m in 0..6 {
            let phi = m as f64 * TAU / 12.0;
            let (sp, cp) = phi.sin_cos();
            for k in 0..WIREFRAME_SEGMENTS {
                let (a, b) = (k as f64 * step, (k + 1) as f64 * step);
                let p = |u: f64| DVec3::new(cp * u.cos(), u.sin(), sp * u.cos());
                push_segment(out, p(a), p(b));
            }
        }
        return Ok(());
    }
    let mut stats = LineStats::default();
    for (a, b) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
        let c = PlaneCircle { a, b };
        sample_line(&c, CIRCLE_SAMPLES, None, projector, out, &mut stats)?;
    }
    Ok(())
}
