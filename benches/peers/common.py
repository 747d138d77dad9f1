"""Shared helpers for the anchor benchmarks (pure Python, no third-party imports).

* parsing of the exact strings in the workload files
* exact half-angle cos/sin for multiples of pi/6 as elements of Q(sqrt3)
* the generic dual-quaternion algorithm (works on any commutative ring
  elements with + - * : Fraction-pairs, fmpq-pairs, sympy ANP, Sage K, float)
* canonical form of a result: every coefficient as (rational, sqrt3) strings
* the timing harness used by bench_exact.py / bench_f64.py
"""
import json
import os
import re
import time
from fractions import Fraction

import tempfile

# keep Sage/passagemath from creating ~/.sage (its per-user dir)
os.environ.setdefault("DOT_SAGE", os.path.join(tempfile.gettempdir(), "exactdq-peers-dotsage"))

HERE = os.path.dirname(os.path.abspath(__file__))
# the workloads are the repository's test fixtures (benches/peers/ -> tests/fixtures/workloads/)
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
WORKLOADS = os.path.join(REPO, "tests", "fixtures", "workloads")
# results go to a writable place (this folder may be read-only); override with PEERS_RESULTS
RESULTS = os.environ.get("PEERS_RESULTS", os.path.join(tempfile.gettempdir(), "exactdq-peers-results"))

# ---------------------------------------------------------------- parsing

_RAT = re.compile(r"^\s*([+-]?\d+)\s*(?:/\s*(\d+))?\s*$")
_ANGLE = re.compile(r"^\s*([+-]?\d+)?\s*\*?\s*pi\s*(?:/\s*(\d+))?\s*$")


def parse_rational(s):
    m = _RAT.match(s)
    if not m:
        raise ValueError(f"not a rational: {s!r}")
    return Fraction(int(m.group(1)), int(m.group(2) or 1))


def parse_angle_pi(s):
    """'5*pi/3' -> Fraction(5, 3) (the multiple of pi); '0' also accepted."""
    m = _ANGLE.match(s)
    if m:
        return Fraction(int(m.group(1) or 1), int(m.group(2) or 1))
    return parse_rational(s)  # plain rational multiple meaning 0 only is sensible
    

# cos(j*pi/6), sin(j*pi/6) for j = 0..11 as (rational, sqrt3-coefficient) pairs
_H = Fraction(1, 2)
_COS6 = [(1, 0), (0, _H), (_H, 0), (0, 0), (-_H, 0), (0, -_H),
         (-1, 0), (0, -_H), (-_H, 0), (0, 0), (_H, 0), (0, _H)]
_SIN6 = [(0, 0), (_H, 0), (0, _H), (1, 0), (0, _H), (_H, 0),
         (0, 0), (-_H, 0), (0, -_H), (-1, 0), (0, -_H), (-_H, 0)]


def half_angle_cos_sin(angle_pi):
    """Exact cos(phi/2), sin(phi/2) for phi = angle_pi*pi, angle_pi a multiple of 1/3.

    Returns ((c_rat, c_sqrt3), (s_rat, s_sqrt3)) with Fraction entries."""
    j = angle_pi * 3  # phi/2 = j*pi/6
    if j.denominator != 1:
        raise ValueError("only multiples of pi/3 are supported by this table")
    j = int(j) % 12
    c = tuple(Fraction(x) for x in _COS6[j])
    s = tuple(Fraction(x) for x in _SIN6[j])
    return c, s


def load_workload(path):
    with open(path) as f:
        return json.load(f)


def workload_path(name):
    if os.path.exists(name):
        return name
    return os.path.join(WORKLOADS, name if name.endswith(".json") else name + ".json")


def motions_qs3(w):
    """Motions as exact data over Q(sqrt3): list of
    ('rot', (c_pair, s_pair), (ux, uy, uz))  or  ('trans', (tx, ty, tz)), Fractions."""
    out = []
    for m in w["motions"]:
        if m["kind"] == "rotation":
            cs = half_angle_cos_sin(parse_angle_pi(m["angle"]))
            out.append(("rot", cs, tuple(parse_rational(x) for x in m["axis"])))
        elif m["kind"] == "translation":
            out.append(("trans", tuple(parse_rational(x) for x in m["vector"])))
        else:
            raise ValueError(m["kind"])
    return out


# ------------------------------------------------- generic dual quaternions
# A quaternion is a 4-tuple (w, x, y, z); a dual quaternion is (real, dual).

def qmul(p, q):
    a0, a1, a2, a3 = p
    b0, b1, b2, b3 = q
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def qadd(p, q):
    return (p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3])


def dqmul(A, B):
    ar, ad = A
    br, bd = B
    return (qmul(ar, br), qadd(qmul(ar, bd), qmul(ad, br)))


def dq_conj_combined(A):
    (r0, r1, r2, r3), (d0, d1, d2, d3) = A
    return ((r0, -r1, -r2, -r3), (-d0, d1, d2, d3))


def compose(dqs, one):
    """M = D[n-1] * ... * D[0]  (later motions multiply on the left)."""
    zero = one - one
    M = ((one, zero, zero, zero), (zero, zero, zero, zero))
    for D in dqs:
        M = dqmul(D, M)
    return M


def transform_point(M, p, one):
    zero = one - one
    xi = ((one, zero, zero, zero), (zero, p[0], p[1], p[2]))
    return dqmul(dqmul(M, xi), dq_conj_combined(M))


def build_generic(motions, F):
    """Build motion dual quaternions with coefficient constructor F(rational, sqrt3coef)."""
    one, zero = F(1, 0), F(0, 0)
    half = Fraction(1, 2)
    out = []
    for m in motions:
        if m[0] == "rot":
            (c, s), u = m[1], m[2]
            cc = F(*c)
            out.append(((cc, F(s[0] * u[0], s[1] * u[0]), F(s[0] * u[1], s[1] * u[1]),
                         F(s[0] * u[2], s[1] * u[2])), (zero, zero, zero, zero)))
        else:
            t = m[1]
            out.append(((one, zero, zero, zero),
                        (zero, F(t[0] * half, 0), F(t[1] * half, 0), F(t[2] * half, 0))))
    return out


# ----------------------------------------------------------- canonical form

def fstr(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def canonical(composite_pairs, result_pairs):
    """composite_pairs: 8 (Fraction, Fraction) = rational + sqrt3 parts of
    [r0,r1,r2,r3,d0,d1,d2,d3]; result_pairs: the 8 components of M xi conj(M)."""
    point = result_pairs[5:8]
    ok = (result_pairs[0] == (1, 0) and all(p == (0, 0) for p in result_pairs[1:5]))
    bits_num = max(abs(x.numerator).bit_length() for p in composite_pairs for x in p)
    bits_den = max(x.denominator.bit_length() for p in composite_pairs for x in p)
    pbits_num = max(abs(x.numerator).bit_length() for p in point for x in p)
    pbits_den = max(x.denominator.bit_length() for p in point for x in p)
    return {
        "composite": [[fstr(a), fstr(b)] for a, b in composite_pairs],
        "point": [[fstr(a), fstr(b)] for a, b in point],
        "point_is_proper": ok,  # real part 1, other non-point parts 0
        "bits": {"composite_num": bits_num, "composite_den": bits_den,
                 "point_num": pbits_num, "point_den": pbits_den},
        "point_float": [float(a) + float(b) * 3 ** 0.5 for a, b in point],
    }


def flatten_dq(M):
    return list(M[0]) + list(M[1])


# ------------------------------------------------------------------ timing

class Stopwatch:
    def __init__(self):
        self.t = {}

    def __call__(self, name):
        sw = self

        class _C:
            def __enter__(self_):
                self_.t0 = time.perf_counter()

            def __exit__(self_, *a):
                sw.t[name] = sw.t.get(name, 0.0) + time.perf_counter() - self_.t0
        return _C()


def best_of(fn, repeat):
    """fn() -> (stage_times_dict, value).  Returns (best_total, best_stages, value, all_totals)."""
    best = None
    totals = []
    value = None
    for _ in range(repeat):
        stages, value = fn()
        tot = sum(stages.values())
        totals.append(tot)
        if best is None or tot < best[0]:
            best = (tot, stages)
    return best[0], best[1], value, totals


def write_json(path, obj):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(obj, f, indent=1)
        f.write("\n")


# ------------------------------------------------------ worked-example helpers

EXPECTED_FLOAT = (-1 / 3, 1 / 3 + 3 ** 0.5, 4 / 3 - 3 ** 0.5)


def user_lines(path):
    """Non-blank, non-comment lines between '# --- user code begin' and '# --- user code end'."""
    n, inside = 0, False
    for line in open(path):
        s = line.strip()
        if s.startswith("# --- user code begin"):
            inside = True
            continue
        if s.startswith("# --- user code end"):
            inside = False
            continue
        if inside and s and not s.startswith("#"):
            n += 1
    return n


def example_report(path, library, exact, native_dq, latex, ok, note=""):
    rec = {"library": library, "exact": exact, "native_dq": native_dq, "latex": latex,
           "reproduces_expected": ok, "user_code_lines": user_lines(path), "note": note}
    print("SUMMARY " + json.dumps(rec))
    write_json(os.path.join(RESULTS, "examples", os.path.splitext(os.path.basename(path))[0] + ".json"), rec)
    return rec
