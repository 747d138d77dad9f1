//! Unit tests of the language's crate-internal printers (the examples they had while public).

use super::report::run_json;
use super::show::{angle_plain, plain_closed};
use super::{EvalOptions, LangError, evaluate, parse_file};
use crate::geometry::Angle;
use crate::scalar::Real;

#[test]
fn plain_closed_spells_generators_by_their_closed_forms() -> crate::Result<()> {
    let c = Real::cos_pi(2, 7)?;
    assert_eq!(plain_closed(&(c.clone() * &c)), "cos(2*pi/7)^2");
    assert_eq!(
        plain_closed(&(Real::rational(4, 3) - Real::sqrt_of(3))),
        "4/3 - sqrt(3)"
    );
    Ok(())
}

#[test]
fn angles_are_multiples_of_pi() {
    assert_eq!(angle_plain(Angle::frac_pi::<{ -2 }, 5>()), "-2*pi/5");
    assert_eq!(angle_plain(Angle::degrees(60)), "pi/3");
}

#[test]
fn run_json_holds_the_values_and_the_claims() -> Result<(), LangError> {
    let source = "let x = sqrt(12)\nclaim x = 2*sqrt(3)\n";
    let program = parse_file(source, &Default::default())?;
    let run = evaluate::<Real>(source, &program, &EvalOptions::default())?;
    let out = run_json(source, &run, false, None);
    assert_eq!(out.values[0].name.as_deref(), Some("x"));
    assert_eq!(out.claims[0].verdict, crate::render::json::Verdict::Holds);
    assert!(out.steps.is_none() && out.f64_check.is_none());
    Ok(())
}
