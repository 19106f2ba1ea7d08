#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The power-of-ten table of cli/fmt.c, from exact integer arithmetic.

Entry s (FMT_S_MIN <= s <= FMT_S_MAX) is 10^s = (T + d) * 2^t with
2^127 <= T < 2^128 and 0 <= d < 1 (T is the floor; d = 0 exactly when
0 <= s <= 55).  The range is what sqw_fmt_g can ask for: s = prec - 1 - k0
with k0 = floor(e2 log10 2) for every binary exponent e2 of a double
(-1074..1023) and prec 1..17.  The script also asserts the shift that
fmt.c derives from each (e2, prec) stays in 1..63, the range its
fixed-point split relies on.

Usage: scripts/fmt_pow10.py           print the table
       scripts/fmt_pow10.py --check   fail unless cli/fmt.c holds it
       scripts/fmt_pow10.py --write   put it into cli/fmt.c
"""
import sys

BEGIN = "/* BEGIN fmt_pow10.py table */\n"
END = "/* END fmt_pow10.py table */\n"
PATH = "cli/fmt.c"


def floor_log10_pow2(e):
    # the same integer formula fmt.c uses, checked against exact powers below
    return (e * 78913) // (1 << 18)


def k0_exact(e):
    # largest k with 10^k <= 2^e, by exact rationals
    k = floor_log10_pow2(e)
    def le(k):  # 10^k <= 2^e
        if k >= 0 and e >= 0:
            return 10 ** k <= 2 ** e
        if k >= 0:
            return 10 ** k * 2 ** (-e) <= 1
        if e >= 0:
            return 1 <= 2 ** e * 10 ** (-k)
        return 2 ** (-e) <= 10 ** (-k)
    assert le(k) and not le(k + 1), e
    return k


def entry(s):
    # t such that 2^127 <= 10^s / 2^t < 2^128, and T = floor(10^s / 2^t)
    if s >= 0:
        n = 10 ** s
        t = n.bit_length() - 128
        T = n >> t if t >= 0 else n << -t
    else:
        d = 10 ** (-s)
        # 10^s = 2^-t / d: choose -t so that the quotient has 128 bits
        u = d.bit_length() + 127
        T = (1 << u) // d
        if T.bit_length() > 128:
            u -= 1
            T = (1 << u) // d
        elif T.bit_length() < 128:
            u += 1
            T = (1 << u) // d
        t = -u
    assert T.bit_length() == 128, s
    return T, t


def table():
    e2s = range(-1074, 1024)
    k0s = {e: k0_exact(e) for e in e2s}
    smin = min(1 - 1 - k for k in k0s.values())
    smax = max(17 - 1 - k for k in k0s.values())
    rows = {s: entry(s) for s in range(smin, smax + 1)}
    for e in e2s:
        for p in range(1, 18):
            s = p - 1 - k0s[e]
            q = e - 63 + rows[s][1]
            sh = -q - 128
            assert 1 <= sh <= 63, (e, p, sh)
    out = [BEGIN, "#define FMT_S_MIN (%d)\n#define FMT_S_MAX %d\n" % (smin, smax),
           "static const fmt_pow10 pow10_tab[FMT_S_MAX - FMT_S_MIN + 1] = {\n"]
    for s in range(smin, smax + 1):
        T, t = rows[s]
        out.append("    {0x%016xu, 0x%016xu, %d}, /* 1e%d */\n"
                   % (T >> 64, T & (2 ** 64 - 1), t, s))
    out.append("};\n")
    out.append(END)
    return "".join(out)


def main(argv):
    text = table()
    if len(argv) < 2:
        sys.stdout.write(text)
        return 0
    with open(PATH) as f:
        src = f.read()
    i, j = src.find(BEGIN), src.find(END)
    if i < 0 or j < i:
        sys.stderr.write("fmt_pow10.py: no table markers in %s\n" % PATH)
        return 1
    old = src[i:j + len(END)]
    if argv[1] == "--check":
        if old != text:
            sys.stderr.write("fmt_pow10.py: %s's table differs from a fresh generation\n" % PATH)
            return 1
        print("fmt_pow10.py: %s's table equals a fresh generation" % PATH)
        return 0
    if argv[1] == "--write":
        with open(PATH, "w") as f:
            f.write(src[:i] + text + src[j + len(END):])
        return 0
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
