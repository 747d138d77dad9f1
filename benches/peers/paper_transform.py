#!/usr/bin/env python3
"""SymPy peer of `exactdq transform` on the paper's example, as a whole process.

What `benches/process.rs` times against

    exactdq transform --point 4,2,2 --rotate 1/3,2/3,2/3:pi/3 --translate -3,-2,-1

the usual SymPy way: `sympy.algebras.Quaternion` with exact `sqrt` expressions. A dual
quaternion r + eps d is the pair (r, d) with (r1, d1)(r2, d2) = (r1 r2, r1 d2 + d1 r2); the
rotation by phi about the unit axis u is cos(phi/2) + sin(phi/2) u, the translation by v is
1 + eps v/2, "rotate, then translate" is alpha = alpha_t alpha_r, and the point X moves by
alpha xi alpha~ (xi = 1 + eps X, alpha~ = r* - eps d*). It prints the moved point,
(-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3)), and exits 1 if that is not what it got.

    python3 benches/peers/paper_transform.py
"""
import sys

from sympy import Rational, cos, pi, simplify, sin, sqrt
from sympy.algebras.quaternion import Quaternion


def mul(a, b):
    (r1, d1), (r2, d2) = a, b
    return (r1 * r2, r1 * d2 + d1 * r2)


def main():
    u = (Rational(1, 3), Rational(2, 3), Rational(2, 3))
    phi = pi / 3
    v = (-3, -2, -1)
    x = (4, 2, 2)
    c, s = cos(phi / 2), sin(phi / 2)
    rot = (Quaternion(c, s * u[0], s * u[1], s * u[2]), Quaternion(0, 0, 0, 0))
    tra = (Quaternion(1, 0, 0, 0), Quaternion(0, Rational(v[0], 2), Rational(v[1], 2), Rational(v[2], 2)))
    alpha = mul(tra, rot)
    xi = (Quaternion(1, 0, 0, 0), Quaternion(0, *x))
    r, d = alpha
    tilde = (r.conjugate(), -d.conjugate())
    moved = mul(mul(alpha, xi), tilde)
    point = [simplify(moved[1].b), simplify(moved[1].c), simplify(moved[1].d)]
    print(f"({', '.join(str(p) for p in point)})")
    expected = [Rational(-1, 3), Rational(1, 3) + sqrt(3), Rational(4, 3) - sqrt(3)]
    if any(simplify(p - e) != 0 for p, e in zip(point, expected)):
        sys.exit(1)


if __name__ == "__main__":
    main()
