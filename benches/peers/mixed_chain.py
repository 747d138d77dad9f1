#!/usr/bin/env python3
"""SymPy peers for `real/mixed-100` in benches/real.rs.

The workload (the same as `mixed_chain::<Real>(100)` there):
  * three rotations about axes through the origin, each axis normalised to unit length:
      R0 = pi/2 about (1, 1, 0),  R1 = pi/3 about (1, 1, 1),  R2 = pi/4 about (1, 2, 2);
    the rotation dual quaternion is  cos(phi/2) + sin(phi/2)(u1 i + u2 j + u3 k) + eps*0;
  * 100 of them taken in turn, R0, R1, R2, R0, ..., composed with later motions on the left:
      M = D[99] * ... * D[1] * D[0],  D[i] = R[i mod 3];
  * the point (1, 2, 3) moved by the sandwich  M xi M~  (xi = 1 + eps(x i + y j + z k),
    M~ the combined conjugate); the moved point is the eps-vector part.
The values live in Q(sqrt2, sqrt3)(sqrt(2 + sqrt2)), degree 8.

Each route is timed as build + compose + apply (stages reported separately), best of
--repeat runs, every route in its own child process with a wall-clock --timeout (for all of its
runs together); SymPy's cache is cleared before every run, so no run reuses an earlier one's
results.  After the timed runs the child checks its exact result: converted into the
number field K = QQ.algebraic_field(sqrt(2), sqrt(3), sqrt(2 + sqrt(2))) it must equal the
field route's point and composite (`==` on field elements); the field route's own point is
checked by |p'|^2 == 14 and N(M) == 1 in K, and against a 50-digit mpmath run and the f64 run.

    PY=$(bash benches/peers/setup.sh)
    $PY benches/peers/mixed_chain.py                      # all routes, repeat 3, timeout 600 s
    $PY benches/peers/mixed_chain.py --list
    $PY benches/peers/mixed_chain.py --route field --repeat 3
"""
import argparse
import json
import math
import os
import selectors
import subprocess
import sys
import time

N = 100
# (angle as p*pi/q, axis), taken in turn: the order of MIXED in benches/real.rs
CHAIN = [((1, 2), (1, 1, 0)), ((1, 3), (1, 1, 1)), ((1, 4), (1, 2, 2))]
POINT = (1, 2, 3)
# what `cargo bench --bench real` prints for mixed-100 (and what the f64 run below gives)
EXPECTED_FLOAT = (1.1401334419581401, 1.6229650112672498, 3.172708670321147)


# ------------------------------------------------------------- quaternion algebra on tuples
# A quaternion is (w, x, y, z); a dual quaternion is (real, dual).  Works for float, mpmath
# mpf and sympy's algebraic-field elements (ANP), which all have + - *.

def q_mul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def dq_mul(a, b):
    (ar, ad), (br, bd) = a, b
    x, y = q_mul(ar, bd), q_mul(ad, br)
    return (q_mul(ar, br), tuple(s + t for s, t in zip(x, y)))


def dq_combined_conjugate(m):
    (r0, r1, r2, r3), (d0, d1, d2, d3) = m
    return ((r0, -r1, -r2, -r3), (-d0, d1, d2, d3))


def chain_generic(rots, one, zero, point):
    """Compose N motions taken in turn from rots (later on the left), move point by the sandwich."""
    m = ((one, zero, zero, zero), (zero, zero, zero, zero))
    for i in range(N):
        m = dq_mul(rots[i % 3], m)
    xi = ((one, zero, zero, zero), (zero,) + tuple(point))
    return m, dq_mul(dq_mul(m, xi), dq_combined_conjugate(m))


def rotations_numeric(cos, sin, sqrt, pi, num):
    out = []
    for (p, q), u in CHAIN:
        half = num(p) * pi / (2 * num(q))
        c, s = cos(half), sin(half)
        n = sqrt(num(sum(x * x for x in u)))
        zero = num(0)
        out.append(((c,) + tuple(s * num(x) / n for x in u), (zero, zero, zero, zero)))
    return out


def run_f64():
    rots = rotations_numeric(math.cos, math.sin, math.sqrt, math.pi, float)
    m, moved = chain_generic(rots, 1.0, 0.0, [float(x) for x in POINT])
    return m, moved[1][1:]


def run_mpmath(dps=50):
    import mpmath
    with mpmath.workdps(dps):
        rots = rotations_numeric(mpmath.cos, mpmath.sin, mpmath.sqrt, mpmath.pi, mpmath.mpf)
        m, moved = chain_generic(rots, mpmath.mpf(1), mpmath.mpf(0),
                                 [mpmath.mpf(x) for x in POINT])
        return m, moved[1][1:]


# ----------------------------------------------------------------------------- the routes

def sympy_rotation_data(sp):
    """cos/sin of the half angles and the normalised axis, as SymPy expressions."""
    out = []
    for (p, q), u in CHAIN:
        phi = sp.Rational(p, q) * sp.pi
        c, s = sp.cos(phi / 2), sp.sin(phi / 2)
        u = [sp.Integer(x) for x in u]
        n = sp.sqrt(sum(x * x for x in u))
        out.append((c, s, [x / n for x in u]))
    return out


class QuaternionExprRoute:
    """sympy.algebras.quaternion.Quaternion pairs (real, dual) with Expr coefficients; every
    coefficient of every product passed through `simp`."""

    def __init__(self, name, simp_name, note):
        self.name, self.simp_name, self.note = name, simp_name, note

    def setup(self):
        import sympy as sp
        from sympy.algebras.quaternion import Quaternion
        self.sp, self.Q = sp, Quaternion
        simps = {
            "expand": sp.expand,
            "radsimp": sp.radsimp,
            "nsimplify": sp.nsimplify,
            "expand+radsimp": lambda e: sp.radsimp(sp.expand(e)),
            "expand+nsimplify": lambda e: sp.nsimplify(sp.expand(e)),
        }
        self.simp = simps[self.simp_name]

    def _s(self, q):
        return self.Q(*[self.simp(c) for c in q.args])

    def _mul(self, a, b):
        (ar, ad), (br, bd) = a, b
        return (self._s(ar * br), self._s(ar * bd + ad * br))

    def run(self):
        sp, Q = self.sp, self.Q
        t = {}
        t0 = time.perf_counter()
        rots = []
        for c, s, u in sympy_rotation_data(sp):
            rots.append((self._s(Q(c, s * u[0], s * u[1], s * u[2])), Q(0, 0, 0, 0)))
        t1 = time.perf_counter()
        m = (Q(1, 0, 0, 0), Q(0, 0, 0, 0))
        last = t1
        for i in range(N):
            m = self._mul(rots[i % 3], m)
            now = time.perf_counter()
            if now - last > 5.0:  # progress for the timeout report (a slow route only)
                print(json.dumps({"progress": i + 1, "t": now - t0}), flush=True)
                last = now
        t2 = time.perf_counter()
        xi = (Q(1, 0, 0, 0), Q(0, *[sp.Integer(x) for x in POINT]))
        r, d = m
        mt = (Q(r.a, -r.b, -r.c, -r.d), Q(-d.a, d.b, d.c, d.d))
        moved = self._mul(self._mul(m, xi), mt)
        t3 = time.perf_counter()
        t.update(build=t1 - t0, compose=t2 - t1, apply=t3 - t2)
        composite = list(m[0].args) + list(m[1].args)
        full = list(moved[0].args) + list(moved[1].args)
        return t, (composite, full)

    def to_field(self, K, result):
        composite, full = result
        return [K.from_sympy(x) for x in composite], [K.from_sympy(x) for x in full]

    def point_float(self, result):
        return [float(self.sp.N(x, 30)) for x in result[1][5:8]]

    def point_exprs(self, result):
        return result[1][5:8]

    def describe(self, result):
        composite, full = result
        return {"ops_point": [int(self.sp.count_ops(x)) for x in full[5:8]],
                "chars_point": [len(str(x)) for x in full[5:8]],
                "point_exprs": [str(x) if len(str(x)) < 300 else str(x)[:300] + "..."
                                for x in full[5:8]]}


class FieldRoute:
    """SymPy's number-field domain: elements of QQ.algebraic_field(sqrt2, sqrt3, sqrt(2+sqrt2))
    (ANP, dense polynomials in a primitive element modulo its degree-8 minimal polynomial),
    the dual-quaternion product written out on tuples."""

    name = "sympy-algebraic-field"
    note = ("K = QQ.algebraic_field(sqrt(2), sqrt(3), sqrt(2 + sqrt(2))) built in the timed "
            "'field' stage; cos/sin/axis via K.from_sympy; products on K elements (canonical)")

    def setup(self):
        import sympy as sp
        self.sp = sp

    def make_field(self):
        sp = self.sp
        return sp.QQ.algebraic_field(sp.sqrt(2), sp.sqrt(3), sp.sqrt(2 + sp.sqrt(2)))

    def run(self):
        sp = self.sp
        t0 = time.perf_counter()
        K = self.make_field()
        t1 = time.perf_counter()
        rots = []
        for c, s, u in sympy_rotation_data(sp):
            rots.append(((K.from_sympy(c),) + tuple(K.from_sympy(s * x) for x in u),
                         (K.zero, K.zero, K.zero, K.zero)))
        t2 = time.perf_counter()
        m = ((K.one, K.zero, K.zero, K.zero), (K.zero,) * 4)
        for i in range(N):
            m = dq_mul(rots[i % 3], m)
        t3 = time.perf_counter()
        xi = ((K.one, K.zero, K.zero, K.zero), (K.zero,) + tuple(K.convert(x) for x in POINT))
        moved = dq_mul(dq_mul(m, xi), dq_combined_conjugate(m))
        t4 = time.perf_counter()
        self.K = K
        return ({"field": t1 - t0, "build": t2 - t1, "compose": t3 - t2, "apply": t4 - t3},
                (list(m[0]) + list(m[1]), list(moved[0]) + list(moved[1])))

    def to_field(self, K, result):
        return result  # already elements of K

    def point_float(self, result):
        return [float(self.sp.N(self.K.to_sympy(x), 30)) for x in result[1][5:8]]

    def point_exprs(self, result):
        return [self.K.to_sympy(x) for x in result[1][5:8]]

    def describe(self, result):
        composite, full = result
        bits = max(max(abs(c.numerator).bit_length(), c.denominator.bit_length())
                   for x in composite + full for c in x.to_list())
        return {"max_coefficient_bits": bits}


ROUTES = [
    QuaternionExprRoute("sympy-Quaternion-expand", "expand",
                        "Quaternion pairs, sympy.expand on every coefficient after every product"),
    QuaternionExprRoute("sympy-Quaternion-expand-radsimp", "expand+radsimp",
                        "Quaternion pairs, sympy.radsimp(sympy.expand(c)) after every product"),
    QuaternionExprRoute("sympy-Quaternion-expand-nsimplify", "expand+nsimplify",
                        "Quaternion pairs, sympy.nsimplify(sympy.expand(c)) after every product"),
    QuaternionExprRoute("sympy-Quaternion-radsimp", "radsimp",
                        "Quaternion pairs, sympy.radsimp(c) (no expand) after every product"),
    QuaternionExprRoute("sympy-Quaternion-nsimplify", "nsimplify",
                        "Quaternion pairs, sympy.nsimplify(c) (no expand) after every product"),
    FieldRoute(),
]
BY_NAME = {r.name: r for r in ROUTES}


# ------------------------------------------------------------------------ verification

def field_reference(route_field=None):
    """The field route's exact result and K (computed once, untimed)."""
    r = route_field or FieldRoute()
    r.setup()
    _, res = r.run()
    return r.K, res


def verify(route, result, K, ref):
    """Exact checks of result against the field reference ref (composite, full sandwich)."""
    import mpmath
    sp = __import__("sympy")
    out = {}
    rcomp, rfull = ref
    one, zero = K.one, K.zero
    # independent checks of the reference itself
    p = rfull[5:8]
    out["field_point_norm_is_14"] = bool(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] == K.convert(14))
    r = rcomp[:4]
    out["field_composite_is_unit"] = bool(sum((x * x for x in r), zero) == one
                                          and all(x == zero for x in rcomp[4:]))
    mp_m, mp_p = run_mpmath(60)
    with mpmath.workdps(60):
        exact50 = [sp.N(K.to_sympy(x), 50) for x in p]
        err = max(abs(mpmath.mpf(str(a)) - b) for a, b in zip(exact50, mp_p))
        cerr = max(abs(mpmath.mpf(str(sp.N(K.to_sympy(a), 50))) - b)
                   for a, b in zip(rcomp, list(mp_m[0]) + list(mp_m[1])))
    out["field_vs_mpmath_50digits_max_abs_err"] = float(err)
    out["field_composite_vs_mpmath_max_abs_err"] = float(cerr)
    # the route's own result, numerically (from its own form, not through K)
    try:
        own = route.point_float(result)
        out["point_float"] = own
        out["point_float_matches_expected"] = bool(
            max(abs(a - b) for a, b in zip(own, EXPECTED_FLOAT)) < 1e-12)
    except Exception as e:
        out["point_float"] = None
        out["point_float_matches_expected"] = False
        out["point_float_error"] = repr(e)[:300]
    # the route's point against the field route's at 100 digits: a difference far above the
    # evaluation error shows the exact result is wrong even when it cannot be put into K
    try:
        diffs = [abs(sp.N(e - K.to_sympy(f), 100, maxn=4000))
                 for e, f in zip(route.point_exprs(result), p)]
        out["point_minus_field_route_100digits"] = max(float(d) for d in diffs)
    except Exception as e:
        out["point_minus_field_route_100digits"] = None
        out["point_diff_error"] = repr(e)[:300]
    # the route's exact result, in K
    try:
        comp, full = route.to_field(K, result)
        out["sandwich_is_a_point"] = bool(full[0] == one and all(x == zero for x in full[1:5]))
        out["point_equals_field_route"] = bool(full[5:8] == rfull[5:8])
        out["composite_equals_field_route"] = bool(comp == rcomp)
    except Exception as e:
        out["sandwich_is_a_point"] = out["point_equals_field_route"] = None
        out["composite_equals_field_route"] = None
        out["to_field_error"] = repr(e)[:300]
    out["verified"] = all(out[k] for k in ("sandwich_is_a_point", "point_equals_field_route",
                                           "composite_equals_field_route",
                                           "field_point_norm_is_14", "field_composite_is_unit",
                                           "point_float_matches_expected")) and err < 1e-40
    return out


# ------------------------------------------------------------------------- child / parent

def child(name, repeat):
    route = BY_NAME[name]
    route.setup()
    result = None
    from sympy.core.cache import clear_cache
    for i in range(repeat):
        clear_cache()  # every run starts cold: no results cached by an earlier run
        stages, result = route.run()
        print(json.dumps({"run": i, "stages": stages, "total": sum(stages.values())}), flush=True)
    info = {}
    try:
        info.update(route.describe(result))
    except Exception as e:  # the description is informational only
        info["describe_error"] = repr(e)
    if isinstance(route, FieldRoute):
        K, ref = route.K, result
    else:
        K, ref = field_reference()
    info.update(verify(route, result, K, ref))
    print(json.dumps({"verify": info}), flush=True)


def run_route(name, repeat, timeout, verify_timeout):
    cmd = [sys.executable, os.path.abspath(__file__), "--child", name, "--repeat", str(repeat)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sel = selectors.DefaultSelector()
    sel.register(proc.stdout, selectors.EVENT_READ)
    start = time.monotonic()
    deadline = start + timeout
    runs, ver, status, progress = [], None, "ok", None
    buf = ""
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            status = "timeout" if len(runs) < repeat else "verify-timeout"
            proc.kill()
            break
        if not sel.select(timeout=min(left, 1.0)):
            if proc.poll() is not None:
                break
            continue
        chunk = os.read(proc.stdout.fileno(), 65536).decode()
        if not chunk:
            break
        buf += chunk
        while "\n" in buf:
            line, buf = buf.split("\n", 1)
            rec = json.loads(line)
            if "run" in rec:
                runs.append(rec)
                if len(runs) == repeat:  # timed part done: the check gets its own allowance
                    deadline = time.monotonic() + verify_timeout
            elif "progress" in rec:
                progress = rec
            elif "verify" in rec:
                ver = rec["verify"]
    proc.wait()
    err = proc.stderr.read()
    if status == "ok" and (proc.returncode != 0 or ver is None):
        status = f"error (exit {proc.returncode})"
    return {"route": name, "note": BY_NAME[name].note, "status": status, "progress": progress,
            "elapsed_s": time.monotonic() - start, "runs": runs, "verify": ver,
            "stderr_tail": err[-2000:] if status != "ok" else ""}


def fmt_s(x):
    return f"{x * 1e3:.1f} ms" if x < 1 else f"{x:.2f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--route", action="append", help="route name (repeatable; default: all)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="seconds per route for all its timed runs (default 600)")
    ap.add_argument("--verify-timeout", type=float, default=600.0,
                    help="seconds for the exact check after the timed runs (default 600)")
    ap.add_argument("--json", help="write all results to this file")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a.child, a.repeat)
    if a.list:
        for r in ROUTES:
            print(f"{r.name:36} {r.note}")
        return
    import sympy
    m, p = run_f64()
    print(f"mixed-{N}: sympy {sympy.__version__}, python {sys.version.split()[0]}; "
          f"repeat {a.repeat}, timeout {a.timeout:.0f} s per route")
    print(f"f64 point: ({p[0]!r}, {p[1]!r}, {p[2]!r})  expected ≈ {EXPECTED_FLOAT}  "
          f"max diff {max(abs(x - y) for x, y in zip(p, EXPECTED_FLOAT)):.1e}")
    results = []
    for name in a.route or [r.name for r in ROUTES]:
        res = run_route(name, a.repeat, a.timeout, a.verify_timeout)
        results.append(res)
        runs = res["runs"]
        head = f"{name:36}"
        if runs:
            best = min(runs, key=lambda r: r["total"])
            st = ", ".join(f"{k} {fmt_s(v)}" for k, v in best["stages"].items())
            head += (f" best of {len(runs)}: {fmt_s(best['total'])}  ({st})"
                     f"  all: {', '.join(fmt_s(r['total']) for r in runs)}")
        if res["status"] != "ok":
            head += f"  [{res['status'].upper()} after {res['elapsed_s']:.0f} s"
            head += f", {len(runs)} of {a.repeat} runs finished"
            pr = res["progress"]
            if pr and res["status"] == "timeout":
                head += (f"; run {len(runs) + 1} had composed {pr['progress']} of {N} motions"
                         f" after {pr['t']:.0f} s")
            head += "]"
        print(head, flush=True)
        v = res["verify"]
        if v:
            pf = v["point_float"]
            pfs = f"({pf[0]!r}, {pf[1]!r}, {pf[2]!r})" if pf else "n/a"
            d = v.get("point_minus_field_route_100digits")
            wrong = d is not None and d > 1e-60
            verdict = ("WRONG: the point differs from the exact one by "
                       f"{d:.1e} (100-digit evaluation)" if wrong else
                       "VERIFIED" if v["verified"] else "NOT VERIFIED")
            print(f"    point ≈ {pfs}; exact check: {verdict} "
                  f"(point == field route: {v['point_equals_field_route']}, "
                  f"composite == field route: {v['composite_equals_field_route']}, "
                  f"sandwich is a point: {v['sandwich_is_a_point']}; field route: |p|^2 == 14 "
                  f"{v['field_point_norm_is_14']}, unit {v['field_composite_is_unit']}, "
                  f"vs mpmath {v['field_vs_mpmath_50digits_max_abs_err']:.1e})", flush=True)
            extra = {k: v[k] for k in ("max_coefficient_bits", "ops_point", "chars_point",
                                       "point_float_error", "to_field_error", "describe_error",
                                       "point_diff_error")
                     if k in v}
            if extra:
                print(f"    info: {extra}", flush=True)
        if res["stderr_tail"]:
            print("    stderr: " + res["stderr_tail"].strip().replace("\n", "\n    "))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"f64_point": list(p), "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
