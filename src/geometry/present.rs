//! The geometry's values as formulas ([`ToFormula`]), so that `plain`, `latex`, `text` and the
//! `Display` adapters take them as they take the algebra's: an [`Angle`] as `pi/3`, a
//! [`Line`] as `plucker(d, m)`, a [`Plane`] as `plane(n, offset)`, each in the syntax the
//! language reads back and prints. (Vectors, points and matrices, plain arrays, are in
//! [`formula`](crate::formula) with the other values.)

use super::{Angle, Line, Plane};
use crate::formula::stated_definitions;
use crate::formula::{Delim, Formula, GeneratorDefinition, Symbol, ToFormula, angle_formula};
use crate::scalar::Ring;

/// `name(a, b)` in every spelling: `\operatorname{name}\left(a, b\right)` in LaTeX.
fn call(latex: &'static str, plain: &'static str, args: [Formula; 2]) -> Formula {
    Formula::call(
        Symbol::from_static(latex, plain),
        Formula::tuple(Delim::Round, args),
    )
}

/// `p·π/q`: `pi/3`, `-2*pi/5`, `0` (LaTeX `\frac{\pi}{3}`, text `π/3`), as the language writes
/// an angle. (`Display` gives the text form `π/3`, for messages.)
///
/// # Examples
/// ```
/// use exactdq::geometry::Angle;
/// use exactdq::render::{latex, plain, text};
/// let a = Angle::frac_pi::<{ -2 }, 5>();
/// assert_eq!((plain(&a), latex(&a), text(&a)), ("-2*pi/5".into(), r"-\frac{2\pi}{5}".into(), "−2π/5".into()));
/// assert_eq!(plain(&Angle::degrees(180)), "pi");
/// ```
impl ToFormula for Angle {
    fn to_formula(&self) -> Formula {
        angle_formula(self.numer(), self.denom())
    }
}

/// `plucker(d, m)`, the direction then the moment, as the language prints a line and reads it
/// back.
///
/// # Examples
/// ```
/// use exactdq::geometry::Line;
/// use exactdq::render::{latex, plain};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let l = Line::through([z(1), z(0), z(0)], [z(0), z(0), z(1)])?;
/// assert_eq!(plain(&l), "plucker((0, 0, 1), (0, -1, 0))");
/// assert_eq!(l.to_string(), plain(&l));
/// assert_eq!(
///     latex(&l),
///     r"\operatorname{plucker}\left(\left(0, 0, 1\right), \left(0, -1, 0\right)\right)"
/// );
/// # Ok::<(), exactdq::Error>(())
/// ```
impl<T: Ring + ToFormula> ToFormula for Line<T> {
    fn to_formula(&self) -> Formula {
        call(
            r"\operatorname{plucker}",
            "plucker",
            [self.direction.to_formula(), self.moment.to_formula()],
        )
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self.direction.iter().chain(&self.moment))
    }
}

/// `plane(n, offset)`, the normal then the offset, as the language prints a plane and reads it
/// back.
///
/// # Examples
/// ```
/// use exactdq::geometry::Plane;
/// use exactdq::render::{latex, plain};
/// use exactdq::rational;
/// let z = |n| rational(n, 1);
/// let p = Plane::new([z(0), z(0), z(2)], rational(1, 2))?;
/// assert_eq!(plain(&p), "plane((0, 0, 2), 1/2)");
/// assert_eq!(p.to_string(), plain(&p));
/// assert_eq!(latex(&p), r"\operatorname{plane}\left(\left(0, 0, 2\right), \frac{1}{2}\right)");
/// # Ok::<(), exactdq::Error>(())
/// ```
impl<T: Ring + ToFormula> ToFormula for Plane<T> {
    fn to_formula(&self) -> Formula {
        call(
            r"\operatorname{plane}",
            "plane",
            [self.normal.to_formula(), self.offset.to_formula()],
        )
    }

    fn definitions(&self) -> Vec<GeneratorDefinition> {
        stated_definitions(self.normal.iter().chain([&self.offset]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{latex, plain, text};
    use crate::{Real, rational};

    #[test]
    fn angles_print_as_the_language_writes_them() {
        for (a, p, l) in [
            (Angle::frac_pi::<1, 3>(), "pi/3", r"\frac{\pi}{3}"),
            (Angle::frac_pi::<1, 1>(), "pi", r"\pi"),
            (Angle::frac_pi::<{ -1 }, 2>(), "-pi/2", r"-\frac{\pi}{2}"),
            (Angle::zero(), "0", "0"),
            (Angle::degrees(270), "3*pi/2", r"\frac{3\pi}{2}"),
        ] {
            assert_eq!(plain(&a), p);
            assert_eq!(latex(&a), l);
        }
        assert_eq!(text(&Angle::degrees(-45)), "−π/4");
    }

    #[test]
    fn lines_and_planes_carry_their_generators() {
        let c = Real::cos_pi(2, 7).unwrap();
        let z = Real::from(0);
        let l = Line::new(
            [z.clone(), z.clone(), Real::from(1)],
            [c.clone(), z.clone(), z.clone()],
        )
        .unwrap();
        assert_eq!(plain(&l), "plucker((0, 0, 1), (c, 0, 0))");
        assert_eq!(l.definitions().len(), 1);
        let p = Plane::new([Real::from(1), z.clone(), z], c).unwrap();
        assert_eq!(plain(&p), "plane((1, 0, 0), c)");
        assert_eq!(plain(&p.definitions()[0].formulas()[0]), "c = cos(2*pi/7)");
        // a rational line has none
        let r = |n| rational(n, 1);
        let q = Line::through([r(0), r(0), r(0)], [r(1), r(0), r(0)]).unwrap();
        assert!(q.definitions().is_empty());
    }
}
