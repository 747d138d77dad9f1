//! Book chains and claims: which part is the reference, a definition's name, the verdict on
//! every other part, and the components in which two values differ.

use super::stops_the_run;
use super::{ClaimResult, Difference, Entry, Evaluator, Verdict, conjugate, mark_of};
use crate::language::ast::{Expr, ExprKind, Mark, MulOp, Stmt};
use crate::language::error::{ErrorKind, LangError};
use crate::language::show::plain_closed;
use crate::language::span::Span;
use crate::language::value::{LangScalar, Value};
use crate::trace::{Operation, Step};

impl<T: LangScalar> Evaluator<'_, T> {
    /// Records an error met reading or evaluating the book text at `span` as a claim that was
    /// not checked, so the rest of the file is still checked.
    pub(super) fn book_error(&mut self, stmt: &Stmt, span: Span, err: &LangError) {
        let (line, _) = crate::language::span::line_col(self.source, span.start);
        let verdict = if err.kind == ErrorKind::Ambiguous {
            Verdict::Ambiguous(err.readings().to_vec())
        } else {
            let mut message = format!("{}: {}", err.kind.title(), err.message);
            if let Some(x) = &err.expected {
                message.push_str(&format!("; expected {x}"));
            }
            if let Some(h) = &err.suggestion {
                message.push_str(&format!("; {h}"));
            }
            let (err_line, err_col) = crate::language::span::line_col(self.source, err.span.start);
            message.push_str(&format!(" (at {err_line}:{err_col})"));
            Verdict::Error(message)
        };
        self.out.claims.push(ClaimResult {
            line,
            chain: stmt.span,
            part: span,
            reference: span,
            index: 0,
            parts: 1,
            verdict,
        });
    }

    /// A book chain: a definition of its first part when that is a name not yet bound, and a
    /// claim for every other `=`.
    pub(super) fn chain(&mut self, stmt: &Stmt, parts: &[Expr]) -> Result<(), LangError> {
        if let Some(defined) = self.function_definition(stmt, parts) {
            return defined;
        }
        let undecided = self.undecided_names(parts);
        let before = self.out.claims.len();
        self.chain_parts(stmt, parts)?;
        if undecided.is_empty() {
            return Ok(());
        }
        // `\mathbf{A}` beside `A` with no `notation \mathbf` line: every claim reads two ways
        let claims: Vec<(usize, Span)> = self.out.claims[before..]
            .iter()
            .map(|c| (c.index, c.reference))
            .collect();
        for (offset, (idx, reference)) in claims.into_iter().enumerate() {
            let (Some(part), Some(reference)) =
                (parts.get(idx), parts.iter().find(|p| p.span == reference))
            else {
                continue;
            };
            let readings = self.decorated_readings(reference, part, &undecided);
            self.out.claims[before + offset].verdict = Verdict::Ambiguous(readings);
        }
        Ok(())
    }

    /// [`chain`](Self::chain), the notation decided.
    fn chain_parts(&mut self, stmt: &Stmt, parts: &[Expr]) -> Result<(), LangError> {
        // a name whose definition could not be evaluated is not defined again by a later line
        // (`Q = 2 \div …` unreadable, then `Q = 0.9962 + …`): that line is about the name
        if let ExprKind::Name(n) = &parts[0].kind
            && !self.failed.is_empty()
            && let Some(line) = self.failed.get(&*self.key(n)).copied()
            && !self.is_bound(n)
        {
            let why = vec![format!(
                "{n} (its definition on line {line} could not be evaluated)"
            )];
            let values = vec![None; parts.len()];
            let missing = vec![why; parts.len()];
            let errors = vec![None; parts.len()];
            return self.compare_parts(stmt, parts, &values, &missing, &errors, 0);
        }
        let defines = match &parts[0].kind {
            ExprKind::Name(n) if !self.is_bound(n) => Some(n.clone()),
            _ => None,
        };
        // `det = v \times u = …`: a word of unbound letters labels the chain
        let label = defines.is_none() && parts.len() > 1 && self.is_word(&parts[0]);
        let mut values: Vec<Option<Value<T>>> = Vec::with_capacity(parts.len());
        let mut missing: Vec<Vec<String>> = Vec::with_capacity(parts.len());
        let mut errors: Vec<Option<LangError>> = vec![None; parts.len()];
        for (idx, p) in parts.iter().enumerate() {
            if idx == 0 && (defines.is_some() || label) {
                values.push(None);
                missing.push(Vec::new());
                continue;
            }
            let unbound = self.unbound(p);
            if unbound.is_empty() {
                let label = match (&defines, values.iter().any(Option::is_some)) {
                    (Some(n), false) => Some(n.label()),
                    _ => None,
                };
                let v = if label.is_some() {
                    self.top(p, label).map(std::sync::Arc::unwrap_or_clone)
                } else {
                    self.eval(p, 0)
                };
                match v {
                    Ok(v) => values.push(Some(v)),
                    // the time limit stops the run; any other error, a field limit too, is this
                    // part's, reported in place
                    Err(e) if stops_the_run(&e) => return Err(e),
                    Err(e) => {
                        values.push(None);
                        errors[idx] = Some(e);
                    }
                }
                missing.push(Vec::new());
            } else {
                values.push(None);
                missing.push(unbound.into_iter().map(|(n, _)| n.to_string()).collect());
            }
        }
        let Some(name) = defines else {
            self.record_conjugate(&parts[0], values.first().cloned().flatten());
            let reference = values.iter().position(Option::is_some).unwrap_or(0);
            return self.compare_parts(stmt, parts, &values, &missing, &errors, reference);
        };
        let Some(def) = values.iter().position(Option::is_some) else {
            // nothing could be evaluated: every part is not checked, the name stays unbound;
            // when a part failed (not only names nobody bound), the name is remembered so that
            // a later line does not silently define it again
            if errors.iter().any(Option::is_some) {
                self.failed.insert(self.key(&name).into_owned(), stmt.line);
            }
            return self.compare_parts(stmt, parts, &values, &missing, &errors, 0);
        };
        let v = std::sync::Arc::new(
            values[def]
                .clone()
                .unwrap_or_else(|| Value::rational(crate::rational(0, 1))),
        );
        // the name and its entry share the value
        self.env
            .insert(self.key(&name).into_owned(), std::sync::Arc::clone(&v));
        self.out.entries.push(Entry {
            name: Some(name),
            value: v,
            line: stmt.line,
            span: stmt.span,
            angles: Vec::new(),
        });
        self.compare_parts(stmt, parts, &values, &missing, &errors, def)?;
        // the claims read `name = part`: point them at the name the definition bound
        let first = parts[0].span;
        let n = self.out.claims.len();
        for c in self
            .out
            .claims
            .iter_mut()
            .rev()
            .take_while(|c| c.chain == stmt.span)
            .take(n)
        {
            c.reference = first;
        }
        Ok(())
    }

    /// Whether `e` is a word: two or more single Latin letters side by side (an implicit
    /// product), none of them bound (`det`, `AB`; an `e` among them may read several ways, one
    /// of them the name `e`), in a book line a run of letters that reads as a name or their
    /// product (`AB`), or a conjugate mark over a name nobody bound (`p^*_\epsilon`, the
    /// source's name for another conjugate). A chain that starts with one labels its parts: no
    /// claim for the word.
    pub(super) fn is_word(&self, e: &Expr) -> bool {
        let letter = |x: &Expr| {
            let single = |n: &crate::language::names::Name| {
                n.sub.is_none()
                    && n.accent.is_none()
                    && n.base.len() == 1
                    && n.base.bytes().all(|b| b.is_ascii_alphabetic())
                    && !self.is_bound(n)
            };
            match &x.kind {
                ExprKind::Name(n) => single(n),
                ExprKind::Ambiguous(readings) => readings
                    .iter()
                    .any(|r| matches!(&r.expr.kind, ExprKind::Name(n) if single(n))),
                _ => false,
            }
        };
        match &e.kind {
            ExprKind::Product(first, rest) => {
                !rest.is_empty()
                    && letter(first)
                    && rest
                        .iter()
                        .all(|(op, f)| *op == MulOp::Implicit && letter(f))
            }
            // `\mathbf{p^*}_\epsilon = …`: a mark over a name nobody bound names a new thing
            // that no `let` can write: a label too
            ExprKind::Conjugate(_, x) => {
                matches!(&x.kind, ExprKind::Name(n) if !self.is_bound(n) && !self.is_bound(&n.unaccented()))
            }
            // a book line's run of letters: the name (unbound) or the product of its letters
            ExprKind::Ambiguous(readings) => {
                readings
                    .iter()
                    .any(|r| matches!(&r.expr.kind, ExprKind::Name(n) if !self.is_bound(n)))
                    && readings.iter().any(|r| {
                        matches!(r.expr.kind, ExprKind::Product(..)) && self.is_word(&r.expr)
                    })
            }
            _ => false,
        }
    }

    /// When the chain starts with an accented name read as a conjugate (`\hat{\alpha}_t`),
    /// records the step that computes it, so a derivation shows the value the claims are
    /// checked against.
    fn record_conjugate(&mut self, first: &Expr, value: Option<Value<T>>) {
        let Some(v) = value else {
            return;
        };
        let (label, mark, input) = match &first.kind {
            ExprKind::Name(n) => {
                let Some(accent) = n.accent else {
                    return;
                };
                if self.env.contains_key(&*self.key(n)) {
                    return;
                }
                (n.label(), mark_of(accent), n.unaccented().label())
            }
            // `q^*`, `\overline{q}`: a mark on a bound name
            ExprKind::Conjugate(mark, x) => {
                let ExprKind::Name(n) = &x.kind else {
                    return;
                };
                let label = match mark {
                    Mark::Bar => n.label().with_accent(crate::formula::Accent::Bar),
                    Mark::Hat => n.label().with_accent(crate::formula::Accent::Hat),
                    Mark::Tilde => n.label().with_accent(crate::formula::Accent::Tilde),
                    Mark::Star => crate::trace::Label::user(&format!("{n}^*")),
                    Mark::Dagger => crate::trace::Label::user(&format!("{n}^†")),
                };
                (label, *mark, n.label())
            }
            _ => return,
        };
        let kind = self.notation.conjugate(mark);
        if let (Some(d), Some(tv)) = (self.derivation.as_mut(), v.to_trace()) {
            let step =
                Step::new(label, Operation::Conjugate(conjugate(kind)), tv).with_inputs([input]);
            d.push(step);
        }
    }

    /// Records a claim for every part other than `reference` (and a definition's name).
    pub(super) fn compare_parts(
        &mut self,
        stmt: &Stmt,
        parts: &[Expr],
        values: &[Option<Value<T>>],
        missing: &[Vec<String>],
        errors: &[Option<LangError>],
        reference: usize,
    ) -> Result<(), LangError> {
        let reference_value = values.get(reference).cloned().flatten();
        let error_text = |e: &LangError| {
            if e.kind == ErrorKind::Ambiguous {
                return Verdict::Ambiguous(e.readings().to_vec());
            }
            let (l, c) = crate::language::span::line_col(self.source, e.span.start);
            let mut m = format!("{}: {} (at {l}:{c})", e.kind.title(), e.message);
            if let Some(h) = &e.suggestion {
                m.push_str(&format!("; {h}"));
            }
            Verdict::Error(m)
        };
        for (idx, part) in parts.iter().enumerate() {
            if idx == reference {
                continue;
            }
            let verdict = match (&values[idx], &reference_value) {
                (Some(v), Some(r)) => match claim_differences(r, v) {
                    Ok(diffs) if diffs.is_empty() => Verdict::Holds,
                    Ok(diffs) => Verdict::Fails(diffs),
                    Err(e) => error_text(&e.at(part.span)),
                },
                (None, _) if errors.get(idx).is_some_and(Option::is_some) => errors[idx]
                    .as_ref()
                    .map_or_else(|| Verdict::Error(String::new()), error_text),
                (None, _) if !missing[idx].is_empty() => Verdict::NotChecked(missing[idx].clone()),
                (None, _) => continue, // the name a definition defines
                (Some(_), None) => match errors.get(reference).and_then(Option::as_ref) {
                    Some(e) => error_text(e),
                    None => Verdict::NotChecked(missing[reference].clone()),
                },
            };
            let (line, _) = crate::language::span::line_col(self.source, part.span.start);
            self.out.claims.push(ClaimResult {
                line,
                chain: stmt.span,
                part: part.span,
                reference: parts[reference].span,
                index: idx,
                parts: parts.len(),
                verdict,
            });
        }
        Ok(())
    }
}

/// Whether `a` and `b` are the same value (as a claim compares them).
pub(super) fn same_value<T: LangScalar>(a: &Value<T>, b: &Value<T>) -> bool {
    claim_differences(a, b).is_ok_and(|d| d.is_empty())
}

/// The components that differ between the reference `r` and the part `v`, in plain syntax.
pub(super) fn claim_differences<T: LangScalar>(
    r: &Value<T>,
    v: &Value<T>,
) -> crate::language::value::OpResult<Vec<Difference>> {
    let diff = |component: String, as_written: String, computed: String| Difference {
        component,
        as_written,
        computed,
    };
    match (r, v) {
        (Value::Approx(_), _) | (_, Value::Approx(_)) => Err(crate::language::value::OpError::new(
            ErrorKind::Type,
            "an f64 approximation (from sclerp) cannot be checked exactly; compare exact values",
        )),
        // π is transcendental: an angle r·π equals a number only when both are 0
        (a, b)
            if (a.angle_multiple().is_some() && b.as_scalar().is_some())
                || (a.as_scalar().is_some() && b.angle_multiple().is_some()) =>
        {
            let zero = |x: &Value<T>| match x.angle_multiple() {
                Some(a) => num_traits::Zero::is_zero(&a),
                None => x.as_rational().is_some_and(num_traits::Zero::is_zero),
            };
            Ok(if zero(r) && zero(v) {
                Vec::new()
            } else {
                vec![diff(
                    "value".into(),
                    crate::language::show::value_plain(v),
                    crate::language::show::value_plain(r),
                )]
            })
        }
        (Value::Expression { plain: a, .. }, Value::Expression { plain: b, .. }) => Ok(if a == b {
            Vec::new()
        } else {
            vec![diff("value".into(), b.clone(), a.clone())]
        }),
        (Value::Record(a), Value::Record(b)) => {
            if a.len() != b.len() || a.iter().zip(b).any(|((x, _), (y, _))| x != y) {
                return Err(crate::language::value::OpError::new(
                    ErrorKind::Type,
                    "cannot compare records with different fields",
                ));
            }
            let mut out = Vec::new();
            for ((name, x), (_, y)) in a.iter().zip(b) {
                for d in claim_differences(x, y)? {
                    out.push(diff(
                        format!("{name} {}", d.component),
                        d.as_written,
                        d.computed,
                    ));
                }
            }
            Ok(out)
        }
        _ => Ok(r
            .differences(v)?
            .into_iter()
            .map(|(component, e, f)| diff(component, plain_closed(&f), plain_closed(&e)))
            .collect()),
    }
}
