//! The viewer's copy-free sampling path.
//!
//! A [`Sampler`] owns its input buffers (control polygon, global / per-segment / per-joint
//! shape parameters) and output buffers (curve polyline, control polygon, segment control
//! nets, curvature comb, curvature and arc length per sample, basis plot) inside wasm memory.
//! JS writes the inputs and reads the outputs through typed-array views on `memory.buffer` at
//! the pointers below — no copies across the boundary, and no reallocation of these buffers per
//! update once they have reached their size (they grow only when the sample or segment count
//! grows; building the curve itself allocates its segments' shared bases, and the chapter-2
//! splines their construction). Views must be re-acquired after wasm memory grows (their
//! `buffer` is then detached).
//!
//! Everything computed here comes from the core — the curve from the registry entry's
//! construction, the samples with κ, τ and polyline length from
//! [`crate::analysis::sample_segments`], the lean path's points from each basis's kernel
//! ([`crate::curve::BasisBezier::sample_points`]), the joints from
//! [`crate::analysis::piecewise_continuity`]; the sampler checks counts and writes the views.
//!
//! Line outputs are in the segment layout three.js's `LineSegmentsGeometry` (used by `Line2`)
//! reads: start xyz, end xyz per line segment, f32.

use glam::DVec3;
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::analysis::continuity::{piecewise_continuity, Tolerances};
use crate::analysis::{sample_segments, ParamCurve3};
use crate::curve::Piecewise;
use crate::display::{f32s, push_segment};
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
/// [`MAX_POINTS`], and never shrink.
const INITIAL_POINTS: usize = 64;
/// f64 values per joint in the joint output (see [`Sampler::joints_ptr`]).
pub const JOINT_STRIDE: usize = 11;

/// Samples one curve of a registry family into reusable buffers (see the module doc).
#[wasm_bindgen]
pub struct Sampler {
    family: &'static FamilySpec,
    degree: usize,
    closed: bool,
    point_count: usize,
    segments: usize,
    counts: [usize; 3],
    points_in: Vec<f64>,
    global_in: [f64; MAX_GLOBAL],
    segment_in: Vec<f64>,
    joint_in: Vec<f64>,
    scratch: Vec<DVec3>,
    curve: Piecewise,
    samples: Vec<f64>,
    line: Vec<f32>,
    polygon: Vec<f32>,
    net: Vec<f32>,
    comb: Vec<f32>,
    curvature: Vec<f32>,
    torsion: Vec<f32>,
    arclen: Vec<f32>,
    joints: Vec<f64>,
    basis_plot: Vec<f32>,
    max_curvature: f64,
    undefined_curvature: usize,
    warning_count: usize,
}

fn check_count(what: &'static str, v: u32, min: usize, max: usize) -> Result<usize, CurveError> {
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

impl Sampler {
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

    fn inputs(&self) -> Inputs<'_> {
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

    /// Reads the polygon from the input buffer and builds the curve (into the reused
    /// piecewise curve).
    fn rebuild(&mut self) -> Result<(), CurveError> {
        self.scratch.clear();
        for c in self.points_in[..3 * self.point_count].chunks_exact(3) {
            self.scratch.push(DVec3::new(c[0], c[1], c[2]));
        }
        let mut curve = std::mem::replace(&mut self.curve, Piecewise::uniform(Vec::new(), false));
        let inputs = self.inputs();
        let result = self.family.build(&inputs, &mut curve);
        let warnings = if result.is_ok() {
            self.family.warning_count(&inputs)
        } else {
            self.warning_count
        };
        self.curve = curve;
        self.warning_count = warnings;
        result
    }

    fn sample(
        &mut self,
        per_segment: usize,
        plot_samples: usize,
        basis_segment: usize,
        comb_scale: f64,
    ) {
        let curve = &self.curve;
        self.samples.clear();
        self.curvature.clear();
        self.torsion.clear();
        self.arclen.clear();
        self.line.clear();
        self.comb.clear();
        // Teeth are capped at the polygon's diagonal: near a cusp κ grows without bound, and a
        // tooth thousands of polygons long is unreadable and very slow to rasterize.
        let (lo, hi) = self.scratch[..self.point_count].iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(a, b), p| (a.min(*p), b.max(*p)),
        );
        let max_tooth = (hi - lo).length().max(1e-12);
        let (mut prev, mut prev_tip) = (DVec3::ZERO, DVec3::ZERO);
        let summary = sample_segments(curve, per_segment, |s| {
            let p = s.point;
            self.samples.extend_from_slice(&[p.x, p.y, p.z]);
            // 0 where κ or τ is undefined (cusps; straight parts and inflections for τ).
            self.curvature.push(f32s(s.curvature.unwrap_or(0.0)));
            let tau = s.torsion.filter(|t| t.is_finite()).unwrap_or(0.0);
            self.torsion.push(f32s(tau));
            let len = s.polyline_length;
            self.arclen
                .push(if len.is_finite() { f32s(len) } else { f32::MAX });
            // Curvature comb: a tooth from the curve against the curvature vector (drawn on
            // the convex side), and the envelope through the tooth ends (within a segment).
            let mut tooth = s.curvature_vector.unwrap_or(DVec3::ZERO) * comb_scale;
            let len = tooth.length();
            if len > max_tooth {
                tooth *= max_tooth / len;
            }
            let tip = p - tooth;
            push_segment(&mut self.comb, p, tip);
            if s.index > 0 {
                push_segment(&mut self.line, prev, p);
                push_segment(&mut self.comb, prev_tip, tip);
            }
            (prev, prev_tip) = (p, tip);
        });
        self.max_curvature = summary.max_curvature;
        self.undefined_curvature = summary.undefined_curvature;
        // The control polygon (closing edge when closed) and the segments' control nets.
        self.polygon.clear();
        let pts = &self.scratch[..self.point_count];
        for w in pts.windows(2) {
            push_segment(&mut self.polygon, w[0], w[1]);
        }
        if self.closed && pts.len() > 2 {
            push_segment(&mut self.polygon, pts[pts.len() - 1], pts[0]);
        }
        self.net.clear();
        for seg in &curve.segments {
            for w in seg.points().windows(2) {
                push_segment(&mut self.net, w[0], w[1]);
            }
        }
        // Joint continuity: position, tangent angle, derivative and curvature-vector residuals.
        self.joints.clear();
        for j in piecewise_continuity(curve, &Tolerances::default()) {
            let p = curve.segments[j.outgoing].point(0.0);
            let level = |l: Option<u8>| l.map_or(-1.0, f64::from);
            let rel =
                |r: Option<crate::analysis::continuity::Residual>| r.map_or(-1.0, |r| r.relative);
            self.joints.extend_from_slice(&[
                p.x,
                p.y,
                p.z,
                j.position.relative,
                j.tangent_angle.unwrap_or(-1.0),
                rel(j.d1),
                rel(j.d2),
                rel(j.curvature_vector),
                level(j.c_level),
                level(j.g_level),
                j.incoming as f64,
            ]);
        }
        // Basis plot of one segment: each function, then their sum.
        let seg = &curve.segments[basis_segment.min(curve.segments.len() - 1)];
        let basis = seg.basis();
        let k = basis.count();
        self.basis_plot.clear();
        self.basis_plot.resize((k + 1) * plot_samples, 0.0);
        let pstep = 1.0 / (plot_samples - 1) as f64;
        for j in 0..plot_samples {
            let v = basis.eval_array(j as f64 * pstep, 0);
            let mut sum = 0.0;
            for (i, vi) in v.iter().enumerate().take(k) {
                self.basis_plot[i * plot_samples + j] = f32s(*vi);
                sum += vi;
            }
            self.basis_plot[k * plot_samples + j] = f32s(sum);
        }
    }
}

#[wasm_bindgen]
impl Sampler {
    /// A sampler on the default family (λμ-B, λ = μ = 0, four control points at the origin).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Sampler {
        let family = &registry::FAMILIES[0];
        let degree = family.default_degree;
        let mut s = Sampler {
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
    /// with [`Sampler::set_topology`]). The inputs keep their values.
    #[wasm_bindgen(js_name = setFamily)]
    pub fn set_family(&mut self, id: &str, degree: i32) -> Result<(), JsValue> {
        let spec = registry::family(id).map_err(to_js)?;
        let n = spec.check_degree(degree as i64).map_err(to_js)?;
        self.family = spec;
        self.degree = n;
        self.set_counts();
        self.closed = false;
        self.point_count = spec.control_points(n);
        self.segments = spec.segments(n, self.point_count, false).map_err(to_js)?;
        Ok(())
    }

    /// Sets the number of control points and whether the polygon is closed; returns the
    /// number of segments (an error names the valid point counts).
    #[wasm_bindgen(js_name = setTopology)]
    pub fn set_topology(&mut self, points: u32, closed: bool) -> Result<usize, JsValue> {
        let segments = self
            .family
            .segments(self.degree, points as usize, closed)
            .map_err(to_js)?;
        let n = points as usize;
        // Grow the inputs (existing values kept); the JS side re-acquires its views because
        // the pointers and capacities change.
        if self.points_in.len() < 3 * n {
            self.points_in.resize(3 * n, 0.0);
        }
        if self.segment_in.len() < MAX_SCOPED * n {
            self.segment_in.resize(MAX_SCOPED * n, 0.0);
            self.joint_in.resize(MAX_SCOPED * n, 0.0);
        }
        self.point_count = n;
        self.closed = closed;
        self.segments = segments;
        Ok(segments)
    }

    /// Number of control points of the current polygon.
    #[wasm_bindgen(js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        self.point_count
    }

    /// Number of segments of the current polygon.
    #[wasm_bindgen(js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.segments
    }

    /// Number of joints of the current polygon.
    #[wasm_bindgen(js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.family.joints(self.segments, self.closed)
    }

    /// Number of global shape parameters.
    #[wasm_bindgen(js_name = paramCount)]
    pub fn param_count(&self) -> usize {
        self.counts[0]
    }

    /// Number of parameters per segment.
    #[wasm_bindgen(js_name = segmentParamCount)]
    pub fn segment_param_count(&self) -> usize {
        self.counts[1]
    }

    /// Number of parameters per joint.
    #[wasm_bindgen(js_name = jointParamCount)]
    pub fn joint_param_count(&self) -> usize {
        self.counts[2]
    }

    /// Pointer to the control-polygon input: 3·`maxPoints` f64 (xyz per point).
    #[wasm_bindgen(js_name = controlPtr)]
    pub fn control_ptr(&self) -> *const f64 {
        self.points_in.as_ptr()
    }

    /// Current capacity of the control-polygon input, in points (grows with `setTopology`
    /// up to the registry's MAX_POINTS).
    #[wasm_bindgen(js_name = maxPoints)]
    pub fn max_points(&self) -> usize {
        self.points_in.len() / 3
    }

    /// Current capacity of the segment- and joint-parameter inputs, in f64 values.
    #[wasm_bindgen(js_name = scopedCapacity)]
    pub fn scoped_capacity(&self) -> usize {
        self.segment_in.len()
    }

    /// Pointer to the global-parameter input: 16 f64.
    #[wasm_bindgen(js_name = paramsPtr)]
    pub fn params_ptr(&self) -> *const f64 {
        self.global_in.as_ptr()
    }

    /// Pointer to the segment-parameter input: `scopedCapacity` f64 (segment i at i·k, k = segmentParamCount).
    #[wasm_bindgen(js_name = segmentParamsPtr)]
    pub fn segment_params_ptr(&self) -> *const f64 {
        self.segment_in.as_ptr()
    }

    /// Pointer to the joint-parameter input: `scopedCapacity` f64 (joint j at j·k, k = jointParamCount).
    #[wasm_bindgen(js_name = jointParamsPtr)]
    pub fn joint_params_ptr(&self) -> *const f64 {
        self.joint_in.as_ptr()
    }

    /// Validates the inputs and samples: `samples` points per segment (2..=100 000, at most
    /// 400 000 in all) with curvature, comb (teeth of length `comb_scale`·κ) and arc length, the
    /// polygon and control nets, and `plot_samples` values (2..=4096) of every basis function
    /// of segment `basis_segment`. On error the previous outputs are kept unchanged.
    pub fn update(
        &mut self,
        samples: u32,
        plot_samples: u32,
        basis_segment: u32,
        comb_scale: f64,
    ) -> Result<(), JsValue> {
        let per = self.per_segment(samples, MAX_SAMPLES).map_err(to_js)?;
        let ps = check_count("plot samples", plot_samples, 2, MAX_PLOT_SAMPLES).map_err(to_js)?;
        let comb = if comb_scale.is_finite() {
            comb_scale
        } else {
            0.0
        };
        self.rebuild().map_err(to_js)?;
        self.sample(per, ps, basis_segment as usize, comb);
        Ok(())
    }

    /// Whether every output of the last update is finite (no NaN or ±∞ can reach a GPU
    /// buffer or a plot): the invariant the fuzz suite and the browser tests check.
    #[wasm_bindgen(js_name = outputsFinite)]
    pub fn outputs_finite(&self) -> bool {
        self.samples.iter().all(|v| v.is_finite())
            && self.joints.iter().all(|v| v.is_finite())
            && [
                &self.line,
                &self.polygon,
                &self.net,
                &self.comb,
                &self.curvature,
                &self.torsion,
                &self.arclen,
                &self.basis_plot,
            ]
            .iter()
            .all(|b| b.iter().all(|v| v.is_finite()))
    }

    /// Writes control point `i` (for callers that do not use the input views).
    #[wasm_bindgen(js_name = setPoint)]
    pub fn set_point(&mut self, i: u32, x: f64, y: f64, z: f64) -> Result<(), JsValue> {
        let i =
            check_count("point index", i, 0, self.point_count.saturating_sub(1)).map_err(to_js)?;
        self.points_in[3 * i..3 * i + 3].copy_from_slice(&[x, y, z]);
        Ok(())
    }

    /// Writes shape parameter `k` of a scope (0 global, 1 segment, 2 joint) for segment or
    /// joint `at` (ignored for global), for callers that do not use the input views.
    #[wasm_bindgen(js_name = setParam)]
    pub fn set_param(&mut self, scope: u32, at: u32, k: u32, value: f64) -> Result<(), JsValue> {
        let scope = check_count("parameter scope", scope, 0, 2).map_err(to_js)?;
        let per = self.counts[scope];
        let k = check_count("parameter index", k, 0, per.saturating_sub(1)).map_err(to_js)?;
        if per == 0 {
            return Err(to_js(CurveError::CountOutOfRange {
                what: "parameter index",
                value: k as i64,
                min: 0,
                max: 0,
            }));
        }
        match scope {
            0 => self.global_in[k] = value,
            _ => {
                let copies = if scope == 1 {
                    self.segments
                } else {
                    self.joint_count()
                };
                let at = check_count("segment or joint index", at, 0, copies.saturating_sub(1))
                    .map_err(to_js)?;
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

    /// Validates and samples only the points (f64 xyz at `pointsPtr`), `samples` per segment:
    /// the lean path for scripting and benchmarks (no analysis, no display buffers).
    #[wasm_bindgen(js_name = samplePoints)]
    pub fn sample_points(&mut self, samples: u32) -> Result<(), JsValue> {
        let per = self
            .per_segment(samples, MAX_TOTAL_SAMPLES)
            .map_err(to_js)?;
        self.rebuild().map_err(to_js)?;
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

    /// Number of parameters (any scope) outside their non-negativity range, last update.
    #[wasm_bindgen(js_name = warningCount)]
    pub fn warning_count(&self) -> usize {
        self.warning_count
    }

    /// The messages for the out-of-range parameters (allocates: call when the count is > 0).
    pub fn warnings(&self) -> Vec<String> {
        self.family.warnings_for(&self.inputs(), super::num)
    }

    /// The labels of the parameters [`Sampler::warnings`] speaks of (with their segment or
    /// joint), in the same order, for messages composed in another language.
    #[wasm_bindgen(js_name = warningLabels)]
    pub fn warning_labels(&self) -> Vec<String> {
        self.family
            .warning_fields(&self.inputs())
            .into_iter()
            .map(|w| w.0)
            .collect()
    }

    /// Three values per warning, in the order of [`Sampler::warnings`]: the parameter's value
    /// and its non-negativity range.
    #[wasm_bindgen(js_name = warningValues)]
    pub fn warning_values(&self) -> Vec<f64> {
        let fields = self.family.warning_fields(&self.inputs());
        fields.iter().flat_map(|w| [w.1, w.2, w.3]).collect()
    }

    /// Pointer to the torsion at each sample (f32; 0 where undefined).
    #[wasm_bindgen(js_name = torsionPtr)]
    pub fn torsion_ptr(&self) -> *const f32 {
        self.torsion.as_ptr()
    }

    /// Pointer to the cumulative arc length (polyline) at each sample (f32).
    #[wasm_bindgen(js_name = arclenPtr)]
    pub fn arclen_ptr(&self) -> *const f32 {
        self.arclen.as_ptr()
    }

    /// Largest curvature over the samples.
    #[wasm_bindgen(js_name = maxCurvature)]
    pub fn max_curvature(&self) -> f64 {
        self.max_curvature
    }

    /// Number of samples where the curvature is undefined (r′ = 0).
    #[wasm_bindgen(js_name = undefinedCurvature)]
    pub fn undefined_curvature(&self) -> usize {
        self.undefined_curvature
    }

    /// Number of functions of the plotted basis.
    #[wasm_bindgen(js_name = basisFunctions)]
    pub fn basis_functions(&self) -> usize {
        self.curve
            .segments
            .first()
            .map(|s| s.basis().count())
            .unwrap_or(0)
    }
}

buffer_views!(Sampler {
    "Pointer to the sampled points: f64 xyz, segment after segment (`pointsLen` values)."
    samples: f64 => points_ptr pointsPtr, points_len pointsLen;
    "Pointer to the curve polyline in segment layout (f32, `lineLen` values)."
    line: f32 => line_ptr linePtr, line_len lineLen;
    "Pointer to the control polygon in segment layout."
    polygon: f32 => polygon_ptr polygonPtr, polygon_len polygonLen;
    "Pointer to the segments' control nets (for Gamma/Beta: the Bézier points) in segment layout."
    net: f32 => net_ptr netPtr, net_len netLen;
    "Pointer to the curvature comb (teeth and envelope) in segment layout."
    comb: f32 => comb_ptr combPtr, comb_len combLen;
    "Pointer to the curvature at each sample (f32; 0 where undefined)."
    curvature: f32 => curvature_ptr curvaturePtr, curvature_len curvatureLen;
    "Pointer to the joint analysis: per joint 11 f64 — x, y, z, position gap (relative), tangent angle (rad), |ΔS′| and |ΔS″| in the global parameter and the curvature-vector difference (relative; −1 where undefined), C level, G level (−1: not even C0/G0 or undefined), incoming segment index."
    joints: f64 => joints_ptr jointsPtr, joints_len jointsLen;
    "Pointer to the basis plot: for each function i = 0..n and then their sum, a row of `plot_samples` f32 values over t ∈ [0, 1]."
    basis_plot: f32 => basis_ptr basisPtr, basis_len basisLen;
});

impl Default for Sampler {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_buffers_without_reallocating_on_repeat() {
        let mut s = Sampler::new();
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

    /// Every registry family fits the sampler's fixed input slots at every degree (a new
    /// family with more parameters needs larger slots, not a silent truncation).
    #[test]
    fn every_family_fits_the_input_slots() {
        for f in registry::FAMILIES {
            for n in f.min_degree..=f.max_degree {
                let [g, s, j] = [Scope::Global, Scope::Segment, Scope::Joint]
                    .map(|scope| f.scoped(n, scope).len());
                assert!(
                    g <= MAX_GLOBAL && s <= MAX_SCOPED && j <= MAX_SCOPED,
                    "{}",
                    f.id
                );
                let mut sampler = Sampler::new();
                sampler.set_family(f.id, n as i32).unwrap();
                assert_eq!(sampler.point_count(), f.control_points(n), "{}", f.id);
            }
        }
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
            let mut s = Sampler::new();
            s.set_family(id, 3).unwrap();
            let n = s.point_count();
            for i in 0..n {
                let a = i as f64 * 0.7;
                s.set_point(i as u32, a.cos() * 3.0, a.sin() * 2.0, 0.3 * a)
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
