//! Conversion of core errors into JS `Error` objects with machine-readable fields.

use wasm_bindgen::JsValue;

use crate::error::CurveError;

fn set(obj: &js_sys::Error, key: &str, value: JsValue) {
    // Reflect::set fails only on frozen objects; a fresh Error is not.
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(key), &value);
}

/// A JS `Error` named `CurveError` whose message is [`CurveError::message`] (numbers as JS
/// writes them), with `code` and the variant's fields, so that the UI can say the same in
/// another language (`web/src/core/errors.ts`): `param`, `value`, `min`, `max` for range
/// errors (the degree's too), and `what`, `index`, `expected`, `given`, `family`, `id`,
/// `first`, `second` where the variant has them.
pub fn to_js(e: CurveError) -> JsValue {
    let err = js_sys::Error::new(&e.message(super::num));
    err.set_name("CurveError");
    set(&err, "code", JsValue::from_str(e.code()));
    let str = |k: &str, v: &str| set(&err, k, JsValue::from_str(v));
    let num = |k: &str, v: f64| set(&err, k, JsValue::from_f64(v));
    // `value`, `min`, `max` of a range error, after `name` = `label`.
    let range = |name: &str, label: &str, v: f64, lo: f64, hi: f64| {
        str(name, label);
        num("value", v);
        num("min", lo);
        num("max", hi);
    };
    match &e {
        CurveError::UnknownFamily { id } => str("id", id),
        CurveError::DegreeOutOfRange {
            family,
            degree,
            min,
            max,
        } => {
            str("family", family);
            range("param", "degree", *degree as f64, *min as f64, *max as f64);
        }
        CurveError::ParamOutOfRange {
            param,
            value,
            min,
            max,
        } => range("param", param, *value, *min, *max),
        CurveError::WrongLength {
            what,
            expected,
            given,
        } => {
            str("what", what);
            num("expected", *expected as f64);
            num("given", *given as f64);
        }
        CurveError::NotFinite { what, index } | CurveError::ZeroNorm { what, index } => {
            str("what", what);
            num("index", *index as f64);
        }
        CurveError::PointCount {
            family,
            given,
            expected,
        } => {
            str("family", family);
            num("given", *given as f64);
            str("expected", expected);
        }
        CurveError::NotSingle { family } => str("family", family),
        CurveError::NotPositive { param, value } => {
            str("param", param);
            num("value", *value);
        }
        CurveError::ZeroDenominator { what, value } => {
            str("what", what);
            num("value", *value);
        }
        CurveError::CountOutOfRange {
            what,
            value,
            min,
            max,
        } => range("what", what, *value as f64, *min as f64, *max as f64),
        CurveError::Antipodal {
            what,
            first,
            second,
        } => {
            str("what", what);
            num("first", *first as f64);
            num("second", *second as f64);
        }
    }
    err.into()
}
