//! Conversion of core errors into JS `Error` objects with machine-readable fields.

use wasm_bindgen::JsValue;

use crate::error::CurveError;

fn set(obj: &js_sys::Error, key: &str, value: JsValue) {
    // Reflect::set fails only on frozen objects; a fresh Error is not.
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(key), &value);
}

/// A JS `Error` named `CurveError` whose message is [`CurveError::message`] (numbers as JS
/// writes them), with `code`
/// and — for parameter errors — `param`, `value`, `min`, `max`.
pub fn to_js(e: CurveError) -> JsValue {
    let err = js_sys::Error::new(&e.message(super::num));
    err.set_name("CurveError");
    set(&err, "code", JsValue::from_str(e.code()));
    match &e {
        CurveError::ParamOutOfRange {
            param,
            value,
            min,
            max,
        } => {
            set(&err, "param", JsValue::from_str(param));
            set(&err, "value", JsValue::from_f64(*value));
            set(&err, "min", JsValue::from_f64(*min));
            set(&err, "max", JsValue::from_f64(*max));
        }
        CurveError::DegreeOutOfRange {
            degree, min, max, ..
        } => {
            set(&err, "param", JsValue::from_str("degree"));
            set(&err, "value", JsValue::from_f64(*degree as f64));
            set(&err, "min", JsValue::from_f64(*min as f64));
            set(&err, "max", JsValue::from_f64(*max as f64));
        }
        _ => {}
    }
    err.into()
}
