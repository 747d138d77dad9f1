//! What a source's symbols mean: the `notation` statement's settings, in force from its line
//! on, read by both readers and the evaluator.
//!
//! The defaults are what most sources mean (README, "Notation"); a setting that no default
//! can decide (`k^11`, `cos(x)` without a backslash, an undeclared `e`) makes the claims that
//! depend on it *ambiguous* until a `notation` line decides.

use crate::language::LangError;
use crate::language::ast::{ConjugateKind, Mark};

/// The order of a quaternion written as a 4-tuple.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TupleOrder {
    /// `(w, x, y, z)`: w + xi + yj + zk (the default).
    #[default]
    Wxyz,
    /// `(x, y, z, w)`: xi + yj + zk + w.
    Xyzw,
}

/// What `\cdot` or `\times` means between two 3-vectors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VectorProduct {
    /// The dot product (`\cdot`'s default).
    Dot,
    /// The cross product (`\times`'s default).
    Cross,
    /// The quaternion product of the vectors as pure quaternions.
    Product,
}

/// Whether a decorated name (`\mathbf{A}`, `\vec{A}`, `\boldsymbol{A}`) and the plain one are
/// one name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Decorated {
    /// One name.
    Same,
    /// Two names.
    Distinct,
}

/// How a run of letters that spells a function (`cos`, `sin`, `sqrt`) is read without a
/// backslash.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Words {
    /// As the function.
    Functions,
    /// Letter by letter, each its own symbol (TeX's reading).
    Letters,
}

/// How `x^11` (a superscript of several digits without braces) is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Power {
    /// As `x^{11}`.
    Whole,
    /// As TeX sets it: `x^1 1`.
    Tex,
}

/// One `KEY = VALUE` of a `notation` statement.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Setting {
    /// `tuple = wxyz | xyzw`.
    Tuple(TupleOrder),
    /// `dual = LETTER`: the dual unit's letter (`e`, `\epsilon`, `E`, …).
    Dual(String),
    /// `\cdot = dot | cross | product`.
    Cdot(VectorProduct),
    /// `\times = dot | cross | product`.
    Times(VectorProduct),
    /// `MARK = conj1 | conj2 | conj3` (`^*`, `^\dagger`, `\bar`/`\overline`, `\hat`, `\tilde`).
    Conjugate(Mark, ConjugateKind),
    /// `\mathbf = same | distinct`.
    Decorated(Decorated),
    /// `words = functions | letters`.
    Words(Words),
    /// `power = whole | tex`.
    Power(Power),
}

/// The notation in force at a point of a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Notation {
    /// The order of 4-tuples.
    pub tuple: TupleOrder,
    /// Letters declared as the dual unit besides `\varepsilon`, `\epsilon`, `ε`.
    pub dual: Vec<String>,
    /// What a `notation \cdot = …` line declared; `None`: nothing (the dot product between
    /// two 3-vectors, both readings compared between two pure quaternions).
    pub cdot: Option<VectorProduct>,
    /// What a `notation \times = …` line declared; `None`: nothing (the cross product between
    /// two 3-vectors, both readings compared between two pure quaternions).
    pub times: Option<VectorProduct>,
    /// The conjugate each mark means, by [`Mark`] (`Bar`, `Hat`, `Tilde`, `Star`, `Dagger`).
    pub marks: [ConjugateKind; 5],
    /// Whether decorated and plain names are one; `None`: one, unless a file writes both.
    pub decorated: Option<Decorated>,
    /// Function words without a backslash; `None`: ambiguous.
    pub words: Option<Words>,
    /// `x^11`; `None`: ambiguous.
    pub power: Option<Power>,
}

impl Default for Notation {
    fn default() -> Self {
        Notation {
            tuple: TupleOrder::Wxyz,
            dual: Vec::new(),
            cdot: None,
            times: None,
            marks: [
                ConjugateKind::First,
                ConjugateKind::Second,
                ConjugateKind::Third,
                ConjugateKind::First,
                ConjugateKind::Third,
            ],
            decorated: None,
            words: None,
            power: None,
        }
    }
}

impl Notation {
    /// The conjugate `mark` means.
    #[must_use]
    pub fn conjugate(&self, mark: Mark) -> ConjugateKind {
        self.marks[mark_index(mark)]
    }

    /// What `\cdot` means between two 3-vectors: the declared product, the dot product by
    /// default.
    #[must_use]
    pub fn cdot(&self) -> VectorProduct {
        self.cdot.unwrap_or(VectorProduct::Dot)
    }

    /// What `\times` means between two 3-vectors: the declared product, the cross product by
    /// default.
    #[must_use]
    pub fn times(&self) -> VectorProduct {
        self.times.unwrap_or(VectorProduct::Cross)
    }

    /// The notation that `text` sets on top of the default: settings as a `notation`
    /// statement writes them after its keyword (`\cdot = dot, \hat = conj2`), one line or
    /// more, or whole `notation …` and `accent …` statements; what [`Options::notation`]
    /// takes, so that a document is read in it from its first line.
    ///
    /// # Errors
    /// A syntax error at the setting that is not one (an unknown key or value), with the
    /// keys or values there are; the error holds `text`, named `<notation>`.
    ///
    /// # Examples
    /// ```
    /// use exactdq::language::{ConjugateKind, Mark, Notation, VectorProduct};
    /// let n = Notation::read("\\cdot = cross, \\hat = conj3")?;
    /// assert_eq!(n.cdot(), VectorProduct::Cross);
    /// assert_eq!(n.conjugate(Mark::Hat), ConjugateKind::Third);
    /// let e = Notation::read("\\cdot = wedge").unwrap_err();
    /// assert!(e.to_string().starts_with("syntax error: `wedge` is not a value of `\\cdot`"));
    /// # Ok::<(), exactdq::language::LangError>(())
    /// ```
    ///
    /// [`Options::notation`]: crate::language::Options::notation
    pub fn read(text: &str) -> Result<Notation, LangError> {
        let settings = super::plain::notation_settings(text, &super::LanguageLimits::default())
            .map_err(|e| e.with_text(text).with_document("<notation>"))?;
        let mut n = Notation::default();
        for s in &settings {
            n.apply(s);
        }
        Ok(n)
    }

    /// This notation with `setting` applied.
    pub fn apply(&mut self, setting: &Setting) {
        match setting {
            Setting::Tuple(t) => self.tuple = *t,
            Setting::Dual(d) => {
                if !self.dual.contains(d) {
                    self.dual.push(d.clone());
                }
            }
            Setting::Cdot(p) => self.cdot = Some(*p),
            Setting::Times(p) => self.times = Some(*p),
            Setting::Conjugate(m, k) => self.marks[mark_index(*m)] = *k,
            Setting::Decorated(d) => self.decorated = Some(*d),
            Setting::Words(w) => self.words = Some(*w),
            Setting::Power(p) => self.power = Some(*p),
        }
    }
}

fn mark_index(mark: Mark) -> usize {
    match mark {
        Mark::Bar => 0,
        Mark::Hat => 1,
        Mark::Tilde => 2,
        Mark::Star => 3,
        Mark::Dagger => 4,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn read_takes_settings_statements_and_comments() {
        let n = Notation::read(
            "tuple = xyzw, \\cdot = cross\n# why\n\nnotation \\times = dot\naccent \\bar = conj3\n",
        )
        .unwrap();
        assert_eq!(n.tuple, TupleOrder::Xyzw);
        assert_eq!(n.cdot, Some(VectorProduct::Cross));
        assert_eq!(n.times, Some(VectorProduct::Dot));
        assert_eq!(n.conjugate(Mark::Bar), ConjugateKind::Third);
        assert_eq!(Notation::read("").unwrap(), Notation::default());
        // another statement is refused where it stands, on its own line
        let e = Notation::read("tuple = xyzw\nlet x = 1\n").unwrap_err();
        assert_eq!((e.span.start, e.span.end), (13, 16));
        assert!(e.to_string().contains("not a `let` statement"), "{e}");
        assert!(e.to_string().contains("--> <notation>:2:1"), "{e}");
        // a bad value points at itself
        let e = Notation::read("tuple = xyzw, \\cdot = wedge").unwrap_err();
        assert_eq!(e.span.text("tuple = xyzw, \\cdot = wedge"), "wedge");
    }

    #[test]
    fn defaults_and_settings() {
        let mut n = Notation::default();
        assert_eq!(n.conjugate(Mark::Star), ConjugateKind::First);
        assert_eq!(n.conjugate(Mark::Hat), ConjugateKind::Second);
        n.apply(&Setting::Conjugate(Mark::Star, ConjugateKind::Third));
        assert_eq!(n.conjugate(Mark::Star), ConjugateKind::Third);
        n.apply(&Setting::Dual("e".into()));
        n.apply(&Setting::Dual("e".into()));
        assert_eq!(n.dual, vec!["e".to_string()]);
        // a declared product is told from the default
        assert_eq!((n.cdot, n.cdot()), (None, VectorProduct::Dot));
        assert_eq!((n.times, n.times()), (None, VectorProduct::Cross));
        n.apply(&Setting::Times(VectorProduct::Cross));
        assert_eq!(
            (n.times, n.times()),
            (Some(VectorProduct::Cross), VectorProduct::Cross)
        );
    }
}
