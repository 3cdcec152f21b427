//! Numbers written into text — error messages, warnings, JSON — through a function chosen by
//! the caller. Natively that is Rust's shortest round-trip form ([`rust_num`]); the wasm
//! facade passes JavaScript's `Number.prototype.toString` instead, so the wasm modules carry
//! none of `core::fmt`'s float formatting (≈ 20 KB of code; docs/PERFORMANCE.md, payload) and
//! numbers read the way the JS side writes them.

/// Writes one number: finite values round-trip exactly (both forms are shortest
/// round-trip), `NaN` and `±inf`/`±Infinity` as themselves.
pub type NumFmt = fn(f64) -> String;

/// Rust's `Display` of an `f64` (e.g. `1.5`, `-3`, `0.0001`).
pub fn rust_num(v: f64) -> String {
    format!("{v}")
}
