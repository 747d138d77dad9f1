//! How a file is split into plain statements and math, and read.

use proptest::prelude::*;

use super::*;
use crate::language::ast::ExprKind;

/// Each segment as `P<line>:text` or `M<line>:text` (without the line unless `lines`).
fn shown(src: &str, lines: bool) -> Vec<String> {
    segments(src)
        .unwrap_or_else(|e| panic!("{}", e.render("t", src)))
        .iter()
        .map(|s| {
            let kind = match s.kind {
                SegmentKind::Plain => "P",
                SegmentKind::Math => "M",
                SegmentKind::Book => "B",
            };
            let line = if lines {
                s.line.to_string()
            } else {
                String::new()
            };
            format!("{kind}{line}:{}", s.span.text(src))
        })
        .collect()
}

fn split(src: &str) -> Vec<String> {
    shown(src, true)
}

fn texts(src: &str) -> Vec<String> {
    shown(src, false)
}

fn err(src: &str) -> LangError {
    segments(src).expect_err(src)
}

#[test]
fn prose_around_math_is_ignored() {
    let src = r"The transformed point \tilde{X} has coordinates $[\tilde{\Xi}_2, \tilde{\Xi}_3]$, i.e. $\tilde{X} = [1, 2]$.";
    assert_eq!(
        texts(src),
        [r"M:[\tilde{\Xi}_2, \tilde{\Xi}_3]", r"M:\tilde{X} = [1, 2]"]
    );
}

#[test]
fn delimiters() {
    let src = "a $x$ b $$y$$ c \\[z\\] d \\(w\\)\n\\begin{equation} u \\end{equation}\n\\begin{align*}\nv &= 1 \\\\\n&= 1\n\\end{align*}";
    assert_eq!(
        split(src),
        [
            "M1:x",
            "M1:y",
            "M1:z",
            "M1:w",
            "M2: u ",
            // an aligning environment keeps its markers: the reader needs its `&` columns
            "M3:\\begin{align*}\nv &= 1 \\\\\n&= 1\n\\end{align*}",
        ]
    );
    // `\$` is a dollar sign; `$a$$b$` is two inline maths
    assert_eq!(texts(r"costs \$5: $a$$b$"), ["M:a", "M:b"]);
    // a `%` comment hides a `$`, inside math too
    assert_eq!(
        texts("% $ not math\ntext % $ neither\n$x % $\n$"),
        ["M:x % $\n"]
    );
    // `\begin{aligned}` is not a delimiter, and `\end{aligned}` does not close `$$`
    assert_eq!(
        texts(r"$$\begin{aligned} a \end{aligned}$$"),
        [r"M:\begin{aligned} a \end{aligned}"]
    );
}

#[test]
fn plain_statements_among_prose() {
    let src = "# a $ comment\nlet a = 1\nSome prose, then $x = a$.\n  claim a = 1  \nprint(a)\nletter $y$\naccent \\hat = conj3";
    assert_eq!(
        split(src),
        [
            "P2:let a = 1",
            "M3:x = a",
            "P4:claim a = 1",
            "P5:print(a)",
            "M6:y",
            "P7:accent \\hat = conj3",
        ]
    );
}

#[test]
fn book_lines_without_delimiters() {
    let src = "let a = 1\r\n\\alpha = \\frac12\n\nb = 2\n# c\n% d\n   ";
    assert_eq!(
        split(src),
        ["P1:let a = 1", "M2:\\alpha = \\frac12", "B4:b = 2",]
    );
}

#[test]
fn unclosed_and_stray_delimiters() {
    for (src, opener, expected) in [
        ("text $x", "$", "`$`"),
        ("$$ x $", "$", "`$$` to end the display math"),
        ("a\n\\begin{align*} x", r"\begin{align*}", r"`\end{align*}`"),
        ("\\[ x", r"\[", r"`\]`"),
        ("x \\] y", r"\]", "an opener before it"),
        ("\\end{equation}", r"\end{equation}", "an opener before it"),
    ] {
        let e = err(src);
        assert_eq!(e.span.text(src), opener, "{src}");
        assert_eq!(e.expected.as_deref(), Some(expected), "{src}");
    }
}

#[test]
fn the_statement_limit() {
    let limits = LanguageLimits {
        max_statements: 2,
        ..LanguageLimits::default()
    };
    let src = "$a$ and $b$, $c$";
    let e = parse_file(src, &limits).expect_err("three statements");
    assert_eq!(e.kind, ErrorKind::Limit);
    assert_eq!(e.span.text(src), "c");
    assert_eq!(parse_file("$a$ $b$", &limits).map(|p| p.stmts.len()), Ok(2));
    let big = LanguageLimits {
        max_input_bytes: 3,
        ..LanguageLimits::default()
    };
    assert_eq!(
        parse_file("$ab$", &big).map_err(|e| e.kind),
        Err(ErrorKind::Limit)
    );
}

#[test]
fn long_inputs_take_linear_time() {
    let started = std::time::Instant::now();
    for src in [
        r"\begin{".repeat(100_000),
        r"\\[".repeat(100_000),
        "$x$".repeat(100_000),
    ] {
        let _ = segments(&src);
    }
    let many = "$x$ ".repeat(20_000);
    let e = parse_file(&many, &LanguageLimits::default()).expect_err("too many");
    assert_eq!(e.kind, ErrorKind::Limit);
    assert!(started.elapsed().as_secs() < 10, "{:?}", started.elapsed());
}

#[test]
fn math_tags() {
    let src = "A quaternion <math>{\\displaystyle q = a + b}</math> and\n<math display=\"block\">x</math>.";
    assert_eq!(split(src), ["M1:{\\displaystyle q = a + b}", "M2:x"]);
    assert_eq!(texts("<mathematics> $y$"), ["M:y"]);
    let e = err("<math>x");
    assert_eq!(e.expected.as_deref(), Some("`</math>`"));
    assert_eq!(err("x</math>").span.text("x</math>"), "</math>");
    let p = parse_file(src, &LanguageLimits::default()).unwrap();
    assert_eq!(p.stmts.len(), 2);
    assert!(matches!(&p.stmts[0].kind, StmtKind::Chain(parts) if parts.len() == 2));
}

#[test]
fn more_math_environments() {
    let src = "\\begin{eqnarray} a &=& b \\end{eqnarray}\n\\begin{alignat*}{2} c &= d & e &= f \\end{alignat*}";
    assert_eq!(
        split(src),
        [
            "M1: a &=& b ",
            "M2:\\begin{alignat*}{2} c &= d & e &= f \\end{alignat*}"
        ]
    );
    let p = parse_file(src, &LanguageLimits::default()).unwrap();
    assert_eq!(p.stmts.len(), 3);
}

/// A plain reader that knows `notation power = …` and `notation dual = …` (the plain
/// syntax's own reading is the notation work's).
fn with_notation(
    source: &str,
    span: Span,
    line: usize,
    limits: &LanguageLimits,
) -> Result<Stmt, LangError> {
    use crate::language::notation::{Power, Setting};
    let text = span.text(source);
    let setting = match text {
        "notation power = whole" => Setting::Power(Power::Whole),
        "notation power = tex" => Setting::Power(Power::Tex),
        "notation dual = e" => Setting::Dual("e".into()),
        _ => return plain::parse_statement(source, span, line, limits),
    };
    Ok(Stmt {
        kind: StmtKind::Notation(vec![setting]),
        span,
        line,
    })
}

#[test]
fn notation_statements_apply_from_their_line_on() {
    let src = "$k^11$\nnotation power = whole\n$k^11$\nnotation power = tex\n$k^11 e$\nnotation dual = e\n$e$";
    let p = read_file_with(
        src,
        &LanguageLimits::default(),
        with_notation,
        &Notation::default(),
    )
    .unwrap();
    let kinds: Vec<&str> = p
        .stmts
        .iter()
        .map(|s| match &s.kind {
            StmtKind::Expr(e) => match &e.kind {
                ExprKind::Ambiguous(_) => "ambiguous",
                ExprKind::Pow(..) => "power",
                ExprKind::Product(_, rest) if rest.len() == 2 => "tex, e ambiguous",
                ExprKind::Constant(_) => "dual unit",
                _ => "other",
            },
            StmtKind::Notation(_) => "notation",
            _ => "other",
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "ambiguous",
            "notation",
            "power",
            "notation",
            "tex, e ambiguous",
            "notation",
            "dual unit"
        ]
    );
    let StmtKind::Expr(e) = &p.stmts[4].kind else {
        panic!("{:?}", p.stmts[4])
    };
    let ExprKind::Product(_, rest) = &e.kind else {
        panic!("{e:?}")
    };
    assert!(matches!(rest[1].1.kind, ExprKind::Ambiguous(_)));
    // a `notation` line is a plain statement, not prose
    assert_eq!(
        split("notation dual = e\n$x$"),
        ["P1:notation dual = e", "M2:x"]
    );
}

#[test]
fn a_display_starting_with_eq_continues_the_chain() {
    let src = "We have\n$$q p = r$$\nand so\n$$= s.$$\n";
    let p = parse_file(src, &LanguageLimits::default()).unwrap();
    assert_eq!(p.stmts.len(), 1);
    assert!(matches!(&p.stmts[0].kind, StmtKind::Chain(parts) if parts.len() == 3));
    assert_eq!(p.stmts[0].line, 2);
    // a plain statement between them ends the run
    let src = "$$a = b$$\nlet c = 1\n$$= c$$";
    let p = parse_file(src, &LanguageLimits::default()).unwrap();
    assert_eq!(p.stmts.len(), 3);
    assert!(matches!(&p.stmts[2].kind, StmtKind::Chain(parts)
        if matches!(parts[0].kind, ExprKind::Unreadable(_))));
}

const PIECES: &[&str] = &[
    "$",
    "$$",
    r"\[",
    r"\]",
    r"\(",
    r"\)",
    r"\$",
    r"\\",
    r"\begin{equation}",
    r"\end{equation}",
    r"\begin{align*}",
    r"\end{align*}",
    r"\begin{aligned}",
    "<math>",
    "<math display=\"block\">",
    "</math>",
    "<",
    r"\end",
    r"\begin{",
    "%",
    r"\%",
    "\n",
    "\r\n",
    " ",
    "let ",
    "claim",
    "# ",
    "x",
    "é",
    "=",
    "\\",
    "{",
    "}",
    "α",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn segments_never_panic(ix in prop::collection::vec(0..PIECES.len(), 0..40)) {
        let src: String = ix.into_iter().filter_map(|i| PIECES.get(i).copied()).collect();
        match segments(&src) {
            Ok(segs) => {
                let mut last = 0;
                for s in segs {
                    prop_assert!(last <= s.span.start && s.span.start <= s.span.end);
                    prop_assert!(s.span.end <= src.len());
                    prop_assert!(src.is_char_boundary(s.span.start));
                    prop_assert!(src.is_char_boundary(s.span.end));
                    last = s.span.end;
                }
            }
            Err(e) => {
                prop_assert!(e.span.start <= e.span.end && e.span.end <= src.len());
            }
        }
    }
}

fn program(src: &str) -> Program {
    parse_file(src, &LanguageLimits::default()).unwrap_or_else(|e| panic!("{}", e.render("t", src)))
}

/// The number of parts of each statement (0 for what is not a chain).
fn chains(src: &str) -> Vec<usize> {
    program(src)
        .stmts
        .iter()
        .map(|s| match &s.kind {
            StmtKind::Chain(parts) => parts.len(),
            _ => 0,
        })
        .collect()
}

#[test]
fn book_lines_read_as_math_when_words_are_letters() {
    // without the notation, a line without a backslash is plain: `ij` is one name there
    let src = "notation words = letters\ni^2jk = -1\nij = k\nlet a = 1\nq∙r = a";
    assert_eq!(
        split(src),
        [
            "P1:notation words = letters",
            "B2:i^2jk = -1",
            "B3:ij = k",
            "P4:let a = 1",
            "B5:q∙r = a"
        ]
    );
    let p = program(src);
    assert_eq!(chains(src), [0, 2, 2, 0, 2]);
    assert!(matches!(&p.stmts[1].kind, StmtKind::Chain(parts)
        if matches!(parts[0].kind, ExprKind::Product(..))));
    // the notation takes effect from its line on: before it, the line is the plain reader's
    // (i²·jk, the run `jk` read two ways)
    let before = parse_file(
        "i^2jk = -1\nnotation words = letters",
        &LanguageLimits::default(),
    )
    .expect("plain before the notation");
    assert!(format!("{before:?}").contains("Ambiguous"), "{before:?}");
    // a line that is neither plain nor LaTeX is reported in place and says how to mark the math
    let p = parse_file("i^2jk = = -1\n1 = 1", &LanguageLimits::default()).expect("read");
    let e = p.unreadable().next().expect("the first line is unreadable");
    assert_eq!(p.stmts.len(), 2, "{p:?}");
    let help = e.suggestion.clone().unwrap_or_default();
    assert!(
        help.contains("`$…$`") && help.contains("notation words = letters"),
        "{help}"
    );
    // a line continued by the next is one chain
    assert_eq!(chains("notation words = letters\nij =\ni * j =\nk"), [0, 3]);
}

#[test]
fn restructured_text_math() {
    let src = "Some prose.\n\n.. math::\n   :label: e1\n   :nowrap:\n\n   a = b\n     + c\n\n   d = e\nMore prose with :math:`x = y` in it.\n.. math:: f = g\n";
    assert_eq!(
        split(src),
        ["M7:a = b\n     + c", "M10:d = e", "M11:x = y", "M12:f = g"]
    );
    // the block ends at the first line indented less than its first line
    let src = "  .. math::\n\n      p = q\n    r = s $t$";
    assert_eq!(split(src), ["M3:p = q", "M4:t"]);
    // a directive with nothing indented after it is empty
    assert_eq!(split(".. math::\nx = y"), Vec::<String>::new());
    let src = ".. math::\n\n    \\mathbf{pp^*} = 1 = \\\\\n    = 1\n";
    assert_eq!(chains(src), [3]);
}

#[test]
fn wikitext_math_and_indentation() {
    let src = ":<math>a = b</math>\n::<math display=block>c = d</math>\n<math display=\"inline\">e_1 = f</math>";
    assert_eq!(split(src), ["M1:a = b", "M2:c = d", "M3:e_1 = f"]);
    assert_eq!(chains(src), [2, 2, 2]);
}

#[test]
fn equation_numbers_end_the_statement_before_them() {
    let pieces = |line: &str| -> Vec<String> {
        super::numbered_pieces(line)
            .into_iter()
            .map(|(a, b)| line[a..b].to_string())
            .collect()
    };
    assert_eq!(
        pieces("a · b = b · a, (1) a × b = −b × a, (2)"),
        ["a · b = b · a", " a × b = −b × a"]
    );
    assert_eq!(pieces("x = y    (3)"), ["x = y"]);
    assert_eq!(pieces("x = c. (4)"), ["x = c"]);
    // a single space before a group is a product; a call is a call
    assert_eq!(pieces("x = 3 (1)"), ["x = 3 (1)"]);
    assert_eq!(pieces("f(1) = 2"), ["f(1) = 2"]);
    assert_eq!(pieces("(1)"), ["(1)"]);
}
