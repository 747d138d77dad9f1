#!/usr/bin/env python3
"""Deterministic generator of the dual-quaternion benchmark workloads.

A workload is a chain of N rigid motions, alternating rotation and translation
(motion 0 is a rotation, motion 1 a translation, ...).  All values are exact
and stored as strings ("1/3", "-2/7", "5*pi/3") so that any exact engine
(Rust crate, sympy, Sage, ...) can parse them without floating point.

Rules (everything below is part of the format; a re-implementation in another
language must reproduce the files byte-for-byte up to JSON whitespace):

* LCG: state_{n+1} = (1664525 * state_n + 1013904223) mod 2**32, seed
  state_0 = 20240601.  A "draw" advances the state once and returns
  u = state_{n+1} >> 16 (a 16-bit value).
* Motions are generated in order m = 0 .. N-1.
* m even -> rotation number r = m // 2 about an axis through the origin:
    - angle = k*pi/3 with k = (r % 5) + 1        (pi/3, 2*pi/3, pi, 4*pi/3, 5*pi/3)
    - (a, b, c, n) = QUADS[r % 6], QUADS = (1,2,2,3), (2,3,6,7), (1,4,8,9),
      (4,4,7,9), (2,6,9,11), (6,6,7,11)   (a^2+b^2+c^2 = n^2)
    - cyclic permutation p = (r // 6) % 3: p=0 (a,b,c), p=1 (b,c,a), p=2 (c,a,b)
    - one draw u; sign bits s = u & 7; component x (resp. y, z) is negated
      when bit 0 (resp. bit 1, bit 2) of s is set
    - axis = (x/n, y/n, z/n), written in lowest terms
* m odd -> translation by (tx, ty, tz); three draws u1, u2, u3 (in this order),
  t = (u % 11) - 5, i.e. integers in [-5, 5].
* Point to transform: (4, 2, 2).

Dual-quaternion conventions used by every route (same as the worked example):
  rotation    D = cos(phi/2) + sin(phi/2)(ux i + uy j + uz k)
  translation D = 1 + eps (tx/2 i + ty/2 j + tz/2 k)
  composite   M = D_{N-1} * ... * D_1 * D_0   (first motion applied first)
  point       xi = 1 + eps (4 i + 2 j + 2 k);  result = M xi conj(M), where
              conj negates the vector part of the real quaternion and the
              scalar part of the dual quaternion (combined conjugate).

Usage:
  python workloads.py                  # writes tests/fixtures/workloads/chain-{10,100,1000}.json and example.json
  python workloads.py --n 100000 --out chain-100000.json
"""
import argparse
import json
import os
from fractions import Fraction

LCG_A = 1664525
LCG_C = 1013904223
LCG_M = 2 ** 32
SEED = 20240601
QUADS = [(1, 2, 2, 3), (2, 3, 6, 7), (1, 4, 8, 9), (4, 4, 7, 9), (2, 6, 9, 11), (6, 6, 7, 11)]
POINT = ["4", "2", "2"]
HERE = os.path.dirname(os.path.abspath(__file__))
WORKLOAD_DIR = os.path.normpath(os.path.join(HERE, "..", "..", "tests", "fixtures", "workloads"))


class LCG:
    def __init__(self, seed=SEED):
        self.state = seed % LCG_M

    def draw(self):
        self.state = (LCG_A * self.state + LCG_C) % LCG_M
        return self.state >> 16


def fstr(x):
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def angle_str(k):
    """k*pi/3 as a string: pi/3, 2*pi/3, pi, 4*pi/3, 5*pi/3."""
    f = Fraction(k, 3)
    num = "pi" if f.numerator == 1 else f"{f.numerator}*pi"
    return num if f.denominator == 1 else f"{num}/{f.denominator}"


def generate(n):
    rng = LCG()
    motions = []
    for m in range(n):
        if m % 2 == 0:
            r = m // 2
            k = (r % 5) + 1
            a, b, c, d = QUADS[r % 6]
            p = (r // 6) % 3
            comps = [(a, b, c), (b, c, a), (c, a, b)][p]
            s = rng.draw() & 7
            comps = [(-x if (s >> bit) & 1 else x) for bit, x in enumerate(comps)]
            motions.append({"kind": "rotation", "angle": angle_str(k),
                            "axis": [fstr(Fraction(x, d)) for x in comps]})
        else:
            t = [(rng.draw() % 11) - 5 for _ in range(3)]
            motions.append({"kind": "translation", "vector": [fstr(x) for x in t]})
    return motions


def workload(n):
    return {
        "format": "dq-motion-chain/1",
        "name": f"chain-{n}",
        "n_motions": n,
        "point": POINT,
        "conventions": {
            "rotation": "axis through the origin; D = cos(phi/2) + sin(phi/2)(ux i + uy j + uz k)",
            "translation": "D = 1 + eps*(tx/2 i + ty/2 j + tz/2 k)",
            "composite": "M = D[n-1] * ... * D[1] * D[0] (first motion applied first)",
            "transform": "xi = 1 + eps*(x i + y j + z k); result = M * xi * conj(M), conj = combined conjugate "
                         "(negate real-part vector and dual-part scalar)",
            "values": "exact strings: integers, p/q, and angles as [p*]pi[/q]",
        },
        "generator": {
            "script": "bench/peers/workloads.py",
            "lcg": "state = (1664525*state + 1013904223) mod 2^32; draw = state >> 16",
            "seed": SEED,
            "rotation": "r = m//2; k = r%5+1; angle = k*pi/3; quad = QUADS[r%6]; perm = (r//6)%3 cyclic; "
                        "signs = draw & 7 (bit0 x, bit1 y, bit2 z)",
            "translation": "three draws, t = draw % 11 - 5",
            "quads": [list(q) for q in QUADS],
        },
        "motions": generate(n),
    }


def example():
    """The worked example as a 2-motion chain (expected (-1/3, 1/3+sqrt3, 4/3-sqrt3))."""
    w = workload(0)
    w["name"] = "example"
    w["n_motions"] = 2
    w["motions"] = [
        {"kind": "rotation", "angle": "pi/3", "axis": ["1/3", "2/3", "2/3"]},
        {"kind": "translation", "vector": ["-3", "-2", "-1"]},
    ]
    w["expected_point"] = [{"rational": "-1/3", "sqrt3": "0"},
                           {"rational": "1/3", "sqrt3": "1"},
                           {"rational": "4/3", "sqrt3": "-1"}]
    del w["generator"]
    return w


def _pretty(x, ind=0):
    """JSON with dicts indented, lists of scalars and each motion on one line."""
    pad = "  " * ind
    if isinstance(x, dict):
        if not x:
            return "{}"
        items = [f'{pad}  {json.dumps(k)}: {_pretty(v, ind + 1)}' for k, v in x.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(x, list) and any(isinstance(e, (dict, list)) for e in x):
        items = [pad + "  " + (json.dumps(e) if isinstance(e, dict) else _pretty(e, ind + 1)) for e in x]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return json.dumps(x)


def dump(obj, path):
    with open(path, "w") as f:
        f.write(_pretty(obj) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, action="append", help="chain length (repeatable)")
    ap.add_argument("--out", help="output path (only with a single --n)")
    args = ap.parse_args()
    ns = args.n or [10, 100, 1000]
    os.makedirs(WORKLOAD_DIR, exist_ok=True)
    for n in ns:
        path = args.out if (args.out and len(ns) == 1) else os.path.join(WORKLOAD_DIR, f"chain-{n}.json")
        dump(workload(n), path)
        print("wrote", path)
    if not args.n:
        path = os.path.join(WORKLOAD_DIR, "example.json")
        dump(example(), path)
        print("wrote", path)


if __name__ == "__main__":
    main()
