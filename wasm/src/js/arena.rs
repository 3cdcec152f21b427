//! The rotation-spline arena for JS (issue 16): delegates to
//! [`crate::sphere::arena::flat::arena`], where the layout of the result is documented. In
//! the library module only (cargo feature `api`), so that the viewer's S³ module stays
//! within its size budget.

use wasm_bindgen::prelude::*;

use super::error::to_js;
use crate::sphere::arena::flat;

/// The arena on flat wxyz keyframes: `times` one of `uniform`, `chordal`, `centripetal`,
/// `given` (then `givenTimes`, one per keyframe); `alignment` `given` or `predecessor`;
/// `methods` comma-separated ids (`slerp`, `squad`, `catmull-rom`, `kochanek-bartels`,
/// `barry-goldman`, `kim-kim-shin`, `shape-spline`, `cumulative`) with their parameters
/// concatenated in `params` (KB: T, C, B; shape spline: λ1, λ2, λ3, s; cumulative: λ, μ);
/// `samples` per method over [t0, tm]; `reference` the index of the reference method
/// (negative for none). Returns the flat result of [`flat::arena`].
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen(js_name = s3Arena)]
pub fn s3_arena(
    points: &[f64],
    times: &str,
    given_times: &[f64],
    alignment: &str,
    methods: &str,
    params: &[f64],
    samples: u32,
    reference: i32,
) -> Result<Vec<f64>, JsValue> {
    flat::arena(
        points,
        times,
        given_times,
        alignment,
        methods,
        params,
        samples,
        reference,
    )
    .map_err(to_js)
}
