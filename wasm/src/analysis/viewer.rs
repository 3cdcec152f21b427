//! The R³ viewer's sampler of one curve of a registry family, allocation-free in steady
//! state (the R³ analogue of [`crate::sphere::viewer`]): its inputs (control polygon, global /
//! per-segment / per-joint shape parameters) and outputs (curve polyline, control polygon,
//! segment control nets, curvature comb, κ, τ and arc length per sample, joint analysis,
//! basis plot) live in buffers that are reused — they grow only when the sample or segment
//! count grows; building the curve itself allocates its segments' shared bases, and the
//! chapter-2 splines their construction — and that the facade (`js::sampler::Sampler`) hands
//! to JS as typed-array views.
//!
//! Everything computed comes from the core: the curve from the registry entry's
//! construction ([`FamilySpec::build`]), the samples with κ, τ and polyline length from
//! [`super::sample_segment`] (segment by segment: `analysis::viewer_local` resamples only
//! what an edit touches), the lean path's points from each basis's kernel
//! ([`crate::curve::BasisBezier::sample_points`]), the joints from the residuals of
//! [`super::continuity::joint_continuity`].
//!
//! Line outputs are in the segment layout three.js's `LineSegmentsGeometry` (used by `Line2`)
//! reads: start xyz, end xyz per line segment, f32 ([`crate::display::push_segment`]).

use glam::DVec3;

pub use super::viewer_local::LocalState;
use crate::curve::Piecewise;
use crate::display::f32s;
use crate::error::CurveError;
use crate::registry::{self, FamilySpec, Inputs, Scope};

/// Largest number of samples per segment.
pub const MAX_SAMPLES: usize = 100_000;
/// Largest number of samples over the whole curve.
pub const MAX_TOTAL_SAMPLES: usize = 400_000;
/// Largest number of basis-plot samples.
pub const MAX_PLOT_SAMPLES: usize = 4_096;
/// Largest number of parameters of one scope per segment or joint.
pub const MAX_SCOPED: usize = 4;
/// Global parameter slots.
pub const MAX_GLOBAL: usize = 16;
/// Input capacity (points) before the first growth; inputs grow with the polygon, up to
/// the registry's `MAX_POINTS`, and never shrink.
const INITIAL_POINTS: usize = 64;
/// f64 values per joint in the joint output (see `ViewSampler::joints`).
pub const JOINT_STRIDE: usize = 11;

/// `v` as a count in `min..=max`, else [`CurveError::CountOutOfRange`] naming `what`.
pub fn check_count(
    what: &'static str,
    v: u32,
    min: usize,
    max: usize,
) -> Result<usize, CurveError> {
    if (v as usize) < min || v as usize > max {
        Err(CurveError::CountOutOfRange {
            what,
            value: v as i64,
            min,
            max,
        })
    } else {
        Ok(v as usize)
    }
}

/// Samples one curve of a registry family into reusable buffers (see the module doc).
pub struct ViewSampler {
    pub(crate) family: &'static FamilySpec,
    pub(crate) degree: usize,
    pub(crate) closed: bool,
    pub(crate) point_count: usize,
    pub(crate) segments: usize,
    pub(crate) counts: [usize; 3],
    pub(crate) points_in: Vec<f64>,
    pub(crate) global_in: [f64; MAX_GLOBAL],
    pub(crate) segment_in: Vec<f64>,
    pub(crate) joint_in: Vec<f64>,
    pub(crate) scratch: Vec<DVec3>,
    pub(crate) curve: Piecewise,
    /// The sampled points: f64 xyz, segment after segment.
    pub(crate) samples: Vec<f64>,
    pub(crate) line: Vec<f32>,
    pub(crate) polygon: Vec<f32>,
    pub(crate) net: Vec<f32>,
    pub(crate) comb: Vec<f32>,
    pub(crate) curvature: Vec<f32>,
    pub(crate) torsion: Vec<f32>,
    pub(crate) arclen: Vec<f32>,
    /// [`JOINT_STRIDE`] f64 per joint (see [`ViewSampler::analyse_joints`]).
    pub(crate) joints: Vec<f64>,
    pub(crate) basis_plot: Vec<f32>,
    pub(crate) max_curvature: f64,
    pub(crate) undefined_curvature: usize,
    pub(crate) warning_count: usize,
    /// What the local updates need (`analysis::viewer_local`): the build the buffers show,
    /// its parameters, per-segment summaries and the ranges the last update rewrote.
    pub(crate) local: LocalState,
}

impl Default for ViewSampler {
    fn default() -> Self {
        Self::new()
    }
}

impl ViewSampler {
    /// A sampler on the default family (the registry's first, at its default degree, its
    /// default number of control points at the origin, every parameter 0).
    pub fn new() -> ViewSampler {
        let family = &registry::FAMILIES[0];
        let degree = family.default_degree;
        let mut s = ViewSampler {
            family,
            degree,
            closed: false,
            point_count: family.control_points(degree),
            segments: 1,
            counts: [0; 3],
            points_in: vec![0.0; 3 * INITIAL_POINTS],
            global_in: [0.0; MAX_GLOBAL],
            segment_in: vec![0.0; MAX_SCOPED * INITIAL_POINTS],
            joint_in: vec![0.0; MAX_SCOPED * INITIAL_POINTS],
            scratch: Vec::with_capacity(INITIAL_POINTS),
            curve: Piecewise::uniform(Vec::new(), false),
            samples: Vec::new(),
            line: Vec::new(),
            polygon: Vec::new(),
            net: Vec::new(),
            comb: Vec::new(),
            curvature: Vec::new(),
            torsion: Vec::new(),
            arclen: Vec::new(),
            joints: Vec::new(),
            basis_plot: Vec::new(),
            max_curvature: 0.0,
            undefined_curvature: 0,
            warning_count: 0,
            local: LocalState::default(),
        };
        s.set_counts();
        s
    }

    fn set_counts(&mut self) {
        let n = self.degree;
        self.counts = [Scope::Global, Scope::Segment, Scope::Joint]
            .map(|scope| self.family.scoped(n, scope).len());
    }

    /// Chooses the family and degree, and its default number of control points (change it
    /// with [`ViewSampler::set_topology`]). The inputs keep their values.
    pub fn set_family(&mut self, id: &str, degree: i64) -> Result<(), CurveError> {
        let spec = registry::family(id)?;
        let n = spec.check_degree(degree)?;
        self.family = spec;
        self.degree = n;
        self.local.layout = None;
        self.set_counts();
        self.closed = false;
        self.point_count = spec.control_points(n);
        self.segments = spec.segments(n, self.point_count, false)?;
        Ok(())
    }

    /// Sets the number of control points and whether the polygon is closed; returns the
    /// number of segments. The inputs grow (their values kept, their pointers changed).
    pub fn set_topology(&mut self, points: usize, closed: bool) -> Result<usize, CurveError> {
        let segments = self.family.segments(self.degree, points, closed)?;
        if self.points_in.len() < 3 * points {
            self.points_in.resize(3 * points, 0.0);
        }
        if self.segment_in.len() < MAX_SCOPED * points {
            self.segment_in.resize(MAX_SCOPED * points, 0.0);
            self.joint_in.resize(MAX_SCOPED * points, 0.0);
        }
        self.point_count = points;
        self.closed = closed;
        self.segments = segments;
        self.local.layout = None;
        Ok(segments)
    }

    /// Number of control points of the current polygon.
    pub fn point_count(&self) -> usize {
        self.point_count
    }

    /// Number of segments of the current polygon.
    pub fn segment_count(&self) -> usize {
        self.segments
    }

    /// Number of joints of the current polygon.
    pub fn joint_count(&self) -> usize {
        self.family.joints(self.segments, self.closed)
    }

    /// Numbers of global, per-segment and per-joint parameters.
    pub fn param_counts(&self) -> [usize; 3] {
        self.counts
    }

    /// The number of functions of the plotted basis (0 before the first build).
    pub fn basis_functions(&self) -> usize {
        self.curve
            .segments
            .first()
            .map(|s| s.basis().count())
            .unwrap_or(0)
    }

    /// `samples` per segment, checked: 2..=`max` each, at most [`MAX_TOTAL_SAMPLES`] in all.
    fn per_segment(&self, samples: u32, max: usize) -> Result<usize, CurveError> {
        let per = check_count("samples", samples, 2, max)?;
        if per * self.segments > MAX_TOTAL_SAMPLES {
            return Err(CurveError::CountOutOfRange {
                what: "samples in all segments",
                value: (per * self.segments) as i64,
                min: 2,
                max: MAX_TOTAL_SAMPLES,
            });
        }
        Ok(per)
    }

    /// The current inputs as the registry reads them.
    pub fn inputs(&self) -> Inputs<'_> {
        let [kg, ks, kj] = self.counts;
        let joints = self.family.joints(self.segments, self.closed);
        Inputs {
            degree: self.degree,
            points: &self.scratch[..self.point_count],
            closed: self.closed,
            global: &self.global_in[..kg],
            segment: &self.segment_in[..ks * self.segments],
            joint: &self.joint_in[..kj * joints],
        }
    }

    /// Reads the polygon from the input buffer and builds the curve — a B-spline-like
    /// family's edited segments alone, in place (`build_locally`), else every segment into
    /// the reused spare piecewise curve, which becomes the current one on success (the
    /// previous build is kept for the local update's comparison, and a refused input leaves
    /// the current curve as it was); counts the parameters outside their non-negativity range.
    pub fn rebuild(&mut self) -> Result<(), CurveError> {
        self.scratch.clear();
        for c in self.points_in[..3 * self.point_count].chunks_exact(3) {
            self.scratch.push(DVec3::new(c[0], c[1], c[2]));
        }
        self.local.in_place = false;
        if let Some(result) = self.build_locally() {
            if result.is_ok() {
                self.warning_count = self.family.warning_count(&self.inputs());
            }
            return result;
        }
        let mut curve =
            std::mem::replace(&mut self.local.spare, Piecewise::uniform(Vec::new(), false));
        let inputs = self.inputs();
        let result = self.family.build(&inputs, &mut curve);
        let warnings = if result.is_ok() {
            self.family.warning_count(&inputs)
        } else {
            self.warning_count
        };
        if result.is_ok() {
            self.local.spare = std::mem::replace(&mut self.curve, curve);
        } else {
            self.local.spare = curve;
        }
        self.warning_count = warnings;
        result
    }

    /// Validates the counts, rebuilds and samples: `samples` points per segment (2..=100 000,
    /// at most 400 000 in all) with κ, τ, comb (teeth of length `comb_scale`·κ; a non-finite
    /// scale counts as 0) and arc length, the polygon and control nets, the joints, and
    /// `plot_samples` values (2..=4096) of every basis function of segment `basis_segment`.
    /// On error the previous outputs are kept unchanged.
    pub fn update(
        &mut self,
        samples: u32,
        plot_samples: u32,
        basis_segment: usize,
        comb_scale: f64,
    ) -> Result<(), CurveError> {
        let per = self.per_segment(samples, MAX_SAMPLES)?;
        let ps = check_count("plot samples", plot_samples, 2, MAX_PLOT_SAMPLES)?;
        let comb = if comb_scale.is_finite() {
            comb_scale
        } else {
            0.0
        };
        self.rebuild()?;
        self.sample(per, ps, basis_segment, comb);
        Ok(())
    }

    /// Every output of the last update computed from the built curve.
    pub(crate) fn sample(
        &mut self,
        per_segment: usize,
        plot_samples: usize,
        basis_segment: usize,
        comb_scale: f64,
    ) {
        self.sample_curve(per_segment, comb_scale);
        self.draw_polygons();
        self.analyse_joints();
        self.plot_basis(basis_segment, plot_samples);
    }

    /// The basis of segment `segment` (the last if beyond) at `samples` uniform t ∈ [0, 1]:
    /// a row per function b_i, then their sum Σ b_i (1 for a partition of unity).
    fn plot_basis(&mut self, segment: usize, samples: usize) {
        let curve = &self.curve;
        let seg = &curve.segments[segment.min(curve.segments.len() - 1)];
        let basis = seg.basis();
        let k = basis.count();
        self.basis_plot.clear();
        self.basis_plot.resize((k + 1) * samples, 0.0);
        let pstep = 1.0 / (samples - 1) as f64;
        for j in 0..samples {
            let v = basis.eval_array(j as f64 * pstep, 0);
            let mut sum = 0.0;
            for (i, vi) in v.iter().enumerate().take(k) {
                self.basis_plot[i * samples + j] = f32s(*vi);
                sum += vi;
            }
            self.basis_plot[k * samples + j] = f32s(sum);
        }
    }

    /// Whether every output of the last update is finite (no NaN or ±∞ can reach a GPU
    /// buffer or a plot).
    pub fn outputs_finite(&self) -> bool {
        self.samples.iter().all(|v| v.is_finite())
            && self.local.starts.iter().all(|v| v.is_finite())
            && self.joints.iter().all(|v| v.is_finite())
            && [
                &self.line,
                &self.polygon,
                &self.net,
                &self.comb,
                &self.curvature,
                &self.torsion,
                &self.local.arclen,
                &self.basis_plot,
            ]
            .iter()
            .all(|b| b.iter().all(|v| v.is_finite()))
    }

    /// Writes control point `i`.
    pub fn set_point(&mut self, i: u32, p: [f64; 3]) -> Result<(), CurveError> {
        let i = check_count("point index", i, 0, self.point_count.saturating_sub(1))?;
        self.points_in[3 * i..3 * i + 3].copy_from_slice(&p);
        Ok(())
    }

    /// Writes shape parameter `k` of a scope (0 global, 1 segment, 2 joint) for segment or
    /// joint `at` (ignored for global).
    pub fn set_param(&mut self, scope: u32, at: u32, k: u32, value: f64) -> Result<(), CurveError> {
        let scope = check_count("parameter scope", scope, 0, 2)?;
        let per = self.counts[scope];
        let k = check_count("parameter index", k, 0, per.saturating_sub(1))?;
        if per == 0 {
            return Err(CurveError::CountOutOfRange {
                what: "parameter index",
                value: k as i64,
                min: 0,
                max: 0,
            });
        }
        match scope {
            0 => self.global_in[k] = value,
            _ => {
                let copies = if scope == 1 {
                    self.segments
                } else {
                    self.joint_count()
                };
                let at = check_count("segment or joint index", at, 0, copies.saturating_sub(1))?;
                let buf = if scope == 1 {
                    &mut self.segment_in
                } else {
                    &mut self.joint_in
                };
                buf[at * per + k] = value;
            }
        }
        Ok(())
    }

    /// Validates and samples only the points (f64 xyz into the samples), `samples` per
    /// segment at t = i/(samples − 1), each segment by its basis's kernel: the lean path for
    /// scripting and benchmarks (no analysis, no display buffers).
    pub fn sample_points(&mut self, samples: u32) -> Result<(), CurveError> {
        let per = self.per_segment(samples, MAX_TOTAL_SAMPLES)?;
        self.rebuild()?;
        // The samples' layout is the lean one now: the next update samples every segment.
        self.local.layout = None;
        let step = 1.0 / (per - 1) as f64;
        self.samples.clear();
        self.samples
            .resize(3 * per * self.curve.segments.len(), 0.0);
        for (seg, out) in self
            .curve
            .segments
            .iter()
            .zip(self.samples.chunks_exact_mut(3 * per))
        {
            seg.sample_points(step, out);
        }
        Ok(())
    }

    /// The labels and values of the parameters outside their non-negativity range: per
    /// warning the label, and value, min, max.
    pub fn warning_fields(&self) -> (Vec<String>, Vec<f64>) {
        let fields = self.family.warning_fields(&self.inputs());
        let values = fields.iter().flat_map(|w| [w.1, w.2, w.3]).collect();
        (fields.into_iter().map(|w| w.0).collect(), values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_buffers_without_reallocating_on_repeat() {
        let mut s = ViewSampler::new();
        for (i, v) in [0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 3.0, 2.0, 0.0, 4.0, 0.0, 0.0]
            .iter()
            .enumerate()
        {
            s.points_in[i] = *v;
        }
        s.rebuild().unwrap();
        s.sample(64, 32, 0, 0.5);
        assert_eq!(s.samples.len(), 3 * 64);
        assert_eq!(s.line.len(), 6 * 63);
        assert_eq!(s.polygon.len(), 6 * 3);
        assert_eq!(s.basis_plot.len(), 5 * 32);
        let ptrs = (
            s.samples.as_ptr(),
            s.line.as_ptr(),
            s.comb.as_ptr(),
            s.basis_plot.as_ptr(),
        );
        s.global_in[0] = 0.8;
        s.rebuild().unwrap();
        s.sample(64, 32, 0, 0.5);
        assert_eq!(
            ptrs,
            (
                s.samples.as_ptr(),
                s.line.as_ptr(),
                s.comb.as_ptr(),
                s.basis_plot.as_ptr()
            )
        );
        assert!(s.curvature.iter().all(|k| k.is_finite() && *k > 0.0));
        assert!(s.arclen.windows(2).all(|w| w[1] >= w[0]));
    }

    /// The lean path (each basis's sampling kernel; for λμ-B the lane kernel of
    /// `basis::lambda_mu`, whose b2 is now s·t·t like the basis's own evaluation, not s·t²)
    /// gives exactly the points of the full path (Σ P_i b_i(t) per sample), for every family
    /// of a single curve and a spline.
    #[test]
    fn lean_path_points_equal_the_full_path() {
        for (id, global) in [
            ("lambda_mu", &[0.8, -2.5][..]),
            ("lambda_mu", &[3.0, 4.5][..]),
            ("gen_bernstein", &[0.5, -1.0, 0.25][..]),
            ("xu_wang_cubic", &[][..]),
        ] {
            let mut s = ViewSampler::new();
            s.set_family(id, 3).unwrap();
            let n = s.point_count();
            for i in 0..n {
                let a = i as f64 * 0.7;
                s.set_point(i as u32, [a.cos() * 3.0, a.sin() * 2.0, 0.3 * a])
                    .unwrap();
            }
            s.global_in[..global.len()].copy_from_slice(global);
            s.segment_in.iter_mut().for_each(|v| *v = 0.5);
            for per in [2, 63, 64] {
                s.update(per as u32, 8, 0, 1.0).unwrap();
                let full = s.samples.clone();
                s.sample_points(per as u32).unwrap();
                assert_eq!(s.samples, full, "{id} {per}");
            }
        }
    }
}
