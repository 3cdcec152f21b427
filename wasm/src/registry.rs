//! The registry of curve families: one table of data — ids, names, thesis sections, degree
//! ranges and, per degree, the shape parameters with their ranges and defaults. Validation
//! here, the UI panel and the URL schema (through [`to_json`]) all come from it.
//!
//! Every parameter has two ranges. The *non-negativity range* `[min, max]` is where the basis
//! is non-negative (sharp, MATH.md); values there are silent. The *hard range*
//! `[hard_min, hard_max]` extends it by its own width on each side — wide enough for the
//! thesis's own figures (figure 2-6 plots λ = 3 outside [−3, 1]) — and values between the
//! two ranges are accepted with a warning ([`FamilySpec::warnings`]). Values outside the hard
//! range, or not finite, are errors.

use std::fmt::Write;

use glam::DVec3;

use crate::basis::gen_bernstein::{self, GenBernstein, MAX_DEGREE};
use crate::basis::{FamilyBasis, LambdaMu};
use crate::error::CurveError;

/// One shape parameter of a family at a given degree.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSpec {
    /// Stable key, e.g. `lambda`, `mu`, `lambda3`.
    pub key: String,
    /// Display label, e.g. `λ`, `λ3`.
    pub label: String,
    /// Lower end of the non-negativity range.
    pub min: f64,
    /// Upper end of the non-negativity range.
    pub max: f64,
    /// Lower end of the hard range.
    pub hard_min: f64,
    /// Upper end of the hard range.
    pub hard_max: f64,
    /// Default value.
    pub default: f64,
}

impl ParamSpec {
    fn new(key: String, label: String, min: f64, max: f64) -> Self {
        let w = max - min;
        Self {
            key,
            label,
            min,
            max,
            hard_min: min - w,
            hard_max: max + w,
            default: 0.0,
        }
    }
}

/// One curve family.
#[derive(Clone, Copy, Debug)]
pub struct FamilySpec {
    /// Stable id used by the API and in URLs.
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// Thesis section.
    pub section: &'static str,
    /// One-line description.
    pub summary: &'static str,
    /// Smallest degree.
    pub min_degree: usize,
    /// Largest degree.
    pub max_degree: usize,
    /// Default degree.
    pub default_degree: usize,
    params: fn(usize) -> Vec<ParamSpec>,
}

fn lambda_mu_params(_n: usize) -> Vec<ParamSpec> {
    vec![
        ParamSpec::new("lambda".into(), "λ".into(), -3.0, 1.0),
        ParamSpec::new("mu".into(), "μ".into(), -3.0, 1.0),
    ]
}

fn gen_bernstein_params(n: usize) -> Vec<ParamSpec> {
    (1..=n)
        .map(|i| {
            let (lo, hi) = gen_bernstein::range(n, i);
            ParamSpec::new(format!("lambda{i}"), format!("λ{i}"), lo, hi)
        })
        .collect()
}

/// The table of families.
pub static FAMILIES: &[FamilySpec] = &[
    FamilySpec {
        id: "lambda_mu",
        name: "λμ-B cubic Bézier",
        section: "1.1",
        summary: "Cubic Bézier curve on the λμ-B basis: λ pulls the curve to P1, μ to P2.",
        min_degree: 3,
        max_degree: 3,
        default_degree: 3,
        params: lambda_mu_params,
    },
    FamilySpec {
        id: "gen_bernstein",
        name: "Generalized Bernstein Bézier",
        section: "3.1.1",
        summary: "Degree-n Bézier curve on the generalized Bernstein basis with λ1..λn.",
        min_degree: 1,
        max_degree: MAX_DEGREE,
        default_degree: 3,
        params: gen_bernstein_params,
    },
];

/// The family with this id.
pub fn family(id: &str) -> Result<&'static FamilySpec, CurveError> {
    FAMILIES
        .iter()
        .find(|f| f.id == id)
        .ok_or_else(|| CurveError::UnknownFamily { id: id.to_owned() })
}

impl FamilySpec {
    /// Checks `1 ≤ min_degree ≤ n ≤ max_degree`.
    pub fn check_degree(&self, n: i64) -> Result<usize, CurveError> {
        if n < self.min_degree as i64 || n > self.max_degree as i64 {
            return Err(CurveError::DegreeOutOfRange {
                family: self.id,
                degree: n,
                min: self.min_degree,
                max: self.max_degree,
            });
        }
        Ok(n as usize)
    }

    /// The shape parameters at degree n (n must be valid).
    pub fn params(&self, n: usize) -> Vec<ParamSpec> {
        (self.params)(n)
    }

    /// Number of control points of one curve at degree n.
    pub fn control_points(&self, n: usize) -> usize {
        n + 1
    }

    /// Checks the parameter count, finiteness and hard ranges.
    pub fn validate(&self, n: usize, values: &[f64]) -> Result<(), CurveError> {
        validate_values(&self.params(n), values)
    }

    /// One message per parameter outside its non-negativity range (values already valid).
    pub fn warnings(&self, n: usize, values: &[f64]) -> Vec<String> {
        self.params(n)
            .iter()
            .zip(values)
            .filter(|(s, v)| **v < s.min || **v > s.max)
            .map(|(s, v)| {
                format!(
                    "{} = {} is outside [{}, {}], where the basis is non-negative: \
                     the curve may leave the convex hull of its control polygon",
                    s.label, v, s.min, s.max
                )
            })
            .collect()
    }

    /// The validated basis for degree `n` and parameter values.
    pub fn basis(&self, n: i64, values: &[f64]) -> Result<FamilyBasis, CurveError> {
        let n = self.check_degree(n)?;
        self.validate(n, values)?;
        Ok(self.build(n, values))
    }

    /// The basis for an already validated degree and parameter values (no allocation).
    pub fn build(&self, n: usize, values: &[f64]) -> FamilyBasis {
        match self.id {
            "lambda_mu" => FamilyBasis::LambdaMu(LambdaMu::new(values[0], values[1])),
            _ => FamilyBasis::GenBernstein(GenBernstein::new(n, values)),
        }
    }
}

/// Checks `values` against `specs`: the count, finiteness and the hard ranges.
pub fn validate_values(specs: &[ParamSpec], values: &[f64]) -> Result<(), CurveError> {
    if values.len() != specs.len() {
        return Err(CurveError::WrongLength {
            what: "shape parameters",
            expected: specs.len(),
            given: values.len(),
        });
    }
    for (s, v) in specs.iter().zip(values) {
        if !v.is_finite() || *v < s.hard_min || *v > s.hard_max {
            return Err(CurveError::ParamOutOfRange {
                param: s.label.clone(),
                value: *v,
                min: s.hard_min,
                max: s.hard_max,
            });
        }
    }
    Ok(())
}

/// Bit i set when parameter i lies outside its non-negativity range (no allocation).
pub fn out_of_range_mask(specs: &[ParamSpec], values: &[f64]) -> u32 {
    specs
        .iter()
        .zip(values)
        .enumerate()
        .filter(|(_, (s, v))| **v < s.min || **v > s.max)
        .fold(0, |m, (i, _)| m | (1 << i))
}

/// Reads `count` control points from flat xyz coordinates, checking length and finiteness.
pub fn control_points(flat: &[f64], count: usize) -> Result<Vec<DVec3>, CurveError> {
    if flat.len() != 3 * count {
        return Err(CurveError::WrongLength {
            what: "control point coordinates",
            expected: 3 * count,
            given: flat.len(),
        });
    }
    if let Some(index) = flat.iter().position(|v| !v.is_finite()) {
        return Err(CurveError::NotFinite {
            what: "control point coordinates",
            index,
        });
    }
    Ok(flat
        .chunks_exact(3)
        .map(|c| DVec3::new(c[0], c[1], c[2]))
        .collect())
}

fn json_str(out: &mut String, s: &str) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

/// The whole registry as JSON: `[{id, name, section, summary, minDegree, maxDegree,
/// defaultDegree, params: {"<n>": [{key, label, min, max, hardMin, hardMax, default}]}}]`.
pub fn to_json() -> String {
    let mut o = String::from("[");
    for (fi, f) in FAMILIES.iter().enumerate() {
        if fi > 0 {
            o.push(',');
        }
        o.push_str("{\"id\":");
        json_str(&mut o, f.id);
        o.push_str(",\"name\":");
        json_str(&mut o, f.name);
        o.push_str(",\"section\":");
        json_str(&mut o, f.section);
        o.push_str(",\"summary\":");
        json_str(&mut o, f.summary);
        let _ = write!(
            o,
            ",\"minDegree\":{},\"maxDegree\":{},\"defaultDegree\":{},\"params\":{{",
            f.min_degree, f.max_degree, f.default_degree
        );
        for n in f.min_degree..=f.max_degree {
            if n > f.min_degree {
                o.push(',');
            }
            let _ = write!(o, "\"{n}\":[");
            for (pi, p) in f.params(n).iter().enumerate() {
                if pi > 0 {
                    o.push(',');
                }
                o.push_str("{\"key\":");
                json_str(&mut o, &p.key);
                o.push_str(",\"label\":");
                json_str(&mut o, &p.label);
                let _ = write!(
                    o,
                    ",\"min\":{},\"max\":{},\"hardMin\":{},\"hardMax\":{},\"default\":{}}}",
                    p.min, p.max, p.hard_min, p.hard_max, p.default
                );
            }
            o.push(']');
        }
        o.push_str("}}");
    }
    o.push(']');
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambda_mu_ranges() {
        let f = family("lambda_mu").unwrap();
        let p = f.params(3);
        assert_eq!(
            (p[0].min, p[0].max, p[0].hard_min, p[0].hard_max),
            (-3.0, 1.0, -7.0, 5.0)
        );
        // Figure 2-6's λ = 3 is accepted with a warning.
        assert!(f.validate(3, &[3.0, 0.0]).is_ok());
        assert_eq!(f.warnings(3, &[3.0, 0.0]).len(), 1);
        assert!(f.warnings(3, &[1.0, -3.0]).is_empty());
    }

    #[test]
    fn errors_name_param_value_and_range() {
        let f = family("lambda_mu").unwrap();
        let e = f.validate(3, &[0.0, 9.5]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "μ = 9.5 is outside the allowed range [-7, 5]"
        );
        let e = f.validate(3, &[f64::NAN, 0.0]).unwrap_err();
        assert!(e.to_string().contains("not a finite number"));
        let e = family("gen_bernstein").unwrap().basis(11, &[]).unwrap_err();
        assert_eq!(e.code(), "degree-out-of-range");
        assert!(family("nope").is_err());
        assert!(control_points(&[0.0, 1.0], 1).is_err());
        assert!(control_points(&[0.0, f64::INFINITY, 1.0], 1).is_err());
    }

    #[test]
    fn json_lists_every_family_and_degree() {
        let j = to_json();
        assert!(j.starts_with("[{\"id\":\"lambda_mu\""));
        assert!(j.contains("\"10\":[{\"key\":\"lambda1\""));
        assert_eq!(
            j.matches("\"hardMin\"").count(),
            2 + (1..=10).sum::<usize>()
        );
    }
}
