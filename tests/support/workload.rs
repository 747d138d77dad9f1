//! Loader for the benchmark workloads (`dq-motion-chain/1`) and their expected answers.
//!
//! The workloads are data in the repository, in `tests/fixtures/workloads/` (its README says
//! what they are and where they come from): `<name>.json` is a chain of motions and a point,
//! `<name>.expected.json` the exact composite and moved point that 15 independent reference
//! routes agreed on, each coefficient as `[rational part, coefficient of √3]`.
//!
//! Shared by the integration tests and the benches, which include it with a `#[path]`
//! attribute naming `tests/support/workload.rs` relative to their own folder.
//!
//! No JSON crate: a small recursive-descent parser reads the (regular) files into a [`Json`]
//! tree, and every malformed input comes back as an `Err(String)` that names the file and the
//! place in it, never as a panic.
#![allow(dead_code)]

use exactdq::geometry::{Angle, rotation, transform_point, translation};
use exactdq::{DualQuaternion, Q3, Rational, Ring, Sqrt, Trig};
use std::path::PathBuf;

/// The `format` tag the workload files carry.
pub const FORMAT: &str = "dq-motion-chain/1";

/// One motion of a chain.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// The rotation by `angle = (p, q)`, i.e. pπ/q, about the unit `axis` through the origin.
    Rotation {
        /// `(p, q)` of the angle pπ/q.
        angle: (i64, i64),
        /// The unit axis.
        axis: [Rational; 3],
    },
    /// The translation by the vector.
    Translation([Rational; 3]),
}

/// A motion chain and the point it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Workload {
    /// The workload's name (`chain-10`, `example`, …).
    pub name: String,
    /// The point to move.
    pub point: [Rational; 3],
    /// The motions, first applied first.
    pub motions: Vec<Motion>,
}

/// The exact answer for a workload.
#[derive(Clone, Debug, PartialEq)]
pub struct Expected {
    /// The composite M = D[n−1] ⋯ D[0], coefficients in the order [1, i, j, k, ε, εi, εj, εk].
    pub composite: [Q3; 8],
    /// The moved point.
    pub point: [Q3; 3],
}

// ---------------------------------------------------------------- locating and loading

/// The folder the workloads are read from: `tests/fixtures/workloads` in the crate.
pub fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/workloads")
}

fn read(file: &str) -> Result<String, String> {
    let path = dir().join(file);
    std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Reads and parses `<name>.json`.
pub fn load(name: &str) -> Result<Workload, String> {
    let file = format!("{name}.json");
    parse_workload(&read(&file)?).map_err(|e| format!("{file}: {e}"))
}

/// Reads and parses `<name>.expected.json`.
pub fn load_expected(name: &str) -> Result<Expected, String> {
    let file = format!("{name}.expected.json");
    parse_expected(&read(&file)?).map_err(|e| format!("{file}: {e}"))
}

/// Parses the text of a workload file.
pub fn parse_workload(text: &str) -> Result<Workload, String> {
    let root = Json::parse(text)?;
    let format = root.field("format")?.string("format")?;
    if format != FORMAT {
        return Err(format!("format is {format:?}, expected {FORMAT:?}"));
    }
    let name = root.field("name")?.string("name")?.to_string();
    let point = rational_triple(root.field("point")?, "point")?;
    let list = root.field("motions")?.array("motions")?;
    let mut motions = Vec::with_capacity(list.len());
    for (n, m) in list.iter().enumerate() {
        let at = format!("motions[{n}]");
        let kind = m.field("kind").map_err(|e| format!("{at}: {e}"))?;
        let motion = match kind.string(&format!("{at}.kind"))? {
            "rotation" => {
                let angle_at = format!("{at}.angle");
                let text = m.field("angle").map_err(|e| format!("{at}: {e}"))?;
                let angle =
                    parse_angle(text.string(&angle_at)?).map_err(|e| format!("{angle_at}: {e}"))?;
                let axis = m.field("axis").map_err(|e| format!("{at}: {e}"))?;
                Motion::Rotation {
                    angle,
                    axis: rational_triple(axis, &format!("{at}.axis"))?,
                }
            }
            "translation" => {
                let v = m.field("vector").map_err(|e| format!("{at}: {e}"))?;
                Motion::Translation(rational_triple(v, &format!("{at}.vector"))?)
            }
            other => {
                return Err(format!(
                    "{at}.kind is {other:?}, expected \"rotation\" or \"translation\""
                ));
            }
        };
        motions.push(motion);
    }
    if let Some(n) = root.get("n_motions") {
        let n = n.integer("n_motions")?;
        if n != motions.len() as i64 {
            return Err(format!(
                "n_motions is {n} but the file lists {} motions",
                motions.len()
            ));
        }
    }
    Ok(Workload {
        name,
        point,
        motions,
    })
}

/// Parses the text of an `*.expected.json` file.
pub fn parse_expected(text: &str) -> Result<Expected, String> {
    let root = Json::parse(text)?;
    let composite = q3_list::<8>(root.field("composite")?, "composite")?;
    let point = q3_list::<3>(root.field("point")?, "point")?;
    Ok(Expected { composite, point })
}

fn rational_triple(v: &Json, at: &str) -> Result<[Rational; 3], String> {
    let items = v.array(at)?;
    let [x, y, z] = items else {
        return Err(format!("{at}: expected 3 entries, found {}", items.len()));
    };
    let one = |j: &Json, i: usize| {
        let at = format!("{at}[{i}]");
        parse_rational(j.string(&at)?).map_err(|e| format!("{at}: {e}"))
    };
    Ok([one(x, 0)?, one(y, 1)?, one(z, 2)?])
}

fn q3_list<const N: usize>(v: &Json, at: &str) -> Result<[Q3; N], String> {
    let items = v.array(at)?;
    if items.len() != N {
        return Err(format!("{at}: expected {N} entries, found {}", items.len()));
    }
    let mut out = Vec::with_capacity(N);
    for (i, pair) in items.iter().enumerate() {
        let at = format!("{at}[{i}]");
        let parts = pair.array(&at)?;
        let [a, b] = parts else {
            return Err(format!(
                "{at}: expected [rational part, sqrt(3) part], found {} entries",
                parts.len()
            ));
        };
        let a =
            parse_rational(a.string(&format!("{at}[0]"))?).map_err(|e| format!("{at}[0]: {e}"))?;
        let b =
            parse_rational(b.string(&format!("{at}[1]"))?).map_err(|e| format!("{at}[1]: {e}"))?;
        out.push(Q3::new(a, b));
    }
    out.try_into()
        .map_err(|_| format!("{at}: internal error collecting {N} entries"))
}

// ---------------------------------------------------------------- exact strings

fn is_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// An exact rational written `n` or `n/d` (optional leading `-` or `+`, decimal digits).
pub fn parse_rational(s: &str) -> Result<Rational, String> {
    let t = s.trim();
    let unsigned = t.strip_prefix(['-', '+']).unwrap_or(t);
    let (n, d) = match unsigned.split_once('/') {
        Some((n, d)) => (n, Some(d)),
        None => (unsigned, None),
    };
    if !is_digits(n) || !d.is_none_or(is_digits) {
        return Err(format!("{s:?} is not a rational (expected n or n/d)"));
    }
    if d.is_some_and(|d| d.bytes().all(|b| b == b'0')) {
        return Err(format!("{s:?} has a zero denominator"));
    }
    t.strip_prefix('+')
        .unwrap_or(t)
        .parse::<Rational>()
        .map_err(|e| format!("{s:?} is not a rational: {e}"))
}

/// An angle written `[-][p*]pi[/q]` (also a bare `0`), as `(p, q)` of pπ/q.
pub fn parse_angle(s: &str) -> Result<(i64, i64), String> {
    let bad = || format!("{s:?} is not an angle of the form [p*]pi[/q]");
    let int = |digits: &str| -> Result<i64, String> {
        if !is_digits(digits) {
            return Err(bad());
        }
        digits
            .parse::<i64>()
            .map_err(|_| format!("{s:?}: {digits} does not fit in 64 bits"))
    };
    let t = s.trim();
    if t == "0" {
        return Ok((0, 1));
    }
    let (negative, t) = match t.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, t),
    };
    let (before, after) = t.split_once("pi").ok_or_else(bad)?;
    let p = match before {
        "" => 1,
        b => int(b.strip_suffix('*').ok_or_else(bad)?)?,
    };
    let q = match after {
        "" => 1,
        a => int(a.strip_prefix('/').ok_or_else(bad)?)?,
    };
    if q == 0 {
        return Err(format!("{s:?} has a zero denominator"));
    }
    Ok((if negative { -p } else { p }, q))
}

// ---------------------------------------------------------------- building and running

/// The motion as a dual quaternion over `T` (rotation α_r or translation α_t).
pub fn motion<T: Trig + Sqrt>(m: &Motion) -> Result<DualQuaternion<T>, String> {
    match m {
        Motion::Rotation { angle, axis } => {
            let a = Angle::pi_fraction(angle.0, angle.1)
                .map_err(|e| format!("angle {}π/{}: {e}", angle.0, angle.1))?;
            rotation(axis.clone().map(|c| T::from_rational(&c)), a)
                .map_err(|e| format!("rotation by {a} about {axis:?}: {e}"))
        }
        Motion::Translation(v) => Ok(translation(v.clone().map(|c| T::from_rational(&c)))),
    }
}

/// The motions of `w` as dual quaternions over `T`, in list order.
pub fn build<T: Trig + Sqrt>(w: &Workload) -> Result<Vec<DualQuaternion<T>>, String> {
    w.motions
        .iter()
        .enumerate()
        .map(|(n, m)| motion(m).map_err(|e| format!("{}: motions[{n}]: {e}", w.name)))
        .collect()
}

/// The composite M = D[n−1] ⋯ D[1] · D[0] (later motions multiply on the left).
pub fn compose_all<T: Ring>(dqs: &[DualQuaternion<T>]) -> DualQuaternion<T> {
    let mut m = DualQuaternion::identity();
    for d in dqs {
        // by value: the composite's memory holds the next composite
        m = d * m;
    }
    m
}

/// The point of `w` over `T`.
pub fn point<T: Ring>(w: &Workload) -> [T; 3] {
    w.point.clone().map(|c| T::from_rational(&c))
}

/// Composes the chain of `w` over `T` and moves its point: `(M, M ξ M̃ read back)`.
pub fn run<T: Trig + Sqrt>(w: &Workload) -> Result<(DualQuaternion<T>, [T; 3]), String> {
    let m = compose_all(&build::<T>(w)?);
    let p = transform_point(&m, point::<T>(w)).map_err(|e| format!("{}: {e}", w.name))?;
    Ok((m, p))
}

// ---------------------------------------------------------------- a minimal JSON reader

/// A parsed JSON value. Numbers keep their text (the workloads carry exact values as strings).
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    /// `null`
    Null,
    /// `true` / `false`
    Bool(bool),
    /// A number, as written.
    Number(String),
    /// A string, unescaped.
    String(String),
    /// An array.
    Array(Vec<Json>),
    /// An object, keys in file order.
    Object(Vec<(String, Json)>),
}

/// Deeper nesting than this is refused (the workloads nest three levels).
const MAX_DEPTH: usize = 64;

impl Json {
    /// Parses a whole JSON document.
    pub fn parse(text: &str) -> Result<Json, String> {
        let mut p = Parser {
            s: text.as_bytes(),
            i: 0,
        };
        let v = p.value(0)?;
        p.space();
        if p.i != p.s.len() {
            return Err(p.error("trailing characters after the JSON value"));
        }
        Ok(v)
    }

    fn kind(&self) -> &'static str {
        match self {
            Json::Null => "null",
            Json::Bool(_) => "a boolean",
            Json::Number(_) => "a number",
            Json::String(_) => "a string",
            Json::Array(_) => "an array",
            Json::Object(_) => "an object",
        }
    }

    /// The member `key` of an object, if present.
    pub fn get(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Object(members) => members.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    /// The member `key` of an object, or an error naming it.
    pub fn field(&self, key: &str) -> Result<&Json, String> {
        match self {
            Json::Object(_) => self
                .get(key)
                .ok_or_else(|| format!("missing field {key:?}")),
            other => Err(format!(
                "expected an object with field {key:?}, found {}",
                other.kind()
            )),
        }
    }

    /// The string value; `at` names the place for the error.
    pub fn string(&self, at: &str) -> Result<&str, String> {
        match self {
            Json::String(s) => Ok(s),
            other => Err(format!("{at}: expected a string, found {}", other.kind())),
        }
    }

    /// The array value; `at` names the place for the error.
    pub fn array(&self, at: &str) -> Result<&[Json], String> {
        match self {
            Json::Array(a) => Ok(a),
            other => Err(format!("{at}: expected an array, found {}", other.kind())),
        }
    }

    /// An integer number; `at` names the place for the error.
    pub fn integer(&self, at: &str) -> Result<i64, String> {
        match self {
            Json::Number(n) => n
                .parse::<i64>()
                .map_err(|_| format!("{at}: expected an integer, found {n}")),
            other => Err(format!("{at}: expected an integer, found {}", other.kind())),
        }
    }
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

impl Parser<'_> {
    fn error(&self, what: &str) -> String {
        let before = &self.s[..self.i.min(self.s.len())];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let column = before.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
        format!("JSON error at line {line}, column {column}: {what}")
    }

    fn space(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.s.get(self.i) {
            self.i += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn expect(&mut self, b: u8) -> Result<(), String> {
        if self.peek() == Some(b) {
            self.i += 1;
            Ok(())
        } else {
            Err(self.error(&format!("expected '{}'", b as char)))
        }
    }

    fn literal(&mut self, word: &str, v: Json) -> Result<Json, String> {
        if self.s[self.i..].starts_with(word.as_bytes()) {
            self.i += word.len();
            Ok(v)
        } else {
            Err(self.error("unexpected character"))
        }
    }

    fn value(&mut self, depth: usize) -> Result<Json, String> {
        if depth > MAX_DEPTH {
            return Err(self.error("nesting too deep"));
        }
        self.space();
        match self.peek() {
            None => Err(self.error("unexpected end of input")),
            Some(b'{') => self.object(depth),
            Some(b'[') => self.array(depth),
            Some(b'"') => Ok(Json::String(self.string()?)),
            Some(b't') => self.literal("true", Json::Bool(true)),
            Some(b'f') => self.literal("false", Json::Bool(false)),
            Some(b'n') => self.literal("null", Json::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => Err(self.error("unexpected character")),
        }
    }

    fn object(&mut self, depth: usize) -> Result<Json, String> {
        self.expect(b'{')?;
        let mut members = Vec::new();
        self.space();
        if self.peek() == Some(b'}') {
            self.i += 1;
            return Ok(Json::Object(members));
        }
        loop {
            self.space();
            if self.peek() != Some(b'"') {
                return Err(self.error("expected a string key"));
            }
            let key = self.string()?;
            self.space();
            self.expect(b':')?;
            let v = self.value(depth + 1)?;
            members.push((key, v));
            self.space();
            match self.peek() {
                Some(b',') => self.i += 1,
                Some(b'}') => {
                    self.i += 1;
                    return Ok(Json::Object(members));
                }
                _ => return Err(self.error("expected ',' or '}' in object")),
            }
        }
    }

    fn array(&mut self, depth: usize) -> Result<Json, String> {
        self.expect(b'[')?;
        let mut items = Vec::new();
        self.space();
        if self.peek() == Some(b']') {
            self.i += 1;
            return Ok(Json::Array(items));
        }
        loop {
            items.push(self.value(depth + 1)?);
            self.space();
            match self.peek() {
                Some(b',') => self.i += 1,
                Some(b']') => {
                    self.i += 1;
                    return Ok(Json::Array(items));
                }
                _ => return Err(self.error("expected ',' or ']' in array")),
            }
        }
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.i;
        while let Some(b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9') = self.peek() {
            self.i += 1;
        }
        let text =
            std::str::from_utf8(&self.s[start..self.i]).map_err(|_| self.error("bad number"))?;
        if text.parse::<f64>().is_err() {
            return Err(self.error(&format!("bad number {text:?}")));
        }
        Ok(Json::Number(text.to_string()))
    }

    fn hex4(&mut self) -> Result<u32, String> {
        let digits = self
            .s
            .get(self.i..self.i + 4)
            .ok_or_else(|| self.error("truncated \\u escape"))?;
        let text = std::str::from_utf8(digits).map_err(|_| self.error("bad \\u escape"))?;
        let v = u32::from_str_radix(text, 16).map_err(|_| self.error("bad \\u escape"))?;
        self.i += 4;
        Ok(v)
    }

    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = Vec::new();
        loop {
            let Some(b) = self.peek() else {
                return Err(self.error("unterminated string"));
            };
            self.i += 1;
            match b {
                b'"' => break,
                b'\\' => {
                    let Some(e) = self.peek() else {
                        return Err(self.error("unterminated escape"));
                    };
                    self.i += 1;
                    let c = match e {
                        b'"' => '"',
                        b'\\' => '\\',
                        b'/' => '/',
                        b'b' => '\u{8}',
                        b'f' => '\u{c}',
                        b'n' => '\n',
                        b'r' => '\r',
                        b't' => '\t',
                        b'u' => {
                            let hi = self.hex4()?;
                            let code = if (0xD800..0xDC00).contains(&hi) {
                                if !self.s[self.i..].starts_with(b"\\u") {
                                    return Err(self.error("unpaired surrogate"));
                                }
                                self.i += 2;
                                let lo = self.hex4()?;
                                if !(0xDC00..0xE000).contains(&lo) {
                                    return Err(self.error("unpaired surrogate"));
                                }
                                0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                            } else {
                                hi
                            };
                            char::from_u32(code).ok_or_else(|| self.error("bad \\u escape"))?
                        }
                        _ => return Err(self.error("unknown escape")),
                    };
                    let mut buf = [0; 4];
                    out.extend_from_slice(c.encode_utf8(&mut buf).as_bytes());
                }
                0x00..=0x1f => return Err(self.error("control character in string")),
                _ => out.push(b),
            }
        }
        String::from_utf8(out).map_err(|_| self.error("string is not UTF-8"))
    }
}
