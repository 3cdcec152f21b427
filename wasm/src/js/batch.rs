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

/// Capacity of the parameter input (f64).
pub const MAX_R3_PARAMS: usize = 4 * MAX_FUNCTIONS;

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

    /// Capacity of the control point input, in points.
    #[wasm_bindgen(js_name = maxPoints)]
    pub fn max_points(&self) -> usize {
        MAX_FUNCTIONS
    }

    /// Capacity of the parameter input, in values.
    #[wasm_bindgen(js_name = maxParams)]
    pub fn max_params(&self) -> usize {
        MAX_R3_PARAMS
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
buffer_views!(R3Batch {
    "Pointer to the control points: xyz per point, room for the largest family."
    points: f64 => control_ptr controlPtr;
    "Pointer to the shape parameters (room for [`MAX_R3_PARAMS`])."
    params: f64 => params_ptr paramsPtr;
    "Pointer to the output (xyz per t), valid until the next `evaluate`."
    out: f64 => out_ptr outPtr;
});

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::ParamCurve3;
    use crate::registry::bezier_curve as curve;

    #[test]
    fn evaluates_in_place_like_the_general_path_and_reports_bad_input() {
        let mut b = R3Batch::new();
        let p = [
            -3.0, -1.0, 0.2, -2.0, 2.0, 1.5, 2.0, 2.4, -1.5, 3.0, -1.0, 1.0,
        ];
        b.0.points[..12].copy_from_slice(&p);
        b.0.params[..2].copy_from_slice(&[1.0, -2.0]);
        assert!(b.0.evaluate_r3(0, 0).is_err(), "no curve yet");
        assert_eq!(b.0.set_r3("lambda_mu", 3, 2, 4).unwrap(), 4);
        b.ts_ptr(101);
        for (i, t) in b.0.ts.iter_mut().enumerate() {
            *t = i as f64 / 100.0;
        }
        let c = curve("lambda_mu", 3, &[1.0, -2.0], &p).unwrap();
        for order in 0..=2u32 {
            assert_eq!(b.0.evaluate_r3(order, 101).unwrap(), 303);
            for i in 0..101 {
                let e = c.eval(i as f64 / 100.0, order as usize);
                let o = &b.0.out[3 * i..3 * i + 3];
                let d = (o[0] - e.x)
                    .abs()
                    .max((o[1] - e.y).abs())
                    .max((o[2] - e.z).abs());
                assert!(d < 1e-13 * (1.0 + e.length()), "order {order}, t {i}: {d}");
            }
        }
        assert!(b.0.evaluate_r3(0, 102).is_err(), "more t than reserved");
        assert_eq!(
            b.0.evaluate_r3(3, 10).unwrap_err().code(),
            "count-out-of-range"
        );
        b.0.ts[5] = 1.5;
        assert_eq!(
            b.0.evaluate_r3(0, 10).unwrap_err().code(),
            "param-out-of-range"
        );
        b.0.ts[5] = f64::NAN;
        assert_eq!(b.0.evaluate_r3(0, 10).unwrap_err().code(), "not-finite");
        b.0.params[0] = 99.0;
        assert_eq!(
            b.0.set_r3("lambda_mu", 3, 2, 4).unwrap_err().code(),
            "param-out-of-range"
        );
        assert!(
            b.0.evaluate_r3(0, 1).is_err(),
            "a refused curve is not kept"
        );
        assert!(b.0.set_r3("nope", 3, 2, 4).is_err());
        assert!(b.0.set_r3("lambda_mu", 3, MAX_R3_PARAMS + 1, 4).is_err());
        b.0.params[0] = 1.0;
        assert_eq!(
            b.0.set_r3("lambda_mu", 3, 1, 4).unwrap_err().code(),
            "wrong-length"
        );
        assert_eq!(
            b.0.set_r3("lambda_mu", 3, 2, 3).unwrap_err().code(),
            "wrong-length"
        );
        assert!(b.0.set_r3("lambda_mu", 3, 2, MAX_FUNCTIONS + 1).is_err());
    }
}
