//! The registry as JSON, for the front end (panel, URL schema, validation messages).

use std::fmt::Write;

use super::{Topology, FAMILIES};
use crate::text::NumFmt;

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
/// defaultDegree, topology: {kind, window?, step?, closable?, defaultPoints?},
/// params: {"<n>": [{key, label, scope, min, max, hardMin, hardMax, default, stated?}]}}]`,
/// numbers written by `num` ([`crate::text`]: both choices write valid JSON numbers).
pub fn to_json(num: NumFmt) -> String {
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
            ",\"minDegree\":{},\"maxDegree\":{},\"defaultDegree\":{},",
            f.min_degree, f.max_degree, f.default_degree
        );
        match f.topology {
            Topology::Single => o.push_str("\"topology\":{\"kind\":\"single\"}"),
            Topology::Spline {
                window,
                step,
                closable,
                default_points,
            } => {
                let _ = write!(
                    o,
                    "\"topology\":{{\"kind\":\"spline\",\"window\":{window},\"step\":{step},\"closable\":{closable},\"defaultPoints\":{default_points}}}"
                );
            }
        }
        o.push_str(",\"params\":{");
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
                    ",\"scope\":\"{}\",\"min\":{},\"max\":{},\"hardMin\":{},\"hardMax\":{},\"default\":{}",
                    p.scope.name(),
                    num(p.min),
                    num(p.max),
                    num(p.hard_min),
                    num(p.hard_max),
                    num(p.default)
                );
                if let Some((lo, hi)) = p.stated {
                    let _ = write!(o, ",\"stated\":[{},{}]", num(lo), num(hi));
                }
                o.push('}');
            }
            o.push(']');
        }
        o.push_str("}}");
    }
    o.push(']');
    o
}
