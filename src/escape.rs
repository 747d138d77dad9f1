//! Escaping of user-supplied text for every output: LaTeX math (names and symbols), LaTeX text
//! (titles and notes), plain-syntax identifiers and JSON strings.
//!
//! Nothing a user types can reach a LaTeX document as a command: every character that LaTeX
//! interprets is spelled as itself (`\input{secrets.tex}` shows the backslash and the braces),
//! and characters outside the ones pdflatex and KaTeX both set safely become `?`.

/// The Greek letters with a LaTeX command: (letter, command without the backslash, plain name).
const GREEK: &[(char, &str, &str)] = &[
    ('α', "alpha", "alpha"),
    ('β', "beta", "beta"),
    ('γ', "gamma", "gamma"),
    ('δ', "delta", "delta"),
    ('ε', "varepsilon", "eps"),
    ('ζ', "zeta", "zeta"),
    ('η', "eta", "eta"),
    ('θ', "theta", "theta"),
    ('ι', "iota", "iota"),
    ('κ', "kappa", "kappa"),
    ('λ', "lambda", "lambda"),
    ('μ', "mu", "mu"),
    ('ν', "nu", "nu"),
    ('ξ', "xi", "xi"),
    ('π', "pi", "pi"),
    ('ρ', "rho", "rho"),
    ('σ', "sigma", "sigma"),
    ('τ', "tau", "tau"),
    ('υ', "upsilon", "upsilon"),
    ('φ', "varphi", "phi"),
    ('χ', "chi", "chi"),
    ('ψ', "psi", "psi"),
    ('ω', "omega", "omega"),
    ('Γ', "Gamma", "Gamma"),
    ('Δ', "Delta", "Delta"),
    ('Θ', "Theta", "Theta"),
    ('Λ', "Lambda", "Lambda"),
    ('Ξ', "Xi", "Xi"),
    ('Π', "Pi", "Pi"),
    ('Σ', "Sigma", "Sigma"),
    ('Υ', "Upsilon", "Upsilon"),
    ('Φ', "Phi", "Phi"),
    ('Ψ', "Psi", "Psi"),
    ('Ω', "Omega", "Omega"),
];

fn greek(c: char) -> Option<(&'static str, &'static str)> {
    GREEK
        .iter()
        .find(|(g, _, _)| *g == c)
        .map(|(_, latex, plain)| (*latex, *plain))
}

/// Letters of Latin-1 and Latin Extended-A (`é`, `š`, …), which pdflatex's UTF-8 input and
/// KaTeX both set in text mode.
fn latin_letter(c: char) -> bool {
    matches!(c, '\u{C0}'..='\u{17F}') && c.is_alphabetic() && c != '\u{D7}' && c != '\u{F7}'
}

/// How user text is escaped for one LaTeX mode: what is not an ASCII letter or digit, nor
/// punctuation both modes set as itself, nor one of the characters both modes escape alike.
struct LatexMode {
    /// The spelling of a character this mode treats on its own (`None`: not one of them).
    special: fn(char) -> Option<&'static str>,
    /// Written around a Greek letter's command (which has no backslash).
    greek: [&'static str; 2],
    /// Written around a Latin-1 or Latin Extended-A letter.
    latin: [&'static str; 2],
}

/// Math mode: Greek letters as `\alpha{}`, accented letters in `\text{…}`.
const MATH: LatexMode = LatexMode {
    special: math_special,
    greek: ["\\", "{}"],
    latin: [r"\text{", "}"],
};

/// Text mode: Greek letters as `$\alpha$`, accented letters as they are.
const TEXT: LatexMode = LatexMode {
    special: text_special,
    greek: ["$\\", "$"],
    latin: ["", ""],
};

fn math_special(c: char) -> Option<&'static str> {
    Some(match c {
        '<' => "<",
        '>' => ">",
        '|' => "|",
        ' ' => r"\ ",
        '\\' => r"\backslash{}",
        '^' => r"\wedge{}",
        '~' => r"\sim{}",
        '\'' | '`' => r"{}'",
        '"' => r"{}''",
        _ => return None,
    })
}

/// Also spells out a few typographic characters (`−`, `…`, curly quotes, dashes).
fn text_special(c: char) -> Option<&'static str> {
    Some(match c {
        ' ' => " ",
        '\'' | '`' | '\u{2018}' | '\u{2019}' => "'",
        '\\' => r"\textbackslash{}",
        '^' => r"\textasciicircum{}",
        '~' => r"\textasciitilde{}",
        '<' => r"\textless{}",
        '>' => r"\textgreater{}",
        '|' => r"\textbar{}",
        '"' | '\u{201D}' => "''",
        '\u{201C}' => "``",
        '\u{2212}' => "$-$",
        '\u{211A}' => r"$\mathbf{Q}$",
        '\u{221A}' => r"$\surd$",
        '\u{B7}' => r"$\cdot$",
        '\u{2013}' => "--",
        '\u{2014}' => "---",
        '\u{2026}' => r"\dots{}",
        '\n' | '\t' | '\r' => " ",
        _ => return None,
    })
}

/// Punctuation that both modes set as itself.
const PUNCTUATION: &str = ".,:;()[]/+-=!?*@";

/// The characters both modes escape alike.
fn shared_special(c: char) -> Option<&'static str> {
    Some(match c {
        '{' => r"\{",
        '}' => r"\}",
        '_' => r"\_",
        '#' => r"\#",
        '$' => r"\$",
        '%' => r"\%",
        '&' => r"\&",
        _ => return None,
    })
}

/// Appends `text` to `out`, escaped for `mode`; a character that cannot be set becomes `?`.
fn push_latex(out: &mut String, text: &str, mode: &LatexMode) {
    for c in text.chars() {
        if c.is_ascii_alphanumeric() || PUNCTUATION.contains(c) {
            out.push(c);
        } else if let Some(s) = shared_special(c).or_else(|| (mode.special)(c)) {
            out.push_str(s);
        } else if let Some((cmd, _)) = greek(c) {
            out.push_str(mode.greek[0]);
            out.push_str(cmd);
            out.push_str(mode.greek[1]);
        } else if latin_letter(c) {
            out.push_str(mode.latin[0]);
            out.push(c);
            out.push_str(mode.latin[1]);
        } else {
            out.push('?');
        }
    }
}

/// A name in LaTeX math mode: a single ASCII letter as itself (`p`), a single Greek letter as
/// its command (`\alpha`), anything else upright in `\mathrm{…}` with every special character
/// escaped (`\mathrm{\backslash{}input\{secrets.tex\}}`). The empty name is `\mathrm{?}`.
pub(crate) fn latex_math_name(name: &str) -> String {
    let mut chars = name.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) if c.is_ascii_alphabetic() => return c.to_string(),
        (Some(c), None) => {
            if let Some((cmd, _)) = greek(c) {
                return format!("\\{cmd}");
            }
        }
        _ => {}
    }
    let mut out = String::from(r"\mathrm{");
    if name.is_empty() {
        out.push('?');
    }
    push_latex(&mut out, name, &MATH);
    out.push('}');
    out
}

/// Text for LaTeX text mode (titles, notes): every special character escaped, Greek letters in
/// `$…$`, a few typographic characters spelled out, others that pdflatex cannot set as `?`.
pub(crate) fn latex_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    push_latex(&mut out, text, &TEXT);
    out
}

/// An identifier of the plain syntax: ASCII letters, digits and `_` kept, Greek letters by
/// name (`ξ` → `xi`), everything else `_`; never empty, never starting with a digit.
pub(crate) fn plain_identifier(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for c in name.chars() {
        match c {
            c if c.is_ascii_alphanumeric() || c == '_' => out.push(c),
            c => match greek(c) {
                Some((_, plain)) => out.push_str(plain),
                None => out.push('_'),
            },
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// A JSON string literal, quotes included: `"`, `\` and every control character escaped
/// (`\n`, `\t`, …, otherwise `\u00XX`); all other characters, Unicode included, as they are.
pub(crate) fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\u{8}' => out.push_str("\\b"),
            '\u{C}' => out.push_str("\\f"),
            c if (c as u32) < 0x20 || c == '\u{7F}' || c == '\u{2028}' || c == '\u{2029}' => {
                out.push_str(&format!("\\u{:04x}", c as u32));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn injection_attempts_appear_as_text() {
        assert_eq!(
            latex_math_name(r"}\end{document}"),
            r"\mathrm{\}\backslash{}end\{document\}}"
        );
        assert_eq!(
            latex_text(r"\input{secrets.tex} 100% & $x^2$ #1 a_b ~"),
            r"\textbackslash{}input\{secrets.tex\} 100\% \& \$x\textasciicircum{}2\$ \#1 a\_b \textasciitilde{}"
        );
        assert_eq!(latex_math_name(""), r"\mathrm{?}");
        assert_eq!(latex_math_name("ξ"), r"\xi");
        assert_eq!(latex_math_name("α_t"), r"\mathrm{\alpha{}\_t}");
        assert_eq!(latex_math_name("Kureš 1"), r"\mathrm{Kure\text{š}\ 1}");
        assert_eq!(latex_math_name("a☃"), r"\mathrm{a?}");
        assert_eq!(
            latex_text("Kureš: α·β − γ"),
            r"Kureš: $\alpha$$\cdot$$\beta$ $-$ $\gamma$"
        );
    }

    #[test]
    fn identifiers_and_json() {
        assert_eq!(plain_identifier("ξ̃ 2"), "xi__2");
        assert_eq!(plain_identifier("2x"), "_2x");
        assert_eq!(plain_identifier(""), "_");
        assert_eq!(
            json_string("a\"b\\c\nd\u{1}é"),
            "\"a\\\"b\\\\c\\nd\\u0001é\""
        );
    }
}
