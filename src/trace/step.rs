//! A derivation step, its value, the operation that produced it, and notes.

use std::sync::Arc;

use super::Label;
use crate::algebra::{Conjugate, Dual, DualQuaternion, Quaternion};
use crate::formula::Formula;
use crate::shape::{Angle, Line, Matrix, Plane};

/// One step of a derivation: `label = rule = value`, produced by `operation`.
#[derive(Clone, Debug, PartialEq)]
pub struct Step<T> {
    /// What the quantity is called (`\alpha`, `\tilde{\xi}`).
    pub label: Label,
    /// The rule over the labels of the inputs (`\alpha_t \cdot \alpha_r`), if it says more than
    /// the label.
    pub rule: Option<Formula>,
    /// The labels of the inputs, in the order the operation takes them.
    pub inputs: Vec<Label>,
    /// The operation that produced the value.
    pub operation: Operation,
    /// The exact value, shared: steps that hold the same value (the language's `let c = q`
    /// after `let q = …`, traced) hold one copy of it ([`Step::shared`]). It compares with a
    /// plain [`Value`] (`step.value == Value::Scalar(2)`).
    pub value: Arc<Value<T>>,
    /// A remark shown with the step (for example where a book's label differs from the
    /// conjugate actually used).
    pub note: Option<Note>,
    /// Other labels the value goes by, under which later steps may take it as an input (the
    /// paper's ᾱ_r is also α̃_r, since α_r has no dual part). Not shown in LaTeX or text; JSON
    /// lists them, and [`Derivation::input_steps`](super::Derivation::input_steps) finds them.
    pub aliases: Vec<Label>,
}

impl<T> Step<T> {
    /// A step with no rule, inputs or note.
    #[must_use]
    pub fn new(label: Label, operation: Operation, value: Value<T>) -> Self {
        Step::shared(label, operation, Arc::new(value))
    }

    /// A step with no rule, inputs or note, holding a value other steps (or the caller) hold
    /// too: nothing is copied.
    ///
    /// # Examples
    /// ```
    /// use exactdq::trace::{Label, Operation, Step, Value};
    /// use std::sync::Arc;
    /// let v = Arc::new(Value::Vector([1, 2, 3]));
    /// let a = Step::shared(Label::user("a"), Operation::Given, Arc::clone(&v));
    /// let b = Step::shared(Label::user("b"), Operation::Evaluated, Arc::clone(&v));
    /// assert!(Arc::ptr_eq(&a.value, &b.value));
    /// assert_eq!(b.value, Value::Vector([1, 2, 3]));
    /// ```
    #[must_use]
    pub fn shared(label: Label, operation: Operation, value: Arc<Value<T>>) -> Self {
        Step {
            label,
            rule: None,
            inputs: Vec::new(),
            operation,
            value,
            note: None,
            aliases: Vec::new(),
        }
    }

    /// The same step with `rule`.
    #[must_use]
    pub fn with_rule(mut self, rule: Formula) -> Self {
        self.rule = Some(rule);
        self
    }

    /// The same step with the input labels `inputs`.
    #[must_use]
    pub fn with_inputs(mut self, inputs: impl IntoIterator<Item = Label>) -> Self {
        self.inputs = inputs.into_iter().collect();
        self
    }

    /// The same step, also known as `alias` (see [`Step::aliases`]).
    #[must_use]
    pub fn with_alias(mut self, alias: Label) -> Self {
        self.aliases.push(alias);
        self
    }

    /// The same step with `note`.
    #[must_use]
    pub fn with_note(mut self, note: Note) -> Self {
        self.note = Some(note);
        self
    }
}

/// A shared step value compares with a plain one: `step.value == Value::Scalar(2)`.
impl<T: PartialEq> PartialEq<Value<T>> for Arc<Value<T>> {
    fn eq(&self, other: &Value<T>) -> bool {
        **self == *other
    }
}

/// The exact value of a step.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Value<T> {
    /// A scalar.
    Scalar(T),
    /// A dual number `a + bε` (for example a norm α ᾱ).
    Dual(Dual<T>),
    /// A quaternion.
    Quaternion(Quaternion<T>),
    /// A dual quaternion.
    DualQuaternion(DualQuaternion<T>),
    /// A vector `(x, y, z)` (an axis, a translation).
    Vector([T; 3]),
    /// A point `[x, y, z]`.
    Point([T; 3]),
    /// A Plücker line: its direction `d` and its moment `m = p × d` (`p` any point on it).
    Line(Line<T>),
    /// A plane `n · x = offset`.
    Plane(Plane<T>),
    /// A matrix: a 3×3 rotation matrix, a 4×4 homogeneous matrix.
    Matrix(Matrix<T>),
    /// The exact angle `p·π/q`.
    Angle(Angle),
    /// A record of named values (the Chasles decomposition of a motion: its direction,
    /// moment, point, angle, displacement and pitch), shown `(name = value, …)`.
    Record(Vec<(String, Value<T>)>),
    /// An exact value written as a closed form that is not a field element (`acos(1/3)`,
    /// `6/pi`, `∞`), with its value rounded to `f64`.
    Formula(Formula, f64),
}

impl<T> Value<T> {
    /// References to the scalar coefficients in their canonical order (a dual quaternion's
    /// `[1, i, j, k, ε, εi, εj, εk]`; a line's direction then moment, a plane's normal then
    /// offset, a matrix's entries row by row, a record's fields' coefficients in order); empty
    /// for an angle and a closed form.
    #[must_use]
    pub fn coefficients(&self) -> Vec<&T> {
        match self {
            Value::Scalar(x) => vec![x],
            Value::Dual(d) => vec![&d.real, &d.dual],
            Value::Quaternion(q) => q.coefficient_refs().to_vec(),
            Value::DualQuaternion(dq) => dq.coefficient_refs().to_vec(),
            Value::Vector(v) | Value::Point(v) => v.iter().collect(),
            Value::Line(l) => l.direction.iter().chain(&l.moment).collect(),
            Value::Plane(p) => p.normal.iter().chain([&p.offset]).collect(),
            Value::Matrix(m) => m.entries().iter().collect(),
            Value::Record(fields) => fields.iter().flat_map(|(_, v)| v.coefficients()).collect(),
            Value::Angle(_) | Value::Formula(..) => Vec::new(),
        }
    }

    /// The same value with `f` applied to every scalar coefficient (an angle and a closed form
    /// are kept as they are).
    #[must_use]
    pub fn map<'a, U>(&'a self, f: &impl Fn(&'a T) -> U) -> Value<U> {
        let q = |q: &'a Quaternion<T>| Quaternion::new(f(&q.w), f(&q.x), f(&q.y), f(&q.z));
        match self {
            Value::Scalar(x) => Value::Scalar(f(x)),
            Value::Dual(d) => Value::Dual(Dual::new(f(&d.real), f(&d.dual))),
            Value::Quaternion(x) => Value::Quaternion(q(x)),
            Value::DualQuaternion(dq) => {
                Value::DualQuaternion(DualQuaternion::new(q(&dq.real), q(&dq.dual)))
            }
            Value::Vector(v) => Value::Vector(v.each_ref().map(f)),
            Value::Point(v) => Value::Point(v.each_ref().map(f)),
            Value::Line(l) => Value::Line(Line {
                direction: l.direction.each_ref().map(f),
                moment: l.moment.each_ref().map(f),
            }),
            Value::Plane(p) => Value::Plane(Plane {
                normal: p.normal.each_ref().map(f),
                offset: f(&p.offset),
            }),
            Value::Matrix(m) => Value::Matrix(m.map(f)),
            Value::Angle(a) => Value::Angle(*a),
            Value::Record(fields) => Value::Record(
                fields
                    .iter()
                    .map(|(name, v)| (name.clone(), v.map(f)))
                    .collect(),
            ),
            Value::Formula(x, approx) => Value::Formula(x.clone(), *approx),
        }
    }

    /// The kind of value, as JSON names it: `scalar`, `dual`, `quaternion`, `dual_quaternion`,
    /// `vector`, `point`, `line`, `plane`, `matrix`, `angle`, `record`, `formula`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "scalar",
            Value::Dual(_) => "dual",
            Value::Quaternion(_) => "quaternion",
            Value::DualQuaternion(_) => "dual_quaternion",
            Value::Vector(_) => "vector",
            Value::Point(_) => "point",
            Value::Line(_) => "line",
            Value::Plane(_) => "plane",
            Value::Matrix(_) => "matrix",
            Value::Angle(_) => "angle",
            Value::Record(_) => "record",
            Value::Formula(..) => "formula",
        }
    }
}

/// The operation that produced a step's value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Operation {
    /// Given data, not computed.
    Given,
    /// A point embedded as ξ = 1 + ε(x i + y j + z k).
    Point,
    /// A rotation axis scaled to unit length.
    AxisNormalisation,
    /// A rotation cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k).
    Rotation,
    /// A translation 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k).
    Translation,
    /// A product a · b.
    Product,
    /// A composition "first a, then b", the product b · a.
    Composition,
    /// One of the three conjugates.
    Conjugate(Conjugate),
    /// The sandwich α ξ α̃ that moves a point.
    Sandwich,
    /// The dual-number norm α ᾱ.
    Norm,
    /// The inverse ᾱ (α ᾱ)⁻¹.
    Inverse,
    /// The dual-number magnitude ‖α‖ = √(α ᾱ).
    Magnitude,
    /// The unit dual quaternion α / ‖α‖.
    Normalisation,
    /// A point read back from the εi, εj, εk slots.
    ReadBack,
    /// A point moved by a motion directly (without the two products of the sandwich).
    TransformPoint,
    /// An expression evaluated as written (a `let` or a book line of the language).
    Evaluated,
    /// The 3×3 rotation matrix of a motion's real part.
    RotationMatrix,
    /// The translation t = 2 d r̄ of a unit motion r + εd.
    MotionTranslation,
    /// The 4×4 homogeneous matrix [[R, t], [0, 1]] of a motion.
    HomogeneousMatrix,
    /// A Plücker line moved by a motion.
    TransformLine,
    /// A plane moved by a motion.
    TransformPlane,
    /// A screw motion cos(Θ/2) + sin(Θ/2)(û + εm), Θ = φ + εh.
    Screw,
    /// A power qⁿ or qᵗ of a motion.
    Power,
    /// The Chasles decomposition of a motion: its screw axis, angle, displacement and pitch.
    Chasles,
    /// A motion read from its homogeneous (or rotation) matrix.
    FromMatrix,
    /// A Plücker line from a point and a direction, or from a direction and a moment.
    Line,
    /// A plane n · x = offset.
    Plane,
    /// The screw-linear interpolation a (a⁻¹b)ᵗ.
    Sclerp,
}

impl Operation {
    /// A short machine name (`conjugate_combined`, `composition`, …), as JSON gives it.
    #[must_use]
    pub fn id(&self) -> &'static str {
        match self {
            Operation::Given => "given",
            Operation::Point => "point",
            Operation::AxisNormalisation => "axis_normalisation",
            Operation::Rotation => "rotation",
            Operation::Translation => "translation",
            Operation::Product => "product",
            Operation::Composition => "composition",
            Operation::Conjugate(Conjugate::Quaternion) => "conjugate_quaternion",
            Operation::Conjugate(Conjugate::Dual) => "conjugate_dual",
            Operation::Conjugate(Conjugate::Combined) => "conjugate_combined",
            Operation::Sandwich => "sandwich",
            Operation::Norm => "norm",
            Operation::Inverse => "inverse",
            Operation::Magnitude => "magnitude",
            Operation::Normalisation => "normalisation",
            Operation::ReadBack => "read_back",
            Operation::TransformPoint => "transform_point",
            Operation::Evaluated => "evaluated",
            Operation::RotationMatrix => "rotation_matrix",
            Operation::MotionTranslation => "motion_translation",
            Operation::HomogeneousMatrix => "homogeneous_matrix",
            Operation::TransformLine => "transform_line",
            Operation::TransformPlane => "transform_plane",
            Operation::Screw => "screw",
            Operation::Power => "power",
            Operation::Chasles => "chasles",
            Operation::FromMatrix => "from_matrix",
            Operation::Line => "line",
            Operation::Plane => "plane",
            Operation::Sclerp => "sclerp",
        }
    }

    /// A description for a reader, e.g. `combined conjugate r̄ − εd̄ (third kind)`.
    #[must_use]
    pub fn description(&self) -> &'static str {
        match self {
            Operation::Given => "given",
            Operation::Point => "point as a dual quaternion 1 + ε(x i + y j + z k)",
            Operation::AxisNormalisation => "axis scaled to unit length",
            Operation::Rotation => "rotation cos(φ/2) + sin(φ/2)(u₁ i + u₂ j + u₃ k)",
            Operation::Translation => "translation 1 + ε(v₁/2 i + v₂/2 j + v₃/2 k)",
            Operation::Product => "product",
            Operation::Composition => "composition: the later motion multiplies on the left",
            Operation::Conjugate(Conjugate::Quaternion) => {
                "quaternion conjugate r̄ + εd̄ (first kind)"
            }
            Operation::Conjugate(Conjugate::Dual) => "dual-number conjugate r − εd (second kind)",
            Operation::Conjugate(Conjugate::Combined) => "combined conjugate r̄ − εd̄ (third kind)",
            Operation::Sandwich => "the point moved by the sandwich α ξ α̃",
            Operation::Norm => "dual-number norm α ᾱ",
            Operation::Inverse => "inverse ᾱ (α ᾱ)⁻¹",
            Operation::Magnitude => "dual-number magnitude √(α ᾱ)",
            Operation::Normalisation => "unit dual quaternion α / ‖α‖",
            Operation::ReadBack => "the point read back from the εi, εj, εk coefficients",
            Operation::TransformPoint => "the point moved by the motion",
            Operation::Evaluated => "the expression evaluated as written",
            Operation::RotationMatrix => "rotation matrix of the real part r",
            Operation::MotionTranslation => "translation t = 2 d r̄ of the motion r + εd",
            Operation::HomogeneousMatrix => "homogeneous matrix [[R, t], [0, 1]]",
            Operation::TransformLine => {
                "the line moved: d' = R d, m' = R m + t × d' (the sandwich α (d + εm) ᾱ)"
            }
            Operation::TransformPlane => {
                "the plane moved: n' = R n, offset' = offset + n'·t (the sandwich α (n − ε·offset) α̃)"
            }
            Operation::Screw => "screw motion cos(Θ/2) + sin(Θ/2)(û + εm), Θ = φ + εh",
            Operation::Power => "power of a motion",
            Operation::Chasles => {
                "Chasles decomposition: screw axis (direction, moment, point), angle, displacement and pitch"
            }
            Operation::FromMatrix => "the motion of a homogeneous matrix [[R, t], [0, 1]]",
            Operation::Line => "Plücker line: direction d and moment m = p × d",
            Operation::Plane => "plane n · x = offset",
            Operation::Sclerp => "screw-linear interpolation a (a⁻¹b)ᵗ",
        }
    }
}

/// A part of a [`Note`]: text, or a formula set as mathematics.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum NotePart {
    /// Text (escaped in LaTeX output).
    Text(String),
    /// A formula.
    Math(Formula),
}

/// A remark attached to a step: text with formulas in it.
///
/// # Examples
/// ```
/// use exactdq::trace::Note;
/// use exactdq::formula::Formula;
/// let n = Note::new().text("equals ").math(Formula::int(1));
/// assert_eq!(n.parts().len(), 2);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Note {
    parts: Vec<NotePart>,
}

impl Note {
    /// An empty note.
    #[must_use]
    pub fn new() -> Self {
        Note::default()
    }

    /// The note followed by `text`.
    #[must_use]
    pub fn text(mut self, text: impl Into<String>) -> Self {
        self.parts.push(NotePart::Text(text.into()));
        self
    }

    /// The note followed by the formula `math`.
    #[must_use]
    pub fn math(mut self, math: Formula) -> Self {
        self.parts.push(NotePart::Math(math));
        self
    }

    /// The parts, in order.
    #[must_use]
    pub fn parts(&self) -> &[NotePart] {
        &self.parts
    }
}
