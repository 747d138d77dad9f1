//! The evaluator's walk over an expression: a work list of its own instead of recursion, so
//! that no input the readers accept can overflow the thread's stack.

use num_traits::ToPrimitive;

use super::Evaluator;
use super::functions::builtin_name;
use crate::algebra::{Dual, Quaternion};
use crate::geometry::{Angle, Matrix};
use crate::language::ast::{Constant, Expr, ExprKind, MulOp};
use crate::language::builtins::{self, Builtin};
use crate::language::error::{ErrorKind, LangError, suggest};
use crate::language::names::Name;
use crate::language::notation::Notation;
use crate::language::span::Span;
use crate::language::value::products::{self, MAX_DETERMINANT};
use crate::language::value::{LangScalar, Value, at, tuples};
use crate::trace::Value as Shared;

/// The parameters of the function call being evaluated, bound to their values.
type Frame<T> = Vec<(Name, Value<T>)>;

impl<T: LangScalar> Evaluator<'_, T> {
    /// Evaluates `e` (at nesting `depth`) with a work list of its own instead of recursion, so
    /// that the deepest input the readers accept cannot overflow the thread's stack (a frame
    /// of a recursive evaluator holds several values of up to 900 bytes; a debug build ran out
    /// of a 2 MiB stack at 35 nested `-(`). The work runs in the order a recursive evaluator
    /// would: the same values are computed and the same first error is reported.
    pub(super) fn eval<'e>(&'e self, e: &'e Expr, depth: usize) -> Result<Value<T>, LangError> {
        // a spent budget stops the arithmetic deep inside an operation; it is an error of
        // the expression being evaluated
        match crate::budget::guard(|| self.walk(e, depth)) {
            Ok(r) => r,
            Err(err) => Err(budget_error(e.span, err)),
        }
    }

    /// [`eval`](Self::eval), without the budget's boundary.
    fn walk<'e>(&'e self, e: &'e Expr, depth: usize) -> Result<Value<T>, LangError> {
        let mut tasks = vec![Task::Visit(e, depth)];
        let mut values: Vec<Value<T>> = Vec::new();
        // the innermost call's parameters (a body sees only its own, never its caller's)
        let mut frames: Vec<Frame<T>> = Vec::new();
        let missing = || LangError::new(ErrorKind::Type, e.span, "the evaluator lost a value");
        while let Some(task) = tasks.pop() {
            match task {
                Task::Visit(e, depth) => {
                    self.limits.check_depth(depth, e.span)?;
                    crate::budget::check("evaluating the program");
                    self.visit(e, depth + 1, frames.last(), &mut tasks, &mut values)?;
                }
                Task::Combine(e, idx) => {
                    let v = values.pop().ok_or_else(missing)?;
                    let acc = values.pop().ok_or_else(missing)?;
                    let acc = match &e.kind {
                        ExprKind::Sum(_, rest) => {
                            let (minus, t) = rest.get(idx).ok_or_else(missing)?;
                            at(t.span, if *minus { acc.sub(&v) } else { acc.add(&v) })?
                        }
                        ExprKind::Product(_, rest) => {
                            let (op, f) = rest.get(idx).ok_or_else(missing)?;
                            let r = products::product_owned(acc, &v, *op, self.notation());
                            match at(f.span, r) {
                                Ok(v) => v,
                                Err(err) if *op == MulOp::Div && degree_literal(f) => {
                                    return Err(err.with_suggestion(format!(
                                        "the degree unit belongs to `{}` alone, so this divides \
                                         by that angle; for a fraction of a degree write a \
                                         decimal, 0.5deg, or (1/2)*deg",
                                        f.span.text(self.source)
                                    )));
                                }
                                Err(err) => return Err(err),
                            }
                        }
                        _ => return Err(missing()),
                    };
                    at(e.span, acc.check())?;
                    values.push(acc);
                }
                Task::Neg => {
                    let v = values.pop().ok_or_else(missing)?;
                    values.push(v.neg());
                }
                Task::Pow(e) => {
                    let ExprKind::Pow(_, x) = &e.kind else {
                        return Err(missing());
                    };
                    let ex = values.pop().ok_or_else(missing)?;
                    let base = values.pop().ok_or_else(missing)?;
                    let n = self.exponent(&ex, x.span)?;
                    values.push(at(e.span, base.pow(n))?);
                }
                Task::Call(e, name_span, n, b) => {
                    let start = values.len().checked_sub(n).ok_or_else(missing)?;
                    let given = values.split_off(start);
                    self.note_angles(&given, b.uses_half_angles());
                    values.push(builtins::call(b, name_span, e.span, &given, self.limits)?);
                }
                Task::Enter(params, body, depth) => {
                    let start = values.len().checked_sub(params.len()).ok_or_else(missing)?;
                    let given = values.split_off(start);
                    frames.push(params.iter().cloned().zip(given).collect());
                    tasks.push(Task::Leave);
                    tasks.push(Task::Visit(body, depth));
                }
                Task::Leave => {
                    frames.pop();
                }
                Task::Times(e, factor) => {
                    let v = values.pop().ok_or_else(missing)?;
                    let product = products::product(&factor, &v, MulOp::Implicit, self.notation());
                    values.push(at(e.span, product)?);
                }
                Task::Norm(e) => {
                    let v = values.pop().ok_or_else(missing)?;
                    values.push(at(e.span, v.magnitude())?);
                }
                Task::Det(e, n) => {
                    let start = values.len().checked_sub(n * n).ok_or_else(missing)?;
                    let entries = values.split_off(start);
                    values.push(at(e.span, products::determinant(n, &entries))?);
                }
                Task::Item(it) => match values.last() {
                    Some(v) if v.as_scalar().is_some() => {}
                    // an entry whose value is a number written with ε (`2\epsilon (…)` where the
                    // bracket is 0) is that number
                    Some(v)
                        if v.as_dual_number()
                            .is_some_and(|d| num_traits::Zero::is_zero(&d.dual)) =>
                    {
                        if let Some(d) = values.pop().and_then(|v| v.as_dual_number()) {
                            values.push(Value::scalar(d.real));
                        }
                    }
                    Some(other) => {
                        return Err(LangError::new(
                            ErrorKind::Type,
                            it.span,
                            format!(
                                "a vector's components are numbers, this is {}",
                                other.kind_words()
                            ),
                        ));
                    }
                    None => return Err(missing()),
                },
                Task::Tuple(e, n) => {
                    let start = values.len().checked_sub(n).ok_or_else(missing)?;
                    let items = values.split_off(start);
                    values.push(at(
                        e.span,
                        tuples::tuple_value(items, self.notation().tuple),
                    )?);
                }
                Task::Matrix(rows, cols) => {
                    let start = values.len().checked_sub(rows * cols).ok_or_else(missing)?;
                    let mut entries = Vec::with_capacity(rows * cols);
                    for v in values.split_off(start) {
                        if let Value::Trace(Shared::Scalar(x), _) = v {
                            entries.push(x);
                        }
                    }
                    let m = Matrix::new(rows, cols, entries).map_err(|_| missing())?;
                    values.push(Value::matrix(m));
                }
                Task::Conjugate(e) => {
                    let ExprKind::Conjugate(mark, _) = &e.kind else {
                        return Err(missing());
                    };
                    let v = values.pop().ok_or_else(missing)?;
                    values.push(self.conjugate_mark(*mark, &v, e.span)?);
                }
                Task::Check(e) => {
                    at(e.span, values.last().ok_or_else(missing)?.check())?;
                }
            }
        }
        match (values.pop(), values.is_empty()) {
            (Some(v), true) => Ok(v),
            _ => Err(missing()),
        }
    }

    /// One node: a leaf's value is pushed; an inner node pushes the work that evaluates its
    /// children (at `depth`) and combines them.
    fn visit<'e>(
        &'e self,
        e: &'e Expr,
        depth: usize,
        frame: Option<&Frame<T>>,
        tasks: &mut Vec<Task<'e, T>>,
        values: &mut Vec<Value<T>>,
    ) -> Result<(), LangError> {
        let leaf = match &e.kind {
            ExprKind::Number(r) => Value::rational(r.clone()),
            ExprKind::Constant(c) => match c {
                Constant::I => Value::quaternion(Quaternion::i()),
                Constant::J => Value::quaternion(Quaternion::j()),
                Constant::K => Value::quaternion(Quaternion::k()),
                // `e` after `let e = …` is that name (the book's `e` too)
                Constant::Eps => self
                    .bound_e(e.span)
                    .unwrap_or_else(|| Value::dual(Dual::epsilon())),
                Constant::Pi => Value::angle(Angle::frac_pi::<1, 1>()),
                Constant::Degree => Value::angle(Angle::degrees(1)),
            },
            ExprKind::Name(n) => match frame.and_then(|f| f.iter().find(|(m, _)| m == n)) {
                Some((_, v)) => v.clone(),
                None => self.lookup(n, e.span)?,
            },
            ExprKind::Ambiguous(readings) => self.ambiguous_value(readings, e.span, depth)?,
            ExprKind::Unreadable(err) => return Err((**err).clone()),
            kind => {
                // pushed in reverse: the last pushed runs first
                tasks.push(Task::Check(e));
                match kind {
                    ExprKind::Neg(x) => {
                        tasks.push(Task::Neg);
                        tasks.push(Task::Visit(x, depth));
                    }
                    ExprKind::Sum(first, rest) => {
                        for (idx, (_, t)) in rest.iter().enumerate().rev() {
                            tasks.push(Task::Combine(e, idx));
                            tasks.push(Task::Visit(t, depth));
                        }
                        tasks.push(Task::Visit(first, depth));
                    }
                    ExprKind::Product(first, rest) => {
                        for (idx, (_, f)) in rest.iter().enumerate().rev() {
                            tasks.push(Task::Combine(e, idx));
                            tasks.push(Task::Visit(f, depth));
                        }
                        tasks.push(Task::Visit(first, depth));
                    }
                    ExprKind::Pow(b, x) => {
                        tasks.push(Task::Pow(e));
                        tasks.push(Task::Visit(x, depth));
                        tasks.push(Task::Visit(b, depth));
                    }
                    ExprKind::Call {
                        name,
                        name_span,
                        args,
                    } => {
                        let Some(b) = builtins::find(name) else {
                            return Err(unknown_function(name, *name_span));
                        };
                        tasks.push(Task::Call(e, *name_span, args.len(), b));
                        tasks.extend(args.iter().rev().map(|a| Task::Visit(a, depth)));
                    }
                    ExprKind::Apply {
                        name,
                        name_span,
                        args,
                    } => self.apply(e, (name, *name_span, args), depth, frame, tasks)?,
                    ExprKind::Tuple(rows) if literal_matrix(rows).is_some() => {
                        let (r, c) = literal_matrix(rows).unwrap_or_default();
                        tasks.push(Task::Matrix(r, c));
                        for row in rows.iter().rev() {
                            if let ExprKind::Tuple(entries) = &row.kind {
                                for it in entries.iter().rev() {
                                    tasks.push(Task::Item(it));
                                    tasks.push(Task::Visit(it, depth + 1));
                                }
                            }
                        }
                    }
                    // a bracket around one value is that value (`[(-1/2, 0, -1/2)]`)
                    ExprKind::Tuple(items) if items.len() == 1 => {
                        tasks.push(Task::Visit(&items[0], depth));
                    }
                    ExprKind::Tuple(items) => {
                        let inner: Vec<usize> = items
                            .iter()
                            .filter_map(|it| match &it.kind {
                                ExprKind::Tuple(xs) => Some(xs.len()),
                                _ => None,
                            })
                            .collect();
                        // a pair holds a vector or a quaternion, `[s, (x, y, z)]`, or two
                        // 4-tuples; any other bracket of brackets is a matrix written wrong
                        let pair = items.len() == 2
                            && match inner.as_slice() {
                                [n] => *n == 3 || *n == 4,
                                [4, 4] => true,
                                _ => false,
                            };
                        if !inner.is_empty() && !pair {
                            return Err(LangError::new(
                                ErrorKind::Type,
                                e.span,
                                "a matrix is written by rows of the same number of entries",
                            )
                            .with_expected("[[a, b], [c, d]]"));
                        }
                        if ![2, 3, 4, 8].contains(&items.len()) {
                            return Err(LangError::new(
                                ErrorKind::Type,
                                e.span,
                                format!(
                                    "a tuple of {} items is none of the values exactdq reads",
                                    items.len()
                                ),
                            )
                            .with_expected(
                                "a vector (x, y, z), a quaternion (w, x, y, z) or [s, v], a dual \
                                 quaternion (q_r, q_d) or 8 numbers",
                            ));
                        }
                        tasks.push(Task::Tuple(e, items.len()));
                        for it in items.iter().rev() {
                            // a pair's items are quaternions, vectors or numbers
                            if items.len() != 2 {
                                tasks.push(Task::Item(it));
                            }
                            tasks.push(Task::Visit(it, depth));
                        }
                    }
                    ExprKind::Matrix(rows) => {
                        let (r, c) = rectangle(rows, e.span)?;
                        let entries = rows.iter().flatten();
                        let pair = (r == 1 || c == 1) && r * c == 2;
                        if (r == 1 || c == 1) && [2, 3, 4, 8].contains(&(r * c)) {
                            // a column or a row: as the tuple of its entries (a pair `[s, v]`,
                            // a vector, a quaternion, a dual quaternion)
                            tasks.push(Task::Tuple(e, r * c));
                        } else {
                            tasks.push(Task::Matrix(r, c));
                        }
                        for it in entries.rev() {
                            // a pair's items are quaternions, vectors or numbers
                            if !pair {
                                tasks.push(Task::Item(it));
                            }
                            tasks.push(Task::Visit(it, depth));
                        }
                    }
                    ExprKind::Det(rows) => {
                        let (r, c) = rectangle(rows, e.span)?;
                        if r != c || r > MAX_DETERMINANT {
                            return Err(LangError::new(
                                ErrorKind::Type,
                                e.span,
                                format!(
                                    "a determinant is square, of at most {MAX_DETERMINANT} rows; \
                                     this has {r} rows of {c}"
                                ),
                            ));
                        }
                        tasks.push(Task::Det(e, r));
                        tasks.extend(rows.iter().flatten().rev().map(|it| Task::Visit(it, depth)));
                    }
                    ExprKind::Norm(x) => {
                        tasks.push(Task::Norm(e));
                        tasks.push(Task::Visit(x, depth));
                    }
                    ExprKind::Conjugate(_, x) => {
                        tasks.push(Task::Conjugate(e));
                        tasks.push(Task::Visit(x, depth));
                    }
                    ExprKind::Number(_) | ExprKind::Constant(_) | ExprKind::Name(_) => {}
                    // issue 13: evaluated by the notation work
                    _ => {
                        return Err(LangError::new(
                            ErrorKind::Type,
                            e.span,
                            "this notation is read but not yet evaluated",
                        ));
                    }
                }
                return Ok(());
            }
        };
        at(e.span, leaf.check())?;
        values.push(leaf);
        Ok(())
    }

    /// The value of the name `e` when the text at `span` is `e` and `let e = …` bound it.
    fn bound_e(&self, span: Span) -> Option<Value<T>> {
        if span.text(self.source) != "e" {
            return None;
        }
        self.env
            .get(&Name::from_plain("e"))
            .map(|v| Value::clone(v))
    }

    /// The notation in force.
    ///
    /// issue 13: `&self.notation` once the evaluator has the field (the notation work).
    pub(super) fn notation(&self) -> &Notation {
        &self.notation
    }

    /// `name(args…)`: a book's function is called (its body evaluated with the parameters
    /// bound to the arguments), a name bound to a value multiplies the group (`a(b + c)`), a
    /// builtin's name is the builtin's call.
    fn apply<'e>(
        &'e self,
        e: &'e Expr,
        (name, name_span, args): (&'e Name, Span, &'e [Expr]),
        depth: usize,
        frame: Option<&Frame<T>>,
        tasks: &mut Vec<Task<'e, T>>,
    ) -> Result<(), LangError> {
        let bound = frame
            .and_then(|f| f.iter().find(|(m, _)| m == name))
            .map(|(_, v)| v.clone());
        if let (None, Some(f)) = (&bound, self.functions.get(name)) {
            if f.params.len() != args.len() {
                return Err(LangError::new(
                    ErrorKind::Type,
                    e.span,
                    format!(
                        "`{name}` takes {} argument{} (as it was defined), it is given {}",
                        f.params.len(),
                        if f.params.len() == 1 { "" } else { "s" },
                        args.len()
                    ),
                ));
            }
            tasks.push(Task::Enter(&f.params, &f.body, depth));
            tasks.extend(args.iter().rev().map(|a| Task::Visit(a, depth)));
            return Ok(());
        }
        let value = match bound {
            Some(v) => Some(v),
            None if self.is_bound(name) => Some(self.lookup(name, name_span)?),
            None => None,
        };
        if let Some(v) = value {
            let [arg] = args else {
                return Err(LangError::new(
                    ErrorKind::Type,
                    e.span,
                    format!(
                        "`{name}` is {}, not a function, and it is followed by {} items: a \
                         value times a group takes one",
                        v.kind_words(),
                        args.len()
                    ),
                ));
            };
            // boxed: a value is up to 900 bytes, and every task would be as large
            tasks.push(Task::Times(e, Box::new(v)));
            tasks.push(Task::Visit(arg, depth));
            return Ok(());
        }
        let Some(b) = builtin_name(name) else {
            return Err(LangError::new(
                ErrorKind::Name,
                name_span,
                format!("`{name}` is not bound, and no function of that name was defined"),
            )
            .with_suggestion(format!(
                "define it with a line `{name}(x) = …`, or bind it first: `let {} = …`",
                name.plain()
            )));
        };
        tasks.push(Task::Call(e, name_span, args.len(), b));
        tasks.extend(args.iter().rev().map(|a| Task::Visit(a, depth)));
        Ok(())
    }

    /// An integer exponent within the limits.
    fn exponent(&self, ex: &Value<T>, span: Span) -> Result<i64, LangError> {
        let Some(r) = ex.as_rational() else {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!("exponents are integers; this is {}", ex.kind_words()),
            ));
        };
        if !r.is_integer() {
            return Err(LangError::new(
                ErrorKind::Type,
                span,
                format!(
                    "the exponent {} is not an integer",
                    crate::scalar::real::rational_text(r)
                ),
            )
            .with_suggestion("only integer powers are exact here; for a square root use sqrt(x)"));
        }
        let max = i64::from(self.limits.max_exponent);
        match r.to_integer().to_i64() {
            Some(n) if n.unsigned_abs() <= max.unsigned_abs() => Ok(n),
            _ => Err(LangError::new(
                ErrorKind::Limit,
                span,
                format!(
                    "the exponent {} is past the limit LanguageLimits::max_exponent = {max}",
                    crate::scalar::real::rational_text(r)
                ),
            )
            .with_limit(crate::language::LanguageLimit::Exponent {
                needed: r.to_integer().magnitude().to_u64(),
                max: self.limits.max_exponent,
            })),
        }
    }
}

/// One piece of the evaluator's work list (see `Evaluator::eval`).
enum Task<'e, T> {
    /// Evaluate this node at this depth, pushing its value.
    Visit(&'e Expr, usize),
    /// Pop a term or factor and the value so far, combine them with the `idx`-th operator of
    /// this sum or product, and push the result.
    Combine(&'e Expr, usize),
    /// Negate the top value.
    Neg,
    /// Pop the exponent and the base of this power and push the power.
    Pow(&'e Expr),
    /// Pop this call's arguments (the name's span, how many) and push the builtin's value.
    Call(&'e Expr, Span, usize, Builtin),
    /// Pop the arguments of a call of a book's function (its parameters, as many), bind them
    /// in a frame of their own and evaluate the body (at this depth) in it.
    Enter(&'e [Name], &'e Expr, usize),
    /// The call's body is evaluated: drop its frame.
    Leave,
    /// Pop a value and push this factor times it (`a(b + c)`, `a` bound to a value).
    Times(&'e Expr, Box<Value<T>>),
    /// Pop a value and push its magnitude.
    Norm(&'e Expr),
    /// Pop the n × n entries of this determinant and push its value.
    Det(&'e Expr, usize),
    /// The top value, this vector component, must be a number.
    Item(&'e Expr),
    /// Pop this many items and push the tuple's value (a vector, a quaternion, a dual
    /// quaternion; see `value/tuples.rs`).
    Tuple(&'e Expr, usize),
    /// Pop rows × columns numbers and push this matrix.
    Matrix(usize, usize),
    /// Pop a value and push its conjugate by this node's mark.
    Conjugate(&'e Expr),
    /// The top value, this node's, must be usable (within the field limits).
    Check(&'e Expr),
}

/// `(rows, columns)` when `rows` is a matrix literal `[[a, b], [c, d]]` (how matrices print),
/// except a pair of 4-tuples, which is a dual quaternion `(q_r, q_d)`.
fn literal_matrix(rows: &[Expr]) -> Option<(usize, usize)> {
    matrix_shape(rows).filter(|&shape| shape != (2, 4))
}

/// `(rows, columns)` of a `pmatrix` or `vmatrix`, or an error unless every row has as many
/// entries.
fn rectangle(rows: &[Vec<Expr>], span: Span) -> Result<(usize, usize), LangError> {
    let cols = rows.first().map_or(0, Vec::len);
    if cols == 0 || rows.iter().any(|r| r.len() != cols) {
        return Err(LangError::new(
            ErrorKind::Type,
            span,
            "a matrix has rows of the same number of entries, at least one",
        ));
    }
    Ok((rows.len(), cols))
}

/// `(rows, columns)` when `rows` is a matrix literal `[[a, b], [c, d]]` (how matrices print):
/// at least one row, every row a bracket of the same number of entries. A vector's components
/// are numbers, so a bracket of brackets is never a vector.
fn matrix_shape(rows: &[Expr]) -> Option<(usize, usize)> {
    let mut cols = None;
    for row in rows {
        let ExprKind::Tuple(entries) = &row.kind else {
            return None;
        };
        if entries.is_empty() || cols.is_some_and(|c| c != entries.len()) {
            return None;
        }
        cols = Some(entries.len());
    }
    Some((rows.len(), cols?))
}

fn unknown_function(name: &str, span: Span) -> LangError {
    let mut err = LangError::new(
        ErrorKind::Name,
        span,
        format!("there is no function `{name}`"),
    )
    .with_expected(format!(
        "a built-in function ({} of them: {}, …; `exactdq --help` and the README list all)",
        builtins::names().count(),
        builtins::names().take(8).collect::<Vec<_>>().join(", ")
    ));
    if let Some(s) = suggest(name, builtins::names()) {
        err = err.with_suggestion(format!("did you mean `{s}`?"));
    }
    err
}

/// Whether `e` is a number with its degree unit (`2deg`, `2°`, `2^\circ`).
fn degree_literal(e: &Expr) -> bool {
    matches!(&e.kind, ExprKind::Product(n, rest)
        if matches!(n.kind, ExprKind::Number(_))
            && matches!(rest.as_slice(), [(MulOp::Implicit, d)]
                if d.kind == ExprKind::Constant(Constant::Degree)))
}

/// The error of a run whose budget ran out (`e`, [`Error::BudgetExceeded`]) while it evaluated
/// the text at `span`.
///
/// [`Error::BudgetExceeded`]: crate::Error::BudgetExceeded
#[cold]
#[inline(never)]
pub(super) fn budget_error(span: Span, e: crate::Error) -> LangError {
    LangError::from_math(span, e).with_suggestion(
        "keep the computation in smaller fields (fewer square roots, angles with smaller \
         denominators), split it into several files, or give the run a larger budget \
         (Options::budget)",
    )
}

#[cfg(test)]
mod tests;
