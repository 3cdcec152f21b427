//! [`R3Batch`]: an R³ curve of any registry family evaluated at caller-given t straight in
//! wasm memory — the zero-copy form of `evaluate` (issue 12). JS writes the control points and
//! parameters through views of [`R3Batch::control_ptr`] / [`R3Batch::params_ptr`], calls
//! [`R3Batch::set_curve`] (validated and built once), writes t through the view of
//! [`R3Batch::ts_ptr`], calls [`R3Batch::evaluate`] and reads xyz through [`R3Batch::out_ptr`].
//! Nothing is copied or allocated per call once the buffers have their size (they grow, and
//! their pointers and every view may change when wasm memory grows, only for a larger count).

use wasm_bindgen::prelude::*;

use super::api::{check_order, check_ts, curve};
use super::error::to_js;
use crate::basis::MAX_FUNCTIONS;
use crate::curve::BasisBezier;
use crate::error::CurveError;

/// Capacity of the parameter input (f64).
pub const MAX_R3_PARAMS: usize = 4 * MAX_FUNCTIONS;

/// Evaluates one R³ curve at many t through buffers in wasm memory.
#[wasm_bindgen]
pub struct R3Batch {
    control: Vec<f64>,
    params: Vec<f64>,
    ts: Vec<f64>,
    out: Vec<f64>,
    curve: Option<BasisBezier>,
}

impl Default for R3Batch {
    fn default() -> Self {
        Self::new()
    }
}

impl R3Batch {
    fn set_inner(
        &mut self,
        family: &str,
        degree: i32,
        params: usize,
        points: usize,
    ) -> Result<usize, CurveError> {
        self.curve = None;
        let control = self
            .control
            .get(..3 * points)
            .ok_or(CurveError::CountOutOfRange {
                what: "control points",
                value: points as i64,
                min: 0,
                max: MAX_FUNCTIONS,
            })?;
        let p = self
            .params
            .get(..params)
            .ok_or(CurveError::CountOutOfRange {
                what: "shape parameters",
                value: params as i64,
                min: 0,
                max: MAX_R3_PARAMS,
            })?;
        let c = curve(family, degree, p, control)?;
        self.curve = Some(c);
        Ok(points)
    }

    fn eval_inner(&mut self, order: u32, count: usize) -> Result<usize, CurveError> {
        let c = self.curve.as_ref().ok_or(CurveError::CountOutOfRange {
            what: "curves set (call setCurve first)",
            value: 0,
            min: 1,
            max: 1,
        })?;
        let ts = self.ts.get(..count).ok_or(CurveError::WrongLength {
            what: "parameter values t (reserve them with tsPtr first)",
            expected: self.ts.len(),
            given: count,
        })?;
        let order = check_order(order)?;
        check_ts(ts)?;
        if self.out.len() < 3 * count {
            self.out.resize(3 * count, 0.0);
        }
        c.values_at(ts, order, &mut self.out[..3 * count]);
        Ok(3 * count)
    }
}

#[wasm_bindgen]
impl R3Batch {
    /// An empty batch (no curve yet).
    #[wasm_bindgen(constructor)]
    pub fn new() -> R3Batch {
        R3Batch {
            control: vec![0.0; 3 * MAX_FUNCTIONS],
            params: vec![0.0; MAX_R3_PARAMS],
            ts: Vec::new(),
            out: Vec::new(),
            curve: None,
        }
    }

    /// Pointer to the control points: xyz per point, room for the largest family.
    #[wasm_bindgen(js_name = controlPtr)]
    pub fn control_ptr(&self) -> *const f64 {
        self.control.as_ptr()
    }

    /// Pointer to the shape parameters (room for [`MAX_R3_PARAMS`]).
    #[wasm_bindgen(js_name = paramsPtr)]
    pub fn params_ptr(&self) -> *const f64 {
        self.params.as_ptr()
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
        self.set_inner(family, degree, params, points)
            .map_err(to_js)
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
        if self.ts.len() < count {
            self.ts.resize(count, 0.0);
        }
        self.ts.as_ptr()
    }

    /// Points (`order` 0) or derivatives (1, 2) at the first `count` t into the output
    /// buffer (xyz per t); returns the number of f64 written. t ∈ [0, 1], finite.
    pub fn evaluate(&mut self, order: u32, count: usize) -> Result<usize, JsValue> {
        self.eval_inner(order, count).map_err(to_js)
    }

    /// Pointer to the output (xyz per t), valid until the next `evaluate`.
    #[wasm_bindgen(js_name = outPtr)]
    pub fn out_ptr(&self) -> *const f64 {
        self.out.as_ptr()
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::analysis::ParamCurve3;

    #[test]
    fn evaluates_in_place_like_the_general_path_and_reports_bad_input() {
        let mut b = R3Batch::new();
        let p = [
            -3.0, -1.0, 0.2, -2.0, 2.0, 1.5, 2.0, 2.4, -1.5, 3.0, -1.0, 1.0,
        ];
        b.control[..12].copy_from_slice(&p);
        b.params[..2].copy_from_slice(&[1.0, -2.0]);
        assert!(b.eval_inner(0, 0).is_err(), "no curve yet");
        assert_eq!(b.set_inner("lambda_mu", 3, 2, 4).unwrap(), 4);
        b.ts_ptr(101);
        for (i, t) in b.ts.iter_mut().enumerate() {
            *t = i as f64 / 100.0;
        }
        let c = curve("lambda_mu", 3, &[1.0, -2.0], &p).unwrap();
        for order in 0..=2u32 {
            assert_eq!(b.eval_inner(order, 101).unwrap(), 303);
            for i in 0..101 {
                let e = c.eval(i as f64 / 100.0, order as usize);
                let o = &b.out[3 * i..3 * i + 3];
                let d = (o[0] - e.x)
                    .abs()
                    .max((o[1] - e.y).abs())
                    .max((o[2] - e.z).abs());
                assert!(d < 1e-13 * (1.0 + e.length()), "order {order}, t {i}: {d}");
            }
        }
        assert!(b.eval_inner(0, 102).is_err(), "more t than reserved");
        assert_eq!(
            b.eval_inner(3, 10).unwrap_err().code(),
            "count-out-of-range"
        );
        b.ts[5] = 1.5;
        assert_eq!(
            b.eval_inner(0, 10).unwrap_err().code(),
            "param-out-of-range"
        );
        b.ts[5] = f64::NAN;
        assert_eq!(b.eval_inner(0, 10).unwrap_err().code(), "not-finite");
        b.params[0] = 99.0;
        assert_eq!(
            b.set_inner("lambda_mu", 3, 2, 4).unwrap_err().code(),
            "param-out-of-range"
        );
        assert!(b.eval_inner(0, 1).is_err(), "a refused curve is not kept");
        assert!(b.set_inner("nope", 3, 2, 4).is_err());
        assert!(b.set_inner("lambda_mu", 3, MAX_R3_PARAMS + 1, 4).is_err());
        b.params[0] = 1.0;
        assert_eq!(
            b.set_inner("lambda_mu", 3, 1, 4).unwrap_err().code(),
            "wrong-length"
        );
        assert_eq!(
            b.set_inner("lambda_mu", 3, 2, 3).unwrap_err().code(),
            "wrong-length"
        );
        assert!(b.set_inner("lambda_mu", 3, 2, MAX_FUNCTIONS + 1).is_err());
    }
}
