#!/usr/bin/env python3
"""The quadrature battery side by side with scipy's quad (QUADPACK's QAGS, QAGP with breakpoints).

    SCHLICKBRDF_QUADRATURE_BATTERY_OUT=build/battery.jsonl \\
        ./build/bin/schlickbrdf_tests "quadrature battery*"           # the library's runs
    python3 tools/compare_quadrature_scipy.py build/battery.jsonl      # rewrites docs/quadrature.md's table

Needs scipy and mpmath (PyPI; tools only). For every case of tools/quadrature_battery.py and every
tolerance of the battery test (relative and absolute 1e-6, 1e-8, 1e-10, 1e-12; 1000 intervals),
scipy.integrate.quad runs on the same integrand in double (numpy's functions, IEEE results as in
C++); the exact values
are the battery's (mpmath, 40 digits). Compared per run: the true error, the evaluations, whether
the estimate bounds the true error (honest), whether the run says it converged (scipy: ier = 0),
and whether a converged run meets its tolerance. The library's figures are those the test wrote.
The table goes between the markers <!-- battery:begin --> and <!-- battery:end --> of
docs/quadrature.md.
"""
import json
import os
import sys
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import quadrature_battery as qb  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "quadrature.md")
TOLERANCES = (1e-6, 1e-8, 1e-10, 1e-12)
LIMIT = 1000
# 4 ulps of |exact| in double: the rounding allowance of the battery test.
SLACK_ULPS = 4 * 2.0**-52


def scipy_runs(exact):
    import numpy as np
    from scipy import integrate
    np.seterr(all="ignore")  # IEEE results (inf, nan) as in C++, not Python's exceptions
    runs = {}
    for c in qb.BATTERY:
        g = eval("lambda x: " + c["py"], {"m": np, "abs": abs, "sum": sum})

        def f(x, g=g):
            return float(g(np.float64(x)))
        a = np.pi if c["a"] == "pi" else float(c["a"])
        b = np.pi if c["b"] == "pi" else float(c["b"])
        for relative in (True, False):
            for tol in TOLERANCES:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    out = integrate.quad(f, a, b, epsabs=0.0 if relative else tol, epsrel=tol if relative else 0.0,
                                         limit=LIMIT, points=c["points"] or None, full_output=1)
                value, err, info = out[:3]
                ier = 0 if len(out) == 3 else 1  # a fourth element is QUADPACK's message for ier > 0
                runs[(c["name"], relative, tol)] = dict(value=value, error=err, evaluations=info["neval"],
                                                        converged=ier == 0, true_error=abs(value - exact[c["name"]]))
    return runs


def library_runs(path):
    runs = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            if r["mode"] == "extrapolate":
                runs[(r["case"], r["relative"], r["tol"])] = r
    return runs


def judge(r, exact, relative, tol):
    slack = SLACK_ULPS * abs(exact)
    requested = tol * abs(exact) if relative else tol
    return dict(honest=r["true_error"] <= r["error"] + slack, converged=r["converged"],
                within=r["converged"] and r["true_error"] <= requested + slack)


def main(path):
    import mpmath
    mpmath.mp.dps = 40
    exact = {c["name"]: float(c["exact"](mpmath)) for c in qb.BATTERY}
    lib = library_runs(path)
    sp = scipy_runs(exact)
    keys = sorted(sp, key=lambda k: ([c["name"] for c in qb.BATTERY].index(k[0]), not k[1], -k[2]))
    totals = dict(runs=0, lib_evals=0, sp_evals=0, lib_better=0, sp_better=0, tie=0,
                  lib_honest=0, sp_honest=0, lib_conv=0, sp_conv=0, lib_within=0, sp_within=0,
                  lib_evals_both=0, sp_evals_both=0, both=0)
    rows = []
    for k in keys:
        name, relative, tol = k
        l, s = lib[k], sp[k]
        jl, js = judge(l, exact[name], relative, tol), judge(s, exact[name], relative, tol)
        totals["runs"] += 1
        totals["lib_evals"] += l["evaluations"]
        totals["sp_evals"] += s["evaluations"]
        for who, j in (("lib", jl), ("sp", js)):
            totals[who + "_honest"] += j["honest"]
            totals[who + "_conv"] += j["converged"]
            totals[who + "_within"] += j["within"]
        if jl["converged"] and js["converged"]:
            totals["both"] += 1
            totals["lib_evals_both"] += l["evaluations"]
            totals["sp_evals_both"] += s["evaluations"]
        # More accurate: a smaller true error, ties within the rounding slack.
        slack = SLACK_ULPS * abs(exact[name])
        if abs(l["true_error"] - s["true_error"]) <= slack:
            totals["tie"] += 1
        elif l["true_error"] < s["true_error"]:
            totals["lib_better"] += 1
        else:
            totals["sp_better"] += 1
        rows.append("| %s | %s %g | %.1e / %.1e / %d%s | %.1e / %.1e / %d%s |" % (
            name, "rel" if relative else "abs", tol, l["true_error"], l["error"], l["evaluations"],
            "" if jl["converged"] else " (not converged)", s["true_error"], s["error"], s["evaluations"],
            "" if js["converged"] else " (not converged)"))
    t = totals
    summary = [
        "Measured %s on %d runs (%d integrals x 8 tolerances, 1000 intervals); schlickbrdf in its default mode"
        % ("with scipy %s" % __import__("scipy").__version__, t["runs"], len(qb.BATTERY)),
        " (`extrapolate`), scipy's `quad` (QUADPACK QAGS / QAGP, 21-point rule):",
        "",
        "| | schlickbrdf | scipy |",
        "|---|---|---|",
        "| evaluations, all runs | %d | %d |" % (t["lib_evals"], t["sp_evals"]),
        "| evaluations where both converged (%d runs) | %d | %d |" % (t["both"], t["lib_evals_both"], t["sp_evals_both"]),
        "| converged | %d | %d |" % (t["lib_conv"], t["sp_conv"]),
        "| converged and within the tolerance | %d | %d |" % (t["lib_within"], t["sp_within"]),
        "| estimate >= true error | %d | %d |" % (t["lib_honest"], t["sp_honest"]),
        "| more accurate (ties within 4 ulps: %d) | %d | %d |" % (t["tie"], t["lib_better"], t["sp_better"]),
        "",
        "Per run: true error / estimate / evaluations.",
        "",
        "| integral | tolerance | schlickbrdf | scipy |",
        "|---|---|---|---|",
    ]
    table = "\n".join(summary + rows) + "\n"
    with open(DOC) as f:
        doc = f.read()
    begin, end = "<!-- battery:begin -->\n", "<!-- battery:end -->"
    if begin in doc and end in doc:
        doc = doc[:doc.index(begin) + len(begin)] + table + doc[doc.index(end):]
    else:
        doc += "\n" + begin + table + end + "\n"
    with open(DOC, "w") as f:
        f.write(doc)
    print("\n".join(summary[:12]))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: compare_quadrature_scipy.py <battery.jsonl written by the battery test>")
    main(sys.argv[1])
