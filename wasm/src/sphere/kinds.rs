//! The table of curve kinds on S³ (thesis chapter 3) — the S³ counterpart of the R³
//! registry's `FAMILIES` — and everything read from it: ids, labels, point counts, the
//! parameters' labels and ranges, and validation.
//!
//! | id | thesis | points | parameters |
//! | --- | --- | --- | --- |
//! | `bezier` | Algorithm 1 (3.1.2) | 2..=11 (degree n = points − 1) | λ1..λn |
//! | `spline` | G¹ spline (3.2) | 2..=the caller's maximum | λ1, λ2, λ3 per segment |
//! | `cumulative` | cumulative basis (3.4) | exactly 4 | λ, μ |
//!
//! Adding a kind: its module under `sphere/`, one [`KINDS`] entry (and its [`Kind`]
//! variant), its arm in [`super::curve::S3Curve`], its Chinese name in
//! `web/src/i18n/names.zh.ts`. The front end reads this table (`s3Kinds`, JSON).

use crate::basis::gen_bernstein::{range as gb_range, MAX_DEGREE};
use crate::error::CurveError;

/// The kinds of curve on S³, in the order of [`KINDS`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Algorithm 1 (3.1.2), any degree 1..10.
    Bezier,
    /// The G¹ interpolating spline (3.2).
    Spline,
    /// The cumulative-basis curve (3.4).
    Cumulative,
}

/// How a kind's shape parameters are laid out, as lists of values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// One list of n = points − 1 values (the degree).
    Degree,
    /// One list of this many values per segment (points − 1 segments).
    PerSegment(usize),
    /// One list of this many values.
    Fixed(usize),
}

/// The non-negativity box of one entry of a parameter list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamBox {
    /// λ_i of the generalized Bernstein basis of degree n = the list's length (3.1.1): every
    /// slerp weight w_i of Algorithm 1 lies in [0, 1] exactly there.
    GenBernstein,
    /// [−3, 1], where the λμ-B basis (1.1) — and so the cumulative basis — is non-negative.
    LambdaMu,
}

/// One row of [`KINDS`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KindSpec {
    /// The kind.
    pub kind: Kind,
    /// Stable id (URLs, the facade).
    pub id: &'static str,
    /// English label (the UI's; the Chinese one is in `web/src/i18n`).
    pub label: &'static str,
    /// Thesis section.
    pub section: &'static str,
    /// The family named in point-count errors.
    pub family: &'static str,
    /// What its points are called in messages.
    pub what: &'static str,
    /// Fewest points.
    pub min_points: usize,
    /// Most points; `None`: the caller's maximum (the viewer holds 64, the API 4096).
    pub max_points: Option<usize>,
    /// The parameter lists.
    pub layout: Layout,
    /// Labels of a list's entries: one label, numbered 1..=len (`λ` → λ1, λ2, …), or one
    /// label per entry.
    pub labels: &'static [&'static str],
    /// Keys of a list's entries (URL and panel ids), like `labels`.
    pub keys: &'static [&'static str],
    /// The non-negativity box of every entry.
    pub param_box: ParamBox,
}

/// Defines [`KINDS`] and [`TABLE_TEXT`] from one list of rows.
macro_rules! kind_table {
    ($( $kind:ident {
        id: $id:literal, label: $label:literal, section: $section:literal,
        family: $family:literal, what: $what:literal,
        points: $min:expr, $max:expr, layout: $layout:expr,
        labels: [$($lab:literal),+], keys: [$($key:literal),+], param_box: $pbox:expr $(,)?
    } )+) => {
        /// The S³ kinds.
        pub const KINDS: [KindSpec; [$($id),+].len()] = [$(KindSpec {
            kind: Kind::$kind,
            id: $id,
            label: $label,
            section: $section,
            family: $family,
            what: $what,
            min_points: $min,
            max_points: $max,
            layout: $layout,
            labels: &[$($lab),+],
            keys: &[$($key),+],
            param_box: $pbox,
        }),+];

        /// The table's text for the front end (web/src/core/s3kinds.ts; the numbers are
        /// [`table_numbers`]): one line per kind in the order of [`KINDS`], fields separated
        /// by tabs: id, label, section, keys, labels — the last two each name followed by
        /// `,` (one name is numbered 1..=n, several name the entries one by one:
        /// [`Kind::list_label`]). A constant: it costs the wasm module no code.
        pub const TABLE_TEXT: &str = concat!($(
            $id, "\t", $label, "\t", $section, "\t", $($key, ","),+, "\t", $($lab, ","),+, "\n"
        ),+);
    };
}

kind_table! {
    Bezier {
        id: "bezier", label: "Algorithm 1 spherical Bézier", section: "3.1.2",
        family: "sphere-bezier", what: "control points",
        points: 2, Some(MAX_DEGREE + 1), layout: Layout::Degree,
        labels: ["λ"], keys: ["lambda"], param_box: ParamBox::GenBernstein,
    }
    Spline {
        id: "spline", label: "G¹ spherical spline", section: "3.2",
        family: "sphere-spline", what: "spline data points",
        points: 2, None, layout: Layout::PerSegment(3),
        labels: ["λ"], keys: ["lambda"], param_box: ParamBox::GenBernstein,
    }
    Cumulative {
        id: "cumulative", label: "Cumulative-basis curve", section: "3.4",
        family: "sphere-cumulative", what: "control points",
        points: 4, Some(4), layout: Layout::Fixed(2),
        labels: ["λ", "μ"], keys: ["lambda", "mu"], param_box: ParamBox::LambdaMu,
    }
}

/// The ranges of one shape parameter: the non-negativity box and the hard range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamRange {
    /// Lower end of the box where the basis is non-negative (all slerp weights in [0, 1]).
    pub min: f64,
    /// Upper end of that box.
    pub max: f64,
    /// Lower end of the accepted values.
    pub hard_min: f64,
    /// Upper end of the accepted values.
    pub hard_max: f64,
}

/// THE rule of the S³ hard ranges: the non-negativity box [lo, hi] widened by **twice** its
/// width on each side, [lo − 2w, hi + 2w] with w = hi − lo ([−11, 9] for [−3, 1]). R³ widens
/// by once its width (`registry`); S³ needs more, because the thesis's own sets go farther
/// beyond the box: the caption of Example 1 B has λ3 = 6, outside [−3, 1] widened once
/// ([−7, 5]). There the slerp weights extrapolate along the great circle (MATH.md), with a
/// warning. No kind and no parameter has an exception to this rule.
pub fn hard_range((lo, hi): (f64, f64)) -> ParamRange {
    let w = hi - lo;
    ParamRange {
        min: lo,
        max: hi,
        hard_min: lo - 2.0 * w,
        hard_max: hi + 2.0 * w,
    }
}

impl Kind {
    /// Its row of [`KINDS`].
    pub fn spec(self) -> &'static KindSpec {
        &KINDS[self as usize]
    }

    /// The kind with that id (`bezier`, `spline`, `cumulative`).
    pub fn from_id(id: &str) -> Result<Kind, CurveError> {
        KINDS
            .iter()
            .find(|k| k.id == id)
            .map(|k| k.kind)
            .ok_or_else(|| CurveError::UnknownFamily { id: id.to_owned() })
    }

    /// The id of this kind.
    pub fn id(self) -> &'static str {
        self.spec().id
    }

    /// What its points are called in messages.
    pub fn what(self) -> &'static str {
        self.spec().what
    }

    /// The most points: the table's, or `max_open` where the table leaves it to the caller.
    pub fn max_points(self, max_open: usize) -> usize {
        self.spec().max_points.unwrap_or(max_open)
    }

    /// An error unless `count` points (at most `max_open` where the table sets no maximum)
    /// suit this kind.
    pub fn check_points(self, count: usize, max_open: usize) -> Result<(), CurveError> {
        let s = self.spec();
        let (lo, hi) = (s.min_points, self.max_points(max_open));
        if (lo..=hi).contains(&count) {
            return Ok(());
        }
        Err(CurveError::PointCount {
            family: s.family,
            given: count,
            expected: match s.layout {
                _ if lo == hi => format!("exactly {lo}"),
                Layout::Degree => format!("{lo} to {hi} (degree {} to {})", lo - 1, hi - 1),
                _ => format!("{lo} to {hi} data points"),
            },
        })
    }

    /// The parameter lists for `count` points: (number of lists, values per list).
    pub fn shape(self, count: usize) -> (usize, usize) {
        let m = count.saturating_sub(1);
        match self.spec().layout {
            Layout::Degree => (1, m),
            Layout::PerSegment(per) => (m, per),
            Layout::Fixed(per) => (1, per),
        }
    }

    /// The number of shape parameters for `count` points.
    pub fn param_count(self, count: usize) -> usize {
        let (lists, per) = self.shape(count);
        lists * per
    }

    /// The box and hard range of entry `i` (0-based) of a list of `per` values.
    #[inline(never)]
    pub fn list_range(self, per: usize, i: usize) -> ParamRange {
        hard_range(match self.spec().param_box {
            ParamBox::GenBernstein => gb_range(per.max(1), i + 1),
            ParamBox::LambdaMu => (-3.0, 1.0),
        })
    }

    /// The label of entry `i` of a list (`λ2`, `μ`).
    pub fn list_label(self, i: usize) -> String {
        numbered(self.spec().labels, i)
    }

    /// The key of entry `i` of a list (`lambda2`, `mu`).
    pub fn list_key(self, i: usize) -> String {
        numbered(self.spec().keys, i)
    }
}

fn numbered(names: &[&str], i: usize) -> String {
    match names {
        [one] => format!("{one}{}", i + 1),
        _ => names[i].to_owned(),
    }
}

/// The ranges of flat parameter `k` of a curve of `kind` on `count` points.
pub fn param_range(kind: Kind, count: usize, k: usize) -> ParamRange {
    let per = kind.shape(count).1.max(1);
    kind.list_range(per, k % per)
}

/// The label of flat parameter `k` on `count` points (`λ2`, `segment 3 λ1`, `μ`).
pub fn param_label(kind: Kind, count: usize, k: usize) -> String {
    let per = kind.shape(count).1.max(1);
    let entry = kind.list_label(k % per);
    match kind.spec().layout {
        Layout::PerSegment(_) => format!("segment {} {entry}", k / per),
        _ => entry,
    }
}

/// Checks the parameter count and that every value is finite and in its hard range.
pub fn check_params(kind: Kind, count: usize, params: &[f64]) -> Result<(), CurveError> {
    let expected = kind.param_count(count);
    if params.len() != expected {
        return Err(CurveError::WrongLength {
            what: "shape parameters",
            expected,
            given: params.len(),
        });
    }
    for (k, &v) in params.iter().enumerate() {
        let r = param_range(kind, count, k);
        if !(v.is_finite() && v >= r.hard_min && v <= r.hard_max) {
            return Err(CurveError::ParamOutOfRange {
                param: param_label(kind, count, k),
                value: v,
                min: r.hard_min,
                max: r.hard_max,
            });
        }
    }
    Ok(())
}

/// The table for the front end (web/src/core/s3kinds.ts), compactly, in two parts.
///
/// Numbers, per kind in the order of [`KINDS`]: min points, max points (`max_open` where the
/// table leaves it to the caller), layout (0: one list of points − 1 values, 1: one list per
/// segment, 2: one fixed list), then every list length the kind takes (Algorithm 1: 1..10;
/// others one) as its length n followed by n × [box min, box max, hard min, hard max], then
/// 0 (no further list length).
pub fn table_numbers(max_open: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for s in &KINDS {
        let hi = s.kind.max_points(max_open);
        let (layout, pers) = match s.layout {
            Layout::Degree => (0.0, s.min_points - 1..hi),
            Layout::PerSegment(n) => (1.0, n..n + 1),
            Layout::Fixed(n) => (2.0, n..n + 1),
        };
        out.extend_from_slice(&[s.min_points as f64, hi as f64, layout]);
        for per in pers {
            out.push(per as f64);
            for j in 0..per {
                let r = s.kind.list_range(per, j);
                out.extend_from_slice(&[r.min, r.max, r.hard_min, r.hard_max]);
            }
        }
        out.push(0.0);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_in_the_order_of_the_enum_and_ids_round_trip() {
        for (i, k) in KINDS.iter().enumerate() {
            assert_eq!(k.kind as usize, i);
            assert_eq!(Kind::from_id(k.id).unwrap(), k.kind);
            assert_eq!(k.kind.spec(), k);
        }
        assert!(Kind::from_id("nope").is_err());
    }

    /// Inside the box every slerp weight of Algorithm 1 lies in [0, 1]; the hard range is
    /// the box widened by twice its width.
    #[test]
    fn boxes_are_where_the_weights_lie_in_the_unit_interval() {
        use crate::basis::GenBernstein;
        for n in 1..=MAX_DEGREE {
            for i in 0..n {
                let r = Kind::Bezier.list_range(n, i);
                let w = r.max - r.min;
                assert_eq!((r.hard_min, r.hard_max), (r.min - 2.0 * w, r.max + 2.0 * w));
                for (v, inside) in [(r.min, true), (r.max, true), (r.min - 0.01, false)] {
                    let mut l = vec![0.0; n];
                    l[i] = v;
                    let wi = GenBernstein::new(n, &l).weight(i + 1);
                    assert_eq!(
                        (-1e-12..=1.0 + 1e-12).contains(&wi),
                        inside,
                        "n {n} i {i} {v}"
                    );
                }
            }
        }
        assert_eq!(
            param_range(Kind::Cumulative, 4, 1),
            ParamRange {
                min: -3.0,
                max: 1.0,
                hard_min: -11.0,
                hard_max: 9.0
            }
        );
    }

    #[test]
    fn point_counts_and_labels() {
        assert!(Kind::Bezier.check_points(11, 64).is_ok());
        assert!(Kind::Bezier.check_points(12, 64).is_err());
        assert!(Kind::Spline.check_points(64, 64).is_ok());
        assert!(Kind::Spline.check_points(65, 64).is_err());
        assert!(Kind::Cumulative.check_points(5, 64).is_err());
        assert_eq!(param_label(Kind::Spline, 6, 7), "segment 2 λ2");
        assert_eq!(param_label(Kind::Bezier, 4, 2), "λ3");
        assert_eq!(param_label(Kind::Cumulative, 4, 1), "μ");
        assert_eq!(Kind::Cumulative.list_key(1), "mu");
        assert_eq!(Kind::Spline.param_count(6), 15);
    }

    #[test]
    fn the_published_table_holds_every_kind_and_list_length() {
        let t = TABLE_TEXT;
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), KINDS.len());
        assert_eq!(
            lines[0],
            "bezier\tAlgorithm 1 spherical Bézier\t3.1.2\tlambda,\tλ,"
        );
        assert_eq!(
            lines[2],
            "cumulative\tCumulative-basis curve\t3.4\tlambda,mu,\tλ,μ,"
        );
        let n = table_numbers(64);
        // Algorithm 1: 2..11 points, degree layout, lists of 1..10 entries (4 numbers each).
        assert_eq!(n[..5], [2.0, 11.0, 0.0, 1.0, -1.0]);
        let bezier_len = 3 + (1..=10).map(|k| 1 + 4 * k).sum::<usize>() + 1;
        assert_eq!(n[bezier_len - 1], 0.0);
        let spline = &n[bezier_len..bezier_len + 3 + 1 + 12 + 1];
        assert_eq!(spline[..4], [2.0, 64.0, 1.0, 3.0]);
        assert_eq!(spline[8..12], [-3.0, 3.0, -15.0, 15.0]);
        let cum = &n[bezier_len + 17..];
        assert_eq!(
            cum,
            [4.0, 4.0, 2.0, 2.0, -3.0, 1.0, -11.0, 9.0, -3.0, 1.0, -11.0, 9.0, 0.0]
        );
    }
}
