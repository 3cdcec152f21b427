//! The viewer's allocation-free sampling path.
//!
//! A [`Sampler`] owns its input buffers (control points, shape parameters) and output buffers
//! (curve polyline, control polygon, curvature, basis plot) inside wasm memory. JS writes the
//! inputs and reads the outputs through typed-array views on `memory.buffer` at the pointers
//! below — no copies across the boundary, and no allocation per update once the buffers have
//! reached their size (they only grow when the sample count grows). Views must be re-acquired
//! after wasm memory grows (their `buffer` is then detached).
//!
//! The polyline is written in the segment layout three.js's `LineSegmentsGeometry` (used by
//! `Line2`) reads: p0 p1, p1 p2, …, each point as f32 xyz.

use glam::DVec3;
use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::analysis::ParamCurve3;
use crate::basis::{Basis, MAX_FUNCTIONS};
use crate::curve::BasisBezier;
use crate::error::CurveError;
use crate::registry::{self, out_of_range_mask, validate_values, FamilySpec, ParamSpec};

/// Largest number of curve samples.
pub const MAX_SAMPLES: usize = 100_000;
/// Largest number of basis-plot samples.
pub const MAX_PLOT_SAMPLES: usize = 4_096;

/// Samples one curve of a registry family into reusable buffers (see the module doc).
#[wasm_bindgen]
pub struct Sampler {
    family: &'static FamilySpec,
    degree: usize,
    control_in: [f64; 3 * MAX_FUNCTIONS],
    params_in: [f64; MAX_FUNCTIONS],
    specs: Vec<ParamSpec>,
    curve: Option<BasisBezier>,
    warning_mask: u32,
    points: Vec<f64>,
    line: Vec<f32>,
    polygon: Vec<f32>,
    curvature: Vec<f32>,
    basis_plot: Vec<f32>,
    max_curvature: f64,
    undefined_curvature: usize,
}

fn write_segments(out: &mut Vec<f32>, pts: impl Iterator<Item = DVec3> + Clone) {
    out.clear();
    let mut prev: Option<DVec3> = None;
    for p in pts {
        if let Some(q) = prev {
            out.extend_from_slice(&[q.x as f32, q.y as f32, q.z as f32]);
            out.extend_from_slice(&[p.x as f32, p.y as f32, p.z as f32]);
        }
        prev = Some(p);
    }
}

impl Sampler {
    /// Validates the inputs in place (no allocation on success) and rebuilds the curve.
    fn rebuild(&mut self) -> Result<(), CurveError> {
        let k = self.specs.len();
        validate_values(&self.specs, &self.params_in[..k])?;
        let count = self.point_count();
        let flat = &self.control_in[..3 * count];
        if let Some(index) = flat.iter().position(|v| !v.is_finite()) {
            return Err(CurveError::NotFinite {
                what: "control point coordinates",
                index,
            });
        }
        let mut pts = [DVec3::ZERO; MAX_FUNCTIONS];
        for (p, c) in pts.iter_mut().zip(flat.chunks_exact(3)) {
            *p = DVec3::new(c[0], c[1], c[2]);
        }
        let basis = self.family.build(self.degree, &self.params_in[..k]);
        self.warning_mask = out_of_range_mask(&self.specs, &self.params_in[..k]);
        self.curve = Some(BasisBezier::new(basis, &pts[..count]));
        Ok(())
    }
}

#[wasm_bindgen]
impl Sampler {
    /// A sampler on the default family (λμ-B, λ = μ = 0, all control points at the origin).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Sampler {
        Sampler {
            family: &registry::FAMILIES[0],
            degree: registry::FAMILIES[0].default_degree,
            control_in: [0.0; 3 * MAX_FUNCTIONS],
            params_in: [0.0; MAX_FUNCTIONS],
            specs: registry::FAMILIES[0].params(registry::FAMILIES[0].default_degree),
            curve: None,
            warning_mask: 0,
            points: Vec::new(),
            line: Vec::new(),
            polygon: Vec::new(),
            curvature: Vec::new(),
            basis_plot: Vec::new(),
            max_curvature: 0.0,
            undefined_curvature: 0,
        }
    }

    /// Chooses the family and degree. The inputs keep their values; call [`Sampler::update`]
    /// after writing the matching number of control points and parameters.
    #[wasm_bindgen(js_name = setFamily)]
    pub fn set_family(&mut self, id: &str, degree: i32) -> Result<(), JsValue> {
        let spec = registry::family(id).map_err(to_js)?;
        let n = spec.check_degree(degree as i64).map_err(to_js)?;
        self.family = spec;
        self.degree = n;
        self.specs = spec.params(n);
        self.curve = None;
        Ok(())
    }

    /// Number of control points the current family and degree take.
    #[wasm_bindgen(js_name = pointCount)]
    pub fn point_count(&self) -> usize {
        self.family.control_points(self.degree)
    }

    /// Number of shape parameters the current family and degree take.
    #[wasm_bindgen(js_name = paramCount)]
    pub fn param_count(&self) -> usize {
        self.specs.len()
    }

    /// Pointer to the control-point input: 3·11 f64 (xyz per point).
    #[wasm_bindgen(js_name = controlPtr)]
    pub fn control_ptr(&self) -> *const f64 {
        self.control_in.as_ptr()
    }

    /// Pointer to the shape-parameter input: 11 f64.
    #[wasm_bindgen(js_name = paramsPtr)]
    pub fn params_ptr(&self) -> *const f64 {
        self.params_in.as_ptr()
    }

    /// Validates the inputs and samples: `samples` curve points (2..=100 000) with their
    /// curvature, the control polygon, and `plot_samples` values of every basis function
    /// (2..=4096). On error the previous outputs are kept unchanged.
    pub fn update(&mut self, samples: u32, plot_samples: u32) -> Result<(), JsValue> {
        let check = |what, v: u32, max| {
            if (v as usize) < 2 || v as usize > max {
                Err(CurveError::CountOutOfRange {
                    what,
                    value: v as i64,
                    min: 2,
                    max,
                })
            } else {
                Ok(v as usize)
            }
        };
        let s = check("samples", samples, MAX_SAMPLES).map_err(to_js)?;
        let ps = check("plot samples", plot_samples, MAX_PLOT_SAMPLES).map_err(to_js)?;
        self.rebuild().map_err(to_js)?;
        let Some(curve) = self.curve.as_ref() else {
            return Ok(());
        };
        let step = 1.0 / (s - 1) as f64;
        self.points.clear();
        self.curvature.clear();
        self.max_curvature = 0.0;
        self.undefined_curvature = 0;
        for i in 0..s {
            let t = i as f64 * step;
            let p = curve.point(t);
            self.points.extend_from_slice(&[p.x, p.y, p.z]);
            let k = match curve.curvature(t) {
                Some(k) => k,
                None => {
                    self.undefined_curvature += 1;
                    0.0
                }
            };
            self.max_curvature = self.max_curvature.max(k);
            self.curvature.push(k as f32);
        }
        let pts = &self.points;
        write_segments(
            &mut self.line,
            (0..s).map(|i| DVec3::new(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2])),
        );
        write_segments(&mut self.polygon, curve.points().iter().copied());
        let basis = curve.basis();
        let k = basis.count();
        self.basis_plot.clear();
        self.basis_plot.resize((k + 1) * ps, 0.0);
        let pstep = 1.0 / (ps - 1) as f64;
        for j in 0..ps {
            let v = basis.eval_array(j as f64 * pstep, 0);
            let mut sum = 0.0;
            for (i, vi) in v.iter().enumerate().take(k) {
                self.basis_plot[i * ps + j] = *vi as f32;
                sum += vi;
            }
            self.basis_plot[k * ps + j] = sum as f32;
        }
        Ok(())
    }

    /// After a successful update: bit i is set when parameter i lies outside its
    /// non-negativity range (the basis may then be negative; the UI warns).
    #[wasm_bindgen(js_name = warningMask)]
    pub fn warning_mask(&self) -> u32 {
        self.warning_mask
    }

    /// The messages for [`Sampler::warning_mask`] (allocates: call when the mask changes).
    pub fn warnings(&self) -> Vec<String> {
        let k = self.specs.len();
        self.family.warnings(self.degree, &self.params_in[..k])
    }

    /// Pointer to the sampled points: f64 xyz, `pointsLen` values.
    #[wasm_bindgen(js_name = pointsPtr)]
    pub fn points_ptr(&self) -> *const f64 {
        self.points.as_ptr()
    }

    /// Number of f64 values at `pointsPtr`.
    #[wasm_bindgen(js_name = pointsLen)]
    pub fn points_len(&self) -> usize {
        self.points.len()
    }

    /// Pointer to the polyline in segment layout: f32, `lineLen` values.
    #[wasm_bindgen(js_name = linePtr)]
    pub fn line_ptr(&self) -> *const f32 {
        self.line.as_ptr()
    }

    /// Number of f32 values at `linePtr` (6 per segment).
    #[wasm_bindgen(js_name = lineLen)]
    pub fn line_len(&self) -> usize {
        self.line.len()
    }

    /// Pointer to the control polygon in segment layout: f32, `polygonLen` values.
    #[wasm_bindgen(js_name = polygonPtr)]
    pub fn polygon_ptr(&self) -> *const f32 {
        self.polygon.as_ptr()
    }

    /// Number of f32 values at `polygonPtr`.
    #[wasm_bindgen(js_name = polygonLen)]
    pub fn polygon_len(&self) -> usize {
        self.polygon.len()
    }

    /// Pointer to the curvature at each sample (f32; 0 where undefined).
    #[wasm_bindgen(js_name = curvaturePtr)]
    pub fn curvature_ptr(&self) -> *const f32 {
        self.curvature.as_ptr()
    }

    /// Number of curvature values.
    #[wasm_bindgen(js_name = curvatureLen)]
    pub fn curvature_len(&self) -> usize {
        self.curvature.len()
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

    /// Pointer to the basis plot: for each function i = 0..n and then their sum, a row of
    /// `plot_samples` f32 values over t ∈ [0, 1].
    #[wasm_bindgen(js_name = basisPtr)]
    pub fn basis_ptr(&self) -> *const f32 {
        self.basis_plot.as_ptr()
    }

    /// Number of f32 values at `basisPtr`.
    #[wasm_bindgen(js_name = basisLen)]
    pub fn basis_len(&self) -> usize {
        self.basis_plot.len()
    }
}

impl Default for Sampler {
    fn default() -> Self {
        Self::new()
    }
}
