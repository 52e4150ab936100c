#!/usr/bin/env python3
"""Per-function table of parity-suite runs side by side, for docs/parity.md.

    ./build/bin/schlickbrdf_gles_tests "[parity]" > gles.txt
    ./build/bin/schlickbrdf_vulkan_tests "[hlsl]" > hlsl.txt
    python3 tools/parity_table.py GLES=gles.txt HLSL=hlsl.txt      # markdown on stdout

Reads the rows the suite prints ("parity: | function | inputs | max ulp vs C++ float | ... |",
parity_suite.cpp's check_function) and writes, per function and run: the inputs, how many results
are not bit-identical to the C++ float twin, the largest ulp distance among them, the check-1 bound,
and how many lie outside the Vulkan-allowed interval. Pure Python, no packages.
"""
import sys

# Columns of a check_function row (after "parity: |"), by position.
NAME, INPUTS, MAX_ULP, NOT_IDENTICAL, BOUND, OUTSIDE = 0, 1, 2, 4, 5, 9


def rows(path):
    """function name -> its fields, in the order of the log."""
    out = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("parity: | ") or line.startswith("parity: | function"):
                continue
            fields = [c.strip() for c in line.strip().split("|")[1:-1]]
            if len(fields) >= 15:  # a check_function row (the HLSL-vs-GLSL rows have 4 columns)
                out[fields[NAME]] = fields
    return out


def main(args):
    runs = [(a.split("=", 1)[0], rows(a.split("=", 1)[1])) for a in args]
    names = list(runs[0][1])
    head = "| function | inputs | " + " | ".join(
        "%s: not bit-identical / max ulp / outside Vulkan" % label for label, _ in runs) + " | check-1 bound |"
    print(head)
    print("|" + "---|" * (3 + len(runs)))
    for name in names:
        first = runs[0][1][name]
        cells = []
        for _, r in runs:
            f = r.get(name)
            cells.append("%s / %s / %s" % (f[NOT_IDENTICAL], f[MAX_ULP], f[OUTSIDE]) if f else "-")
        print("| `%s` | %s | %s | %s |" % (name, first[INPUTS], " | ".join(cells), first[BOUND]))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: parity_table.py LABEL=run.txt [LABEL=run.txt ...]")
    main(sys.argv[1:])
