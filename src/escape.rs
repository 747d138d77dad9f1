//! Escaping of user-supplied text for every output: LaTeX math (names and symbols), LaTeX text
//! (titles and notes), plain-syntax identifiers, visible control characters in plain text
//! ([`visible`]) and in JSON text ([`json_visible`]).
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

/// Letters of Latin-1 and Latin Extended-A (`é`, `š`, …) that pdflatex's UTF-8 input sets
/// with the default font encoding and KaTeX sets in text mode. The others of these blocks
/// (`ð`, `þ`, `ą`, `ŋ`, …: no glyph in OT1) are [`wide_letter`]s.
fn latin_letter(c: char) -> bool {
    /// The letters of these blocks that pdflatex cannot set in OT1 (tried one by one).
    const NOT_IN_OT1: &str = "ÐÞðþĄąĐđĘęĦħĮįĸĿŀŉŊŋŦŧŲųſ";
    matches!(c, '\u{C0}'..='\u{17F}')
        && c.is_alphabetic()
        && c != '\u{D7}'
        && c != '\u{F7}'
        && !NOT_IN_OT1.contains(c)
}

/// Letters and digits of the scripts KaTeX sets in text mode (its `supportedCodepoint`: Latin
/// beyond Extended-A, Cyrillic, Armenian, Brahmic, Georgian, CJK, Hangul) that pdflatex with
/// Debian's basic fonts has no glyph for. They stay as they are, inside `\text{…}` in math, and
/// the standalone document declares each one it uses ([`unicode_declarations`]).
fn wide_letter(c: char) -> bool {
    let scripts = matches!(
        c,
        '\u{C0}'..='\u{24F}'
            | '\u{400}'..='\u{4FF}'
            | '\u{530}'..='\u{58F}'
            | '\u{900}'..='\u{109F}'
            | '\u{10A0}'..='\u{10FF}'
            | '\u{3040}'..='\u{30FF}'
            | '\u{4E00}'..='\u{9FAF}'
            | '\u{FF10}'..='\u{FF5A}'
            | '\u{AC00}'..='\u{D7AF}'
    );
    scripts && c.is_alphanumeric() && !latin_letter(c)
}

/// Symbols both modes set with a math command: (character, command).
const SYMBOLS: &[(char, &str)] = &[
    ('\u{2192}', r"\rightarrow"),
    ('\u{2190}', r"\leftarrow"),
    ('\u{2194}', r"\leftrightarrow"),
    ('\u{21D2}', r"\Rightarrow"),
    ('\u{D7}', r"\times"),
    ('\u{B7}', r"\cdot"),
    ('\u{221E}', r"\infty"),
    ('\u{2264}', r"\leq"),
    ('\u{2265}', r"\geq"),
    ('\u{2260}', r"\neq"),
    ('\u{B1}', r"\pm"),
    ('\u{2212}', "-"),
    ('\u{2218}', r"\circ"),
    ('\u{221A}', r"\surd"),
    ('\u{211A}', r"\mathbf{Q}"),
    ('\u{2032}', r"{}'"),
];

fn symbol(c: char) -> Option<&'static str> {
    SYMBOLS.iter().find(|(s, _)| *s == c).map(|(_, cmd)| *cmd)
}

/// The digit of a subscript (`₀`–`₉`, `Some((false, d))`) or superscript (`⁰`–`⁹`,
/// `Some((true, d))`) digit.
fn script_digit(c: char) -> Option<(bool, char)> {
    let digit = |n: u32| char::from_digit(n, 10);
    match c {
        '\u{2080}'..='\u{2089}' => digit(c as u32 - 0x2080).map(|d| (false, d)),
        '\u{2070}' => Some((true, '0')),
        '\u{B9}' => Some((true, '1')),
        '\u{B2}' => Some((true, '2')),
        '\u{B3}' => Some((true, '3')),
        '\u{2074}'..='\u{2079}' => digit(c as u32 - 0x2070).map(|d| (true, d)),
        _ => None,
    }
}

/// How user text is escaped for one LaTeX mode: what is not an ASCII letter or digit, nor
/// punctuation both modes set as itself, nor one of the characters both modes escape alike.
struct LatexMode {
    /// Whether this is math mode (letters of other scripts go in `\text{…}`, commands get `{}`).
    math: bool,
    /// The spelling of a character this mode treats on its own (`None`: not one of them).
    special: fn(char) -> Option<&'static str>,
}

/// Math mode: Greek letters as `\alpha{}`, other letters in `\text{…}`.
const MATH: LatexMode = LatexMode {
    math: true,
    special: math_special,
};

/// Text mode: Greek letters as `$\alpha$`, other letters as they are.
const TEXT: LatexMode = LatexMode {
    math: false,
    special: text_special,
};

fn math_special(c: char) -> Option<&'static str> {
    Some(match c {
        '<' => "<",
        '>' => ">",
        '|' => "|",
        ' ' => r"\ ",
        '\\' => r"\backslash{}",
        '\'' | '`' => r"{}'",
        '"' => r"{}''",
        _ => return None,
    })
}

/// Characters that math mode sets inside `\text{…}`, spelled there (`^` and `~` as
/// themselves, not as the operators `\wedge` and `\sim`).
fn math_text_special(c: char) -> Option<&'static str> {
    Some(match c {
        '^' => r"\textasciicircum{}",
        '~' => r"\textasciitilde{}",
        _ => return None,
    })
}

/// Also spells out a few typographic characters (`…`, curly quotes, dashes).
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
        '\u{2013}' => "--",
        '\u{2014}' => "---",
        '\u{2026}' => r"\dots{}",
        '\n' | '\t' => " ",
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

/// Appends `text` to `out`, escaped for `mode`. Nothing is lost: a character with no spelling
/// of its own is shown by its code point, `⟨U+2603⟩`.
fn push_latex(out: &mut String, text: &str, mode: &LatexMode) {
    let mut in_text = false; // math mode: inside a `\text{…}` run
    let mut after_script = false; // the last thing written is a sub- or superscript
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        let text_piece = if mode.math {
            math_text_special(c)
                .map(str::to_owned)
                .or_else(|| (latin_letter(c) || wide_letter(c)).then(|| c.to_string()))
        } else {
            None
        };
        if let Some(piece) = text_piece {
            if !in_text {
                out.push_str(r"\text{");
                in_text = true;
            }
            out.push_str(&piece);
            after_script = false;
            continue;
        }
        if in_text {
            out.push('}');
            in_text = false;
        }
        if let Some((sup, d)) = script_digit(c) {
            // a run of script digits of one kind is one script: α₁₂ is α_{12}
            let mut digits = String::from(d);
            while let Some((s, d)) = chars.peek().and_then(|&n| script_digit(n)) {
                if s != sup {
                    break;
                }
                digits.push(d);
                chars.next();
            }
            if after_script {
                out.push_str("{}");
            }
            let script = format!("{}{{{digits}}}", if sup { '^' } else { '_' });
            if mode.math {
                out.push_str(&script);
            } else {
                out.push_str(&format!("${script}$"));
            }
            after_script = true;
            continue;
        }
        after_script = false;
        if c.is_ascii_alphanumeric() || PUNCTUATION.contains(c) {
            out.push(c);
        } else if let Some(s) = shared_special(c).or_else(|| (mode.special)(c)) {
            out.push_str(s);
        } else if let Some(cmd) = greek(c)
            .map(|(cmd, _)| format!("\\{cmd}"))
            .or_else(|| symbol(c).map(str::to_owned))
        {
            if mode.math {
                out.push_str(&cmd);
                if cmd.starts_with('\\') {
                    out.push_str("{}");
                }
            } else {
                out.push_str(&format!("${cmd}$"));
            }
        } else if !mode.math && (latin_letter(c) || wide_letter(c)) {
            out.push(c);
        } else {
            let code = format!("U+{:04X}", c as u32);
            if mode.math {
                out.push_str(&format!(r"\langle\text{{{code}}}\rangle{{}}"));
            } else {
                out.push_str(&format!(r"$\langle${code}$\rangle$"));
            }
        }
    }
    if in_text {
        out.push('}');
    }
}

/// A name in LaTeX math mode: a single ASCII letter as itself (`p`), a single Greek letter as
/// its command (`\alpha`), anything else upright in `\mathrm{…}` with every special character
/// escaped (`\mathrm{\backslash{}input\{secrets.tex\}}`), letters of other scripts as text
/// (`\mathrm{\text{вектор}}`), subscript digits as subscripts (`α₃` is `\mathrm{\alpha{}_{3}}`)
/// and any other character by its code point (`\langle\text{U+2603}\rangle`). The empty name is
/// `\mathrm{?}`.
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

/// Text for LaTeX text mode (titles, notes): every special character escaped, Greek letters and
/// a few symbols in `$…$`, a few typographic characters spelled out, letters of other scripts
/// as they are (the standalone document declares them: [`unicode_declarations`]), any other
/// character by its code point.
pub(crate) fn latex_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    push_latex(&mut out, text, &TEXT);
    out
}

/// The preamble lines that let pdflatex, with Debian's basic fonts (no Cyrillic or CJK), set
/// every letter of another script in `document`: each is declared to print as its code point,
/// `⟨U+0432⟩` (a line may break after it), so that names stay distinct and the document
/// compiles. Empty when the document has none.
pub(crate) fn unicode_declarations(document: &str) -> String {
    let used: std::collections::BTreeSet<char> =
        document.chars().filter(|&c| wide_letter(c)).collect();
    used.iter()
        .map(|&c| {
            let code = format!("{:04X}", c as u32);
            format!(
                "\\DeclareUnicodeCharacter{{{code}}}{{\\ensuremath{{\\langle}}U+{code}\\ensuremath{{\\rangle}}\\hskip0pt plus1pt\\relax}}\n"
            )
        })
        .collect()
}

/// An identifier of the plain syntax: ASCII letters, digits and `_` kept, Greek letters by
/// name (`ξ` → `xi`), every other character by its code point (`вектор` →
/// `_u0432_u0435_u043a_u0442_u043e_u0440`, `x^2` → `x_u005e2`), so that different names stay
/// different; never empty, never starting with a digit.
pub(crate) fn plain_identifier(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for c in name.chars() {
        match c {
            c if c.is_ascii_alphanumeric() || c == '_' => out.push(c),
            c => match greek(c) {
                Some((_, plain)) => out.push_str(plain),
                None if (c as u32) <= 0xFFFF => out.push_str(&format!("_u{:04x}", c as u32)),
                None => out.push_str(&format!("_U{:08x}", c as u32)),
            },
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// Whether `c` would act on a terminal, a text viewer or a LaTeX reader instead of showing as
/// itself: a control character (C0, DEL, C1: `\r`, ESC, NUL, U+0085), a line or paragraph
/// separator (U+2028, U+2029), or a bidirectional control (U+061C, U+200E, U+200F, the
/// embeddings and overrides U+202A–U+202E, the isolates U+2066–U+2069). The tab is not one:
/// it moves the cursor, never the text around it.
pub(crate) fn acts(c: char) -> bool {
    (c.is_control() && c != '\t')
        || matches!(
            c,
            '\u{2028}'
                | '\u{2029}'
                | '\u{061C}'
                | '\u{200E}'
                | '\u{200F}'
                | '\u{202A}'..='\u{202E}'
                | '\u{2066}'..='\u{2069}'
        )
}

/// How plain text shows the character `c` that [`acts`]: `\r` as `␍`, any other as its code
/// point, `\u{1b}`.
pub(crate) fn push_visible(out: &mut String, c: char) {
    if c == '\r' {
        out.push('\u{240D}');
    } else {
        let _ = std::fmt::Write::write_fmt(out, format_args!("\\u{{{:x}}}", c as u32));
    }
}

/// Text from the input (a file name, a book line, a name, a message quoting the input) made
/// safe to print: every character that [`acts`] is made visible — `\r` as `␍`, the others as
/// `\u{…}` (`\u{1b}` for ESC, `\u{202e}` for a right-to-left override) — so that no input can
/// move the cursor, colour the terminal, reorder a line, start a new line (in a report, or in
/// a LaTeX `%` comment) or hide text. Borrowed when there is nothing to change.
pub(crate) fn visible(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.chars().any(acts) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if acts(c) {
            push_visible(&mut out, c);
        } else {
            out.push(c);
        }
    }
    std::borrow::Cow::Owned(out)
}

/// JSON text with every character that [`acts`] and that `serde_json` writes as itself (DEL,
/// the C1 controls, the separators U+2028/U+2029, the bidirectional controls) written as a JSON
/// escape, `\u202e`: the strings read back the same, and the text itself holds no control
/// character. (Outside strings JSON holds only ASCII, so this changes only strings.)
pub(crate) fn json_visible(json: String) -> String {
    // serde_json escapes U+0000–U+001F itself; the JSON text's own newlines are among them
    let json_escaped = |c: char| acts(c) && u32::from(c) >= 0x7F;
    // every such character is at or above U+007F, so text of bytes below 0x7F has none (the
    // usual case, checked a word at a time)
    if json.bytes().all(|b| b < 0x7F) || !json.chars().any(json_escaped) {
        return json;
    }
    let mut out = String::with_capacity(json.len() + 16);
    for c in json.chars() {
        if json_escaped(c) {
            let _ = std::fmt::Write::write_fmt(&mut out, format_args!("\\u{:04x}", c as u32));
        } else {
            out.push(c);
        }
    }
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
        assert_eq!(
            latex_math_name("a☃"),
            r"\mathrm{a\langle\text{U+2603}\rangle{}}"
        );
        assert_eq!(
            latex_text("Kureš: α·β − γ"),
            r"Kureš: $\alpha$$\cdot$$\beta$ $-$ $\gamma$"
        );
    }

    #[test]
    fn other_scripts_and_symbols_stay_readable() {
        assert_eq!(latex_math_name("вектор"), r"\mathrm{\text{вектор}}");
        assert_eq!(latex_math_name("α₃"), r"\mathrm{\alpha{}_{3}}");
        assert_eq!(latex_math_name("x₁₂²"), r"\mathrm{x_{12}{}^{2}}");
        assert_eq!(
            latex_math_name("θ₁ → 旋转"),
            r"\mathrm{\theta{}_{1}\ \rightarrow{}\ \text{旋转}}"
        );
        assert_eq!(
            latex_math_name("x^2~y"),
            r"\mathrm{x\text{\textasciicircum{}}2\text{\textasciitilde{}}y}"
        );
        assert_eq!(latex_math_name("ðé"), r"\mathrm{\text{ðé}}");
        assert_eq!(
            latex_text("вектор α₃ → 旋转 ☃"),
            r"вектор $\alpha$$_{3}$ $\rightarrow$ 旋转 $\langle$U+2603$\rangle$"
        );
        // only the letters pdflatex has no glyph for are declared, each once
        assert_eq!(
            unicode_declarations("é вв ð x"),
            "\\DeclareUnicodeCharacter{00F0}{\\ensuremath{\\langle}U+00F0\\ensuremath{\\rangle}\\hskip0pt plus1pt\\relax}\n\
             \\DeclareUnicodeCharacter{0432}{\\ensuremath{\\langle}U+0432\\ensuremath{\\rangle}\\hskip0pt plus1pt\\relax}\n"
        );
        assert_eq!(unicode_declarations("Kureš α"), "");
    }

    #[test]
    fn control_characters_become_visible() {
        assert_eq!(visible("plain φ\tx"), "plain φ\tx");
        assert!(matches!(visible("plain"), std::borrow::Cow::Borrowed(_)));
        assert_eq!(
            visible("a\r\\input{s}\n\u{1b}[31m\0\u{85}\u{2028}\u{202e}\u{2066}\u{7f}"),
            "a␍\\input{s}\\u{a}\\u{1b}[31m\\u{0}\\u{85}\\u{2028}\\u{202e}\\u{2066}\\u{7f}"
        );
        assert_eq!(
            json_visible("{\n\"a\": \"x\u{202e}\u{85}\u{7f}\\u001b\"}".to_owned()),
            "{\n\"a\": \"x\\u202e\\u0085\\u007f\\u001b\"}"
        );
        // in LaTeX text a carriage return is shown, not a line end
        assert_eq!(latex_text("a\rb"), r"a$\langle$U+000D$\rangle$b");
    }

    #[test]
    fn identifiers() {
        assert_eq!(plain_identifier("ξ̃ 2"), "xi_u0303_u00202");
        // different names stay different
        assert_eq!(plain_identifier("x^2"), "x_u005e2");
        assert_ne!(plain_identifier("x^2"), plain_identifier("x_2"));
        assert_eq!(
            plain_identifier("вектор"),
            "_u0432_u0435_u043a_u0442_u043e_u0440"
        );
        assert_ne!(plain_identifier("вектор"), plain_identifier("вектоp"));
        assert_eq!(plain_identifier("a😀"), "a_U0001f600");
        assert_eq!(plain_identifier("2x"), "_2x");
        assert_eq!(plain_identifier(""), "_");
    }
}
