//! Precedence: how tightly each formula binds, and the one rule that decides where a
//! backend writes parentheses.

use super::Formula;
use num_traits::Signed as _;

/// How tightly a formula binds, from loosest to tightest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Prec {
    /// `a = b`.
    Relation,
    /// `a + b`, `a - b`.
    Sum,
    /// `-a`.
    Neg,
    /// `a b`, `a \cdot b`, and `a/b` when written inline.
    Product,
    /// `a^b`, and a stacked fraction.
    Power,
    /// Literals, symbols, roots, groups: never need parentheses.
    Atom,
}

/// How fractions are written, which decides their precedence: LaTeX stacks them by default
/// (`\frac{a}{b}`) and can write them inline (`a/b`, see
/// [`latex_with`](crate::render::latex_with)); plain and Unicode text always write them inline.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FracLayout {
    /// `\frac{a}{b}`: the braces delimit both parts.
    #[default]
    Stacked,
    /// `a/b`: binds like a product.
    Inline,
}

/// The position of a child inside its parent, which decides how tightly the child must bind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    /// The whole formula, or any delimited position (inside braces, a root, a group).
    Top,
    /// A side of an equality.
    RelationSide,
    /// A term of a sum (not a negated one: its operand is in [`Slot::NegOperand`]).
    SumTerm,
    /// The operand of a unary minus.
    NegOperand,
    /// A factor of a product.
    Factor,
    /// The numerator of a fraction.
    FracNum,
    /// The denominator of a fraction.
    FracDen,
    /// The base of a power or of a subscript.
    Base,
    /// An exponent or a subscript.
    Script,
}

impl Formula {
    /// The precedence of this formula's outermost operator.
    pub(crate) fn precedence(&self, layout: FracLayout) -> Prec {
        match self {
            Formula::Int(n) if n.is_negative() => Prec::Neg,
            Formula::Int(_)
            | Formula::Decimal(_)
            | Formula::Sym(_)
            | Formula::Sqrt(_)
            | Formula::Sub { .. }
            | Formula::Accent(..)
            | Formula::Group(_)
            | Formula::Call { .. }
            | Formula::Tuple { .. } => Prec::Atom,
            Formula::Sum(terms) if terms.is_empty() => Prec::Atom,
            Formula::Sum(_) => Prec::Sum,
            Formula::Neg(_) => Prec::Neg,
            Formula::Product(factors) | Formula::Dot(factors) if factors.is_empty() => Prec::Atom,
            Formula::Product(_) | Formula::Dot(_) => Prec::Product,
            Formula::Frac { .. } => match layout {
                FracLayout::Stacked => Prec::Power,
                FracLayout::Inline => Prec::Product,
            },
            Formula::Pow { .. } => Prec::Power,
            Formula::Equals(_) => Prec::Relation,
        }
    }
}

impl Slot {
    /// The loosest precedence a child in this slot may have without parentheses.
    fn min_precedence(self, layout: FracLayout) -> Prec {
        let delimited = layout == FracLayout::Stacked;
        match self {
            Slot::Top => Prec::Relation,
            Slot::RelationSide => Prec::Sum,
            Slot::SumTerm => Prec::Neg,
            Slot::NegOperand | Slot::Factor => Prec::Product,
            Slot::FracNum if delimited => Prec::Relation,
            Slot::FracNum => Prec::Product,
            Slot::FracDen if delimited => Prec::Relation,
            Slot::FracDen => Prec::Power,
            Slot::Base => Prec::Atom,
            Slot::Script if delimited => Prec::Relation,
            Slot::Script => Prec::Atom,
        }
    }
}

/// Whether `child` needs parentheses in `slot`: the single precedence rule every backend uses.
pub(crate) fn needs_parens(child: &Formula, slot: Slot, layout: FracLayout) -> bool {
    child.precedence(layout) < slot.min_precedence(layout)
}
