#!/usr/bin/env python3
"""Summary of scripts/bench_automaton.sh: reads its results directory, prints markdown.

    python3 bench/automaton_report.py RESULTS_DIR OUT.md

Every measurement is one small file RESULTS_DIR/<case>.<key> written by the script;
a missing file is shown as "-" (a step skipped, a compile that failed or timed out).
"""

import json
import math
import os
import re
import statistics
import sys

# Targets of docs/design-rules.md ("Performance targets").
TARGET_TEXT = 4096          # §4.3 reduced PAR: <= 4 KB .text
TARGET_INSTR = 200          # §4.3 reduced PAR: <= 200 instructions per reaction
TARGET_RATIO = 1.15         # PAR <= 1.15 x CASCADE
TARGET_EXPONENT = 1.05      # .text ~ a n^b, b <= 1.05
TARGET_GEN_SECONDS = 1.0    # rtgen build on 1000 tasks <= 1 s
ESTEREL = {"par": (5200, 237), "cascade": (4500, 217)}
REPORT = {"par": (2651, 13110823), "cascade": (71, 38871)}


def read(res, name, key):
    path = os.path.join(res, "%s.%s" % (name, key))
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return f.read().strip()


def num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def fmt_int(v):
    return "-" if v is None else "{:,}".format(int(round(v)))


def fmt(v, digits=1):
    return "-" if v is None else ("%.*f" % (digits, v))


def parse_case(res, line, gbench):
    name, plan, spec, cap, cg = line.split("|")
    c = {"name": name, "plan": plan, "spec": spec}
    m = re.search(r"(\d+) exec instances, (\d+) registers, (\d+) gates", read(res, name, "build") or "")
    c["execs"], c["regs"], c["gates"] = (int(g) for g in m.groups()) if m else (None, None, None)
    c["gen_seconds"] = num(read(res, name, "gen_seconds"))
    c["compile_status"] = read(res, name, "compile_status")
    c["compile_seconds"] = num(read(res, name, "compile_seconds"))
    c["text"] = c["rodata"] = c["react"] = None
    size = read(res, name, "size")
    if size:
        text = rodata = 0
        for row in size.splitlines():
            parts = row.split()
            if len(parts) >= 2 and parts[1].isdigit():
                if parts[0].startswith(".text"):
                    text += int(parts[1])
                elif parts[0].startswith(".rodata"):
                    rodata += int(parts[1])
        c["text"], c["rodata"] = text, rodata
    for row in (read(res, name, "nm") or "").splitlines():
        parts = row.split(None, 3)
        if len(parts) == 4 and "::react(" in parts[3]:
            c["react"] = int(parts[1], 16)
    # Source bytes of the generated automaton (the report quotes bytes of C).
    gen = os.path.join(os.path.dirname(os.path.abspath(res)), "gen", name, name + "_automaton.cpp")
    c["cpp_bytes"] = os.path.getsize(gen) if os.path.exists(gen) else None
    states = read(res, name, "states")
    c["states"] = c["transitions"] = c["minimal"] = None
    c["states_text"] = "-"
    if states:
        m = re.search(r"automaton (\d+) states, (\d+) transitions \((\d+) states after minimi", states)
        if m:
            c["states"], c["transitions"], c["minimal"] = (int(g) for g in m.groups())
            c["states_text"] = "{:,} / {:,} ({:,} min.)".format(c["states"], c["transitions"], c["minimal"])
        elif re.search(r"more than \d+ states", states):
            c["states_text"] = "> {:,}".format(int(re.search(r"more than (\d+)", states).group(1)))
        else:
            c["states_text"] = "error"
    c["states_seconds"] = num(read(res, name, "states_seconds"))
    instants = num(read(res, name, "instants"))
    c["instr_stop"] = c["instr_nostop"] = c["instr_cross"] = None
    if instants:
        ir = {k: num(read(res, name, k)) for k in ("ir_react.0.02", "ir_react.0", "ir_whole", "ir_baseline")}
        if ir["ir_react.0.02"] is not None:
            c["instr_stop"] = ir["ir_react.0.02"] / instants
        if ir["ir_react.0"] is not None:
            c["instr_nostop"] = ir["ir_react.0"] / instants
        if ir["ir_whole"] is not None and ir["ir_baseline"] is not None:
            c["instr_cross"] = (ir["ir_whole"] - ir["ir_baseline"]) / instants
    c["driver"] = read(res, name, "driver.0.02")
    c["ns_stop"] = gbench.get(("rtgen_app_%s_app" % name, "20"))
    c["ns_nostop"] = gbench.get(("rtgen_app_%s_app" % name, "0"))
    times = [float(t) for t in (read(res, name, "gentimes") or "").split()]
    c["gen_median"] = statistics.median(times) if times else None
    c["n"] = int(name.split("_")[1]) if name.startswith("synth_") else None
    return c


def load_gbench(res):
    """(benchmark type, arg) -> (min, median) CPU ns per reaction over the repetitions."""
    runs = {}
    path = os.path.join(res, "gbench.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    for b in data.get("benchmarks", []):
        if b.get("run_type") != "iteration" or "reaction" not in b:
            continue
        m = re.match(r"BM_reaction<(\w+)>/(\d+)", b["run_name"])
        if m:
            runs.setdefault((m.group(1), m.group(2)), []).append(b["reaction"] * 1e9)  # s -> ns
    return {k: (min(v), statistics.median(v)) for k, v in runs.items()}


def fmt_ns(pair):
    return "-" if pair is None else "%.1f / %.1f" % pair


def fit_power(points):
    """Least squares of ln y = ln a + b ln x; returns (a, b) or None."""
    pts = [(math.log(x), math.log(y)) for x, y in points if x and y]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    b = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    return math.exp(my - b * mx), b


def compile_text(res, c):
    """g++ time, or why there is none."""
    if c["compile_status"] == "ok":
        return fmt(c["compile_seconds"])
    if c["compile_status"] == "timeout":
        return "> %s (timeout)" % (read(res, "run", "compile_timeout") or "?")
    return c["compile_status"] or "-"


def verdict(ok):
    return "-" if ok is None else ("yes" if ok else "**no**")


def main(argv):
    res, out_path = argv[1], argv[2]
    gbench = load_gbench(res)
    with open(os.path.join(res, "cases")) as f:
        cases = [parse_case(res, line.strip(), gbench) for line in f if line.strip()]
    by = {c["name"]: c for c in cases}
    synth = [c for c in cases if c["n"] is not None]
    named = [c for c in cases if c["n"] is None]
    baseline_ns = gbench.get(("baseline_app", "20"))
    lines = ["# Automaton benchmarks (scripts/bench_automaton.sh)", ""]
    env_path = os.path.join(res, "environment")
    for path in (env_path, os.path.join(res, "gbench_load")):
        if os.path.exists(path):
            with open(path) as f:
                lines += ["    " + l.rstrip() for l in f if l.strip()]
    lines.append("")

    # ---- targets ----
    par, cas = by.get("cell43_reduced_par"), by.get("cell43_reduced_cascade")
    fit_text = fit_power([(c["n"], c["text"]) for c in synth])
    fit_total = fit_power([(c["n"], (c["text"] or 0) + (c["rodata"] or 0) if c["text"] else None) for c in synth])
    s1000 = by.get("synth_1000")
    lines += ["## Targets (§4.3 cell, robot-tasks reduced to \"start, await termination\")", "",
              "| quantity | target | measured | state-of-the-art Esterel compiler | met |",
              "|---|---|---|---|---|"]

    def row(q, target, measured, ref, ok):
        lines.append("| %s | %s | %s | %s | %s |" % (q, target, measured, ref, verdict(ok)))

    def shown(c, text):
        """A measurement, or why it is missing (g++ failed or timed out)."""
        if text == "-" and c["compile_status"] not in (None, "ok"):
            return "g++ " + c["compile_status"]
        return text

    if par and cas:
        row("PAR `.text` (bytes, g++ -O2)", "≤ 4 KB (4,096)", shown(par, fmt_int(par["text"])), "≈ 5.2 KB",
            None if par["text"] is None else par["text"] <= TARGET_TEXT)
        row("CASCADE `.text` (bytes)", "-", shown(cas, fmt_int(cas["text"])), "≈ 4.5 KB", None)
        row("PAR instructions / reaction (STOP 2 %)", "≤ 200", shown(par, fmt(par["instr_stop"])), "≈ 237",
            None if par["instr_stop"] is None else par["instr_stop"] <= TARGET_INSTR)
        row("CASCADE instructions / reaction (STOP 2 %)", "-", shown(cas, fmt(cas["instr_stop"])), "≈ 217", None)
        if par["text"] and cas["text"]:
            r = par["text"] / cas["text"]
            row("PAR / CASCADE `.text`", "≤ 1.15", "%.3f" % r, "1.16", r <= TARGET_RATIO)
        if par["instr_stop"] and cas["instr_stop"]:
            r = par["instr_stop"] / cas["instr_stop"]
            row("PAR / CASCADE instructions / reaction", "-", "%.3f" % r, "1.09", None)
        row("PAR states (explicit automaton)", "-", par["states_text"], "report: 2,651 states", None)
        row("CASCADE states", "-", cas["states_text"], "report: 71 states", None)
        row("PAR generated source (bytes)", "-", fmt_int(par["cpp_bytes"]), "report: 13,110,823 B of C", None)
        row("CASCADE generated source (bytes)", "-", fmt_int(cas["cpp_bytes"]), "report: 38,871 B of C", None)
    if fit_text:
        row("growth exponent b, `.text` ≈ a·n^b (synthetic %s)" % ", ".join(str(c["n"]) for c in synth if c["text"]),
            "≤ 1.05", "%.3f" % fit_text[1], "-", fit_text[1] <= TARGET_EXPONENT)
    if s1000 and s1000["gen_median"] is not None:
        row("`rtgen build`, 1000-task plan (s, median of 5)", "≤ 1 s", "%.3f" % s1000["gen_median"], "-",
            s1000["gen_median"] <= TARGET_GEN_SECONDS)
    lines.append("")

    # ---- named cases ----
    lines += ["## Cases", "",
              "`.text` and `.rodata` are the object's sections (`g++ -std=c++17 -O2 -c`, `size -A`), "
              "`react()` its symbol size; states: reachable states / transitions of "
              "`rtgen build --automaton` (after minimisation in parentheses; `> N`: cap hit); "
              "instructions per reaction: callgrind Ir inside `react()` over %s reactions "
              "(trace of bench/automaton_trace.hpp; STOP 2 %% or never); cross-check: "
              "(whole program − same program with an empty react) / reactions, call and reset "
              "included; ns: Google Benchmark CPU time per reaction, min / median of 5 randomly interleaved repetitions%s." %
              (fmt_int(num(read(res, "run", "instants"))),
               "" if baseline_ns is None else " (an empty react in the same loop: %.1f ns)" % baseline_ns[0]),
              "",
              "| case | execs | registers | gates | C++ bytes | `.text` | `.text`+`.rodata` | `react()` | states / transitions | instr/reaction STOP 2 % | no STOP | cross-check | ns/reaction STOP 2 % (min / median) | no STOP | g++ -O2 s |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in named:
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c["name"], fmt_int(c["execs"]), fmt_int(c["regs"]), fmt_int(c["gates"]), fmt_int(c["cpp_bytes"]),
            fmt_int(c["text"]), fmt_int(None if c["text"] is None else c["text"] + c["rodata"]),
            fmt_int(c["react"]), c["states_text"], fmt(c["instr_stop"]), fmt(c["instr_nostop"]),
            fmt(c["instr_cross"]), fmt_ns(c["ns_stop"]), fmt_ns(c["ns_nostop"]),
            compile_text(res, c)))
    lines.append("")
    lines.append("Plans and specs: " + "; ".join("%s = %s + %s" % (c["name"], c["plan"], c["spec"]) for c in named) + ".")
    lines.append("")

    # ---- synthetic ----
    if synth:
        lines += ["## Growth (synthetic plans, bench/synthetic/gen_plan.py)", "",
                  "| tasks n | execs | registers | gates | C++ bytes | `.text` | `.text`/n | `.text`+`.rodata` | instr/reaction STOP 2 % | `rtgen build` s (median of 5) | g++ -O2 s |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for c in synth:
            lines.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c["n"], fmt_int(c["execs"]), fmt_int(c["regs"]), fmt_int(c["gates"]), fmt_int(c["cpp_bytes"]),
                fmt_int(c["text"]), fmt(None if c["text"] is None else c["text"] / c["n"]),
                fmt_int(None if c["text"] is None else c["text"] + c["rodata"]),
                fmt(c["instr_stop"]), fmt(c["gen_median"], 3), compile_text(res, c)))
        lines.append("")
        fits = []
        for label, pts in (("`.text`", [(c["n"], c["text"]) for c in synth]),
                           ("`.text`+`.rodata`", [(c["n"], c["text"] + c["rodata"] if c["text"] else None) for c in synth]),
                           ("gates", [(c["n"], c["gates"]) for c in synth]),
                           ("instructions/reaction", [(c["n"], c["instr_stop"]) for c in synth]),
                           ("`rtgen build` time", [(c["n"], c["gen_median"]) for c in synth]),
                           ("g++ -O2 time", [(c["n"], c["compile_seconds"] if c["compile_status"] == "ok" else None) for c in synth])):
            f = fit_power(pts)
            if f:
                used = [x for x, y in pts if y]
                fits.append("- %s ≈ %.4g · n^**%.3f** (least squares on log-log, n = %s)" %
                            (label, f[0], f[1], ", ".join(str(x) for x in used)))
        lines += fits + [""]
        local = []
        for a, b in zip(synth, synth[1:]):
            if a["text"] and b["text"]:
                local.append("%d→%d: %.3f" % (a["n"], b["n"], math.log(b["text"] / a["text"]) / math.log(b["n"] / a["n"])))
        if local:
            lines += ["Local `.text` exponents: " + ", ".join(local) + ".", ""]

    # ---- traces ----
    drv = ["- %s: %s" % (c["name"], c["driver"]) for c in cases if c["driver"]]
    if drv:
        lines += ["## Trace outcomes (STOP 2 %, callgrind driver)", ""] + drv + [""]
    text = "\n".join(lines)
    with open(out_path, "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
