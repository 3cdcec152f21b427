//! The S³ curves (chapter 3) at caller-given t in one batch: [`s3_evaluate_batch`], the
//! copying call, and [`S3Batch`], its zero-copy form (issue 12). Both run
//! [`S3Curve::values_at`]: Algorithm 1 (3.1.2) and the G¹ spline (3.2) points on the fast
//! kernels of [`crate::sphere::batch`], derivatives and the cumulative curve (3.4) by the
//! exact formulas with the per-curve work hoisted. The values agree with `s3Evaluate` to 1e-13.
//!
//! [`S3Batch`]: JS writes the points and parameters through views of
//! [`S3Batch::points_ptr`] / [`S3Batch::params_ptr`], calls [`S3Batch::set_curve`] (validated
//! and built once), writes t through the view of [`S3Batch::ts_ptr`], calls
//! [`S3Batch::evaluate`] and reads wxyz through [`S3Batch::out_ptr`]. Nothing is copied or
//! allocated per `evaluate` once the buffers have their size. The state and its checks are
//! the core's [`Batch`].

use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::batch::Batch;
use crate::error::CurveError;
use crate::sphere::curve::S3Curve;
use crate::sphere::spline::MAX_DATA_POINTS;

/// [`S3Curve::values_at`], kept at its old path.
pub fn values_at(c: &S3Curve, ts: &[f64], order: u32, out: &mut [f64]) -> Result<(), CurveError> {
    c.values_at(ts, order, out)
}

/// `s3Evaluate` in one batch on the fast kernels: the same arguments, the same values (to
/// 1e-13), the same errors; for a spline t is the chord-length u ∈ [0, t_m] (sorted t are
/// fastest: the segment is found once per run).
#[wasm_bindgen(js_name = s3EvaluateBatch)]
pub fn s3_evaluate_batch(
    kind: &str,
    points: &[f64],
    params: &[f64],
    tangent_scale: f64,
    ts: &[f64],
    order: u32,
) -> Result<Vec<f64>, JsValue> {
    crate::sphere::batch::evaluate(kind, points, params, tangent_scale, ts, order).map_err(to_js)
}

/// Evaluates one S³ curve at many t through buffers in wasm memory.
#[wasm_bindgen]
pub struct S3Batch(Batch<S3Curve>);

wrapper!(S3Batch(Batch<S3Curve>));

#[wasm_bindgen]
impl S3Batch {
    /// An empty batch (no curve yet); room for 4096 points and their parameters.
    #[wasm_bindgen(constructor)]
    pub fn new() -> S3Batch {
        S3Batch(Batch::new(
            vec![0.0; 4 * MAX_DATA_POINTS],
            3 * MAX_DATA_POINTS,
        ))
    }

    /// Validates and builds the curve of `kind` on the first `count` points and the first
    /// `params` parameters (the counts the caller wrote; a parameter count the kind does not
    /// take is a `wrong-length` error), tangent scale `tangent_scale` for a spline. Errors as
    /// `s3Evaluate`.
    #[wasm_bindgen(js_name = setCurve)]
    pub fn set_curve(
        &mut self,
        kind: &str,
        count: usize,
        params: usize,
        tangent_scale: f64,
    ) -> Result<(), JsValue> {
        self.0
            .set_s3(kind, count, params, tangent_scale)
            .map_err(to_js)
    }

    /// Room for `count` parameter values t; returns the pointer to write them at (valid until
    /// the next call that may allocate: `tsPtr` with a larger count or `evaluate`).
    #[wasm_bindgen(js_name = tsPtr)]
    pub fn ts_ptr(&mut self, count: usize) -> *const f64 {
        self.0.reserve_ts(count).as_ptr()
    }

    /// Points (`order` 0), first (1) or second (2, cumulative only) derivatives at the first
    /// `count` t into the output buffer (wxyz per t); returns the number of f64 written.
    pub fn evaluate(&mut self, order: u32, count: usize) -> Result<usize, JsValue> {
        self.0.evaluate_s3(order, count).map_err(to_js)
    }
}

getters!(S3Batch {
    "Capacity of the point input, in points (4096)."
    max_points maxPoints -> usize = |_s| MAX_DATA_POINTS;
    "Capacity of the parameter input, in values (3·4096)."
    max_params maxParams -> usize = |_s| 3 * MAX_DATA_POINTS;
});

buffer_views!(S3Batch {
    "Pointer to the points: wxyz per point (normalised when read), room for 4096."
    points: f64 => points_ptr pointsPtr;
    "Pointer to the flat parameters (bezier λ1..λn; spline λ1..λ3 per segment; λ, μ)."
    params: f64 => params_ptr paramsPtr;
    "Pointer to the output (wxyz per t), valid until the next `evaluate`."
    out: f64 => out_ptr outPtr;
});
