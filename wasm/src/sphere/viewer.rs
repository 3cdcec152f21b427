//! The viewer's sampler of one S³ curve, allocation-free in steady state: its inputs
//! (quaternions, parameters, the view) and outputs (projected polylines in `Line2` segment
//! layout, projected control points, sampled quaternions, |ω|, knots, keyframe times, G¹
//! residuals, the reference grid) live in buffers that are reused (they grow only with the
//! sample or point count) and that the facade (`js::sphere::S3Sampler`) hands to JS as views.
//! The curve constructors allocate their few small vectors on every rebuild (freed again).
//!
//! The projected curve is the one adaptive sampler of [`super::sampling`], seeded with the
//! uniform samples; the control polygon is redrawn only when the points or the view change.

use glam::{DQuat, DVec3};

use super::curve::{g1_residual, S3Curve};
use super::drag::{hidden_radius, unproject_drag};
use super::grid::{arcs, reference_grid};
use super::kinds::{check_params, Kind};
use super::projection::{Projection, Rotation4};
use super::quat::{conj, from_wxyz, mul, normalize, to_wxyz, try_normalize};
use super::sampling::{sample_line, LineStats, Projector, SampleOptions};
use super::slerp::check_parameter;
use super::spline::check_tangent_scale;
use super::warnings::{warning_count, warning_fields, ParamWarning};
use super::SphereCurve;
use crate::display::f32s;
use crate::error::CurveError;

/// Most quaternions a [`ViewSampler`] takes (data points of a spline).
pub const MAX_S3_POINTS: usize = 64;
/// Parameter slots of a [`ViewSampler`] (three per spline segment).
pub const MAX_S3_PARAMS: usize = 3 * MAX_S3_POINTS;
/// Sample counts accepted by [`ViewSampler::sample`].
pub const MIN_S3_SAMPLES: usize = 2;
/// Largest sample count of [`ViewSampler::sample`].
pub const MAX_S3_SAMPLES: usize = 8192;
/// f64 values of the probe (see [`ViewSampler::evaluate_at`]).
pub const PROBE_LEN: usize = 10;
/// f32 values per projected control point: x, y, z, visible (1 or 0).
pub const CONTROL_STRIDE: usize = 4;

/// Samples one S³ curve into reusable buffers (see the module doc).
pub struct ViewSampler {
    pub(crate) kind: Kind,
    pub(crate) count: usize,
    pub(crate) points_in: Vec<f64>,
    pub(crate) params_in: Vec<f64>,
    pub(crate) tangent_scale: f64,
    pub(crate) projector: Projector,
    pub(crate) grid_dirty: bool,
    pub(crate) scratch: Vec<DQuat>,
    pub(crate) next_points: Vec<DQuat>,
    pub(crate) lambdas: Vec<[f64; 3]>,
    pub(crate) curve: Option<S3Curve>,
    pub(crate) line: Vec<f32>,
    pub(crate) polygon: Vec<f32>,
    /// The points and projector `polygon` was drawn for (it depends on nothing else: a change
    /// of shape parameters leaves it as it is).
    pub(crate) polygon_of: (Vec<DQuat>, Option<Projector>),
    pub(crate) net: Vec<f32>,
    pub(crate) grid: Vec<f32>,
    pub(crate) control: Vec<f32>,
    pub(crate) quats: Vec<f64>,
    pub(crate) omega: Vec<f32>,
    pub(crate) knots: Vec<f64>,
    pub(crate) key_times: Vec<f64>,
    pub(crate) g1: Vec<f64>,
    pub(crate) probe: [f64; PROBE_LEN],
    pub(crate) norm_error: f64,
    pub(crate) max_omega: f64,
    pub(crate) stats: LineStats,
    pub(crate) warning_count: usize,
}

impl Default for ViewSampler {
    fn default() -> Self {
        Self::new()
    }
}

impl ViewSampler {
    /// A sampler for a cubic Algorithm 1 curve on four identity quaternions, λ = 0, the
    /// default projection (stereographic from −1), no rotation, clip radius 12 and chord 0.03.
    pub fn new() -> ViewSampler {
        let mut points_in = vec![0.0; 4 * MAX_S3_POINTS];
        for c in points_in.chunks_exact_mut(4) {
            c[0] = 1.0;
        }
        ViewSampler {
            kind: Kind::Bezier,
            count: 4,
            points_in,
            params_in: vec![0.0; MAX_S3_PARAMS],
            tangent_scale: 1.0,
            projector: Projector {
                projection: Projection::default(),
                rotation: Rotation4::IDENTITY,
                options: SampleOptions {
                    initial_samples: 64,
                    max_chord: 0.03,
                    clip_radius: 12.0,
                    max_depth: 14,
                    max_evaluations: 60_000,
                },
            },
            grid_dirty: true,
            scratch: Vec::with_capacity(MAX_S3_POINTS),
            next_points: Vec::with_capacity(MAX_S3_POINTS),
            lambdas: Vec::with_capacity(MAX_S3_POINTS),
            curve: None,
            line: Vec::new(),
            polygon: Vec::new(),
            polygon_of: (Vec::with_capacity(MAX_S3_POINTS), None),
            net: Vec::new(),
            grid: Vec::new(),
            control: Vec::new(),
            quats: Vec::new(),
            omega: Vec::new(),
            knots: Vec::new(),
            key_times: Vec::new(),
            g1: Vec::new(),
            probe: [0.0; PROBE_LEN],
            norm_error: 0.0,
            max_omega: 0.0,
            stats: LineStats::default(),
            warning_count: 0,
        }
    }

    fn param_slice(&self) -> &[f64] {
        &self.params_in[..self.kind.param_count(self.count)]
    }

    /// Chooses the kind and the number of points (validated); returns the number of shape
    /// parameters to write into the parameter input. The inputs keep their values.
    pub fn configure(&mut self, kind: Kind, count: usize) -> Result<usize, CurveError> {
        kind.check_points(count, MAX_S3_POINTS)?;
        self.kind = kind;
        self.count = count;
        Ok(kind.param_count(count))
    }

    /// Chooses the projection (the grid is redrawn when it changes).
    pub fn set_projection(&mut self, projection: Projection) {
        if self.projector.projection != projection {
            self.projector.projection = projection;
            self.grid_dirty = true;
        }
    }

    /// The 4D rotation applied before projecting.
    pub fn set_rotation(&mut self, rotation: Rotation4) {
        if self.projector.rotation != rotation {
            self.projector.rotation = rotation;
            self.grid_dirty = true;
        }
    }

    /// Clip radius and longest drawn segment, both finite and > 0.
    pub fn set_clip(&mut self, clip: f64, chord: f64) -> Result<(), CurveError> {
        for (param, value) in [("clip radius", clip), ("max chord", chord)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CurveError::ParamOutOfRange {
                    param: param.to_owned(),
                    value,
                    min: f64::MIN_POSITIVE,
                    max: f64::MAX,
                });
            }
        }
        if self.projector.options.clip_radius != clip || self.projector.options.max_chord != chord {
            self.projector.options.clip_radius = clip;
            self.projector.options.max_chord = chord;
            self.grid_dirty = true;
        }
        Ok(())
    }

    /// The spline's tangent scale s ∈ [0, 4] (1: the thesis; 1/3: Catmull-Rom).
    pub fn set_tangent_scale(&mut self, s: f64) -> Result<(), CurveError> {
        check_tangent_scale(s)?;
        self.tangent_scale = s;
        Ok(())
    }

    /// Reads and validates the inputs and builds the curve; on error nothing changes.
    pub fn rebuild(&mut self) -> Result<(), CurveError> {
        let kind = self.kind;
        check_params(kind, self.count, self.param_slice())?;
        // Read into the spare buffer: the current points stay with the current curve until
        // the new one is built.
        self.next_points.clear();
        for i in 0..self.count {
            let c = &self.points_in[4 * i..4 * i + 4];
            self.next_points.push(normalize(
                from_wxyz([c[0], c[1], c[2], c[3]]),
                kind.what(),
                i,
            )?);
        }
        let pc = kind.param_count(self.count);
        let curve = S3Curve::build(
            kind,
            &self.next_points,
            &self.params_in[..pc],
            self.tangent_scale,
            &mut self.lambdas,
        )?;
        std::mem::swap(&mut self.scratch, &mut self.next_points);
        self.curve = Some(curve);
        self.warning_count = warning_count(kind, self.count, &self.params_in[..pc]);
        Ok(())
    }

    fn clear_outputs(&mut self) {
        for v in [
            &mut self.line,
            &mut self.polygon,
            &mut self.net,
            &mut self.control,
            &mut self.omega,
        ] {
            v.clear();
        }
        for v in [
            &mut self.quats,
            &mut self.knots,
            &mut self.key_times,
            &mut self.g1,
        ] {
            v.clear();
        }
        self.stats = LineStats::default();
    }

    /// Samples the built curve into the output buffers; on error they are emptied.
    pub fn sample(&mut self, samples: usize) -> Result<(), CurveError> {
        let result = self.sample_unchecked(samples);
        if result.is_err() {
            self.clear_outputs();
        }
        result
    }

    fn sample_unchecked(&mut self, samples: usize) -> Result<(), CurveError> {
        if !(MIN_S3_SAMPLES..=MAX_S3_SAMPLES).contains(&samples) {
            return Err(CurveError::CountOutOfRange {
                what: "samples",
                value: samples as i64,
                min: MIN_S3_SAMPLES,
                max: MAX_S3_SAMPLES,
            });
        }
        let Some(curve) = self.curve.as_ref() else {
            return Err(CurveError::WrongLength {
                what: "curve (call update after writing the inputs)",
                expected: 1,
                given: 0,
            });
        };
        let (t0, t1) = curve.domain();
        // Uniform samples: quaternions, |ω|, the unit-norm error.
        self.quats.clear();
        self.omega.clear();
        self.norm_error = 0.0;
        self.max_omega = 0.0;
        for k in 0..samples {
            let t = if k + 1 == samples {
                t1
            } else {
                t0 + (t1 - t0) * (k as f64 / (samples - 1) as f64)
            };
            let (q, d) = curve.point_and_derivative(t)?;
            self.quats.extend_from_slice(&to_wxyz(q));
            let omega = mul(conj(q), d);
            let w = DVec3::new(omega.x, omega.y, omega.z).length();
            self.omega.push(f32s(w));
            self.max_omega = self.max_omega.max(w);
            self.norm_error = self.norm_error.max((q.length() - 1.0).abs());
        }
        // The projected curve.
        self.line.clear();
        self.stats = LineStats::default();
        sample_line(
            curve,
            samples - 1,
            Some(&self.quats),
            &self.projector,
            &mut self.line,
            &mut self.stats,
        )?;
        // Control polygon (great arcs between consecutive input points) and nets.
        let mut scratch_stats = LineStats::default();
        if self.polygon_of.1 != Some(self.projector) || self.polygon_of.0 != self.scratch {
            self.polygon_of.1 = None;
            self.polygon.clear();
            let what = self.kind.what();
            arcs(
                &self.scratch,
                what,
                None,
                &self.projector,
                &mut self.polygon,
                &mut scratch_stats,
            )?;
            self.polygon_of.0.clone_from(&self.scratch);
            self.polygon_of.1 = Some(self.projector);
        }
        self.net.clear();
        let (pr, net) = (&self.projector, &mut self.net);
        match curve {
            S3Curve::Bezier(c) => {
                arcs(
                    c.elevated_points(),
                    "net points",
                    None,
                    pr,
                    net,
                    &mut scratch_stats,
                )?;
            }
            S3Curve::Spline(c) => {
                for (s, seg) in c.segments().iter().enumerate() {
                    arcs(
                        seg.control_points(),
                        "net points",
                        Some(s),
                        pr,
                        net,
                        &mut scratch_stats,
                    )?;
                }
            }
            S3Curve::Cumulative(_) => {}
        }
        // Projected control points.
        self.control.clear();
        for q in &self.scratch {
            match self.projector.view(*q) {
                Some(p) => self
                    .control
                    .extend_from_slice(&[f32s(p.x), f32s(p.y), f32s(p.z), 1.0]),
                None => self.control.extend_from_slice(&[0.0, 0.0, 0.0, 0.0]),
            }
        }
        // Knots, keyframe times, G¹ residuals.
        self.knots.clear();
        self.key_times.clear();
        self.g1.clear();
        match curve {
            S3Curve::Spline(c) => {
                self.knots.extend_from_slice(c.knots());
                let end = t1;
                for k in c.knots() {
                    self.key_times.push(if end > 0.0 { k / end } else { 0.0 });
                }
                for j in 1..c.segment_count() {
                    self.g1.push(g1_residual(c, j)?);
                }
            }
            _ => {
                let count = self.scratch.len();
                let n = (count - 1) as f64;
                for i in 0..count {
                    self.key_times.push(i as f64 / n);
                }
            }
        }
        if self.grid_dirty {
            self.build_grid()?;
        }
        Ok(())
    }

    fn build_grid(&mut self) -> Result<(), CurveError> {
        reference_grid(&self.projector, &mut self.grid)?;
        self.grid_dirty = false;
        Ok(())
    }

    /// Evaluates the curve at a fraction f ∈ [0, 1] of its domain (clamped) into the probe:
    /// q(t) wxyz, its projection xyz, visible (1/0), |ω(t)| = |q⁻¹q′|, and t itself.
    pub fn evaluate_at(&mut self, fraction: f64) -> Result<(), CurveError> {
        check_parameter(fraction, "curve position (fraction of the domain)")?;
        let curve = self.curve.as_ref().ok_or(CurveError::WrongLength {
            what: "curve (call update first)",
            expected: 1,
            given: 0,
        })?;
        let (t0, t1) = curve.domain();
        let t = t0 + (t1 - t0) * fraction.clamp(0.0, 1.0);
        let (q, d) = curve.point_and_derivative(t)?;
        let omega = mul(conj(q), d);
        let (p, visible) = match self.projector.view(q) {
            Some(p) => (p, 1.0),
            None => (DVec3::ZERO, 0.0),
        };
        self.probe = [
            q.w,
            q.x,
            q.y,
            q.z,
            p.x,
            p.y,
            p.z,
            visible,
            DVec3::new(omega.x, omega.y, omega.z).length(),
            t,
        ];
        Ok(())
    }

    fn point_in(&self, index: usize) -> DQuat {
        let c = &self.points_in[4 * index..4 * index + 4];
        try_normalize(from_wxyz([c[0], c[1], c[2], c[3]])).unwrap_or(DQuat::IDENTITY)
    }

    /// Moves point `index` to the point of S³ shown at `p` ([`unproject_drag`]); false for
    /// a bad index or a non-finite p.
    pub fn move_point(&mut self, index: usize, p: DVec3) -> bool {
        if index >= self.count {
            return false;
        }
        match unproject_drag(&self.projector, self.point_in(index), p) {
            Some(q) => {
                self.points_in[4 * index..4 * index + 4].copy_from_slice(&to_wxyz(q));
                true
            }
            None => false,
        }
    }

    /// For `w0`: the radius √(1 − h²) of the sphere in R³ on which point `index` is dragged
    /// ([`hidden_radius`]); −1 for the stereographic projections or a bad index.
    pub fn hidden_radius(&self, index: usize) -> f64 {
        if index >= self.count {
            return -1.0;
        }
        hidden_radius(&self.projector, self.point_in(index)).unwrap_or(-1.0)
    }

    /// The end of the parameter domain (1, or the spline's last knot t_m).
    pub fn domain_end(&self) -> f64 {
        self.curve.as_ref().map_or(1.0, |c| c.domain().1)
    }

    /// The current kind.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Number of points (control or data points).
    pub fn point_count(&self) -> usize {
        self.count
    }

    /// The current shape parameters (flat).
    pub fn params(&self) -> &[f64] {
        self.param_slice()
    }

    /// The warnings of the current parameters ([`warning_fields`]).
    pub fn warning_fields(&self) -> Vec<ParamWarning> {
        warning_fields(self.kind, self.count, self.param_slice())
    }

    /// The warnings as flat numbers, five per warning: value, min, max of the non-negativity
    /// box, and the index i and value of the slerp weight w_i that leaves [0, 1] (NaN, NaN
    /// where no weight is named).
    pub fn warning_values(&self) -> Vec<f64> {
        let mut out = Vec::new();
        for w in self.warning_fields() {
            let (i, wi) = w
                .weight
                .map_or((f64::NAN, f64::NAN), |(i, x)| (i as f64, x));
            out.extend_from_slice(&[w.value, w.min, w.max, i, wi]);
        }
        out
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sphere::examples::*;
    use crate::sphere::grid::WIREFRAME_SEGMENTS;
    use crate::sphere::kinds::param_range;
    use crate::sphere::projection::rotation_from_angles;
    use std::f64::consts::PI;

    /// From a chosen pole (the sampler given the rotation of [`s3_pole_rotation`]): dragging
    /// a point to the origin puts it at −pole and the pole's image is at infinity, whatever
    /// the caller's 4D rotation.
    #[test]
    fn sampler_projects_from_a_chosen_pole() {
        let mut s = ViewSampler::new();
        s.configure(Kind::Bezier, 4).unwrap();
        let pole = crate::sphere::quat::try_normalize(from_wxyz([0.3, 0.5, -0.2, 0.8])).unwrap();
        let user = rotation_from_angles(&[0.2, -0.4, 0.1, 0.3, 0.0, 0.5]).unwrap();
        s.set_rotation(user.with_pole(pole * 2.0).unwrap());
        assert!(s.move_point(0, DVec3::ZERO));
        assert!((s.point_in(0) + pole).length() < 1e-14, "{}", s.point_in(0));
        assert!(s.projector.view(pole).is_none_or(|p| p.length() > 1e12));
        assert!(s.projector.view(-pole).unwrap().length() < 1e-14);
        // Another point keeps its image through unproject/project.
        assert!(s.move_point(1, DVec3::new(0.4, -1.2, 2.0)));
        let p = s.projector.view(s.point_in(1)).unwrap();
        assert!((p - DVec3::new(0.4, -1.2, 2.0)).length() < 1e-13);
    }

    fn write_points(s: &mut ViewSampler, pts: &[[f64; 4]]) {
        for (i, p) in pts.iter().enumerate() {
            s.points_in[4 * i..4 * i + 4].copy_from_slice(p);
        }
    }

    fn example3_sampler() -> ViewSampler {
        let mut s = ViewSampler::new();
        s.configure(Kind::Spline, 6).unwrap();
        write_points(&mut s, &EXAMPLE3_POINTS);
        for (i, l) in EXAMPLE3_C.iter().enumerate() {
            s.params_in[3 * i..3 * i + 3].copy_from_slice(l);
        }
        s
    }

    /// Points on the great circle of 1 and i at 0°, 100°, 200°, 300°: the curve stays in it
    /// and passes through the pole −1 of the default projection.
    const THROUGH_POLE: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [-0.17364817766693033, 0.984807753012208, 0.0, 0.0],
        [-0.9396926207859084, -0.3420201433256687, 0.0, 0.0],
        [0.5000000000000001, -0.8660254037844386, 0.0, 0.0],
    ];

    /// Every drawn segment is at most the chord long and every point within the clip radius,
    /// whatever the projection and rotation; the line starts and ends at the projected end
    /// points of the curve when those are visible.
    #[test]
    fn the_line_is_short_clipped_and_ends_at_the_curve() {
        let mut s = example3_sampler();
        for projection in Projection::ALL {
            for rot in [
                Rotation4::IDENTITY,
                rotation_from_angles(&[0.3, -0.2, 0.5, 0.1, 0.0, 0.7]).unwrap(),
            ] {
                s.set_projection(projection);
                s.set_rotation(rot);
                s.rebuild().unwrap();
                s.sample(200).unwrap();
                let o = s.projector.options;
                assert!(s.stats.runs >= 1 && s.stats.longest <= o.max_chord);
                for seg in s.line.chunks_exact(6) {
                    let a = DVec3::new(seg[0] as f64, seg[1] as f64, seg[2] as f64);
                    let b = DVec3::new(seg[3] as f64, seg[4] as f64, seg[5] as f64);
                    assert!((b - a).length() <= o.max_chord + 1e-6, "{projection:?}");
                    assert!(a.length() <= o.clip_radius + 1e-4);
                }
                let (t0, t1) = s.curve.as_ref().unwrap().domain();
                let ends = [t0, t1].map(|t| {
                    s.projector
                        .view(s.curve.as_ref().unwrap().point(t).unwrap())
                });
                let first = DVec3::new(s.line[0] as f64, s.line[1] as f64, s.line[2] as f64);
                let n = s.line.len();
                let last = DVec3::new(
                    s.line[n - 3] as f64,
                    s.line[n - 2] as f64,
                    s.line[n - 1] as f64,
                );
                if let Some(p) = ends[0] {
                    assert!((p - first).length() < 1e-5, "{projection:?}");
                }
                if let Some(p) = ends[1] {
                    assert!((p - last).length() < 1e-5, "{projection:?}");
                }
            }
        }
        // Through the pole: split into separate runs, every segment short, every point inside.
        let mut p = ViewSampler::new();
        write_points(&mut p, &THROUGH_POLE);
        p.rebuild().unwrap();
        p.sample(256).unwrap();
        let o = p.projector.options;
        assert!(p.stats.runs >= 2, "{} runs", p.stats.runs);
        assert!(p.stats.longest <= o.max_chord);
        for c in p.line.chunks_exact(3) {
            let v = DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64);
            assert!(v.is_finite() && v.length() <= o.clip_radius + 1e-4);
        }
        // The curve does reach the pole: its w gets to −1.
        let min_w = p
            .quats
            .chunks_exact(4)
            .map(|q| q[0])
            .fold(f64::INFINITY, f64::min);
        assert!(min_w < -0.999, "{min_w}");
    }

    #[test]
    fn outputs_are_unit_finite_and_reuse_their_buffers() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(300).unwrap();
        assert_eq!(s.quats.len(), 4 * 300);
        assert!(s.norm_error < 1e-12);
        assert_eq!(s.knots.len(), 6);
        assert_eq!(s.key_times.first(), Some(&0.0));
        assert_eq!(s.key_times.last(), Some(&1.0));
        assert_eq!(s.g1.len(), 4);
        assert!(s.g1.iter().all(|r| (0.0..1e-9).contains(r)), "{:?}", s.g1);
        assert_eq!(s.control.len(), 6 * CONTROL_STRIDE);
        assert!(s.control.chunks_exact(4).all(|c| c[3] == 1.0));
        assert!(!s.net.is_empty());
        for v in [&s.line, &s.polygon, &s.net, &s.grid, &s.control, &s.omega] {
            assert!(v.iter().all(|x| x.is_finite()));
        }
        // Interpolation: sample at the knots through the probe.
        for (i, f) in s.key_times.clone().iter().enumerate() {
            s.evaluate_at(*f).unwrap();
            let q = from_wxyz([s.probe[0], s.probe[1], s.probe[2], s.probe[3]]);
            let d = s.scratch[i];
            assert!((q - d).length() < 1e-12, "data point {i}");
        }
        let ptrs = (
            s.line.as_ptr(),
            s.quats.as_ptr(),
            s.omega.as_ptr(),
            s.grid.as_ptr(),
        );
        s.params_in[4] = 1.5;
        s.rebuild().unwrap();
        s.sample(300).unwrap();
        s.set_projection(Projection::StereographicFromOne);
        s.sample(300).unwrap();
        s.set_projection(Projection::StereographicFromMinusOne);
        s.sample(300).unwrap();
        // Same sizes (up to the adaptive line, which may shrink): capacity suffices, no move.
        assert_eq!(ptrs.1, s.quats.as_ptr());
        assert_eq!(ptrs.2, s.omega.as_ptr());
        let _ = ptrs;
    }

    #[test]
    fn thesis_examples_in_the_w0_view_lie_on_the_unit_sphere() {
        for (points, sets) in [
            (&EXAMPLE1_POINTS, &EXAMPLE1_SETS),
            (&EXAMPLE2_POINTS, &EXAMPLE2_SETS),
        ] {
            for set in sets.iter() {
                let mut s = ViewSampler::new();
                write_points(&mut s, points);
                s.params_in[..3].copy_from_slice(&set.lambdas);
                s.set_projection(Projection::DropFourth);
                s.rebuild().unwrap();
                s.sample(256).unwrap();
                assert!(s.quats.chunks_exact(4).all(|q| q[3].abs() < 1e-15), "z = 0");
                for c in s.line.chunks_exact(3) {
                    let r = DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64).length();
                    assert!((r - 1.0).abs() < 1e-6, "{}: {r}", set.name);
                }
                // Warnings for the sets outside the box (1B, 1D, 2D in the spec; 2B caption is inside).
                let w = s.warning_count;
                let outside = set
                    .lambdas
                    .iter()
                    .enumerate()
                    .filter(|(k, v)| {
                        let r = param_range(Kind::Bezier, 4, *k);
                        **v < r.min || **v > r.max
                    })
                    .count();
                assert_eq!(w, outside);
            }
        }
    }

    #[test]
    fn dragging_stays_on_s3_and_in_its_slice() {
        let mut s = ViewSampler::new();
        write_points(&mut s, &EXAMPLE1_POINTS);
        // Stereographic: moving a point to where it is shown gives it back; anywhere is on S³.
        s.rebuild().unwrap();
        s.sample(64).unwrap();
        let q1 = s.scratch[1];
        let p = s.projector.view(q1).unwrap();
        assert!(s.move_point(1, p));
        assert!((s.point_in(1) - q1).length() < 1e-12);
        assert!(s.move_point(1, DVec3::new(3.0, -2.0, 7.0)));
        let c = &s.points_in[4..8];
        assert!((c.iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs() < 1e-15);
        assert!(!s.move_point(1, DVec3::new(f64::NAN, 0.0, 0.0)));
        assert!(!s.move_point(9, DVec3::ZERO));
        // w0 with a rotation: the hidden component is kept while dragging.
        let rot = rotation_from_angles(&[0.2, 0.0, 0.4, 0.0, 0.3, 0.0]).unwrap();
        s.set_projection(Projection::DropFourth);
        s.set_rotation(rot);
        let h0 = rot.apply(s.point_in(2)).z;
        let rho = s.hidden_radius(2);
        assert!((rho - (1.0 - h0 * h0).sqrt()).abs() < 1e-15);
        assert!(s.move_point(2, DVec3::new(0.1, 2.0, -0.3)));
        let q = s.point_in(2);
        assert!((rot.apply(q).z - h0).abs() < 1e-12);
        let shown = Projection::DropFourth.project(rot.apply(q)).unwrap();
        assert!((shown.length() - rho).abs() < 1e-12);
        assert!((shown.normalize() - DVec3::new(0.1, 2.0, -0.3).normalize()).length() < 1e-12);
        s.set_projection(Projection::StereographicFromOne);
        assert_eq!(s.hidden_radius(2), -1.0);
    }

    #[test]
    fn grid_circles_and_rotations() {
        let mut s = ViewSampler::new();
        s.rebuild().unwrap();
        s.sample(16).unwrap();
        assert!(!s.grid.is_empty() && s.grid.iter().all(|x| x.is_finite()));
        // Without rotation, the stereographic grid holds the unit circle of the xy-plane.
        let on_unit = s
            .grid
            .chunks_exact(3)
            .filter(|c| {
                c[2].abs() < 1e-6 && ((c[0] * c[0] + c[1] * c[1]).sqrt() - 1.0).abs() < 1e-5
            })
            .count();
        assert!(on_unit > 100, "{on_unit}");
        let n0 = s.grid.len();
        s.set_projection(Projection::DropFourth);
        s.sample(16).unwrap();
        assert_eq!(s.grid.len(), 6 * 11 * WIREFRAME_SEGMENTS);
        assert_ne!(s.grid.len(), n0);
        // Angles compose in order wx, wy, …: a single plane is Rotation4::plane.
        let r = rotation_from_angles(&[0.0, 0.0, PI / 2.0, 0.0, 0.0, 0.0]).unwrap();
        assert!((r.apply(DQuat::IDENTITY) - from_wxyz([0.0, 0.0, 0.0, 1.0])).length() < 1e-15);
        let two = rotation_from_angles(&[0.3, 0.0, 0.0, 0.5, 0.0, 0.0]).unwrap();
        let manual = Rotation4::plane(1, 2, 0.5)
            .unwrap()
            .after(&Rotation4::plane(0, 1, 0.3).unwrap());
        let q = from_wxyz([0.5, 0.5, -0.5, 0.5]);
        assert!((two.apply(q) - manual.apply(q)).length() < 1e-15);
    }

    #[test]
    fn invalid_inputs_keep_the_curve() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(100).unwrap();
        let line = s.line.clone();
        s.params_in[1] = 99.0;
        match s.rebuild() {
            Err(CurveError::ParamOutOfRange {
                param, min, max, ..
            }) => {
                assert_eq!(param, "segment 0 λ2");
                assert_eq!((min, max), (-15.0, 15.0));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(s.line, line);
        s.params_in[1] = 0.0;
        // Antipodal consecutive data points: a typed error, the old curve stays.
        let q0 = [
            EXAMPLE3_POINTS[0][0],
            EXAMPLE3_POINTS[0][1],
            EXAMPLE3_POINTS[0][2],
            0.0,
        ];
        s.points_in[4..8].copy_from_slice(&q0.map(|x| -x));
        assert!(matches!(s.rebuild(), Err(CurveError::Antipodal { .. })));
        assert!(s.sample(100).is_ok());
        assert_eq!(s.line, line);
        assert!(s.sample(1).is_err());
        assert!(s.line.is_empty() && s.quats.is_empty());
        assert!(s.configure(Kind::Cumulative, 5).is_err());
        assert!(s.configure(Kind::Bezier, 12).is_err());
        assert!(s.configure(Kind::Spline, 65).is_err());
        assert!(s.set_tangent_scale(-0.5).is_err());
        assert!(s.set_clip(0.0, 0.1).is_err());
        assert!(check_params(Kind::Cumulative, 4, &[0.0]).is_err());
        assert!(check_params(Kind::Cumulative, 4, &[-11.0, 9.0]).is_ok());
        assert!(check_params(Kind::Cumulative, 4, &[f64::NAN, 0.0]).is_err());
    }

    #[test]
    fn seeded_lines_equal_evaluated_lines_and_the_polygon_follows_only_points_and_view() {
        let mut s = example3_sampler();
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        // The line from the uniform quaternions equals the line that evaluates them itself.
        let mut unseeded = Vec::new();
        let mut stats = LineStats::default();
        sample_line(
            s.curve.as_ref().unwrap(),
            255,
            None,
            &s.projector,
            &mut unseeded,
            &mut stats,
        )
        .unwrap();
        assert_eq!(unseeded.len(), s.line.len());
        let gap = unseeded
            .iter()
            .zip(&s.line)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(gap < 1e-6, "{gap}");
        assert_eq!(stats.evaluations, s.stats.evaluations + 256);
        // A parameter change redraws the curve, not the polygon.
        let (polygon, line) = (s.polygon.clone(), s.line.clone());
        s.params_in[0] += 0.5;
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon == polygon);
        assert!(s.line != line);
        // A moved point, another projection or rotation redraws the polygon.
        s.points_in[4] = 0.9;
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != polygon);
        let moved = s.polygon.clone();
        s.set_projection(Projection::DropFourth);
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != moved);
        let dropped = s.polygon.clone();
        s.set_rotation(Rotation4::plane(0, 3, 0.4).unwrap());
        s.rebuild().unwrap();
        s.sample(256).unwrap();
        assert!(s.polygon != dropped);
    }
}
