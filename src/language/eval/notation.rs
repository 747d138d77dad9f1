//! What the notation decides in the evaluator: conjugate marks, readings of an ambiguous text,
//! and decorated names (`\mathbf{A}`) beside plain ones.

use std::collections::HashSet;

use super::{Evaluator, conjugate};
use crate::language::ast::{Expr, ExprKind, Mark, Program, Reading, StmtKind};
use crate::language::error::{AmbiguousReading, ErrorKind, LangError, ambiguous};
use crate::language::names::Name;
use crate::language::show::value_plain;
use crate::language::span::Span;
use crate::language::value::{LangScalar, Value};

/// A name's base and subscript: what a decorated and a plain spelling share.
pub(super) type Stem = (String, Option<String>, Option<crate::formula::Accent>);

/// Every name in `e` (in every reading of an ambiguous text).
pub(super) fn names_in(e: &Expr) -> Vec<&Name> {
    let mut out = Vec::new();
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Name(n) => out.push(n),
            ExprKind::Apply { name, .. } => out.push(name),
            _ => {}
        }
        stack.extend(e.children());
    }
    out
}

fn stem(n: &Name) -> Stem {
    (n.base.clone(), n.sub.clone(), n.accent)
}

/// The names the book lines of `program` write in two ways: decorated (`\mathbf{A}`) and
/// plain (`A`), or under two decorations (`\mathsf{S}` and `\mathbf{S}`); plain statements
/// (`let`, `claim`, `print`) do not count.
pub(super) fn decorated_conflicts(program: &Program) -> HashSet<Stem> {
    let mut ways: std::collections::HashMap<
        Stem,
        HashSet<Option<crate::language::names::Decoration>>,
    > = std::collections::HashMap::new();
    for stmt in &program.stmts {
        let parts: Vec<&Expr> = match &stmt.kind {
            StmtKind::Chain(parts) => parts.iter().collect(),
            StmtKind::Expr(e) => vec![e],
            _ => continue,
        };
        for n in parts.into_iter().flat_map(names_in) {
            ways.entry(stem(n)).or_default().insert(n.decoration);
        }
    }
    ways.into_iter()
        .filter(|(_, w)| w.len() > 1)
        .map(|(s, _)| s)
        .collect()
}

/// An error's one-line text for a reading that could not be evaluated.
fn why(e: &LangError) -> String {
    format!("{}: {}", e.kind.title(), e.message)
}

impl<T: LangScalar> Evaluator<'_, T> {
    /// The value `mark` (`^*`, `\overline`, …) gives `v` under the notation in force: a
    /// number is its own conjugate; a quaternion's conj1 and conj3 are q̄, its conj2 q; a dual
    /// number's conj2 and conj3 are a − bε, its conj1 itself; a dual quaternion by the kind.
    pub(super) fn conjugate_mark(
        &self,
        mark: Mark,
        v: &Value<T>,
        span: Span,
    ) -> Result<Value<T>, LangError> {
        let kind = self.notation.conjugate(mark);
        v.conjugate(conjugate(kind)).ok_or_else(|| {
            LangError::new(
                ErrorKind::Type,
                span,
                format!("{} has no conjugate", v.kind_words()),
            )
            .with_expected("a number, dual number, quaternion or dual quaternion")
        })
    }

    /// The value of a text that reads several ways: a reading that is a name the user bound
    /// wins outright; readings that all evaluate to the same value give it; otherwise an
    /// [`ErrorKind::Ambiguous`] error listing each reading (with its value, or why it has
    /// none). When no reading can be evaluated, the first reading's error.
    pub(super) fn ambiguous_value(
        &self,
        readings: &[Reading],
        span: Span,
        depth: usize,
    ) -> Result<Value<T>, LangError> {
        for r in readings {
            if let ExprKind::Name(n) = &r.expr.kind {
                if self.env.contains_key(&*self.key(n)) {
                    return self.lookup(n, r.expr.span);
                }
            }
        }
        let mut results = Vec::with_capacity(readings.len());
        for r in readings {
            match self.eval(&r.expr, depth) {
                Err(e) if super::stops_the_run(&e) => return Err(e),
                other => results.push(other),
            }
        }
        let first_ok = results.iter().find_map(|r| r.as_ref().ok());
        let Some(first) = first_ok else {
            return match results.into_iter().next() {
                Some(Err(e)) => Err(e),
                _ => Err(LangError::new(
                    ErrorKind::Type,
                    span,
                    "a text with no reading",
                )),
            };
        };
        let agree = results.iter().all(|r| {
            r.as_ref()
                .is_ok_and(|v| super::claims::same_value(first, v))
        });
        if agree {
            return Ok(first.clone());
        }
        let shown = readings
            .iter()
            .zip(&results)
            .map(|(r, v)| {
                AmbiguousReading::new(
                    r.meaning.clone(),
                    r.notation.clone(),
                    v.as_ref().map(value_plain).map_err(why),
                )
            })
            .collect();
        Err(ambiguous(span, shown))
    }

    /// The names of `parts` that the file writes both decorated and plain, while no `notation
    /// \mathbf` line decides whether they are one name.
    pub(super) fn undecided_names(&self, parts: &[Expr]) -> Vec<String> {
        if self.notation.decorated.is_some() || self.conflicts.is_empty() {
            return Vec::new();
        }
        let mut out: Vec<String> = Vec::new();
        for n in parts.iter().flat_map(names_in) {
            if self.conflicts.contains(&stem(n)) {
                let plain = n.clone().with_decoration(None).unaccented().to_string();
                if !out.contains(&plain) {
                    out.push(plain);
                }
            }
        }
        out
    }

    /// The readings of the claim `reference = part` that uses `names`, written both decorated
    /// and plain: one name (`notation \mathbf = same`) or two (`notation \mathbf =
    /// distinct`), each with the claim's verdict under it (or why it has none).
    pub(super) fn decorated_readings(
        &mut self,
        reference: &Expr,
        part: &Expr,
        names: &[String],
    ) -> Vec<AmbiguousReading> {
        let listed = names.join(", ");
        let mut verdict = |distinct: bool| {
            let before = std::mem::replace(&mut self.distinct, distinct);
            let v = self.claim_verdict(reference, part);
            self.distinct = before;
            v
        };
        let same = verdict(false);
        let distinct = verdict(true);
        vec![
            AmbiguousReading::new(
                format!("one name each for {listed}, however decorated (\\mathbf, \\vec, …)"),
                "notation \\mathbf = same",
                same,
            ),
            AmbiguousReading::new(
                format!(
                    "a name of its own for each way {listed} is written (plain, \\mathbf, \\vec, …)"
                ),
                "notation \\mathbf = distinct",
                distinct,
            ),
        ]
    }

    /// `reference = part` evaluated: `holds`, `fails: …`, or why it cannot be checked.
    fn claim_verdict(&self, reference: &Expr, part: &Expr) -> Result<String, String> {
        let mut values = Vec::with_capacity(2);
        for e in [reference, part] {
            let unbound = self.unbound(e);
            if !unbound.is_empty() {
                let names: Vec<String> = unbound.iter().map(|(n, _)| n.to_string()).collect();
                return Err(format!("it uses {}, which nobody bound", names.join(", ")));
            }
            values.push(self.eval(e, 0).map_err(|e| why(&e))?);
        }
        Ok(if super::claims::same_value(&values[0], &values[1]) {
            "holds".to_string()
        } else {
            format!(
                "fails: {} ≠ {}",
                value_plain(&values[0]),
                value_plain(&values[1])
            )
        })
    }
}

#[cfg(test)]
mod tests;
