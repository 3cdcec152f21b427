//! The thin wasm-bindgen facade: the only module that knows JavaScript.
//!
//! It validates every input through the [`crate::registry`], turns a [`crate::error::CurveError`]
//! into a JS `Error` carrying `code`, `param`, `value`, `min`, `max` (see [`error`]), and hands
//! back typed arrays. [`api`] holds the stateless functions of the documented JS API;
//! [`sampler::Sampler`] is the copy-free path the viewer uses: inputs and outputs live in
//! reused buffers inside wasm memory that JS reads and writes through typed-array views.

/// The pointer (and length) getters of a facade type's buffers, which JS reads and writes
/// as typed-array views into wasm memory (no copy). Each entry `"doc" field: T => ptr jsPtr,
/// len jsLen;` makes `ptr(&self) -> *const T` (`self.field.as_ptr()`, documented by "doc") and
/// `len(&self) -> usize` (`self.field.len()`, in values of T), exported as `jsPtr` and `jsLen`;
/// an entry `"doc" field: T => ptr jsPtr;` makes the pointer getter alone (a buffer whose
/// length JS knows otherwise). `field` is reached through `Deref` on the core type the facade
/// type wraps. (The docs are plain string literals, one or more — a line each: wasm-bindgen
/// copies them into the `.d.ts`.)
macro_rules! buffer_views {
    ($ty:ty { $( $($doc:literal)+ $field:ident : $elem:ty => $ptr:ident $ptr_js:ident $(, $len:ident $len_js:ident)? ; )* }) => {
        #[wasm_bindgen]
        impl $ty {
            $(
                $(#[doc = $doc])+
                #[wasm_bindgen(js_name = $ptr_js)]
                pub fn $ptr(&self) -> *const $elem {
                    self.$field.as_ptr()
                }

                $(
                #[doc = "The number of values at the pointer of the same name (in values of its type, not bytes)."]
                #[wasm_bindgen(js_name = $len_js)]
                pub fn $len(&self) -> usize {
                    self.$field.len()
                }
                )?
            )*
        }
    };
}

/// The read-only getters of a facade type: each entry `"doc" name jsName -> T = |s| expr;`
/// makes `name(&self) -> T` (documented by "doc", exported as `jsName`) returning `expr` with
/// `s` bound to `&self` — a count, a flag or a statistic of the core value it wraps, read
/// after an update. (The docs are plain string literals, as in [`buffer_views!`].)
macro_rules! getters {
    ($ty:ty { $( $($doc:literal)+ $name:ident $js:ident -> $ret:ty = |$s:ident| $body:expr ; )* }) => {
        #[wasm_bindgen]
        impl $ty {
            $(
                $(#[doc = $doc])+
                #[wasm_bindgen(js_name = $js)]
                pub fn $name(&self) -> $ret {
                    let $s = self;
                    $body
                }
            )*
        }
    };
}

/// The impls of a facade type wrapping a core type, Graphite's `WasmBezier(Bezier)` shape
/// (`#[wasm_bindgen] pub struct Name(Core);`, declared beside the call so that its doc
/// comment reaches the `.d.ts` as written): `Deref` to the core type (so that
/// [`buffer_views!`] and the delegates reach its fields and methods), `Default`
/// (`Name::new()`) and `inner_mut` (the core value, for Rust callers and tests).
macro_rules! wrapper {
    ($name:ident($core:ty)) => {
        impl std::ops::Deref for $name {
            type Target = $core;
            fn deref(&self) -> &$core {
                &self.0
            }
        }

        impl Default for $name {
            fn default() -> Self {
                Self::new()
            }
        }

        impl $name {
            /// The core value itself, for Rust callers and tests.
            pub fn inner_mut(&mut self) -> &mut $core {
                &mut self.0
            }
        }
    };
}

#[cfg(feature = "r3")]
pub mod api;
#[cfg(feature = "api")]
pub mod arena;
#[cfg(feature = "api")]
pub mod batch;
pub mod error;
#[cfg(feature = "api")]
pub mod r3_constructions;
#[cfg(feature = "api")]
pub mod s3_constructions;
#[cfg(feature = "api")]
pub mod s3batch;
#[cfg(feature = "r3")]
pub mod sampler;
#[cfg(feature = "s3")]
pub mod sphere;
/// The zero-copy uniform Algorithm-1 sampler (fast kernels): in the library module only; the
/// viewer's S³ module has no use for it and its size is capped.
#[cfg(feature = "api")]
pub mod uniform;

#[cfg(feature = "r3")]
pub use sampler::Sampler;

/// Writes a number into a message or JSON text: in wasm by JavaScript's
/// `Number.prototype.toString` (no float formatting code in the module, see
/// [`crate::text`]); natively — the facade's unit tests — by Rust's `Display`.
#[cfg(target_arch = "wasm32")]
pub fn num(v: f64) -> String {
    js_sys::Number::from(v)
        .to_string_with_radix(10)
        .map(String::from)
        .unwrap_or_default()
}

/// Writes a number into a message or JSON text (natively: Rust's `Display`).
#[cfg(not(target_arch = "wasm32"))]
pub fn num(v: f64) -> String {
    crate::text::rust_num(v)
}
