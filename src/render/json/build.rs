//! Filling the schema's types from a [`Derivation`]: its steps, the definitions of the named
//! symbols in their values, and the document around them.

use super::{Definition, Document, RecordField, Spellings, Step, finite, to_pretty};
use crate::formula::{Formula, GeneratorDefinition, GeneratorNames, ToFormula};
use crate::render::derivation::{angle_formula, note_text};
use crate::render::plain::plain;
use crate::scalar::ToF64;
use crate::trace::{self, Derivation, Value};

/// The exact value as plain-syntax strings (each coefficient's generator under its name in
/// `names`) and as `f64` numbers, coefficient by coefficient; a record's fields one after the
/// other, an angle or a closed form as one entry.
fn push_value<T: ToFormula + ToF64>(
    value: &Value<T>,
    names: &GeneratorNames,
    exact: &mut Vec<String>,
    float: &mut Vec<Option<f64>>,
) {
    match value {
        Value::Angle(a) => {
            exact.push(plain(&angle_formula(a.numer(), a.denom())));
            float.push(finite(crate::scalar::pi_fraction_to_f64(
                a.numer(),
                a.denom(),
            )));
        }
        Value::Formula(f, x) => {
            exact.push(plain(f));
            float.push(finite(*x));
        }
        Value::Record(fields) => {
            for (_, v) in fields {
                push_value(v, names, exact, float);
            }
        }
        other => {
            for c in other.coefficients() {
                exact.push(plain(&names.formula_of(c)));
                float.push(finite(c.to_f64()));
            }
        }
    }
}

/// The number of entries `value` takes in a step's `exact` and `f64` arrays.
fn entry_count<T>(value: &Value<T>) -> usize {
    match value {
        Value::Angle(_) | Value::Formula(..) => 1,
        Value::Record(fields) => fields.iter().map(|(_, v)| entry_count(v)).sum(),
        other => other.coefficients().len(),
    }
}

/// One step, named `names[index]`, its inputs the steps `input_steps` of `names` (see
/// [`Derivation::step_names`] and [`Derivation::input_steps`]), the generators in its exact
/// values under `generators`.
fn step<T: ToFormula + ToF64>(
    index: usize,
    step: &trace::Step<T>,
    names: &[String],
    input_steps: &[Option<usize>],
    generators: &GeneratorNames,
) -> Step {
    let (mut exact, mut float) = (Vec::new(), Vec::new());
    push_value(&step.value, generators, &mut exact, &mut float);
    let inputs = step
        .inputs
        .iter()
        .zip(input_steps)
        .map(|(label, holder)| match holder {
            Some(i) => names.get(*i).cloned().unwrap_or_else(|| label.id()),
            None => label.id(),
        })
        .collect();
    // a record says which entries of `exact` and `f64` are which field
    let fields = match &*step.value {
        Value::Record(fields) => Some(
            fields
                .iter()
                .map(|(name, v)| RecordField {
                    name: name.clone(),
                    kind: v.kind().to_owned(),
                    count: entry_count(v),
                })
                .collect(),
        ),
        _ => None,
    };
    Step {
        index,
        name: names.get(index).cloned().unwrap_or_else(|| step.label.id()),
        symbol: Spellings::of(&step.label.formula()),
        rule: step.rule.as_ref().map(Spellings::of),
        inputs,
        input_steps: input_steps.to_vec(),
        aliases: step.aliases.iter().map(trace::Label::id).collect(),
        operation: step.operation.id().to_owned(),
        description: step.operation.description().to_owned(),
        kind: step.value.kind().to_owned(),
        exact,
        float,
        note: step.note.as_ref().map(note_text),
        fields,
    }
}

impl From<&GeneratorDefinition> for Definition {
    /// The definition of a named symbol: its symbol, closed form (or the root named by its
    /// index), minimal polynomial, which real root it is and its value.
    fn from(def: &GeneratorDefinition) -> Definition {
        Definition {
            symbol: Spellings::of(&Formula::sym(def.symbol.clone())),
            // the closed form, or the root named by its index (`theta = root_of(p, 1)`)
            definition: Spellings::of(&def.formulas()[0]),
            equation: Spellings::of(&def.equation),
            root_index: def.root_index,
            real_roots: def.real_roots,
            float: finite(def.approximation),
        }
    }
}

/// # JSON
impl<T: ToFormula + ToF64> Derivation<T> {
    /// The definitions of the named symbols in the values (see the README's schema); empty when
    /// the values use none. Each carries the symbol the steps' `exact` strings use (`c`, or
    /// `c_1`, `c_2`, … when several fields' generators share it).
    #[must_use]
    pub fn json_definitions(&self) -> Vec<Definition> {
        self.definitions().iter().map(Definition::from).collect()
    }

    /// The steps as the schema's step objects (see the README's schema).
    #[must_use]
    pub fn json_steps(&self) -> Vec<Step> {
        let names = self.step_names();
        let holders = self.input_steps();
        let generators = self.generator_names();
        self.steps()
            .iter()
            .zip(&holders)
            .enumerate()
            .map(|(i, (s, h))| {
                crate::budget::check("rendering the steps");
                step(i, s, &names, h, &generators)
            })
            .collect()
    }

    /// The derivation as a JSON document: its steps and definitions, no title, summary or
    /// cross-check.
    #[must_use]
    pub fn json_document(&self) -> Document {
        Document {
            format: Document::FORMAT.to_owned(),
            version: Document::VERSION,
            title: None,
            summary: None,
            steps: self.json_steps(),
            definitions: self.json_definitions(),
            cross_check: None,
        }
    }

    /// The derivation as JSON text:
    /// `{"format": "exactdq-derivation", "version": 1, "steps": […], "definitions": […]}`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::paper::example_1_derivation;
    /// use exactdq::render::json::Document;
    /// use exactdq::Q3;
    /// let json = example_1_derivation::<Q3>()?.to_json();
    /// let doc: Document = serde_json::from_str(&json)?;
    /// let last = doc.steps.last().ok_or("no steps")?;
    /// assert_eq!(last.exact, ["-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)"]);
    /// assert!(json.contains("\"kind\": \"point\",\n      \"exact\": [\n        \"-1/3\",\n"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn to_json(&self) -> String {
        to_pretty(&self.json_document())
    }
}
