//! [`R3Batch`]: an R³ curve of any registry family evaluated at caller-given t straight in
//! wasm memory — the zero-copy form of `evaluate` (issue 12). JS writes the control points and
//! parameters through views of [`R3Batch::control_ptr`] / [`R3Batch::params_ptr`], calls
//! [`R3Batch::set_curve`] (validated and built once), writes t through the view of
//! [`R3Batch::ts_ptr`], calls [`R3Batch::evaluate`] and reads xyz through [`R3Batch::out_ptr`].
//! Nothing is copied or allocated per call once the buffers have their size (they grow, and
//! their pointers and every view may change when wasm memory grows, only for a larger count).
//! The state and its checks are the core's [`Batch`].

use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::basis::MAX_FUNCTIONS;
use crate::batch::Batch;
use crate::curve::BasisBezier;

/// Capacity of the parameter input (f64), kept at its old path.
pub use crate::batch::MAX_R3_PARAMS;

/// Evaluates one R³ curve at many t through buffers in wasm memory.
#[wasm_bindgen]
pub struct R3Batch(Batch<BasisBezier>);

wrapper!(R3Batch(Batch<BasisBezier>));

#[wasm_bindgen]
impl R3Batch {
    /// An empty batch (no curve yet).
    #[wasm_bindgen(constructor)]
    pub fn new() -> R3Batch {
        R3Batch(Batch::new(vec![0.0; 3 * MAX_FUNCTIONS], MAX_R3_PARAMS))
    }

    /// Validates and builds the curve of `family`, `degree` on the first `points` control
    /// points and the first `params` parameters (the counts the caller wrote; a count the
    /// family does not take is a `wrong-length` error); returns `points`. Errors as `evaluate`.
    #[wasm_bindgen(js_name = setCurve)]
    pub fn set_curve(
        &mut self,
        family: &str,
        degree: i32,
        params: usize,
        points: usize,
    ) -> Result<usize, JsValue> {
        self.0.set_r3(family, degree, params, points).map_err(to_js)
    }

    /// Room for `count` parameter values t; returns the pointer to write them at (valid until
    /// the next call that may allocate: `tsPtr` with a larger count or `evaluate`).
    #[wasm_bindgen(js_name = tsPtr)]
    pub fn ts_ptr(&mut self, count: usize) -> *const f64 {
        self.0.reserve_ts(count).as_ptr()
    }

    /// Points (`order` 0) or derivatives (1, 2) at the first `count` t into the output
    /// buffer (xyz per t); returns the number of f64 written. t ∈ [0, 1], finite.
    pub fn evaluate(&mut self, order: u32, count: usize) -> Result<usize, JsValue> {
        self.0.evaluate_r3(order, count).map_err(to_js)
    }
}

getters!(R3Batch {
    "Capacity of the control point input, in points."
    max_points maxPoints -> usize = |_s| MAX_FUNCTIONS;
    "Capacity of the parameter input, in values."
    max_params maxParams -> usize = |_s| MAX_R3_PARAMS;
});

buffer_views!(R3Batch {
    "Pointer to the control points: xyz per point, room for the largest family."
    points: f64 => control_ptr controlPtr;
    "Pointer to the shape parameters (room for [`MAX_R3_PARAMS`])."
    params: f64 => params_ptr paramsPtr;
    "Pointer to the output (xyz per t), valid until the next `evaluate`."
    out: f64 => out_ptr outPtr;
});
