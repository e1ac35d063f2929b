"""Derive the coefficients of Quan's cubic (9) with sympy and write ``cubic_coefficients.py``.

The paper gives the cubic ``a1 X^3 + a2 X^2 T + a3 X T^2 + a4 T^3 = 0`` in X/T without its
coefficients ("quite long ... easily obtained with Maple").  This script derives them, and
checks the coefficient lists the paper does print:

1. ``F_j = i1 XY + i2 XZ + i3 XT + i4 YZ + i5 YT + i6 ZT`` (eqs. 4-6), linear in Z:
   ``F_j = L_j Z + M_j`` with ``L = i2 X + i4 Y + i6 T`` and ``M = i1 XY + i3 XT + i5 YT``.
2. ``G_1 = Res_Z(F_1, F_2)`` and ``G_2 = Res_Z(F_2, F_3)`` (eqs. 7-8): cubics in X, Y, T with
   coefficients ``e1 .. e7`` of ``X^2Y, XY^2, XYT, X^2T, XT^2, Y^2T, YT^2``.
3. With ``G = A Y^2 + B Y + C`` the resultant in Y is ``X T [X T d^2 + c r]``, ``c`` and ``d``
   being the coefficients of ``H`` (eq. 10) and ``r = (B_1 C_2 - B_2 C_1) / (X T)``.
4. Under ``i1 + ... + i6 = 0`` that octic factors as ``X T (X - T) b(X, T) C(X, T)``, with
   ``b`` the parasite quadratic of the common image 2 and ``C`` the cubic (9).  The division is
   exact in the polynomial ring (checked), which gives ``a1 .. a4`` as polynomials in
   ``i1 .. i5`` of the three images (``i6 = -(i1 + ... + i5)`` substituted).

Run ``python -m sixpoint.routes.derive_cubic_coefficients`` to regenerate the module (the
test suite checks that the committed file is what this script writes), or with ``--check``
to print the comparison with the paper's printed lists.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter
from sympy import ZZ
from sympy.polys.rings import ring

TARGET = pathlib.Path(__file__).with_name("cubic_coefficients.py")
NAMES = [f"i{k}_{j}" for j in (1, 2, 3) for k in range(1, 6)]


def _poly_mul(p, q, zero):
    out = [zero] * (len(p) + len(q) - 1)
    for a, pa in enumerate(p):
        for b, qb in enumerate(q):
            out[a + b] += pa * qb
    return out


def _poly_sub(p, q, zero):
    n = max(len(p), len(q))
    p = [zero] * (n - len(p)) + list(p)
    q = [zero] * (n - len(q)) + list(q)
    return [x - y for x, y in zip(p, q)]


def resultant_coefficients(ia, ib):
    """``e1 .. e7`` of ``Res_Z(F_a, F_b) = L_a M_b - L_b M_a`` (monomial order of eq. 7)."""
    def minor(p, q):  # i_p^(a) i_q^(b) - i_p^(b) i_q^(a), indices from 1
        return ia[p - 1] * ib[q - 1] - ib[p - 1] * ia[q - 1]
    return [
        minor(2, 1),                              # e1: X^2 Y
        minor(4, 1),                              # e2: X Y^2
        minor(2, 5) + minor(4, 3) + minor(6, 1),  # e3: X Y T
        minor(2, 3),                              # e4: X^2 T
        minor(6, 3),                              # e5: X T^2
        minor(4, 5),                              # e6: Y^2 T
        minor(6, 5),                              # e7: Y T^2
    ]


def h_coefficients(e1, e2, zero):
    """``c1 .. c4`` and ``d1 .. d3`` of H (eq. 10), highest power of X/T first."""
    A = lambda e: [e[1], e[5]]          # Y^2:  e2 X + e6 T
    B = lambda e: [e[0], e[2], e[6]]    # Y^1:  e1 X^2 + e3 XT + e7 T^2
    C = lambda e: [e[3], e[4]]          # Y^0:  X T (e4 X + e5 T)
    c = _poly_sub(_poly_mul(A(e2), B(e1), zero), _poly_mul(A(e1), B(e2), zero), zero)
    d = _poly_sub(_poly_mul(A(e2), C(e1), zero), _poly_mul(A(e1), C(e2), zero), zero)
    r = _poly_sub(_poly_mul(B(e1), C(e2), zero), _poly_mul(B(e2), C(e1), zero), zero)
    return c, d, r


def parasite_coefficients(i):
    """The parasite quadratic of the common image: where ``L_2 = M_2 = 0``."""
    i1, i2, i3, i4, i5, i6 = i
    return [i1 * i2, i1 * i6 + i2 * i5 - i3 * i4, i5 * i6]


def derive():
    """Return ``a1 .. a4`` as sympy expressions in ``i1_j .. i5_j`` and the checks made."""
    R, *gens = ring(NAMES, ZZ)
    images = []
    for j in range(3):
        i = gens[5 * j:5 * j + 5]
        images.append(list(i) + [-(i[0] + i[1] + i[2] + i[3] + i[4])])
    zero = R(0)
    e1 = resultant_coefficients(images[0], images[1])
    e2 = resultant_coefficients(images[1], images[2])
    assert sum(e1) == 0 and sum(e2) == 0, "(1,1,1) must lie on both cubic curves"
    c, d, r = h_coefficients(e1, e2, zero)
    octic = _poly_sub(_poly_mul(_poly_mul(d, d, zero), [R(1), zero], zero),
                      [-q for q in _poly_mul(c, r, zero)], zero)  # X T d^2 + c r, / (X T)
    # exact division by (X - T): synthetic division, remainder must vanish
    quotient = [octic[0]]
    for coefficient in octic[1:-1]:
        quotient.append(quotient[-1] + coefficient)
    assert quotient[-1] + octic[-1] == 0, "X = T must be a root"
    b = parasite_coefficients(images[1])
    remainder = list(quotient)
    a = []
    for k in range(4):
        ak = remainder[k].exquo(b[0])  # raises if the division is not exact
        a.append(ak)
        for m in range(3):
            remainder[k + m] -= ak * b[m]
    assert all(q == 0 for q in remainder), "the parasite quadratic must divide exactly"
    return [ak.as_expr() for ak in a]


def generate_source() -> str:
    """The text of ``cubic_coefficients.py``."""
    a = derive()
    replacements, reduced = sp.cse(a, optimizations="basic")
    lines = [
        '"""Coefficients a1 .. a4 of Quan\'s cubic (9), generated -- do not edit.',
        "",
        "Written by ``python -m sixpoint.routes.derive_cubic_coefficients`` (sympy "
        f"{sp.__version__}).",
        "Each a_k is a polynomial of degree 6 in the relative invariants i1 .. i5 of the three",
        "images (i6 = -(i1 + ... + i5) is substituted); common subexpressions are shared.",
        '"""',
        "",
        "import numpy as np",
        "",
        "",
        "def cubic_coefficients(i_1, i_2, i_3):",
        '    """``(a1, a2, a3, a4)`` for invariants ``i_j`` of shape (6, ...) -> (4, ...)."""',
    ]
    for j in (1, 2, 3):
        unpack = ", ".join(f"i{k}_{j}" for k in range(1, 6))
        lines.append(f"    {unpack} = (i_{j}[k] for k in range(5))")
    printer = PythonCodePrinter({"standard": "python3"})
    for symbol, expression in replacements:
        lines.append(f"    {symbol} = {printer.doprint(expression)}")
    body = ", ".join(printer.doprint(expression) for expression in reduced)
    lines.append(f"    return np.stack(np.broadcast_arrays({body}))")
    return "\n".join(lines) + "\n"


# The paper's printed lists (Sec. IV-B), transcribed: (j) and (j+1) written as a and b.
PAPER_E = {
    "e1": ("i4", "i5"), "e2": ("i4", "i6"), "e3": ("i1", "i5"),
    "e4": ("i1", "i3"), "e5": ("i2", "i6"), "e6": ("i2", "i3"),
}


def compare_with_paper() -> list[str]:
    """Sentences stating where the paper's printed coefficient lists differ from ours."""
    ia = sp.symbols("i1:7_a")
    ib = sp.symbols("i1:7_b")
    ours = resultant_coefficients(ia, ib)
    index = {f"i{k}": k - 1 for k in range(1, 7)}
    report = []
    for name, (p, q) in PAPER_E.items():
        printed = ib[index[p]] * ia[index[q]] - ia[index[p]] * ib[index[q]]
        hits = [f"e{k + 1}" for k, e in enumerate(ours) if sp.expand(e - printed) == 0
                or sp.expand(e + printed) == 0]
        report.append(
            f"printed {name} = {p}^(j+1) {q}^(j) - {p}^(j) {q}^(j+1): "
            + (f"equals +-(our {', '.join(hits)})" if hits else "is no coefficient of Res_Z")
        )
    report.append("printed list stops at e6; e7 (of Y T^2) = i6^(a) i5^(b) - i6^(b) i5^(a)")
    i = sp.symbols("i1:7")
    printed_b = [i[3] * i[4], i[2] * i[3] + i[1] * i[4] - i[0] * i[5], i[1] * i[2]]
    ours_b = parasite_coefficients(i)
    report.append(f"parasite quadratic: printed b = {printed_b}, derived b = {ours_b}")
    return report


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="print the comparison with the paper instead of writing")
    args = parser.parse_args(argv)
    if args.check:
        print("\n".join(compare_with_paper()))
        return 0
    TARGET.write_text(generate_source())
    print(f"wrote {TARGET}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
