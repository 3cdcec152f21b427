//! Conversion of core errors into JS `Error` objects with machine-readable fields.

use wasm_bindgen::JsValue;

use crate::error::{CurveError, Field};

/// A JS `Error` named `CurveError` whose message is [`CurveError::message`] (numbers as JS
/// writes them), with `code` and the variant's fields ([`CurveError::fields`]), so that the
/// UI can say the same in another language (`web/src/core/errors.ts`): `param`, `value`,
/// `min`, `max` for range errors (the degree's too), and `what`, `index`, `expected`,
/// `given`, `family`, `id`, `first`, `second` where the variant has them.
pub fn to_js(e: CurveError) -> JsValue {
    let err = js_sys::Error::new(&e.message(super::num));
    err.set_name("CurveError");
    let set = |key: &str, value: Field<'_>| {
        let value = match value {
            Field::Str(s) => JsValue::from_str(s),
            Field::Num(x) => JsValue::from_f64(x),
        };
        // Reflect::set fails only on frozen objects; a fresh Error is not.
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str(key), &value);
    };
    set("code", Field::Str(e.code()));
    e.fields(set);
    err.into()
}
