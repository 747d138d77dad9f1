#!/usr/bin/env python3
"""Readable values at every angle (issue 14): exactdq against SymPy on the same motions, in one run.

The workload: the rotation by each whole degree n = 1, ..., 359 about the axis (1, 2, 3) applied
to the point (4, 2, 2). Rodrigues' formula gives the moved point in closed form,

    p' = p cos t + (u x p) sin t + u (u.p)(1 - cos t),   u = (1, 2, 3)/sqrt(14),  t = n*pi/180
       = (1 + 3 cos t - 2 sin t/sqrt(14),  2 + 10 sin t/sqrt(14),  3 - cos t - 6 sin t/sqrt(14)),

which is what every route must produce (exactly), or what it is checked against.

- exactdq: one process, `exactdq run FILE --format json` of the generated 359-line program
  (`let p_n = transform(rotation((1, 2, 3), n*pi/180), (4, 2, 2))`), at the default limits;
  best and median of --repeat runs. Its f64 is checked against the closed form; the lengths of
  its exact strings are reported, and SymPy's proof that a sample of them equals the closed form
  (`sympify`, then `expand`, `trigsimp`, `equals`) is timed as `sympy-reads-exactdq`.
- sympy-rodrigues-trigsimp: SymPy computes each point from its own cos/sin of n degrees by
  Rodrigues' formula and simplifies each coordinate with `trigsimp`.
- sympy-quaternion-trigsimp: the same motion the way a SymPy user applies a rotation,
  `Quaternion.from_axis_angle` and `Quaternion.rotate_point` (half angles), then `trigsimp`.
- sympy-nsimplify: SymPy recovers each coordinate from exactdq's f64 with
  `nsimplify(x, [cos t, sin t/sqrt(14)])`; `sympy-nsimplify-basis-c-s-sqrt14` gives it the
  basis [cos t, sin t, sqrt(14)] instead.

Each SymPy route is timed in this process, SymPy's cache cleared before every point, with a
time limit per point; a route's result is then checked (not timed) against the closed form: a
miss is a point with a coordinate not proven equal (`==`, `expand`, `equals`), reported as
`wrong` when it differs numerically (to 30 digits) and `unproved` otherwise.

The two field examples of the issue, `cos(pi/7)*cos(pi/9)*cos(pi/11)` (true degree 45) and
`cos(2*pi/7)+cos(2*pi/11)+cos(2*pi/13)` (true degree 90), are timed as `exactdq eval EXPR
--max-degree 400` processes and, for reference, SymPy's `minimal_polynomial` of each.

From the repository root, after `cargo build --release`:

    python3 benches/peers/whole_degrees.py                       # everything, SymPy on every degree where cheap
    python3 benches/peers/whole_degrees.py --sample 20           # SymPy routes on every 20th degree only
    python3 benches/peers/whole_degrees.py --json /tmp/whole-degrees.json

It reads and writes only files of this repository (the generated program goes to target/tmp).
"""
import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
AXIS = (1, 2, 3)
POINT = (4, 2, 2)
DEGREES = list(range(1, 360))
FIELD_EXAMPLES = [
    ("cos(pi/7)*cos(pi/9)*cos(pi/11)", 45),
    ("cos(2*pi/7)+cos(2*pi/11)+cos(2*pi/13)", 90),
]


def program():
    a, p = AXIS, POINT
    return "".join(
        f"let p_{n} = transform(rotation(({a[0]}, {a[1]}, {a[2]}), {n}*pi/180), ({p[0]}, {p[1]}, {p[2]}))\n"
        for n in DEGREES
    )


def closed_coefficients(i):
    """(constant, of cos t, of sin t/sqrt(14)) of coordinate i, from integer arithmetic."""
    a, p = AXIS, POINT
    dot = sum(x * y for x, y in zip(a, p))
    assert dot % 14 == 0
    along = dot // 14 * a[i]
    cross = (a[1] * p[2] - a[2] * p[1], a[2] * p[0] - a[0] * p[2], a[0] * p[1] - a[1] * p[0])
    return along, p[i] - along, cross[i]


def closed_f64(n, i):
    import math
    k, c, s = closed_coefficients(i)
    t = math.radians(n)
    return k + c * math.cos(t) + s * math.sin(t) / math.sqrt(14)


def wall(cmd, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
        times.append(time.perf_counter() - t0)
        out = r
    return times, out


class Slow(Exception):
    pass


def _alarm(signum, frame):
    raise Slow()


def limited(seconds, f, *args):
    """f(*args), or Slow after `seconds` (whole seconds, at least 1)."""
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(max(1, int(seconds)))
    try:
        return f(*args)
    finally:
        signal.alarm(0)


def sympy_closed(n):
    from sympy import Rational, cos, pi, sin, sqrt
    t = Rational(n, 180) * pi
    out = []
    for i in range(3):
        k, c, s = closed_coefficients(i)
        out.append(k + c * cos(t) + s * sin(t) / sqrt(14))
    return out


def proven_zero(d, seconds):
    """How SymPy proves d == 0 ('sympify', 'expand', 'trigsimp', 'equals'), or None."""
    import sympy
    methods = [
        ("sympify", lambda: d == 0),
        ("expand", lambda: sympy.expand(d) == 0),
        ("trigsimp", lambda: sympy.trigsimp(d) == 0),
        ("equals", lambda: d.equals(0) is True),
    ]
    try:
        return limited(seconds, lambda: next((name for name, f in methods if f()), None))
    except Slow:
        return None


def check(points, seconds):
    """Misses of a route: {n: 'wrong' | 'unproved' | 'timeout'} against the closed form."""
    import sympy
    misses = {}
    for n, coords in points.items():
        if coords is None:
            misses[n] = "timeout"
            continue
        if isinstance(coords, str):
            misses[n] = "error"
            continue
        for got, want in zip(coords, sympy_closed(n)):
            d = sympy.sympify(got) - want
            if proven_zero(d, seconds) is None:
                try:
                    value = limited(seconds, lambda: abs(sympy.N(d, 30)))
                    wrong = value > sympy.Float("1e-25")
                except Slow:
                    wrong = False
                misses[n] = "wrong" if wrong else "unproved"
                break
    return misses


# ---------------------------------------------------------------- the SymPy routes

def rodrigues_trigsimp(n):
    from sympy import Integer, Rational, cos, pi, sin, sqrt, trigsimp
    t = Rational(n, 180) * pi
    c, s = cos(t), sin(t)
    u = [Integer(x) / sqrt(14) for x in AXIS]
    p = POINT
    cross = [u[1] * p[2] - u[2] * p[1], u[2] * p[0] - u[0] * p[2], u[0] * p[1] - u[1] * p[0]]
    dot = sum(ui * pi_ for ui, pi_ in zip(u, p))
    return [trigsimp(p[i] * c + cross[i] * s + u[i] * dot * (1 - c)) for i in range(3)]


def quaternion_trigsimp(n):
    from sympy import Integer, Rational, pi, sqrt, trigsimp
    from sympy.algebras.quaternion import Quaternion
    u = tuple(Integer(x) / sqrt(14) for x in AXIS)
    q = Quaternion.from_axis_angle(u, Rational(n, 180) * pi)
    return [trigsimp(x) for x in Quaternion.rotate_point(POINT, q)]


def nsimplify_route(basis):
    def route(n, floats):
        from sympy import Float, Rational, cos, nsimplify, pi, sin, sqrt
        t = Rational(n, 180) * pi
        c, s = cos(t), sin(t)
        b = [c, s / sqrt(14)] if basis == "c-s/sqrt14" else [c, s, sqrt(14)]
        return [nsimplify(Float(x, 17), b) for x in floats]
    return route


def time_route(name, route, degrees, seconds, floats=None):
    import sympy
    points, per = {}, []
    t_all = time.perf_counter()
    for n in degrees:
        sympy.core.cache.clear_cache()
        t0 = time.perf_counter()
        try:
            args = (n,) if floats is None else (n, floats[n])
            points[n] = limited(seconds, route, *args)
        except Slow:
            points[n] = None
        except Exception as e:  # SymPy gave up (nsimplify's identify meets a complex number)
            points[n] = f"error: {type(e).__name__}: {e}"[:200]
        per.append(time.perf_counter() - t0)
    total = time.perf_counter() - t_all
    return {"route": name, "points": len(degrees), "seconds": total,
            "per_point_median": statistics.median(per), "per_point_max": max(per),
            "results": points}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exactdq", default=os.path.join(ROOT, "target", "release", "exactdq"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--sample", type=int, default=0,
                    help="run the SymPy routes on every SAMPLE-th degree from 3 only (0: every degree; "
                         "the quaternion route always samples every 20th)")
    ap.add_argument("--timeout", type=float, default=30, help="seconds per point for a SymPy route")
    ap.add_argument("--check-timeout", type=float, default=10,
                    help="seconds per coordinate for checking a result (or proving exactdq's string)")
    ap.add_argument("--long-tries", type=int, default=3,
                    help="how many exactdq strings of 200+ characters SymPy tries to prove (the rest: 'long')")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()

    os.makedirs(os.path.join(ROOT, "target", "tmp"), exist_ok=True)
    path = os.path.join(ROOT, "target", "tmp", "whole-degrees.dq")
    with open(path, "w") as f:
        f.write(program())
    rel = os.path.relpath(path, ROOT)
    report = {"machine_load": os.getloadavg()}

    # exactdq, as a whole process
    cmd = [args.exactdq, "run", rel, "--format", "json"]
    times, r = wall(cmd, args.repeat)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed: {r.stderr.decode()[:2000]}")
    values = json.loads(r.stdout)["values"]
    assert len(values) == len(DEGREES)
    exact = {n: v["exact"] for n, v in zip(DEGREES, values)}
    floats = {n: v["f64"] for n, v in zip(DEGREES, values)}
    worst = max(abs(floats[n][i] - closed_f64(n, i)) for n in DEGREES for i in range(3))
    assert worst < 1e-12, worst
    lengths = [len(s) for n in DEGREES for s in exact[n]]
    report["exactdq"] = {
        "command": "exactdq run target/tmp/whole-degrees.dq --format json",
        "best": min(times), "median": statistics.median(times), "runs": len(times),
        "f64_worst_error": worst, "longest_exact": max(lengths),
        "exact_of_200_or_more": sum(1 for x in lengths if x >= 200), "coordinates": len(lengths),
        "output_bytes": len(r.stdout),
    }
    e = report["exactdq"]
    print(f"exactdq run, 359 rotations, whole process: best {e['best']:.3f} s, median {e['median']:.3f} s "
          f"of {e['runs']}; f64 within {worst:.1e} of the closed form; longest exact string "
          f"{e['longest_exact']} characters, {e['exact_of_200_or_more']} of {e['coordinates']} have 200 or more",
          flush=True)

    # the field examples
    report["fields"] = []
    for expr, degree in FIELD_EXAMPLES:
        cmd = [args.exactdq, "eval", expr, "--max-degree", "400"]
        times, r = wall(cmd, 3)
        row = {"expr": expr, "true_degree": degree, "command": f'exactdq eval "{expr}" --max-degree 400',
               "best": min(times), "ok": r.returncode == 0, "output_characters": len(r.stdout.decode().strip())}
        times_d, r_d = wall([args.exactdq, "eval", expr], 3)
        row["default_limit"] = {"best": min(times_d), "ok": r_d.returncode == 0,
                                "message": r_d.stderr.decode().split("\n")[0][:300]}
        report["fields"].append(row)
        print(f"exactdq eval {expr} --max-degree 400: {row['best']:.3f} s (ok: {row['ok']}, "
              f"{row['output_characters']} characters); at the default limit {min(times_d):.3f} s, "
              f"{'computed' if r_d.returncode == 0 else 'refused'}", flush=True)

    import sympy
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import sympy"], check=True)
    report["python_import_sympy"] = time.perf_counter() - t0
    print(f"python3 -c 'import sympy' (SymPy {sympy.__version__}), whole process: "
          f"{report['python_import_sympy']:.3f} s", flush=True)

    for expr, degree in FIELD_EXAMPLES:
        from sympy import Symbol, minimal_polynomial, sympify
        x = Symbol("x")
        sympy.core.cache.clear_cache()
        t0 = time.perf_counter()
        try:
            m = limited(args.timeout * 10, minimal_polynomial, sympify(expr), x)
            deg = int(sympy.degree(m, x))
        except Slow:
            deg = None
        dt = time.perf_counter() - t0
        report.setdefault("sympy_minimal_polynomial", []).append({"expr": expr, "seconds": dt, "degree": deg})
        print(f"sympy minimal_polynomial({expr}): {dt:.3f} s, degree {deg}", flush=True)

    sample = DEGREES if args.sample == 0 else list(range(3, 360, args.sample))
    every_20th = list(range(3, 360, 20))
    routes = [
        ("sympy-rodrigues-trigsimp", rodrigues_trigsimp, sample, None),
        ("sympy-quaternion-trigsimp", quaternion_trigsimp, every_20th, None),
        ("sympy-nsimplify", nsimplify_route("c-s/sqrt14"), sample, floats),
        ("sympy-nsimplify-basis-c-s-sqrt14", nsimplify_route("c-s-sqrt14"), every_20th, floats),
    ]
    report["routes"] = []
    for name, route, degrees, fl in routes:
        res = time_route(name, route, degrees, args.timeout, fl)
        res["misses"] = check({n: (v if v is None or isinstance(v, str) else [str(c) for c in v])
                               for n, v in res["results"].items()}, args.check_timeout)
        del res["results"]
        report["routes"].append(res)
        kinds = {k: sum(1 for v in res["misses"].values() if v == k)
                 for k in ("wrong", "unproved", "timeout", "error")}
        print(f"{name}: {res['points']} points in {res['seconds']:.2f} s (median {res['per_point_median']*1000:.1f} ms, "
              f"max {res['per_point_max']:.2f} s per point); misses {len(res['misses'])}: {kinds}; "
              f"at {sorted(res['misses'])[:12]}", flush=True)

    # SymPy reading exactdq's printed strings back: the proof the test makes, on the same sample
    t0 = time.perf_counter()
    proofs, long_left = {}, args.long_tries
    for n in every_20th:
        sympy.core.cache.clear_cache()
        proofs[n] = []
        for s, w in zip(exact[n], sympy_closed(n)):
            if len(s) >= 200:
                if long_left <= 0:
                    proofs[n].append("long")
                    continue
                long_left -= 1
            proofs[n].append(proven_zero(sympy.sympify(s) - w, args.check_timeout))
    dt = time.perf_counter() - t0
    proved = sum(1 for v in proofs.values() for m in v if m and m != "long")
    untried = sum(1 for v in proofs.values() for m in v if m == "long")
    report["sympy_reads_exactdq"] = {"points": len(every_20th), "seconds": dt, "coordinates_proved": proved,
                                     "methods": {str(n): v for n, v in proofs.items()}}
    report["sympy_reads_exactdq"]["long_not_tried"] = untried
    print(f"sympy-reads-exactdq: {proved} of {3 * len(every_20th)} sampled coordinates proved equal to the "
          f"closed form in {dt:.2f} s ({untried} of 200+ characters not tried)", flush=True)

    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
