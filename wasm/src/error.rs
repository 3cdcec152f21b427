//! Typed errors of the core. Every failure that user input can cause is one of these values,
//! with a message that names the offending parameter, its value and the allowed range.

use std::fmt;

use crate::text::{rust_num, NumFmt};

/// What went wrong, precisely enough for the UI to say so and keep the rest of the state.
#[derive(Clone, Debug, PartialEq)]
pub enum CurveError {
    /// No family of that id in the [`crate::registry`].
    UnknownFamily {
        /// The id that was asked for.
        id: String,
    },
    /// The degree is outside what the family supports.
    DegreeOutOfRange {
        /// Family id.
        family: &'static str,
        /// Degree asked for.
        degree: i64,
        /// Smallest supported degree.
        min: usize,
        /// Largest supported degree.
        max: usize,
    },
    /// A shape parameter lies outside its hard range (or is not finite).
    ParamOutOfRange {
        /// Parameter label, e.g. `λ` or `λ2`.
        param: String,
        /// The offending value.
        value: f64,
        /// Lower end of the hard range.
        min: f64,
        /// Upper end of the hard range.
        max: f64,
    },
    /// An array has the wrong number of entries.
    WrongLength {
        /// What the array holds, e.g. `control points`.
        what: &'static str,
        /// Entries expected.
        expected: usize,
        /// Entries given.
        given: usize,
    },
    /// A coordinate or parameter value is NaN or infinite.
    NotFinite {
        /// What the array holds.
        what: &'static str,
        /// Index of the first non-finite entry.
        index: usize,
    },
    /// A polygon has a number of points the family cannot use.
    PointCount {
        /// Family id.
        family: &'static str,
        /// Points given.
        given: usize,
        /// What would be valid, in words (e.g. "4 + 2·k for k ≥ 0").
        expected: String,
    },
    /// The family is a spline, not one curve with one basis.
    NotSingle {
        /// Family id.
        family: &'static str,
    },
    /// A value that must be strictly positive (a spacing Δ, a shape parameter r or β1) is not.
    NotPositive {
        /// Parameter label, e.g. `Δ2` or `β1 at joint 3`.
        param: String,
        /// The offending value.
        value: f64,
    },
    /// A construction divides by a quantity that these parameter values make zero (or that
    /// overflows): e.g. the denominator of g_j in the Beta-spline (2.2.2).
    ZeroDenominator {
        /// The quantity, in the thesis's terms and with its index.
        what: String,
        /// Its value.
        value: f64,
    },
    /// A count (samples, derivative order) is outside its range.
    CountOutOfRange {
        /// What is counted.
        what: &'static str,
        /// The value given.
        value: i64,
        /// Smallest allowed.
        min: usize,
        /// Largest allowed.
        max: usize,
    },
    /// A quaternion is zero and cannot be normalised onto the unit sphere S³.
    ZeroNorm {
        /// What the array holds.
        what: &'static str,
        /// Index of the zero entry.
        index: usize,
    },
    /// Two points of S³ are antipodal (to within `sphere::ANTIPODAL_TOLERANCE`): the
    /// great circle through them — so their slerp, bisector and the log of their quotient — is
    /// not determined.
    Antipodal {
        /// What the points are.
        what: &'static str,
        /// Index of the first point of the pair.
        first: usize,
        /// Index of the second point of the pair.
        second: usize,
    },
}

impl CurveError {
    /// A short machine-readable code (stable: the JS side switches on it).
    pub fn code(&self) -> &'static str {
        match self {
            CurveError::UnknownFamily { .. } => "unknown-family",
            CurveError::DegreeOutOfRange { .. } => "degree-out-of-range",
            CurveError::ParamOutOfRange { .. } => "param-out-of-range",
            CurveError::WrongLength { .. } => "wrong-length",
            CurveError::NotFinite { .. } => "not-finite",
            CurveError::CountOutOfRange { .. } => "count-out-of-range",
            CurveError::PointCount { .. } => "point-count",
            CurveError::NotSingle { .. } => "not-single",
            CurveError::NotPositive { .. } => "not-positive",
            CurveError::ZeroDenominator { .. } => "zero-denominator",
            CurveError::ZeroNorm { .. } => "zero-norm",
            CurveError::Antipodal { .. } => "antipodal",
        }
    }
}

impl CurveError {
    /// The message in English, with numbers written by `num` (see [`crate::text`]): it names
    /// the offending parameter or array, its value and what would be valid.
    pub fn message(&self, num: NumFmt) -> String {
        match self {
            CurveError::UnknownFamily { id } => format!("unknown curve family \"{id}\""),
            CurveError::DegreeOutOfRange {
                family,
                degree,
                min,
                max,
            } => format!(
                "degree n = {degree} is outside the range [{min}, {max}] of family {family}"
            ),
            CurveError::ParamOutOfRange {
                param,
                value,
                min,
                max,
            } => {
                let (v, lo, hi) = (num(*value), num(*min), num(*max));
                if value.is_finite() {
                    format!("{param} = {v} is outside the allowed range [{lo}, {hi}]")
                } else {
                    format!("{param} = {v} is not a finite number (allowed range [{lo}, {hi}])")
                }
            }
            CurveError::WrongLength {
                what,
                expected,
                given,
            } => format!("{what}: expected {expected} values, got {given}"),
            CurveError::NotFinite { what, index } => {
                format!("{what}: entry {index} is not a finite number")
            }
            CurveError::PointCount {
                family,
                given,
                expected,
            } => format!("{family} cannot use {given} control points: it needs {expected}"),
            CurveError::NotSingle { family } => format!(
                "{family} is a spline of several segments, not a single curve with one basis"
            ),
            CurveError::NotPositive { param, value } => {
                format!("{param} = {} must be a positive number", num(*value))
            }
            CurveError::ZeroDenominator { what, value } => format!(
                "{what} = {} vanishes for these parameters: the construction divides by it",
                num(*value)
            ),
            CurveError::CountOutOfRange {
                what,
                value,
                min,
                max,
            } => format!("{what} = {value} is outside the range [{min}, {max}]"),
            CurveError::ZeroNorm { what, index } => {
                format!("{what}: entry {index} is zero and has no direction on S³")
            }
            CurveError::Antipodal {
                what,
                first,
                second,
            } => format!(
                "{what}: entries {first} and {second} are antipodal on S³, so the great circle \
                 through them is not determined"
            ),
        }
    }
}

/// The value of one machine-readable field of a [`CurveError`] ([`CurveError::fields`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Field<'a> {
    /// A text: an id, a label, a description.
    Str(&'a str),
    /// A number (counts as f64).
    Num(f64),
}

impl CurveError {
    /// Calls `f` with each of the variant's fields besides `code`, in a fixed order, for a
    /// caller that hands them on
    /// (the facade sets them on a JS `Error`, so that the UI can say the same in another
    /// language): `param`, `value`, `min`, `max` for range errors (the degree's too, as
    /// `param` = "degree"; a count's range names its `what` instead of `param`), and `what`,
    /// `index`, `expected`, `given`, `family`, `id`, `first`, `second` where the variant has
    /// them.
    pub fn fields(&self, mut f: impl FnMut(&'static str, Field<'_>)) {
        use Field::{Num, Str};
        /// `name` = `label`, then `value`, `min`, `max` of a range error.
        fn range(
            f: &mut impl FnMut(&'static str, Field<'_>),
            name: &'static str,
            label: &str,
            v: f64,
            lo: f64,
            hi: f64,
        ) {
            f(name, Field::Str(label));
            f("value", Field::Num(v));
            f("min", Field::Num(lo));
            f("max", Field::Num(hi));
        }
        match self {
            CurveError::UnknownFamily { id } => f("id", Str(id)),
            CurveError::DegreeOutOfRange {
                family,
                degree,
                min,
                max,
            } => {
                f("family", Str(family));
                range(
                    &mut f,
                    "param",
                    "degree",
                    *degree as f64,
                    *min as f64,
                    *max as f64,
                );
            }
            CurveError::ParamOutOfRange {
                param,
                value,
                min,
                max,
            } => range(&mut f, "param", param, *value, *min, *max),
            CurveError::WrongLength {
                what,
                expected,
                given,
            } => {
                f("what", Str(what));
                f("expected", Num(*expected as f64));
                f("given", Num(*given as f64));
            }
            CurveError::NotFinite { what, index } | CurveError::ZeroNorm { what, index } => {
                f("what", Str(what));
                f("index", Num(*index as f64));
            }
            CurveError::PointCount {
                family,
                given,
                expected,
            } => {
                f("family", Str(family));
                f("given", Num(*given as f64));
                f("expected", Str(expected));
            }
            CurveError::NotSingle { family } => f("family", Str(family)),
            CurveError::NotPositive { param, value } => {
                f("param", Str(param));
                f("value", Num(*value));
            }
            CurveError::ZeroDenominator { what, value } => {
                f("what", Str(what));
                f("value", Num(*value));
            }
            CurveError::CountOutOfRange {
                what,
                value,
                min,
                max,
            } => range(
                &mut f,
                "what",
                what,
                *value as f64,
                *min as f64,
                *max as f64,
            ),
            CurveError::Antipodal {
                what,
                first,
                second,
            } => {
                f("what", Str(what));
                f("first", Num(*first as f64));
                f("second", Num(*second as f64));
            }
        }
    }
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(rust_num))
    }
}

impl std::error::Error for CurveError {}
