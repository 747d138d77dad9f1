//! Issue 5's statements, each through the real binary (`run -`, `eval`, `verify -`) with the
//! exact output expected: every builtin and alias printed and claimed equal to a value written
//! without it; the LaTeX reader's features on small book pages (prose, `$…$`, `$$…$$`); every
//! limit (exit status 2, `limit exceeded`, a caret); the exit codes of each command.

use std::time::{Duration, Instant};

use crate::verify::exactdq_with_input;

/// `run -` on `src`: exit status and standard output; standard error must be empty.
fn run(src: &str) -> (i32, String) {
    let (code, out, err) = exactdq_with_input(&["run", "-"], src);
    assert_eq!(err, "", "{src}");
    (code, out)
}

/// `verify -` on `src`: exit status and standard output; standard error must be empty.
fn verify(src: &str) -> (i32, String) {
    let (code, out, err) = exactdq_with_input(&["verify", "-"], src);
    assert_eq!(err, "", "{src}");
    (code, out)
}

// ---------------------------------------------------------------- builtins

/// Every builtin and alias, a row each: the call, what it prints, and a value written without
/// that builtin (`call | prints | equals`).
const CALLS: &str = "\
sqrt(8)*sqrt(2) | 4 | 4
sqrt(4/9) | 2/3 | 2/3
sqrt(3 + 2*sqrt(2)) | 1 + sqrt(2) | 1 + sqrt(2)
cos(pi/3) | 1/2 | 1/2
cos(2*pi/5) | -1/4 + sqrt(5)/4 | (sqrt(5) - 1)/4
cos(4*pi/7) | cos(4*pi/7) | 2*cos(2*pi/7)^2 - 1
sin(pi/6) | 1/2 | 1/2
sin(pi/4) | sqrt(2)/2 | 1/sqrt(2)
sin(-pi/2) | -1 | -1
point((1, 2, 3)) | 1 + eps*i + 2*eps*j + 3*eps*k | 1 + e*(i + 2*j + 3*k)
coords(1 + e*(i - 2*j + k/3)) | (1, -2, 1/3) | (1, -2, 1/3)
rotation((1, 2, 2), pi/3) | sqrt(3)/2 + 1/6*i + 1/3*j + 1/3*k | sqrt(3)/2 + (i + 2*j + 2*k)/6
rotation((0, 0, 1), pi/2, (1, 1, 0)) | sqrt(2)/2 + sqrt(2)/2*eps*i - sqrt(2)/2*eps*j + sqrt(2)/2*k | sqrt(2)/2*(1 + k + e*(i - j))
translation((2, 4, -6)) | 1 + eps*i + 2*eps*j - 3*eps*k | 1 + e*(i + 2*j - 3*k)
transform(rotation((0, 0, 1), pi/2), (1, 0, 0)) | (0, 1, 0) | (0, 1, 0)
transform(translation((1, 2, 3)) * rotation((0, 0, 1), pi/2), (1, 0, 0)) | (1, 3, 3) | (1, 3, 3)
transform(translation((1, 2, 3)), point((1, 0, 0))) | 1 + 2*eps*i + 2*eps*j + 3*eps*k | 1 + e*(2*i + 2*j + 3*k)
transform(rotation((0, 0, 1), pi/2), point((1, 0, 0))) | 1 + eps*j | 1 + e*j
conj1(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 1 + 5*eps + (-2 - 6*eps)*i + (-3 - 7*eps)*j + (-4 - 8*eps)*k | 1 - 2*i - 3*j - 4*k + e*(5 - 6*i - 7*j - 8*k)
conj2(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 1 - 5*eps + (2 - 6*eps)*i + (3 - 7*eps)*j + (4 - 8*eps)*k | 1 + 2*i + 3*j + 4*k - e*(5 + 6*i + 7*j + 8*k)
conj3(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 1 - 5*eps + (-2 + 6*eps)*i + (-3 + 7*eps)*j + (-4 + 8*eps)*k | 1 - 2*i - 3*j - 4*k - e*(5 - 6*i - 7*j - 8*k)
norm(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 30 + 140*eps | 30 + 140*e
norm(rotation((1, 2, 2), pi/3)) | 1 | 1
norm(rotation((1, 2, 2), pi/3) * translation((1, 0, -1))) | 1 | 1
norm(1 + 2*i + 2*j + 4*k) | 25 | 25
inv(3) | 1/3 | 1/3
inv(-2/5) | -5/2 | -5/2
inv(2 + 3*e) | 1/2 - 3/4*eps | 1/2 - 3/4*e
inv(1 + i) | 1/2 - 1/2*i | (1 - i)/2
inv(1 + i + e*j) | 1/2 - 1/2*i - 1/2*eps*j | (1 - i - e*j)/2
(1 + i + e*j) * inv(1 + i + e*j) | 1 | 1
real(1 + 2*e*i) | 1 | 1
dual(1 + 2*e*i) | 2*i | 2*i
real(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 1 + 2*i + 3*j + 4*k | 1 + 2*i + 3*j + 4*k
dual(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k)) | 5 + 6*i + 7*j + 8*k | 5 + 6*i + 7*j + 8*k
real(2 + 3*e) | 2 | 2
dual(2 + 3*e) | 3 | 3
matrix(translation((1, 2, 3))) | [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]] | [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]
matrix(rotation((0, 0, 1), pi/2)) | [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]] | [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
dot((1, 2, 3), (4, 5, 6)) | 32 | 32
cross((1, 2, 3), (4, 5, 6)) | (-3, 6, -3) | (-3, 6, -3)
rotate((0, 0, 1), pi/2) | sqrt(2)/2 + sqrt(2)/2*k | (1 + k)/sqrt(2)
translate((1, 2, 3)) | 1 + 1/2*eps*i + eps*j + 3/2*eps*k | 1 + e*(i/2 + j + 3*k/2)
inverse(2 + 3*e) | 1/2 - 3/4*eps | 1/2 - 3/4*e
conj_quaternion(1 + i + e*j) | 1 - i - eps*j | 1 - i - e*j
conj_dual(1 + i + e*j) | 1 + i - eps*j | 1 + i - e*j
conj_combined(1 + i + e*j) | 1 - i + eps*j | 1 - i + e*j
";

/// The rows of [`CALLS`].
fn calls() -> Vec<(&'static str, &'static str, &'static str)> {
    CALLS
        .lines()
        .map(|row| match row.split(" | ").collect::<Vec<_>>()[..] {
            [call, prints, equals] => (call, prints, equals),
            _ => panic!("a row of CALLS needs three columns: {row}"),
        })
        .collect()
}

/// A claim's first part as a verdict line shows it: up to 30 characters, else 29 and `…`.
fn shown(part: &str) -> String {
    if part.chars().count() <= 30 {
        part.to_string()
    } else {
        format!("{}…", part.chars().take(29).collect::<String>())
    }
}

#[test]
fn every_builtin_prints_and_equals_an_independent_value() {
    // one file: a `print` per call, then a `claim` per call against its independent value
    let calls = calls();
    assert_eq!(calls.len(), 47);
    // the issue's builtins and the aliases each have a row of their own
    let names = "sqrt cos sin point coords rotation translation transform conj1 conj2 conj3 norm \
                 inv real dual matrix dot cross rotate translate inverse conj_quaternion conj_dual \
                 conj_combined";
    for name in names.split_whitespace() {
        let call = format!("{name}(");
        assert!(calls.iter().any(|(c, ..)| c.starts_with(&call)), "{name}");
    }
    let prints: String = calls.iter().map(|(c, ..)| format!("print {c}\n")).collect();
    let claims: String = calls
        .iter()
        .map(|(c, _, v)| format!("claim {c} = {v}\n"))
        .collect();
    let (code, out) = run(&format!("{prints}{claims}"));
    let n = calls.len();
    let values: String = calls.iter().map(|(_, p, _)| format!("{p}\n")).collect();
    let verdicts: String = calls
        .iter()
        .enumerate()
        .map(|(k, (c, _, v))| {
            let line = n + k + 1;
            format!("✓ -:{line}  {} = {v}  [part 2 of 2]\n", shown(c))
        })
        .collect();
    let summary = format!("{n} claims: {n} hold, 0 fail, 0 not checked\n");
    assert_eq!(out, format!("{values}{verdicts}{summary}"));
    assert_eq!(code, 0);
    // `verify` checks the same claims and prints only the verdicts
    let (code, out) = verify(&claims);
    let verdicts: String = calls
        .iter()
        .enumerate()
        .map(|(k, (c, _, v))| {
            let line = k + 1;
            format!("✓ -:{line}  {} = {v}  [part 2 of 2]\n", shown(c))
        })
        .collect();
    assert_eq!((code, out), (0, format!("{verdicts}{summary}")));
    // `eval` prints each alone
    for (call, prints, _) in calls {
        let (code, out, err) = exactdq_with_input(&["eval", call], "");
        assert_eq!(
            (code, out.as_str(), err.as_str()),
            (0, format!("{prints}\n").as_str(), ""),
            "{call}"
        );
    }
}

#[test]
fn builtins_told_apart_fail_with_the_differing_components() {
    // the three conjugates, real and dual, and an alias against another builtin, each claimed
    // equal to the value of a neighbour: every claim fails, naming its components
    let q = "(1 + 2*i + e*(3 + 4*j))";
    let src = format!(
        "claim conj1({q}) = conj2({q})\nclaim conj2({q}) = conj3({q})\nclaim real(1 + 2*e*i) = dual(1 + 2*e*i)\nclaim conj_dual({q}) = conj1({q})\nclaim norm(1 + i + e*j) = 2 + e\nclaim inv(2 + 3*e) = 1/2 + 3/4*e\n"
    );
    let (code, out) = verify(&src);
    assert_eq!(
        out,
        format!(
            "✗ -:1  conj1({q}) ≠ conj2({q})  [part 2 of 2]\n    \
             i: as written 2 (this part), computed -2 (conj1({q}))\n    ε: as written -3 (this part), computed 3 (conj1({q}))\n\
             ✗ -:2  conj2({q}) ≠ conj3({q})  [part 2 of 2]\n    \
             i: as written -2 (this part), computed 2 (conj2({q}))\n    εj: as written 4 (this part), computed -4 (conj2({q}))\n\
             ✗ -:3  real(1 + 2*e*i) ≠ dual(1 + 2*e*i)  [part 2 of 2]\n    \
             1: as written 0 (this part), computed 1 (real(1 + 2*e*i))\n    i: as written 2 (this part), computed 0 (real(1 + 2*e*i))\n\
             ✗ -:4  conj_dual((1 + 2*i + e*(3 + 4… ≠ conj1({q})  [part 2 of 2]\n    \
             i: as written -2 (this part), computed 2 (conj_dual((1 + 2*i + e*(3 + 4…)\n    ε: as written 3 (this part), computed -3 (conj_dual((1 + 2*i + e*(3 + 4…)\n\
             ✗ -:5  norm(1 + i + e*j) ≠ 2 + e  [part 2 of 2]\n    \
             ε: as written 1 (this part), computed 0 (norm(1 + i + e*j))\n\
             ✗ -:6  inv(2 + 3*e) ≠ 1/2 + 3/4*e  [part 2 of 2]\n    \
             ε: as written 3/4 (this part), computed -3/4 (inv(2 + 3*e))\n\
             6 claims: 0 hold, 6 fail, 0 not checked\n"
        )
    );
    assert_eq!(code, 1);
}

#[test]
fn norm_inv_real_and_dual_have_the_documented_kinds() {
    let src = "\
let a = norm(1 + 2*i + 3*j + 4*k + e*(5 + 6*i + 7*j + 8*k))
let b = norm(1 + 2*i + 2*j + 4*k)
let c = inv(3)
let d = inv(2 + 3*e)
let f = inv(1 + i)
let g = inv(1 + i + e*j)
let h = real(1 + 2*e*i)
let l = dual(1 + 2*e*i)
let m = real(2 + 3*e)
let n = matrix(translation((1, 2, 3)))
let p = coords(point((1, 2, 3)))
";
    let (code, out, err) = exactdq_with_input(&["run", "-", "--format", "json"], src);
    assert_eq!((code, err.as_str()), (0, ""), "{out}");
    let kinds: Vec<&str> = out
        .lines()
        .filter_map(|l| l.trim().strip_prefix("\"kind\": \""))
        .map(|k| k.trim_end_matches("\","))
        .collect();
    assert_eq!(
        kinds,
        [
            "dual",
            "scalar",
            "scalar",
            "dual",
            "quaternion",
            "dual_quaternion",
            "quaternion",
            "quaternion",
            "scalar",
            "matrix",
            "vector"
        ]
    );
}

// ---------------------------------------------------------------- the LaTeX reader

#[test]
fn fractions_roots_brackets_products_and_epsilon() {
    let page = r"A small page: only what is between dollars is read, so this prose is ignored.
let phi = pi/3
$$\frac{1}{2} + \frac{1}{3} = \frac{5}{6}.$$
Roots $\sqrt{12} = 2\sqrt{3}$ and products $3\sqrt{3} \cdot \sqrt{3} = 9$, also wrong ones:
$$\frac{1}{2} = \frac{1}{3},$$
$$2 \cdot \left( 1 + \varepsilon \right) \cdot \left( 1 - \epsilon \right) = 2$$
$$\frac{1}{3}\varepsilon i = \frac{\varepsilon i}{3} = \frac{1}{3}\epsilon j$$
$$\sqrt{\frac{1}{4}} + \sqrt{2}\sqrt{2} = \frac{5}{2}$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:3  \frac{1}{2} + \frac{1}{3} = \frac{5}{6}  [part 2 of 2]
✓ -:4  \sqrt{12} = 2\sqrt{3}  [part 2 of 2]
✓ -:4  3\sqrt{3} \cdot \sqrt{3} = 9  [part 2 of 2]
✗ -:5  \frac{1}{2} ≠ \frac{1}{3}  [part 2 of 2]
    value: as written 1/3 (this part), computed 1/2 (\frac{1}{2})
✓ -:6  2 \cdot \left( 1 + \varepsilo… = 2  [part 2 of 2]
✓ -:7  \frac{1}{3}\varepsilon i = \frac{\varepsilon i}{3}  [part 2 of 3]
✗ -:7  \frac{1}{3}\varepsilon i ≠ \frac{1}{3}\epsilon j  [part 3 of 3]
    εi: as written 0 (this part), computed 1/3 (\frac{1}{3}\varepsilon i)
    εj: as written 1/3 (this part), computed 0 (\frac{1}{3}\varepsilon i)
✓ -:8  \sqrt{\frac{1}{4}} + \sqrt{2}… = \frac{5}{2}  [part 2 of 2]
8 claims: 6 hold, 2 fail, 0 not checked
"
    );
    assert_eq!(code, 1);
}

#[test]
fn cos_and_sin_apply_to_the_next_atom() {
    // `\sin \frac{\varphi}{2} u_1 i` is sin(φ/2)·u₁·i, not sin(φ/2·u₁·i)
    let page = r"let phi = pi/3
let u_1 = 1/3
$$\cos \frac{\varphi}{2} = \frac{\sqrt{3}}{2}$$
$$\sin \frac{\varphi}{2} u_1 i = \frac{1}{6} i$$
$$\cos \pi \cdot 2 = -2$$
$$\sin \frac{\pi}{6} \frac{\varphi}{\pi} = \frac{1}{6}$$
$$\cos \frac{\varphi}{2} + \sin \frac{\varphi}{2} i = \frac{\sqrt{3}}{2} + \frac{1}{2} i$$
$$\sin \frac{\varphi}{2} u_1 i = \frac{1}{3} i$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:3  \cos \frac{\varphi}{2} = \frac{\sqrt{3}}{2}  [part 2 of 2]
✓ -:4  \sin \frac{\varphi}{2} u_1 i = \frac{1}{6} i  [part 2 of 2]
✓ -:5  \cos \pi \cdot 2 = -2  [part 2 of 2]
✓ -:6  \sin \frac{\pi}{6} \frac{\var… = \frac{1}{6}  [part 2 of 2]
✓ -:7  \cos \frac{\varphi}{2} + \sin… = \frac{\sqrt{3}}{2} + \frac{1}{2} i  [part 2 of 2]
✗ -:8  \sin \frac{\varphi}{2} u_1 i ≠ \frac{1}{3} i  [part 2 of 2]
    i: as written 1/3 (this part), computed 1/6 (\sin \frac{\varphi}{2} u_1 i)
6 claims: 5 hold, 1 fails, 0 not checked
"
    );
    assert_eq!(code, 1);
}

#[test]
fn greek_names_with_subscripts() {
    let page = r"let alpha_r = 1 + 2*i + 3*j + 4*k
let alpha_t = 1 + e*(i + j)
let xi = 5
Greek names: $\alpha_r = 1 + 2i + 3j + 4k$, $\alpha_{t} = 1 + \varepsilon i + \varepsilon j$ and $\xi = 5$.
$$\alpha_{r} \cdot \alpha_t = \alpha_r + \alpha_r \varepsilon (i + j)$$
$$\xi \alpha_r = 5 + 10i + 15j + 21k$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:4  \alpha_r = 1 + 2i + 3j + 4k  [part 2 of 2]
✓ -:4  \alpha_{t} = 1 + \varepsilon i + \varepsilon j  [part 2 of 2]
✓ -:4  \xi = 5  [part 2 of 2]
✓ -:5  \alpha_{r} \cdot \alpha_t = \alpha_r + \alpha_r \varepsilon (i + j)  [part 2 of 2]
✗ -:6  \xi \alpha_r ≠ 5 + 10i + 15j + 21k  [part 2 of 2]
    k: as written 21 (this part), computed 20 (\xi \alpha_r)
5 claims: 4 hold, 1 fails, 0 not checked
"
    );
    assert_eq!(code, 1);
}

#[test]
fn accents_default_to_the_three_conjugates() {
    // DESIGN.md §1: \bar the first kind r̄ + εd̄, \hat the second r − εd, \tilde the third r̄ − εd̄
    let page = r"let q = 1 + 2*i + e*(3 + 4*j)
let alpha_r = 1 + 2*i + 3*j + 4*k
$$\bar{q} = 1 - 2i + \varepsilon(3 - 4j)$$
$$\hat{q} = 1 + 2i - \varepsilon(3 + 4j)$$
$$\tilde{q} = 1 - 2i - \varepsilon(3 - 4j)$$
$$\tilde{\alpha}_r = 1 - 2i - 3j - 4k$$
$$\bar{\alpha}_r = \tilde{\alpha}_r$$
$$\hat{q} = \bar{q}$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:3  \bar{q} = 1 - 2i + \varepsilon(3 - 4j)  [part 2 of 2]
✓ -:4  \hat{q} = 1 + 2i - \varepsilon(3 + 4j)  [part 2 of 2]
✓ -:5  \tilde{q} = 1 - 2i - \varepsilon(3 - 4j)  [part 2 of 2]
✓ -:6  \tilde{\alpha}_r = 1 - 2i - 3j - 4k  [part 2 of 2]
✓ -:7  \bar{\alpha}_r = \tilde{\alpha}_r  [part 2 of 2]
✗ -:8  \hat{q} ≠ \bar{q}  [part 2 of 2]
    i: as written -2 (this part), computed 2 (\hat{q})
    ε: as written 3 (this part), computed -3 (\hat{q})
6 claims: 5 hold, 1 fails, 0 not checked
"
    );
    assert_eq!(code, 1);
}

#[test]
fn accent_declarations_rebind_the_accents() {
    let page = r"accent \hat = conj3
accent \bar = second
accent \tilde = conj1
let q = 1 + 2*i + e*(3 + 4*j)
$$\bar{q} = 1 + 2i - \varepsilon(3 + 4j)$$
$$\hat{q} = 1 - 2i - \varepsilon(3 - 4j)$$
$$\tilde{q} = 1 - 2i + \varepsilon(3 - 4j)$$
$$\tilde{q} = 1 - 2i - \varepsilon(3 - 4j)$$
accent \tilde = third
$$\tilde{q} = 1 - 2i - \varepsilon(3 - 4j)$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:5  \bar{q} = 1 + 2i - \varepsilon(3 + 4j)  [part 2 of 2]
✓ -:6  \hat{q} = 1 - 2i - \varepsilon(3 - 4j)  [part 2 of 2]
✓ -:7  \tilde{q} = 1 - 2i + \varepsilon(3 - 4j)  [part 2 of 2]
✗ -:8  \tilde{q} ≠ 1 - 2i - \varepsilon(3 - 4j)  [part 2 of 2]
    ε: as written -3 (this part), computed 3 (\tilde{q})
    εj: as written 4 (this part), computed -4 (\tilde{q})
✓ -:10  \tilde{q} = 1 - 2i - \varepsilon(3 - 4j)  [part 2 of 2]
5 claims: 4 hold, 1 fails, 0 not checked
"
    );
    assert_eq!(code, 1);
}

#[test]
fn chains_aligned_blocks_points_and_definitions() {
    let page = r"let a = 2
A chain with a wrong middle, inline: $a = 1 + 1 = 3 = \frac{4}{2}$.
$$\begin{aligned}
\beta &= a \cdot a \\
&= 2 + 2 \\
&= 5 \\
&= 4,
\end{aligned}$$
A point $[1, \frac{1}{2}, a] = [1, 0.5, 2]$ and another $[1, 2, 3] = [1, 2, 4]$.
$$\gamma = a + 1 = 3 = 4.$$
$$\gamma \cdot \beta = 12$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"✓ -:2  a = 1 + 1  [part 2 of 4]
✗ -:2  a ≠ 3  [part 3 of 4]
    value: as written 3 (this part), computed 2 (a)
✓ -:2  a = \frac{4}{2}  [part 4 of 4]
✓ -:5  \beta = 2 + 2  [part 3 of 5]
✗ -:6  \beta ≠ 5  [part 4 of 5]
    value: as written 5 (this part), computed 4 (\beta)
✓ -:7  \beta = 4  [part 5 of 5]
✓ -:9  [1, \frac{1}{2}, a] = [1, 0.5, 2]  [part 2 of 2]
✗ -:9  [1, 2, 3] ≠ [1, 2, 4]  [part 2 of 2]
    z: as written 4 (this part), computed 3 ([1, 2, 3])
✓ -:10  \gamma = 3  [part 3 of 4]
✗ -:10  \gamma ≠ 4  [part 4 of 4]
    value: as written 4 (this part), computed 3 (\gamma)
✓ -:11  \gamma \cdot \beta = 12  [part 2 of 2]
11 claims: 7 hold, 4 fail, 0 not checked
"
    );
    assert_eq!(code, 1);
    // the definitions are values: `run` prints them (β from its first right-hand side)
    let (code, out) = run(page);
    assert!(
        out.starts_with("a = 2\nbeta = 4\ngamma = 3\n✓ -:2  a = 1 + 1  [part 2 of 4]\n"),
        "{out}"
    );
    assert_eq!(code, 1);
}

#[test]
fn parts_with_unbound_names_are_not_checked_and_name_them() {
    let page = r"let a = 2
$$\tilde{\Xi}_1 = a + 1 = \Xi_2 + a = 3$$
$$\delta = x + y = z$$
$$a = 2 = \xi_3 = 1 + 1$$
";
    let (code, out) = verify(page);
    assert_eq!(
        out,
        r"? -:2  \tilde{\Xi}_1 = \Xi_2 + a  [part 3 of 4]  not checked: it uses Xi_2, which nobody bound
✓ -:2  \tilde{\Xi}_1 = 3  [part 4 of 4]
? -:3  \delta = x + y  [part 2 of 3]  not checked: it uses x, y, which nobody bound
? -:3  \delta = z  [part 3 of 3]  not checked: it uses z, which nobody bound
✓ -:4  a = 2  [part 2 of 4]
? -:4  a = \xi_3  [part 3 of 4]  not checked: it uses xi_3, which nobody bound
✓ -:4  a = 1 + 1  [part 4 of 4]
7 claims: 3 hold, 0 fail, 4 not checked
"
    );
    // not checked never fails
    assert_eq!(code, 0);
}

#[test]
fn a_part_starting_with_left_is_echoed_whole() {
    let (code, out) = verify("$$\\left( 1 \\right) = 1$$\n$$1 = \\left( 1 \\right)$$\n");
    assert_eq!(
        (code, out.as_str()),
        (
            0,
            "✓ -:1  \\left( 1 \\right) = 1  [part 2 of 2]\n✓ -:2  1 = \\left( 1 \\right)  [part 2 of 2]\n2 claims: 2 hold, 0 fail, 0 not checked\n"
        )
    );
}

// ---------------------------------------------------------------- limits

/// Checks a limit error: exit status 2, nothing on standard output, standard error starting with
/// `first_line`, a `-->` location, and a caret line `caret` (the `  | ` gutter, spaces, carets).
fn limit_error(args: &[&str], stdin: &str, first_line: &str, caret: &str) {
    let (code, out, err) = exactdq_with_input(args, stdin);
    assert_eq!((code, out.as_str()), (2, ""), "{args:?}: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.first().copied(), Some(first_line), "{err}");
    assert!(first_line.starts_with("limit exceeded: "), "{first_line}");
    assert!(lines.get(1).is_some_and(|l| l.contains("--> ")), "{err}");
    assert!(lines.contains(&caret), "no caret line `{caret}`:\n{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// A caret line under `width` characters from column `col` (1-based) of a one-digit line.
fn caret_at(col: usize, width: usize) -> String {
    format!("  | {}{}", " ".repeat(col - 1), "^".repeat(width))
}

#[test]
fn an_input_over_one_mebibyte_is_refused() {
    // exactly 1 MiB is read; one byte more is refused, on standard input and from a file
    let fits = format!("#{}\n", "x".repeat((1 << 20) - 2));
    assert_eq!(fits.len(), 1 << 20);
    assert_eq!(run(&fits), (0, String::new()));
    let over = format!("#{}\n", "x".repeat((1 << 20) - 1));
    let first = "limit exceeded: the input has 1048577 bytes, past the limit LanguageLimits::max_input_bytes = 1048576";
    limit_error(&["verify", "-"], &over, first, &caret_at(62, 1));
    let dir = std::env::temp_dir().join(format!("exactdq-cli-statements-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("big.tex");
    std::fs::write(&file, &over).unwrap();
    limit_error(
        &["run", file.to_str().unwrap()],
        "",
        first,
        &caret_at(62, 1),
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn more_than_ten_thousand_statements_are_refused() {
    let (code, out) = run(&"print 1\n".repeat(10_000));
    assert_eq!((code, out.lines().count()), (0, 10_000));
    let (code, out, err) = exactdq_with_input(&["verify", "-"], &"print 1\n".repeat(10_001));
    assert_eq!((code, out.as_str()), (2, ""));
    assert_eq!(
        err.lines().take(5).collect::<Vec<_>>(),
        [
            "limit exceeded: the file has more than LanguageLimits::max_statements = 10000 statements",
            "     --> -:10001:1",
            "      |",
            "10001 | print 1",
            "      | ^^^^^^^",
        ]
    );
}

#[test]
fn nesting_deeper_than_two_hundred_is_refused() {
    let nest = |n: usize| format!("{}1{}", "(".repeat(n), ")".repeat(n));
    let (code, out, _) = exactdq_with_input(&["eval", &nest(200)], "");
    assert_eq!((code, out.as_str()), (0, "1\n"));
    let first = "limit exceeded: brackets, calls and powers nest 201 deep here, past the limit LanguageLimits::max_depth = 200";
    limit_error(&["eval", &nest(201)], "", first, &caret_at(62, 1));
    // calls and powers count too, and LaTeX brackets
    let calls = format!("{}1{}", "sqrt(".repeat(201), ")".repeat(201));
    let (code, _, err) = exactdq_with_input(&["eval", &calls], "");
    assert_eq!(code, 2);
    assert!(err.starts_with(first), "{err}");
    let latex = |n: usize| {
        format!(
            "$$ {}1{} = 1 $$\n",
            r"\left(".repeat(n),
            r"\right)".repeat(n)
        )
    };
    assert_eq!(verify(&latex(200)).0, 0);
    // in a book line the limit is reported in place, marked `!`, and verify exits 2 at the end
    let (code, out) = verify(&latex(201));
    assert_eq!(code, 2, "{out}");
    assert!(
        out.starts_with("! -:1  ")
            && out.contains(
                "not checked: limit exceeded: brackets, calls and powers nest 201 deep here"
            ),
        "{}",
        &out[..out.len().min(300)]
    );
}

#[test]
fn a_literal_over_two_thousand_digits_is_refused() {
    let (code, out, _) = exactdq_with_input(&["eval", &"9".repeat(2000)], "");
    assert_eq!((code, out.len()), (0, 2001));
    let src = format!("claim {} = 1\n", "9".repeat(2001));
    limit_error(
        &["verify", "-"],
        &src,
        "limit exceeded: the number has 2001 digits, past the limit LanguageLimits::max_digits = 2000",
        // a span this long is underlined for 80 characters, then `…`
        &format!("  |       {}…", "^".repeat(80)),
    );
}

#[test]
fn an_exponent_over_one_thousand_is_refused() {
    let (code, out, _) = exactdq_with_input(&["eval", "2^1000 - 2^1000 + 2^-1000 * 2^1000"], "");
    assert_eq!((code, out.as_str()), (0, "1\n"));
    for (expr, first) in [
        (
            "2^1001",
            "limit exceeded: the exponent 1001 is past the limit LanguageLimits::max_exponent = 1000",
        ),
        (
            "2^-1001",
            "limit exceeded: the exponent -1001 is past the limit LanguageLimits::max_exponent = 1000",
        ),
    ] {
        limit_error(&["eval", expr], "", first, &caret_at(3, expr.len() - 2));
    }
}

/// A rotation by 23° about (8, 3, 2): cos(23π/360) lives in ℚ(2cos(2π/720)) (degree 96) and
/// the axis, of length √77, needs √7 and √11 on top, degree 384, past the default limit of 256.
const DEGREE_384: &str = "rotation((8, 3, 2), 23*pi/180)";
/// A rotation by 23° about (1, 2, 3): ℚ(2cos(2π/720), √7), degree 192.
const DEGREE_192: &str = "rotation((1, 2, 3), 23*pi/180)";

#[test]
fn a_field_degree_over_the_limit_is_refused_and_max_degree_raises_it() {
    // at the default limit, 256
    let first = "limit exceeded: rotation by 23π/180 about (8, 3, 2): combining values of ℚ(2cos(2π/720)) and ℚ(√7, √11) in ℚ(2cos(2π/720), √7, √11) needs degree 384, past the limit Limits::max_degree = 256; raise it with Limits::set (or Limits::with for one computation), or keep the computation in a smaller field";
    limit_error(
        &["eval", DEGREE_384],
        "",
        first,
        &caret_at(1, DEGREE_384.len()),
    );
    let (_, _, err) = exactdq_with_input(&["eval", DEGREE_384], "");
    assert!(
        err.ends_with(
            "  = help: raise the limit from the command line with --max-degree N (now 256)\n"
        ),
        "{err}"
    );
    // a lower limit set on the command line is the one the error names and the advice quotes
    let first = |limit: u32| {
        format!(
            "limit exceeded: rotation by 23π/180 about (1, 2, 3): combining values of ℚ(2cos(2π/720)) and ℚ(√2, √7) in ℚ(2cos(2π/720), √7) needs degree 192, past the limit Limits::max_degree = {limit}; raise it with Limits::set (or Limits::with for one computation), or keep the computation in a smaller field"
        )
    };
    let caret = caret_at(1, DEGREE_192.len());
    limit_error(
        &["eval", DEGREE_192, "--max-degree", "128"],
        "",
        &first(128),
        &caret,
    );
    let (_, _, err) = exactdq_with_input(&["eval", DEGREE_192, "--max-degree", "128"], "");
    assert!(
        err.ends_with(
            "  = help: raise the limit from the command line with --max-degree N (now 128)\n"
        ),
        "{err}"
    );
    limit_error(
        &["eval", DEGREE_192, "--max-degree", "191"],
        "",
        &first(191),
        &caret,
    );
    // with --max-degree 192 (and at the default) the rotation is made: a unit dual quaternion
    // that fixes its axis and is cos(φ/2) + sin(φ/2)·u/|u| written out
    let src = format!(
        "let a = {DEGREE_192}\nclaim norm(a) = 1\nclaim transform(a, (1, 2, 3)) = (1, 2, 3)\nclaim a = cos(23*pi/360) + sin(23*pi/360)*(i + 2*j + 3*k)/sqrt(14)\n"
    );
    for raised in [&["--max-degree", "192"][..], &[]] {
        let (code, out, err) = exactdq_with_input(&[&["verify", "-"][..], raised].concat(), &src);
        assert_eq!(
            (code, out.as_str(), err.as_str()),
            (
                0,
                "✓ -:2  norm(a) = 1  [part 2 of 2]\n\
                 ✓ -:3  transform(a, (1, 2, 3)) = (1, 2, 3)  [part 2 of 2]\n\
                 ✓ -:4  a = cos(23*pi/360) + sin(23*pi/360)*(i + 2*j + 3*k)/sqrt(14)  [part 2 of 2]\n\
                 3 claims: 3 hold, 0 fail, 0 not checked\n",
                ""
            ),
            "{raised:?}"
        );
    }
    let (code, out, _) = exactdq_with_input(&["eval", DEGREE_192, "--max-degree", "192"], "");
    assert_eq!(code, 0);
    assert!(out.contains("cos(23*pi/360)"), "{out}");
}

#[test]
fn max_bits_sets_the_coefficient_limit() {
    // 2^1000 has 1001 bits
    let (code, out, _) = exactdq_with_input(&["eval", "2^999", "--max-bits", "1000"], "");
    assert_eq!((code, out.len()), (0, 302));
    let (code, out, _) = exactdq_with_input(&["eval", "2^1000", "--max-bits", "1001"], "");
    assert_eq!((code, out.len()), (0, 303));
    let first = "limit exceeded: a product in ℚ needs 1001 bits, past the limit Limits::max_coefficient_bits = 1000; raise it with Limits::set (or Limits::with for one computation), or keep the computation in a smaller field";
    limit_error(
        &["eval", "2^1000", "--max-bits", "1000"],
        "",
        first,
        &caret_at(1, 6),
    );
    let (_, _, err) = exactdq_with_input(&["eval", "2^1000", "--max-bits", "1000"], "");
    assert!(
        err.ends_with(
            "  = help: raise the limit from the command line with --max-bits N (now 1000)\n"
        ),
        "{err}"
    );
    // the default, 2^20 bits
    let (code, _, _) = exactdq_with_input(&["eval", "(2^1000)^1000"], "");
    assert_eq!(code, 0);
    let (code, _, err) = exactdq_with_input(&["eval", "((2^1000)^1000)^2"], "");
    assert_eq!(code, 2);
    assert!(
        err.starts_with("limit exceeded: a product in ℚ needs 2000001 bits, past the limit Limits::max_coefficient_bits = 1048576;"),
        "{err}"
    );
}

/// How long the time limit may take to stop an evaluation: 10 s, and the statement running when
/// it passes (about a second in a debug build, more on a loaded machine).
const TIME_BOUND: Duration = Duration::from_secs(18);

#[test]
fn an_evaluation_past_ten_seconds_is_stopped() {
    // each line inverts a degree-63 element whose coefficients keep growing; 300 lines take far
    // longer than 10 s in any build, so the limit stops them wherever they are
    let src = format!(
        "let a = cos(2*pi/127)\n{}",
        "let a = inv(a + 1/3)\n".repeat(300)
    );
    let start = Instant::now();
    let (code, out, err) = exactdq_with_input(&["run", "-"], &src);
    let took = start.elapsed();
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    let lines: Vec<&str> = err.lines().collect();
    assert!(
        lines.first().is_some_and(|l| l.starts_with(
            "limit exceeded: the run took longer than its time budget of 10 s while "
        )),
        "{err}"
    );
    assert!(
        lines.iter().any(|l| l.ends_with("| let a = inv(a + 1/3)")),
        "{err}"
    );
    // the expression that was running, or the whole statement when the time ran out between
    // two of them (the check at a statement's start; more likely on a loaded machine)
    assert!(
        lines.iter().any(|l| l.ends_with("|         ^^^^^^^^^^^^")
            || l.ends_with("| ^^^^^^^^^^^^^^^^^^^^")),
        "{err}"
    );
    assert!(
        lines.iter().any(|l| l.contains(
            "help: give it more time from the command line with --time-limit SECONDS (now 10 s)"
        )),
        "{err}"
    );
    assert!(took >= Duration::from_secs(10), "{took:?}");
    assert!(took < TIME_BOUND, "{took:?}");
}

// ---------------------------------------------------------------- exit codes

#[test]
fn exit_codes_of_every_command() {
    // 0 success, 1 a claim fails, 2 an input error; `eval` and `transform` make no claims, so
    // they end 0 or 2
    let cases: &[(&[&str], &str, i32)] = &[
        (&["verify", "-"], "claim 1 + 1 = 2\n", 0),
        (&["verify", "-"], "$$ 1 + 1 = 2 = 3 $$\n", 1),
        (&["verify", "-"], "claim 1 + = 2\n", 2),
        (&["verify", "-"], "claim sqrt(-1) = 2\n", 2),
        (&["verify", "--", "-"], "claim 1 = 1\n", 0),
        (&["verify", "-", "--format", "json"], "claim 1 = 2\n", 1),
        (&["verify", "-", "extra"], "", 2),
        (&["run", "-"], "let a = 1\nprint a\n", 0),
        (&["run", "-"], "let a = 1\nclaim a = 2\n", 1),
        (&["run", "-"], "let a = rotatoin(1)\n", 2),
        (&["run", "--", "-"], "claim 1 = 2\n", 1),
        (&["run", "-", "--steps"], "$$ x = 1 $$\n", 0),
        (&["eval", "1 + 1"], "", 0),
        (&["eval", "--", "-1"], "", 0),
        (&["eval", "--format", "json", "--", "-1"], "", 0),
        (&["eval", "1/0"], "", 2),
        (&["eval", "1 = 1"], "", 2),
        (&["eval"], "", 2),
        (&["eval", "1", "2"], "", 2),
        (&["eval", "--", "-1", "--format", "json"], "", 2),
        (&["eval", "1", "--bogus"], "", 2),
        (&["transform", "--point", "1,2,3"], "", 0),
        (
            &["transform", "--point=-1,2,3", "--translate", "1,1,1"],
            "",
            0,
        ),
        (
            &["transform", "--point", "1,2,3", "--rotate", "0,0,0:pi"],
            "",
            2,
        ),
        (&["transform", "--", "--point", "1,2,3"], "", 2),
        (&["transform", "--point", "1,2,3", "extra"], "", 2),
        (&["transform"], "", 2),
        (&["nonsense"], "", 2),
    ];
    for (args, stdin, expected) in cases {
        let (code, ..) = exactdq_with_input(args, stdin);
        assert_eq!(code, *expected, "{args:?} on {stdin:?}");
    }
    // `--` ends the options: what follows is the expression or the file, even if it starts with -
    let (code, out, err) = exactdq_with_input(&["eval", "--", "-1"], "");
    assert_eq!((code, out.as_str(), err.as_str()), (0, "-1\n", ""));
    let (code, out, err) = exactdq_with_input(&["eval", "--", "-(-1/2)"], "");
    assert_eq!((code, out.as_str(), err.as_str()), (0, "1/2\n", ""));
    let (code, out, _) =
        exactdq_with_input(&["transform", "--point=-1,2,3", "--translate", "1,1,1"], "");
    assert_eq!((code, out.as_str()), (0, "(0, 3, 4)\n"));
}

#[test]
fn a_second_argument_is_refused_in_plain_english() {
    let (code, _, err) = exactdq_with_input(&["eval", "1", "2"], "");
    assert_eq!(code, 2);
    assert!(
        !err.contains("takes one an") && !err.contains("takes one a "),
        "{err}"
    );
    let (_, _, err) = exactdq_with_input(&["verify", "a", "b"], "");
    assert!(
        !err.contains("takes one an") && !err.contains("takes one a "),
        "{err}"
    );
}

#[test]
fn help_lines_follow_the_gutter_of_long_line_numbers() {
    let src = format!("{}print rotatoin(1)\n", "print 1\n".repeat(11));
    let (code, _, err) = exactdq_with_input(&["run", "-"], &src);
    assert_eq!(code, 2);
    // the `|` of the gutter is in column 4 for line 12: so are the `=` of the notes
    assert!(
        err.contains("\n   |\n12 | print rotatoin(1)\n   |       ^^^^^^^^\n   = expected"),
        "{err}"
    );
    assert!(
        err.contains("\n   = help: did you mean `rotation`?\n"),
        "{err}"
    );
}
