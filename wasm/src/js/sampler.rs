//! The viewer's copy-free sampling path: [`Sampler`], a thin wrapper of the core's
//! [`ViewSampler`] (`crate::analysis::viewer`, where the sampling, comb, joints and basis plot
//! are computed). JS writes the inputs and reads the outputs through typed-array views on
//! `memory.buffer` at the pointers below — no copies across the boundary. Views must be
//! re-acquired after wasm memory grows (their `buffer` is then detached).

use wasm_bindgen::prelude::*;

use super::error::to_js;
pub use crate::analysis::viewer::{
    ViewSampler, JOINT_STRIDE, MAX_GLOBAL, MAX_PLOT_SAMPLES, MAX_SAMPLES, MAX_SCOPED,
    MAX_TOTAL_SAMPLES,
};

/// Samples one curve of a registry family into reusable buffers (see the module doc).
#[wasm_bindgen]
pub struct Sampler(ViewSampler);

wrapper!(Sampler(ViewSampler));

#[wasm_bindgen]
impl Sampler {
    /// A sampler on the default family (λμ-B, λ = μ = 0, four control points at the origin).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Sampler {
        Sampler(ViewSampler::new())
    }

    /// Chooses the family and degree, and its default number of control points (change it
    /// with [`Sampler::set_topology`]). The inputs keep their values.
    #[wasm_bindgen(js_name = setFamily)]
    pub fn set_family(&mut self, id: &str, degree: i32) -> Result<(), JsValue> {
        self.0.set_family(id, degree as i64).map_err(to_js)
    }

    /// Sets the number of control points and whether the polygon is closed; returns the
    /// number of segments (an error names the valid point counts).
    #[wasm_bindgen(js_name = setTopology)]
    pub fn set_topology(&mut self, points: u32, closed: bool) -> Result<usize, JsValue> {
        self.0.set_topology(points as usize, closed).map_err(to_js)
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
        let b = basis_segment as usize;
        self.0
            .update(samples, plot_samples, b, comb_scale)
            .map_err(to_js)
    }

    /// Writes control point `i` (for callers that do not use the input views).
    #[wasm_bindgen(js_name = setPoint)]
    pub fn set_point(&mut self, i: u32, x: f64, y: f64, z: f64) -> Result<(), JsValue> {
        self.0.set_point(i, [x, y, z]).map_err(to_js)
    }

    /// Writes shape parameter `k` of a scope (0 global, 1 segment, 2 joint) for segment or
    /// joint `at` (ignored for global), for callers that do not use the input views.
    #[wasm_bindgen(js_name = setParam)]
    pub fn set_param(&mut self, scope: u32, at: u32, k: u32, value: f64) -> Result<(), JsValue> {
        self.0.set_param(scope, at, k, value).map_err(to_js)
    }

    /// Makes the cumulative arc length at `arclenPtr` current and returns its length: it is
    /// built from the per-segment prefix sums when asked for (a plot over arc length, an
    /// export), not on every edit.
    #[wasm_bindgen(js_name = finishArclen)]
    pub fn finish_arclen(&mut self) -> usize {
        self.0.arc_lengths().len()
    }

    /// Validates and samples only the points (f64 xyz at `pointsPtr`), `samples` per segment:
    /// the lean path for scripting and benchmarks (no analysis, no display buffers).
    #[wasm_bindgen(js_name = samplePoints)]
    pub fn sample_points(&mut self, samples: u32) -> Result<(), JsValue> {
        self.0.sample_points(samples).map_err(to_js)
    }
}

getters!(Sampler {
    "Number of control points of the current polygon."
    point_count pointCount -> usize = |s| s.0.point_count();
    "Number of segments of the current polygon."
    segment_count segmentCount -> usize = |s| s.0.segment_count();
    "Number of joints of the current polygon."
    joint_count jointCount -> usize = |s| s.0.joint_count();
    "Number of global shape parameters."
    param_count paramCount -> usize = |s| s.param_counts()[0];
    "Number of parameters per segment."
    segment_param_count segmentParamCount -> usize = |s| s.param_counts()[1];
    "Number of parameters per joint."
    joint_param_count jointParamCount -> usize = |s| s.param_counts()[2];
    "Current capacity of the control-polygon input, in points (grows with `setTopology` up to the registry's MAX_POINTS)."
    max_points maxPoints -> usize = |s| s.points_in.len() / 3;
    "Current capacity of the segment- and joint-parameter inputs, in f64 values."
    scoped_capacity scopedCapacity -> usize = |s| s.segment_in.len();
    "Whether every output of the last update is finite (no NaN or ±∞ can reach a GPU buffer or a plot): the invariant the fuzz suite and the browser tests check."
    outputs_finite outputsFinite -> bool = |s| s.0.outputs_finite();
    "Number of parameters (any scope) outside their non-negativity range, last update."
    warning_count warningCount -> usize = |s| s.0.warning_count;
    "The messages for the out-of-range parameters (allocates: call when the count is > 0)."
    warnings warnings -> Vec<String> = |s| s.family.warnings_for(&s.inputs(), super::num);
    "The labels of the parameters [`Sampler::warnings`] speaks of (with their segment or joint), in the same order, for messages composed in another language."
    warning_labels warningLabels -> Vec<String> = |s| s.warning_fields().0;
    "Three values per warning, in the order of [`Sampler::warnings`]: the parameter's value and its non-negativity range."
    warning_values warningValues -> Vec<f64> = |s| s.warning_fields().1;
    "Largest curvature over the samples."
    max_curvature maxCurvature -> f64 = |s| s.0.max_curvature;
    "Number of samples where the curvature is undefined (r′ = 0)."
    undefined_curvature undefinedCurvature -> usize = |s| s.0.undefined_curvature;
    "First segment the last update resampled (with `changedEnd`: the segments `changedFirst..changedEnd` of every per-segment buffer were rewritten; none when equal)."
    changed_first changedFirst -> usize = |s| s.0.local.changed.0;
    "One past the last segment the last update resampled."
    changed_end changedEnd -> usize = |s| s.0.local.changed.1;
    "First joint the last update analysed again (with `changedJointsEnd`, as for the segments)."
    changed_joints_first changedJointsFirst -> usize = |s| s.0.local.changed_joints.0;
    "One past the last joint the last update analysed again."
    changed_joints_end changedJointsEnd -> usize = |s| s.0.local.changed_joints.1;
    "Number of functions of the plotted basis."
    basis_functions basisFunctions -> usize = |s| s.0.basis_functions();
});

buffer_views!(Sampler {
    "Pointer to the control-polygon input: 3·`maxPoints` f64 (xyz per point)."
    points_in: f64 => control_ptr controlPtr;
    "Pointer to the global-parameter input: 16 f64."
    global_in: f64 => params_ptr paramsPtr;
    "Pointer to the segment-parameter input: `scopedCapacity` f64 (segment i at i·k, k = segmentParamCount)."
    segment_in: f64 => segment_params_ptr segmentParamsPtr;
    "Pointer to the joint-parameter input: `scopedCapacity` f64 (joint j at j·k, k = jointParamCount)."
    joint_in: f64 => joint_params_ptr jointParamsPtr;
    "Pointer to the torsion at each sample (f32; 0 where undefined)."
    torsion: f32 => torsion_ptr torsionPtr;
    "Pointer to the cumulative arc length (polyline) at each sample (f32), current after `finishArclen`."
    arclen: f32 => arclen_ptr arclenPtr;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::{self, Scope};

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
}
