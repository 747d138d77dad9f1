//! JSON output, with a small hand-written writer (no serde): a derivation as an object with one
//! entry per step. The schema is in the README ("JSON schema").
//!
//! Exact values are strings in the plain syntax (`"4/3 - sqrt(3)"`), which exactdq's expression
//! language and SymPy's `sympify` both read; the `f64` values are JSON numbers (`null` for a
//! NaN or an infinity), correctly rounded (an angle p·π/q too: `scalar::pi_fraction_to_f64`).
//! Step names are unique within a document and every input is the name of the step that holds
//! it ([`Derivation::step_names`], [`Derivation::input_steps`]).

use super::derivation::{angle_formula, note_text};
use super::plain::plain;
use super::text::text;
use crate::escape::json_string;
use crate::formula::{GeneratorDefinition, GeneratorNames, ToFormula};
use crate::scalar::ToF64;
use crate::trace::{Derivation, Step, Value};
use std::fmt::Write as _;

/// A JSON value, as much as the derivation needs.
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A number; NaN and the infinities are written as `null`.
    Number(f64),
    /// An integer.
    Int(i64),
    /// A string, escaped when written.
    Str(String),
    /// An array.
    Array(Vec<Json>),
    /// An object, its keys in the given order.
    Object(Vec<(String, Json)>),
}

impl Json {
    /// A string value.
    pub fn str(s: impl Into<String>) -> Json {
        Json::Str(s.into())
    }

    /// An object from `(key, value)` pairs.
    pub fn object<'k>(pairs: impl IntoIterator<Item = (&'k str, Json)>) -> Json {
        Json::Object(pairs.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
    }

    /// The JSON text, indented by two spaces per level; arrays of numbers and strings stay on
    /// one line.
    ///
    /// # Examples
    /// ```
    /// use exactdq::render::Json;
    /// let j = Json::object([("a", Json::Array(vec![Json::Number(0.5), Json::Null])), ("b", Json::str("x\"y"))]);
    /// assert_eq!(j.to_pretty(), "{\n  \"a\": [0.5, null],\n  \"b\": \"x\\\"y\"\n}");
    /// ```
    #[must_use]
    pub fn to_pretty(&self) -> String {
        let mut out = String::new();
        self.write(&mut out, 0);
        out
    }

    fn is_flat(&self) -> bool {
        match self {
            Json::Array(items) => items
                .iter()
                .all(|i| !matches!(i, Json::Array(_) | Json::Object(_))),
            Json::Object(_) => false,
            _ => true,
        }
    }

    fn write(&self, out: &mut String, depth: usize) {
        let pad = |n: usize| "  ".repeat(n);
        match self {
            Json::Null => out.push_str("null"),
            Json::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            Json::Number(x) if x.is_finite() => {
                let _ = write!(out, "{x:?}");
            }
            Json::Number(_) => out.push_str("null"),
            Json::Int(n) => {
                let _ = write!(out, "{n}");
            }
            Json::Str(s) => out.push_str(&json_string(s)),
            Json::Array(items) if items.is_empty() => out.push_str("[]"),
            Json::Array(items) if self.is_flat() => {
                out.push('[');
                for (idx, item) in items.iter().enumerate() {
                    if idx > 0 {
                        out.push_str(", ");
                    }
                    item.write(out, depth);
                }
                out.push(']');
            }
            Json::Array(items) => {
                out.push_str("[\n");
                for (idx, item) in items.iter().enumerate() {
                    out.push_str(&pad(depth + 1));
                    item.write(out, depth + 1);
                    out.push_str(if idx + 1 < items.len() { ",\n" } else { "\n" });
                }
                out.push_str(&pad(depth));
                out.push(']');
            }
            Json::Object(pairs) if pairs.is_empty() => out.push_str("{}"),
            Json::Object(pairs) => {
                out.push_str("{\n");
                for (idx, (key, value)) in pairs.iter().enumerate() {
                    out.push_str(&pad(depth + 1));
                    out.push_str(&json_string(key));
                    out.push_str(": ");
                    value.write(out, depth + 1);
                    out.push_str(if idx + 1 < pairs.len() { ",\n" } else { "\n" });
                }
                out.push_str(&pad(depth));
                out.push('}');
            }
        }
    }
}

/// The exact value as plain-syntax strings (each coefficient's generator under its name in
/// `names`) and as `f64` numbers, coefficient by coefficient; a record's fields one after the
/// other, an angle or a closed form as one entry.
fn value_json<T: ToFormula + ToF64>(value: &Value<T>, names: &GeneratorNames) -> (Json, Json) {
    let (mut exact, mut float) = (Vec::new(), Vec::new());
    push_value_json(value, names, &mut exact, &mut float);
    (Json::Array(exact), Json::Array(float))
}

fn push_value_json<T: ToFormula + ToF64>(
    value: &Value<T>,
    names: &GeneratorNames,
    exact: &mut Vec<Json>,
    float: &mut Vec<Json>,
) {
    match value {
        Value::Angle { numer, denom } => {
            exact.push(Json::Str(plain(&angle_formula(*numer, *denom))));
            float.push(Json::Number(crate::scalar::pi_fraction_to_f64(
                *numer, *denom,
            )));
        }
        Value::Formula(f, x) => {
            exact.push(Json::Str(plain(f)));
            float.push(Json::Number(*x));
        }
        Value::Record(fields) => {
            for (_, v) in fields {
                push_value_json(v, names, exact, float);
            }
        }
        other => {
            for c in other.coefficients() {
                exact.push(Json::Str(plain(&names.formula_of(c))));
                float.push(Json::Number(c.to_f64()));
            }
        }
    }
}

/// The number of entries `value` takes in a step's `exact` and `f64` arrays.
fn entry_count<T>(value: &Value<T>) -> usize {
    match value {
        Value::Angle { .. } | Value::Formula(..) => 1,
        Value::Record(fields) => fields.iter().map(|(_, v)| entry_count(v)).sum(),
        other => other.coefficients().len(),
    }
}

/// A record's fields as JSON: `[{"name", "kind", "count"}, …]`, `count` the number of entries
/// the field takes in the step's `exact` and `f64` arrays.
fn fields_json<T>(fields: &[(String, Value<T>)]) -> Json {
    Json::Array(
        fields
            .iter()
            .map(|(name, v)| {
                let count = entry_count(v);
                Json::object([
                    ("name", Json::str(name.clone())),
                    ("kind", Json::str(v.kind())),
                    ("count", Json::Int(i64::try_from(count).unwrap_or(i64::MAX))),
                ])
            })
            .collect(),
    )
}

/// One step as a JSON object (see the README's schema), named `name`, its inputs the steps
/// `input_steps` of `names` (see [`Derivation::step_names`] and [`Derivation::input_steps`]),
/// the generators in its exact values under `generators`.
fn step_json<T: ToFormula + ToF64>(
    index: usize,
    step: &Step<T>,
    names: &[String],
    input_steps: &[Option<usize>],
    generators: &GeneratorNames,
) -> Json {
    let label = step.label.formula();
    let (exact, float) = value_json(&step.value, generators);
    let inputs = step
        .inputs
        .iter()
        .zip(input_steps)
        .map(|(label, holder)| match holder {
            Some(i) => Json::Str(names.get(*i).cloned().unwrap_or_else(|| label.id())),
            None => Json::Str(label.id()),
        });
    let index_of = |holder: &Option<usize>| match holder {
        Some(i) => Json::Int(i64::try_from(*i).unwrap_or(i64::MAX)),
        None => Json::Null,
    };
    let mut object = Json::object([
        ("index", Json::Int(i64::try_from(index).unwrap_or(i64::MAX))),
        (
            "name",
            Json::Str(names.get(index).cloned().unwrap_or_else(|| step.label.id())),
        ),
        ("symbol", formula_json(&label)),
        ("rule", step.rule.as_ref().map_or(Json::Null, formula_json)),
        ("inputs", Json::Array(inputs.collect())),
        (
            "input_steps",
            Json::Array(input_steps.iter().map(index_of).collect()),
        ),
        (
            "aliases",
            Json::Array(step.aliases.iter().map(|a| Json::Str(a.id())).collect()),
        ),
        ("operation", Json::str(step.operation.id())),
        ("description", Json::str(step.operation.description())),
        ("kind", Json::str(step.value.kind())),
        ("exact", exact),
        ("f64", float),
        (
            "note",
            step.note
                .as_ref()
                .map_or(Json::Null, |n| Json::Str(note_text(n))),
        ),
    ]);
    // a record says which entries of `exact` and `f64` are which field
    if let (Value::Record(fields), Json::Object(pairs)) = (&step.value, &mut object) {
        pairs.push(("fields".to_owned(), fields_json(fields)));
    }
    object
}

/// A formula in its three spellings, `{"latex", "text", "plain"}`.
fn formula_json(f: &crate::formula::Formula) -> Json {
    Json::object([
        ("latex", Json::Str(super::latex(f))),
        ("text", Json::Str(text(f))),
        ("plain", Json::Str(plain(f))),
    ])
}

/// One definition of a named symbol as a JSON object (see the README's schema).
pub fn definition_json(def: &GeneratorDefinition) -> Json {
    Json::object([
        (
            "symbol",
            formula_json(&crate::formula::Formula::sym(def.symbol.clone())),
        ),
        // the closed form, or the root named by its index (`theta = root_of(p, 1)`)
        ("definition", formula_json(&def.formulas()[0])),
        ("equation", formula_json(&def.equation)),
        (
            "root_index",
            Json::Int(i64::try_from(def.root_index).unwrap_or(i64::MAX)),
        ),
        (
            "real_roots",
            Json::Int(i64::try_from(def.real_roots).unwrap_or(i64::MAX)),
        ),
        ("f64", Json::Number(def.approximation)),
    ])
}

/// # JSON
impl<T: ToFormula + ToF64> Derivation<T> {
    /// The definitions of the named symbols in the values, as a JSON array (see the README's
    /// schema); empty when the values use none. Each carries the symbol the steps' `exact`
    /// strings use (`c`, or `c_1`, `c_2`, … when several fields' generators share it).
    #[must_use]
    pub fn to_json_definitions(&self) -> Json {
        Json::Array(self.definitions().iter().map(definition_json).collect())
    }

    /// The steps as a JSON array of step objects (see the README's schema).
    #[must_use]
    pub fn to_json_steps(&self) -> Json {
        let names = self.step_names();
        let holders = self.input_steps();
        let generators = self.generator_names();
        Json::Array(
            self.steps()
                .iter()
                .zip(&holders)
                .enumerate()
                .map(|(i, (s, h))| step_json(i, s, &names, h, &generators))
                .collect(),
        )
    }

    /// The derivation as JSON text:
    /// `{"format": "exactdq-derivation", "version": 1, "steps": […], "definitions": […]}`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::paper::example_1_derivation;
    /// use exactdq::Q3;
    /// let json = example_1_derivation::<Q3>()?.to_json();
    /// assert!(json.contains(r#""exact": ["-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)"]"#));
    /// # Ok::<(), exactdq::Error>(())
    /// ```
    #[must_use]
    pub fn to_json(&self) -> String {
        let mut s = Json::object([
            ("format", Json::str("exactdq-derivation")),
            ("version", Json::Int(1)),
            ("steps", self.to_json_steps()),
            ("definitions", self.to_json_definitions()),
        ])
        .to_pretty();
        s.push('\n');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_escaped_nested_json() {
        let j = Json::object([
            ("nan", Json::Number(f64::NAN)),
            ("neg", Json::Number(-0.25)),
            ("one", Json::Number(1.0)),
            (
                "list",
                Json::Array(vec![Json::object([("k", Json::str("\u{1}\n"))])]),
            ),
            ("empty", Json::Array(vec![])),
        ]);
        assert_eq!(
            j.to_pretty(),
            "{\n  \"nan\": null,\n  \"neg\": -0.25,\n  \"one\": 1.0,\n  \"list\": [\n    {\n      \"k\": \"\\u0001\\n\"\n    }\n  ],\n  \"empty\": []\n}"
        );
    }
}
