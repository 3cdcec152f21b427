//! Conversion of core errors into JS `Error` objects with machine-readable fields.

use wasm_bindgen::JsValue;

use crate::error::{CurveError, Field};

/// A JS `Error` named `CurveError` whose message is [`CurveError::message`] (numbers as JS
/// writes them), with `code` and the variant's fields ([`CurveError::fields`]), so that the
/// UI can say the same in another language (`web/src/core/errors.ts`): `param`, `value`,
/// `min`, `max` for range errors (the degree's too), and `what`, `index`, `expected`,
/// `given`, `family`, `id`, `first`, `second` where the variant has them.
pub fn to_js(e: CurveError) -> JsValue {
    let err = coded_error(&e.message(super::num), e.code());
    e.fields(|key, value| {
        let value = match value {
            Field::Str(s) => JsValue::from_str(s),
            Field::Num(x) => JsValue::from_f64(x),
        };
        set_field(&err, key, value);
    });
    err.into()
}

/// A JS `Error` named `CurveError` with `message` and the field `code`.
pub fn coded_error(message: &str, code: &str) -> js_sys::Error {
    let err = js_sys::Error::new(message);
    err.set_name("CurveError");
    set_field(&err, "code", JsValue::from_str(code));
    err
}

/// Sets the field `key` of `err`.
pub fn set_field(err: &js_sys::Error, key: &str, value: JsValue) {
    // Reflect::set fails only on frozen objects; a fresh Error is not.
    let _ = js_sys::Reflect::set(err, &JsValue::from_str(key), &value);
}
