#!/usr/bin/python3
"""Measures salto's speed and accuracy and writes docs/performance.md with its figure.

Runs, on an already built tree (`make perf` builds first):
  - `salto bench --json` over examples x integrators x rtol 1e-4 .. 1e-13: the work-precision
    diagram docs/images/work_precision.{png,svg} and the table of evaluations per target error;
  - build/bench/salto_bench (Google Benchmark): time per dive at the defaults, cost of one
    right-hand-side evaluation against segment count, and the thread speed-up of parallel scans
    (benchmark ScanThreads) when that benchmark is present;
  - build/bench/salto_simbody_bench --json: salto against Simbody at equal final accuracy;
  - build/bench/salto_perf_set: every dive of the benchmark set (bench/dive_set.hpp: random
    trees and whole-body dives from fixed seeds), the distributions of time per dive, per
    segment and per right-hand-side evaluation and of the error over each kind, and the figure
    docs/images/dive_set.{png,svg} of time per dive against segments and moving coordinates
    (--only-dive-set measures this alone and replaces only its section of the page).
Then writes docs/performance.md whole from the template below and the measured tables, with the
machine, its load, the date and the commit.

  /usr/bin/python3 scripts/performance.py [--build build] [--quick] [--no-simbody] [--only-dive-set]

The integrator names come from `salto bench --help`, so new integrators join by themselves.
Only the standard library and Debian's python3-matplotlib are needed.
"""

import argparse
import datetime
import json
import math
import os
import platform
import re
import statistics
import subprocess
import tempfile
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# the work-precision sweep: half decades from 1e-4 to 1e-13
RTOLS = [10 ** (-k / 2) for k in range(8, 27)]
# the targets of the summary table, rad
TARGETS = [1e-8, 1e-10]
# examples in the diagram (all examples go into the table)
PLOTTED = ["default", "measured_arm", "human_pike_two_and_half"]


def save_figure(fig, out_base):
    """Lays out fig and writes it as out_base.png and out_base.svg, then closes it."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    out_base.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_base.with_suffix(".png"), dpi=110)
    fig.savefig(out_base.with_suffix(".svg"))
    plt.close(fig)


def run(cmd, **kw):
    """Runs a command, returns its standard output; stops the script with its stderr on failure."""
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"performance.py: {' '.join(map(str, cmd))} failed ({p.returncode}):\n{p.stderr}")
    return p.stdout


def progress(text):
    print(text, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------
# the machine


def machine(build):
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    compiler = "unknown"
    cache = build / "CMakeCache.txt"
    build_type = "unknown"
    if cache.exists():
        text = cache.read_text()
        m = re.search(r"^CMAKE_CXX_COMPILER:\w+=(.*)$", text, re.M)
        if m:
            version = subprocess.run([m.group(1), "--version"], capture_output=True, text=True)
            compiler = version.stdout.splitlines()[0] if version.returncode == 0 else m.group(1)
        m = re.search(r"^CMAKE_BUILD_TYPE:\w+=(.*)$", text, re.M)
        if m:
            build_type = m.group(1) or "unset"
        m = re.search(r"^SALTO_NATIVE:\w+=(.*)$", text, re.M)
        if m:
            build_type += ", for this processor (SALTO_NATIVE: -march=native)" if m.group(1) in (
                "ON", "1", "TRUE") else ", portable (SALTO_NATIVE off)"
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "arch": platform.machine(),
        "compiler": compiler,
        "build_type": build_type,
        "commit": commit + (" with uncommitted changes" if dirty else ""),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    }


# ---------------------------------------------------------------------------------------------
# salto bench: the work-precision sweep


def integrators(salto):
    """The --integrator names of `salto bench --help` (CLI11 prints them as TEXT:{a,b,c})."""
    m = re.search(r"--integrator\s+\S*?\{([^}]*)\}", run([salto, "bench", "--help"]))
    if not m:
        sys.exit("performance.py: no integrator list in `salto bench --help`")
    return [n.strip() for n in m.group(1).split(",") if n.strip()]


# the default tolerance, as the command's help states it (set in main: `salto bench --help`)
DEFAULT_RTOL = None


def default_rtol(salto):
    """SimulateOptions' default rtol, from the "default X" of --rtol in `salto bench --help`."""
    m = re.search(r"--rtol\b.*?default ([0-9.e+-]+)\)", run([salto, "bench", "--help"]), re.S)
    if not m:
        sys.exit("performance.py: no default of --rtol in `salto bench --help`")
    return float(m.group(1))


def bench(salto, path, integrator, rtol, repeat, *extra):
    out = run([salto, "bench", str(path), "--json", "--repeat", str(repeat),
               "--integrator", integrator, "--rtol", f"{rtol:.3g}", *extra])
    return json.loads(out)


def closed_form_section(salto, examples, default_name, repeat):
    """Each example at the defaults with the stages without moves in closed form and integrated."""
    rows = []
    for path in examples:
        exact = bench(salto, path, default_name, DEFAULT_RTOL, repeat)
        integrated = bench(salto, path, default_name, DEFAULT_RTOL, repeat, "--integrate-rigid")
        rows.append([f"`{path.stem}` ({exact['segments']})",
                     f"{fmt_us(exact['us_per_dive'])}, {fmt_n(exact['rhs_evaluations'])}, "
                     f"{sci(exact['error'])} rad",
                     f"{fmt_us(integrated['us_per_dive'])}, {fmt_n(integrated['rhs_evaluations'])}, "
                     f"{sci(integrated['error'])} rad",
                     f"{exact['closed_form_intervals']}",
                     f"{integrated['us_per_dive'] / exact['us_per_dive']:.2f}"])
    return table(["dive (segments)", "closed form: time, rhs evaluations, error",
                  "integrated (`--integrate-rigid`)", "stages in closed form", "speed-up"], rows)


def instructions(salto, path):
    """Instructions of one dive at the defaults under valgrind's callgrind: the count of
    `salto bench --repeat 21` less that of `--repeat 1`, over 20 (start-up, parsing and the
    reference run cancel). A machine-free cost, where wall times on a shared machine are not.
    None without valgrind."""
    counts = []
    for repeat in (1, 21):
        p = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
                            salto, "bench", path, "--repeat", str(repeat)],
                           capture_output=True, text=True)
        m = re.search(r"Collected : (\d+)", p.stderr)
        if p.returncode != 0 or not m:
            return None
        counts.append(int(m.group(1)))
    return (counts[1] - counts[0]) / 20


def instructions_section(salto, examples):
    """The table of instructions per dive, or a note when valgrind is missing."""
    if subprocess.run(["which", "valgrind"], capture_output=True).returncode != 0:
        return "(valgrind is not installed here: no instruction counts.)", {}
    rows, per_dive = [], {}
    for name, path in examples:
        n = instructions(salto, path)
        if n is None:
            continue
        per_dive[name] = n
        rows.append([f"`{name}`", f"{n / 1e3:.0f} k"])
    return table(["dive", "instructions per dive (callgrind)"], rows), per_dive


def sweep(salto, examples, names, repeat):
    points = []  # one salto bench JSON per (example, integrator, rtol)
    for path in examples:
        for name in names:
            progress(f"  {path.stem} {name}")
            for rtol in RTOLS:
                points.append(dict(bench(salto, path, name, rtol, repeat), example=path.stem))
    return points


def needed(points, target, key):
    """`key` (rhs_evaluations or us_per_dive) at which a sweep (loose to tight) first reaches the
    target error for good: log-log interpolation between the last point above the target and the
    first of the points below it from which every tighter point stays below."""
    pts = sorted(points, key=lambda p: -p["rtol"])
    for i, p in enumerate(pts):
        if all(q["error"] <= target for q in pts[i:]):
            if i == 0:
                return p[key]
            a, b = pts[i - 1], p
            if a["error"] <= 0 or b["error"] <= 0:
                return b[key]
            s = (math.log(target) - math.log(a["error"])) / (math.log(b["error"]) - math.log(a["error"]))
            return math.exp(math.log(a[key]) + s * (math.log(b[key]) - math.log(a[key])))
    return None


def geometric_mean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def plot(points, names, simbody, out_base):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    examples = [e for e in PLOTTED if any(p["example"] == e for p in points)]
    fig, axes = plt.subplots(2, len(examples), figsize=(4.6 * len(examples), 8), squeeze=False)
    markers = "osD^v<>px*"
    floor = 1e-16
    for col, example in enumerate(examples):
        top, bottom = axes[0][col], axes[1][col]
        for k, name in enumerate(names):
            pts = sorted((p for p in points if p["example"] == example and p["integrator"] == name),
                         key=lambda p: -p["rtol"])
            err = [max(p["error"], floor) for p in pts]
            top.loglog([p["rhs_evaluations"] for p in pts], err, marker=markers[k % len(markers)],
                       ms=4, label=name)
            bottom.loglog([p["us_per_dive"] for p in pts], err, marker=markers[k % len(markers)],
                          ms=4, label=name)
        # Simbody's sweeps of the same dive, if it was measured, in the time panel
        for d in simbody.get("dives", []) if simbody else []:
            if Path(d["file"]).stem != example or "simbody_sweeps" not in d:
                continue
            for sname, sw in d["simbody_sweeps"].items():
                bottom.loglog([1e6 * s["seconds"] for s in sw], [max(s["error"], floor) for s in sw],
                              ls=":", marker=".", label=f"Simbody {sname}")
        title = pts[0]["dive"] if pts else example
        top.set_title(f"{example}\n({pts[0]['segments']} segments)" if pts else example, fontsize=10)
        for ax in (top, bottom):
            for t in TARGETS:
                ax.axhline(t, color="grey", lw=0.6, ls="--")
            ax.grid(True, which="major", lw=0.3)
            ax.set_ylabel("final orientation error (rad)")
        top.set_xlabel("right-hand-side evaluations per dive")
        bottom.set_xlabel("wall time per dive (us)")
        del title
    axes[0][0].legend(fontsize=8)
    axes[1][-1].legend(fontsize=7)
    fig.suptitle("salto work-precision: error against rtol 1e-14 (rkf78), rtol 1e-4 .. 1e-13",
                 fontsize=11)
    save_figure(fig, out_base)


# ---------------------------------------------------------------------------------------------
# Google Benchmark and Simbody


def google_benchmark(binary, pattern, min_time=None, repetitions=None):
    """The benchmarks' results; with repetitions, each benchmark's median run over them, with
    the fastest repetition's CPU time as "fastest_cpu_time" (this shared machine's speed changes
    by up to 1.7 times within minutes: the median is the typical time, the fastest the time at
    the machine's full speed)."""
    cmd = [binary, f"--benchmark_filter={pattern}", "--benchmark_format=json"]
    if min_time:
        cmd.append(f"--benchmark_min_time={min_time}")
    if repetitions:
        cmd.append(f"--benchmark_repetitions={repetitions}")
    results = json.loads(run(cmd))["benchmarks"]
    if not repetitions:
        return results
    runs = {}
    for b in results:
        if b.get("run_type", "iteration") == "iteration":
            runs.setdefault(b.get("run_name", b["name"]), []).append(b)
    medians = []
    for name, reps in runs.items():
        reps.sort(key=lambda b: b["cpu_time"])
        median = dict(reps[len(reps) // 2])
        median["name"] = name
        median["fastest_cpu_time"] = reps[0]["cpu_time"]
        medians.append(median)
    return medians


def listed(binary):
    return run([binary, "--benchmark_list_tests=true"]).split()


# ---------------------------------------------------------------------------------------------
# the page


def fmt_us(us):
    if us is None:
        return "-"
    if us >= 1e6:
        return f"{us / 1e6:.2f} s"
    if us >= 1e4:
        return f"{us / 1e3:.0f} ms"
    if us >= 1e3:
        return f"{us / 1e3:.1f} ms"
    return f"{us:.0f} us" if us >= 100 else f"{us:.1f} us"


def fmt_n(n):
    return "-" if n is None else f"{n:.0f}"


def sci(x, digits=1):
    if x is None:
        return "-"
    return f"{x:.{digits}e}".replace("e-0", "e-").replace("e+0", "e")


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def work_precision_section(points, names):
    examples = sorted({p["example"] for p in points})
    segments = {p["example"]: p["segments"] for p in points}
    out = []
    winners = {}
    for target in TARGETS:
        cost = {}  # (example, integrator) -> (evaluations, us)
        for e in examples:
            for name in names:
                sw = [p for p in points if p["example"] == e and p["integrator"] == name]
                cost[e, name] = (needed(sw, target, "rhs_evaluations"),
                                 needed(sw, target, "us_per_dive"))
        rows = []
        for e in examples:
            reached = [cost[e, n][0] for n in names if cost[e, n][0] is not None]
            fewest = min(reached) if reached else None
            rows.append([f"`{e}` ({segments[e]})"] + [
                ("**{}**" if cost[e, n][0] == fewest else "{}").format(
                    f"{fmt_n(cost[e, n][0])} ({fmt_us(cost[e, n][1])})")
                if cost[e, n][0] is not None else "-" for n in names])
        means = {}
        for n in names:
            evals = [cost[e, n][0] for e in examples]
            means[n] = geometric_mean(evals) if None not in evals else None
        rows.append(["geometric mean"] + [fmt_n(means[n]) for n in names])
        winners[target] = sorted((m, n) for n, m in means.items() if m is not None)
        out.append(f"Error {sci(target, 0)} rad: right-hand-side evaluations per dive (wall time) "
                   "needed, interpolated log-log between the sweep's points; bold the fewest, - "
                   "where the error does not stay below the target down to rtol 1e-13.\n")
        out.append(table(["dive (segments)"] + [f"`{n}`" for n in names], rows))
        out.append("")
    summary = []
    for target in TARGETS:
        ranked = winners[target]
        if ranked:
            best, runner = ranked[0], ranked[1] if len(ranked) > 1 else None
            line = (f"at {sci(target, 0)} rad `{best[1]}` needs the fewest evaluations "
                    f"(geometric mean {best[0]:.0f}")
            line += f"; next `{runner[1]}` with {runner[0]:.0f})" if runner else ")"
            summary.append(line)
    return "\n".join(out), summary, winners


def simbody_section(simbody):
    if simbody is None:
        return ("Not measured in this run (`salto_simbody_bench` was not built: Debian's "
                "libsimbody-dev is missing, or the script ran with --no-simbody).", [])
    rows, ratios = [], []
    for d in simbody["dives"]:
        if "skipped" in d:
            continue
        for c in d["comparisons"]:
            target = (f"salto's own error at rtol {DEFAULT_RTOL:g}" if c["target"] == "salto_default_rtol"
                      else "1e-8 rad")
            for s in c["simbody"]:
                if not s["reached"]:
                    rows.append([f"`{Path(d['file']).stem}`", target, s["integrator"],
                                 "not reached", "", "", "", ""])
                    continue
                rows.append([
                    f"`{Path(d['file']).stem}` ({d['segments']} seg.)", target,
                    s["integrator"],
                    f"{sci(s['accuracy'])}: {sci(s['error'])} rad",
                    f"{sci(c['salto']['rtol'], 0)}: {sci(c['salto']['error'])} rad",
                    fmt_us(s["us_per_dive"]), fmt_us(s["salto_us_per_dive"]),
                    f"**{s['ratio']:.0f}**" if s["integrator"] == c["fastest_simbody"]
                    else f"{s['ratio']:.0f}"])
            if c["ratio"] is not None:
                ratios.append((Path(d["file"]).stem, target, c["fastest_simbody"], c["ratio"]))
    text = table(["dive", "target", "Simbody integrator", "Simbody accuracy: error",
                  "salto rtol: error", "Simbody per dive", "salto per dive", "ratio"], rows)
    return text, ratios


def threads_section(runs):
    if not runs:
        return ("Not measured: `build/bench/salto_bench` has no `ScanThreads` benchmark yet. "
                "When it has (threads 1 and 2), this section shows its wall times and speed-up.")
    groups = {}  # benchmark family -> {threads: run}; names are FamilyThreads/<threads>/...
    for b in runs:
        m = re.match(r"(\w*Threads)/(\d+)", b["name"])
        if m and b.get("run_type", "iteration") == "iteration":
            groups.setdefault(m.group(1), {})[int(m.group(2))] = b
    rows = []
    for family, by in sorted(groups.items(), key=lambda g: g[0] != "ScanThreads"):
        one = by.get(1)
        for t, b in sorted(by.items()):
            speedup = one["real_time"] / b["real_time"] if one else None
            rows.append([f"`{family}`", t, f"{b['real_time']:.3g} {b.get('time_unit', 'ns')}",
                         f"{speedup:.2f}" if speedup else "-"])
    return ("Wall time of one scan (`ScanThreads`: the one-arm diver's flight time against "
            "momentum, the paper's figure) and of a batch of 64 simulations (`BatchThreads`), "
            "with 1 and 2 threads; the speed-up is bounded by the cores the other jobs on this "
            "machine leave free (see the load above).\n\n"
            + table(["benchmark", "threads", "wall time", "speed-up against 1 thread"], rows))


def design_section(runs):
    """CPU time of one design (Design/OneArm/<twists>, Design/Human/<twists>)."""
    rows = []
    for b in runs:
        m = re.match(r"Design/(\w+)/(\d+)$", b["name"])
        if m and b.get("run_type", "iteration") == "iteration":
            body = "one_arm_diver" if m.group(1) == "OneArm" else "human"
            rows.append([f"`salto design --body {body}`", f"1.5 somersaults, {m.group(2)} twists",
                         f"{b['cpu_time']:.3g} {b.get('time_unit', 'ns')}"])
    if not rows:
        return "Not measured: `build/bench/salto_bench` has no `Design` benchmarks."
    return ("CPU time of one design (the shooting runs and the check by simulation; 1.7 s of "
            "flight, the preset's technique; `Design/OneArm`, `Design/Human`). The scan of the "
            "paper's figure is `ScanThreads` above.\n\n"
            + table(["design", "dive", "CPU time"], rows))


# ---------------------------------------------------------------------------------------------
# the benchmark set: random trees and whole-body dives from fixed seeds (bench/dive_set.hpp)

DIVE_SET_HEADING = "## A benchmark set nobody tunes to"
DIVE_SET_KINDS = {
    "tree": "random trees",
    "human": "whole-body dives (formulas)",
    "human_sampled": "whole-body dives (sampled at 100 Hz)",
}


def quartet(xs):
    """min, median, 90th percentile (linear between the order statistics) and max."""
    xs = sorted(xs)
    p90 = statistics.quantiles(xs, n=10, method="inclusive")[8] if len(xs) > 1 else xs[0]
    return xs[0], statistics.median(xs), p90, xs[-1]


def plot_dive_set(dives, out_base):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    styles = {"tree": ("o", "C0"), "human": ("s", "C1"), "human_sampled": ("^", "C2")}
    for ax, key, label in ((axes[0], "segments", "segments"),
                           (axes[1], "moving_coordinates", "moving coordinates")):
        for kind, name in DIVE_SET_KINDS.items():
            pts = [d for d in dives if d["kind"] == kind]
            if not pts:
                continue
            marker, color = styles[kind]
            # a whole-body dive and its sampled twin share their sizes: apart a little to be seen
            shift = {"human": -0.15, "human_sampled": 0.15}.get(kind, 0)
            ax.scatter([d[key] + shift for d in pts], [d["us_per_dive_min"] for d in pts], s=16,
                       marker=marker, color=color, alpha=0.75, label=f"{name} ({len(pts)})")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.grid(True, which="both", lw=0.3)
    axes[0].set_ylabel("time per dive, fastest of the runs (us)")
    axes[0].legend(fontsize=8)
    fig.suptitle(f"salto on the benchmark set: time per dive at the defaults (rkf78, rtol {DEFAULT_RTOL:g})",
                 fontsize=11)
    save_figure(fig, out_base)


def dive_set_section(perf_set, info, quick, image_base):
    """Runs salto_perf_set over the set and returns the section (its heading first) and the
    dives' JSON; draws the scaling figure."""
    cmd = [perf_set, "--repeat", "5" if quick else "40"]
    if quick:
        cmd += ["--trees", "10", "--humans", "5"]
    load_before = os.getloadavg()[0]
    dives = [json.loads(line) for line in run(cmd).splitlines() if line.strip()]
    load_after = os.getloadavg()[0]
    repeat = dives[0]["repeat"] if dives else 0
    plot_dive_set(dives, image_base)

    measures = [
        ("time per dive", "us_per_dive_min", fmt_us),
        ("time per segment", "us_per_segment", fmt_us),
        ("time per rhs evaluation", "ns_per_rhs_evaluation",
         lambda ns: f"{ns / 1000:.2f} us" if ns >= 1000 else f"{ns:.0f} ns"),
        ("rhs evaluations", "rhs_evaluations", fmt_n),
        (f"error at rtol {DEFAULT_RTOL:g} (rad)", "error", sci),
    ]
    rows, slowest = [], []
    for kind, name in DIVE_SET_KINDS.items():
        pts = [d for d in dives if d["kind"] == kind]
        if not pts:
            continue
        seg = quartet([d["segments"] for d in pts])
        mov = quartet([d["moving_coordinates"] for d in pts])
        sizes = (f"{seg[0]}-{seg[3]} segments, {mov[0]}-{mov[3]} moving" if seg[0] != seg[3] else
                 f"{seg[0]} segments, {mov[0]}-{mov[3]} moving")
        for k, (measure, key, f) in enumerate(measures):
            q = quartet([d[key] for d in pts])
            first = f"{name} ({len(pts)} dives; {sizes})" if k == 0 else ""
            rows.append([first, measure] + [f(x) for x in q])
        worst = max(pts, key=lambda d: d["us_per_dive_min"])
        slowest.append(f"`{worst['label']}` {fmt_us(worst['us_per_dive_min'])} "
                       f"({worst['rhs_evaluations']} evaluations)")
    text = [DIVE_SET_HEADING, ""]
    text.append(
        f"`build/bench/salto_perf_set` (`bench/dive_set.hpp`) generates its dives from fixed "
        f"seeds, the same on every machine and compiler (its test, `bench_dive_set_test`, holds "
        f"a checksum of the drawn numbers): random trees of 5-20 segments with random parents, offsets, masses "
        f"and inertias, 0-3 coordinates per joint about random, non-orthogonal axes and 1-3 "
        f"moves per coordinate (cosine, quintic or linear) each on its own timing, in flights of "
        f"1-2 s with the momentum for 1-2.5 somersaults about one axis; whole-body dives on the de Leva human preset (1.55-1.92 "
        f"m), both shoulders in two axes, the elbows, hips and knees each on its own timing, with "
        f"one arm adducted across the chest to start a twist, a pike, tuck or open shape and "
        f"1.5-2.5 somersaults in 1.5-1.9 s; and the same whole-body dives with their angles "
        f"sampled at 100 Hz (measured motion, `SampledAngles`). Nobody chose these dives to be "
        f"fast. Each runs at the default options (rkf78, rtol {DEFAULT_RTOL:g}) on one thread; the time is "
        f"the fastest of {repeat} runs after one untimed (this machine is shared with other jobs: "
        f"the fastest run is the least disturbed one), per segment and per right-hand-side "
        f"evaluation divided from it; the error is the final orientation's angle from rkf78 at "
        f"rtol 1e-14. The sizes below are per kind: segments, and the coordinates that move. "
        f"Measured {info['date']} at commit {info['commit']} on {info['cpu']} "
        f"({info['cores']} hardware threads; load average {load_before:.1f} before and "
        f"{load_after:.1f} after).")
    text.append("")
    text.append(table(["kind (dives; sizes)", "measure", "min", "median", "90th percentile",
                       "max"], rows))
    text.append("")
    pairs = {}
    for d in dives:
        if d["kind"] in ("human", "human_sampled"):
            pairs.setdefault(d["seed"], {})[d["kind"]] = d
    ratios = [p["human_sampled"]["us_per_dive_min"] / p["human"]["us_per_dive_min"]
              for p in pairs.values() if len(p) == 2]
    apart = [p["human_sampled"]["sampled_vs_formula"] for p in pairs.values()
             if "sampled_vs_formula" in p.get("human_sampled", {})]
    if ratios:
        r, a = quartet(ratios), quartet(apart) if apart else None
        text.append(
            f"The same dive as measured motion (its angles sampled at 100 Hz and splined) against "
            f"its formulas: time per dive {r[1]:.2f} times as long in the median (from {r[0]:.2f} "
            f"to {r[3]:.2f} times)"
            + (f"; the final orientations of the two motions (each at rtol 1e-14) are "
               f"{sci(a[1])} rad apart in the median and {sci(a[3])} rad at most, the spline's "
               f"departure from the formulas, not an error of the integration" if a else "")
            + ". Slowest of each kind: " + "; ".join(slowest) + ".")
        sampled = [p["human_sampled"] for p in pairs.values() if len(p) == 2]
        per_knot = statistics.median(d["steps"] / (d["duration"] * 100) for d in sampled)
        closed = [statistics.median(p[k]["closed_form_intervals"] for p in pairs.values()
                                    if len(p) == 2) for k in ("human", "human_sampled")]
        text[-1] += (
            f" The sampled dives take {per_knot:.2f} steps per 10 ms sample interval in the "
            f"median: the integrator steps onto every knot of the tables (`Motion::Knots`), so "
            f"their cost follows the sampling rate rather than the error control; and their "
            f"stages without moves are integrated (closed-form stages: median {closed[1]:.0f}, "
            f"against {closed[0]:.0f} for the same dives as formulas), since a table that holds "
            f"still is not a stage without moves.")
        text.append("")
    short = []
    for kind in ("tree", "human"):
        pts = [d for d in dives if d["kind"] == kind and "stages" in d]
        if pts:
            short.append(f"{DIVE_SET_KINDS[kind]} {statistics.median(d['stages'] for d in pts):.0f} "
                         f"stages with "
                         f"{statistics.median(d['steps'] / d['stages'] for d in pts):.1f} "
                         f"accepted steps each")
    if short:
        text.append(
            "Every coordinate on its own timing makes many short stages (the intervals between "
            "the starts and ends of moves, each integrated afresh): in the median, "
            + " and ".join(short) + ". Such stages take the general path "
            "(`detail/posed_bodies.hpp`), which poses the moving composites at all nine new stage "
            "times of an rkf78 step at once, as structures of arrays that vectorise. Where the "
            "time goes (`perf record` over the whole-body dives as formulas, 2026-12-18): a "
            "third in the posed bodies' evaluations (a quarter in the kinematics and the sums, a "
            "tenth in the moves' profiles, `MovePiece::Progress`), a third in the set-up of the "
            "stages (the poses at a stage's start, `UpdateSegmentPose`, the welded composites, "
            "the plan of the posed bodies) and a sixth in the stepper and the driver. The "
            "evaluations are at the arithmetic's limit without fused multiply-adds (about 70 ns "
            "per stage time for the whole-body dives); what is left is fewer stages' set-up and "
            "fewer steps.")
        text.append("")
    targets = []
    humans = [d["us_per_dive_min"] for d in dives if d["kind"] == "human"]
    if humans:
        targets.append(f"a whole-body dive with every limb on its own timing under 100 us (here "
                       f"{fmt_us(statistics.median(humans))} in the median, "
                       f"{fmt_us(min(humans))} at best)")
    nine = [d["us_per_dive_min"] for d in dives if d["kind"] == "tree" and 8 <= d["segments"] <= 10]
    if nine:
        targets.append(f"a 9-segment branched tree with 2- and 3-axis joints under 200 us (here "
                       f"the trees of 8-10 segments take {fmt_us(statistics.median(nine))} in the "
                       f"median)")
    mid = [d["us_per_dive_min"] for d in dives if d["kind"] == "tree" and 14 <= d["segments"] <= 16]
    if mid:
        targets.append(f"a random 15-segment tree with multi-axis joints under 300 us (here the "
                       f"trees of 14-16 segments take {fmt_us(statistics.median(mid))} in the "
                       f"median)")
    if ratios:
        targets.append(f"measured motion within 1.5 times the same motion by formula (here "
                       f"{statistics.median(ratios):.2f} times in the median)")
    if targets:
        text.append("Issue #18's targets for such dives: " + "; ".join(targets) + ".")
        text.append("")
    text.append("![time per dive against segments and moving coordinates](images/dive_set.png)")
    text.append("")
    trees = [d for d in dives if d["kind"] == "tree"]
    scaling = ""
    if len(trees) > 2:
        log_t = [math.log(d["us_per_dive_min"]) for d in trees]
        by = {key: statistics.correlation([d[key] for d in trees], log_t)
              for key in ("segments", "moving_coordinates", "moves")}
        scaling = (f" Over the random trees the correlation of the logarithm of the time with "
                   f"the segment count is {by['segments']:.2f}, with the moving coordinates "
                   f"{by['moving_coordinates']:.2f} and with the number of moves "
                   f"{by['moves']:.2f}.")
    text.append("Time per dive against segments (left) and against moving coordinates (right)."
                + scaling)
    return "\n".join(text), dives


def splice_section(page, heading, section, before):
    """The page with the section starting at `heading` (up to the next heading of its level)
    replaced by `section`, or inserted before the heading `before` when it is not there."""
    start = page.find(heading + "\n")
    if start < 0:
        at = page.find(before + "\n")
        if at < 0:
            return page.rstrip() + "\n\n" + section + "\n"
        return page[:at] + section + "\n\n" + page[at:]
    end = page.find("\n## ", start + len(heading))
    end = len(page) if end < 0 else end + 1
    return page[:start] + section + ("\n\n" if end < len(page) else "\n") + page[end:]


def reflow(page, width=100):
    """Re-wraps the page's paragraphs and bullets (the template's lines took substituted values of
    any length); tables, headings, images and code stay as they are."""
    blocks, out = page.split("\n\n"), []
    for block in blocks:
        lines = block.split("\n")
        if any(l.startswith(("|", "#", "!", "```", "    ")) for l in lines):
            out.append(block)
        elif lines[0].startswith("- "):
            items, current = [], []
            for l in lines:
                if l.startswith("- ") and current:
                    items.append(current)
                    current = []
                current.append(l.strip().removeprefix("- "))
            items.append(current)
            out.append("\n".join(textwrap.fill(" ".join(i), width, initial_indent="- ",
                                                subsequent_indent="  ", break_on_hyphens=False,
                                                break_long_words=False) for i in items))
        else:
            out.append(textwrap.fill(" ".join(l.strip() for l in lines), width,
                                     break_on_hyphens=False, break_long_words=False))
    return "\n\n".join(out)


TEMPLATE = """# Performance

This page is written by `scripts/performance.py` (`make perf` builds and runs it); edit the
template in the script, not the page. Measured {date} at commit {commit}.

**Machine**: {cpu}, {cores} hardware threads ({arch}), {compiler}, CMake build type
{build_type}. Load average {load_before} before the run and {load_after} after it on this
shared machine, so absolute times are upper bounds; ratios measured in one process (salto
against Simbody, threads against one thread) are the numbers to compare.

## What is measured, and how

- `salto bench FILE [--rtol X] [--integrator NAME] [--integrate-rigid] [--repeat N] [--json]`
  (`docs/cli.md`) runs
  one dive N times and prints the median wall time per dive `us_per_dive`, the right-hand-side
  evaluations `rhs_evaluations` and `error`, the angle (rad) of the final orientation from a
  reference run with rkf78 at rtol 1e-14 (its own error is 1e-13 .. 2e-12 rad, from runs at
  rtol 1e-15 with rkf78, dopri5 and bulirsch_stoer: the floor of the diagram), plus `momentum_error`, the relative error of the final L_B.
- `make bench` (or `build/bench/salto_bench`) runs Google Benchmark on
  `Simulate/<example>/rtol{default_rtol}` (one whole simulation at the default tolerance, with counters
  `rhs_evaluations` and `error_rad` as above) and `RhsEvaluation/<n>` (one evaluation of the
  right-hand side during a move for a binary tree of n segments with one moving coordinate each).
- `build/bench/salto_simbody_bench` builds the same dive as a Simbody model (a Free root with
  prescribed pins, the cross-engine tests' `tests/simbody/simbody_model.cpp`), sweeps Simbody's
  integrators over accuracies 1e-3 .. 1e-12, takes for each the loosest accuracy whose final
  orientation error against salto's reference meets the target (and whose next tighter accuracy
  meets it too), and times the two engines in alternation in the same process.

## Work-precision: choosing the integrator

Every example with every integrator at rtol 1e-4 .. 1e-13 (half decades; {repeat} timed runs
each). Top row: final orientation error against right-hand-side evaluations, the machine-free
cost; bottom row: against wall time, with Simbody's integrators on the same dive as dotted lines
where measured. Dashed lines: 1e-8 and 1e-10 rad.

![work-precision diagram](images/work_precision.png)

Stages without moves are solved in closed form whatever the integrator (next sections), so the
diagram compares the integrators where they integrate: the moves, and the stages the closed form
declines. Where a curve turns vertical at loose tolerances, the step size is capped by `max_step_angle` (0.5
rad of body rotation per step, so that angles unwrap), not by the error control: the evaluations
stop falling while the error still grows.

{work_precision}
Summary: {wp_summary}.{default_note}

## salto per dive at the defaults

Google Benchmark, rtol {default_rtol} (the default) with the default integrator; CPU time per dive (the median of 15
repetitions of 0.2 s, and the fastest of them), wall time beside it
(they differ when the other core is busy).

{simulate_table}

Wall times on this shared virtual machine vary by 10 % and more from run to run, and from one
machine of the same kind to the next by up to a factor of two: the same code (commit 1d7fd04) ran
the one-arm dive in 47-49 us on 2026-12-12's machine and in 83-87 us on 2026-12-16's.
Instructions per dive, counted by valgrind's callgrind (the count of 21 dives less that of 1,
over 20), are the machine-free measure of what a change saves:

{instructions_table}

{dive_set}

## Stages without moves in closed form

Between moves the body is rigid and salto solves the Euler top exactly (`FreeRotation`,
`include/salto/free_rotation.hpp`): L_B by Jacobi's elliptic functions, the turn about l_W by
Legendre's incomplete integral of the third kind (Boost.Math, in double precision: its default
policy promotes double to long double, which made each call about eight times slower, 1.5 us
against 0.2 us when measured on 2026-12-16, for no accuracy the dive needs), the angles
followed through sub-samples that Jacobi's addition theorems advance for a few multiply-adds each
(8 or more per period of L_B, and no more than `max_step_angle` of body rotation apart, as the
integrator's steps are). Near the separatrix of the middle axis (1 - k^2 < 1e-4, where Jacobi's
functions of the modulus k lose digits), for a spherical body and at rest the integrator takes
over: the last stage of most of these dives, after the arms return the momentum to the
somersault axis, is such a stage. The table: each example at rtol {default_rtol} (the default), median wall time of
{repeat} runs, right-hand-side evaluations and final error, with the closed form (the default)
and with `--integrate-rigid`.

{closed_form_table}

## Cost of one right-hand-side evaluation

{rhs_table}

The cost of an evaluation grows linearly with the segment count (one pass out, one in; the
benchmark's tree moves every joint, so each segment is posed on every evaluation). In a real dive
far fewer bodies are summed: the segments that do not move relative to the root are summed once
per interval (each segment's sums kept from one interval to the next while its pose stays), a
moving segment carries the segments welded below it as one composite body, and the composites
are posed by Rodrigues' formula applied to the frame before each moving axis, whose first axis on
a parent fixed in the root costs three multiply-adds per entry. When every move of a stage swings
limbs alike (the same timing and profile, spans equal up to sign: the one-armed diver), the
whole body's I and A / u' are fitted in the one common angle u, and the segment sums are not
made at all during the stage. Integrators ask for the inertia terms I^-1 and I^-1 A at repeated
times (rkf78's 13 stages lie on 10), which are remembered (a hashed table of times); before each
rkf78 step the driver has those of all its stage times computed together, one structure of
arrays over the times, whose loops the compiler vectorises on both paths. Measured angles are
one cubic between two knots, evaluated like a move's formula, and the spans between knots of a
stage keep the stage's bodies and sums.

## salto against Simbody at equal final accuracy

Both engines integrate the same body with the same prescribed joint angles; errors are final
orientation angles against salto's rkf78 at rtol 1e-14. Simbody's time is the whole call
(model building is a small part of it); the ratio is Simbody's median time over salto's, both
timed in alternation in this process. Bold: Simbody's fastest integrator at that target, the
fair comparison.

{simbody_table}

{simbody_summary}

Simbody's `CPodesIntegrator` (BDF with Newton iteration, Adams with functional iteration) was
tried as well: on these models its step size collapses to ~1e-18 s inside the first move and it
never finishes, so it is left out.

## Thread speed-up of parallel scans

{threads_table}

## Designs

{design_table}

## Targets

The performance issue asks for salto to be at least 1000 times faster than Simbody at equal final
accuracy{target_status}; for a 15-segment human dive to take at most 150 us{human_status}; and for
the one-armed 1.5-somersault dive (`one_arm_1.5_somersaults_2_twists`) to take at most 30
us{speed_status}. Issue #18 asks the same for motions nobody tuned, at least 2000 times faster
than Simbody{set_ratio_status}, and the benchmark set's targets above.

What made the difference (2026-12-12, each step measured on the one-arm and human pike dives):
remembering the inertia terms at repeated stage times (78 -> 68 us and 288 -> 220 us), composite
bodies for welded subtrees (pike 220 -> 125 us), swung limbs as trigonometric polynomials (one-arm
70 -> 62 us, pike 125 -> 82 us), the closed form between moves (one-arm 62 -> 47 us), one sine
and cosine for limbs at the same angle (pike 77 -> 71 us). On 2026-12-16, on a machine twice as
slow (the one-arm dive took 87 us there before these changes): one common angle when every move
of a stage swings a limb with the same timing and profile and spans equal up to sign (the
one-armed diver; both arms as mirror images), so that the whole body's I and A / u' are fitted as
degree-2 trigonometric polynomials in u and a shape evaluation is one sine and cosine, a 9x5
matrix-vector product and a 3x3 inverse (547 k -> 424 k instructions per dive); the swung limbs'
terms as one vectorised 15x5 matrix each and one profile evaluation for moves of the same timing
(human 4 twists -5.5 %); the first step of the flight from Hairer, Norsett and Wanner's starting
step estimate instead of 1e-3 s (455 -> 431 evaluations, -4.4 %).

Later on 2026-12-16 (instructions per dive by callgrind, before -> after: one-arm 407 k -> 363 k,
-11 %; designed 3-twist human 647 k -> 538 k, -17 %; 4-twist human 796 k -> 665 k; pike 790 k ->
725 k; wall time in one process, A against B alternately, one-arm -14 %): the inertia terms of all
of a step's stage times computed together before its stages (`PrepareShapes`, since replaced by `PrepareStages`),
as structures of arrays that the compiler vectorises, both for the common angle and when every
moving body is a swung limb with a move of its own (the designed human dives' arms of different
spans, the pike's arms and legs), the moves' profiles likewise; a branch-free sine and cosine
(`src/detail/sincos.hpp`, within 0.8 ulp, tested against extended precision) instead of glibc's
in the hot paths; the remembered stage times in a hashed table instead of a scan; the right-hand
side's lookup inline and ahead of the state's loads.

Where the one-arm dive's time goes now (callgrind): ~29 accepted and 4 rejected rkf78 steps, ~26
of them in the two 0.25 s arm moves, where the error control, not `max_step_angle`, sets the step
(~0.02 s at rtol 1e-10; doubling `max_step_angle` saves one step). A step there costs ~7 k
instructions: 9 new shape evaluations (~350 each: the profile's and the angle's sine and cosine,
the 9x5 fitted sums, the symmetric inverse), 13 right-hand sides (~100 with the lookup), rkf78's
algebra on 8 components (~1.8 k) and the driver's bookkeeping (norms, projection, the unwrapped
angles: ~0.9 k). Per dive ~40 k more go to the stage set-up (the limb fits) and ~35 k to the
closed-form stage (its set-up and sub-samples). In the human dives the stage set-up is a quarter
of the instructions (the pike's 16 limb fits, five kinematics passes each): fitting the limbs'
terms from their joint axes in closed form (Rodrigues' formula) would remove most of it. The profile is flat now: the 30 us target needs
fewer steps (a method of higher order with few distinct stage times) rather than cheaper parts.

On 2026-12-17 (callgrind, one-arm 359 k -> 338 k instructions per dive, -6 %): the somersault
and twist are followed through the steps and the closed-form sub-samples with an inline atan2
good to 3e-9 rad (`src/detail/atan2.hpp`), which is all that unwrapping needs, and the tilt by
the largest sine; glibc's exact atan2 and asin now run only at the ends of the stages and at the
samples (before: three calls per step, 6 % of the dive). The limb fits take their five angles'
sines and cosines from a table. Measured and not kept that day: odeint's algebra with loops
marked free of dependences, so that they vectorise (the same bits, 1 % fewer instructions: the
stage algebra is at its floor without FMA); no step increase right after a rejection (Hairer,
Norsett and Wanner's rule: 3 % fewer evaluations on most examples but errors up to 40 % larger,
the same work-precision curve); Rodrigues' formula with the inline sine for the joint rotations
(0.3 %). What is left of the 30 us target is a quarter of the instructions, spread thinly: the
two moves' ~30 steps are 70 % of the dive (per step ~3.9 k for 9 shape evaluations, 1.6 k for
13 right-hand sides, 1.5 k of stage algebra, 0.8 k of driver), the stage set-up 12 %, the
closed-form stage 8 %, the near-saddle last stage (integrated: 1 - k^2 < 1e-4) 5 %.

Later on 2026-12-17 (one-arm dive; instructions by callgrind, wall times as the least of 30
batches of 1000 dives in one process, two builds run alternately, because this host's speed
varied by half within minutes): salto's own Fehlberg 7(8) stepper, `src/detail/rkf78.hpp`, with
odeint's tableau, error norm and step rules but the tableau a compile-time constant, so that
zero terms are not formed (340 k -> 326 k instructions); the build for this processor
(`SALTO_NATIVE`, `-march=native`, products never fused), where the batched shape loops take
AVX2's width (323 k -> 244 k, 41 -> 34 us); a step's stage terms read by stage, without the
hashed lookups (`PrepareStages`, 244 k -> 228 k; little time: the lookups ran beside the chain
of stages); the derivative stored as two blocks of four, which the next stage's vector loads take
from the store buffer (a wide load over several narrow stores waited for them: 34 -> 32 us),
with Omega / 2 in the inertia terms (q' needs no multiply, L' = 2 L x (Omega / 2) exactly); the
closed-form stage's stepper started from L0's own elliptic functions, its frames followed from
L_P directly, the end's turn taken from the same evaluation (30.7 -> 29.8 us); the limb fits
posed by Rodrigues' formula from the table's cosines and sines (29.8 -> 29.4 us); the driver's
diagnostics divided once at the end instead of per step (29.3 -> 28.2 us); the followed section
with one root and one quotient (28.4 -> 27.4 us); the followed angles' atan2 to 1.3e-5 rad with
one quotient and no branches, which unwrapping allows (27.2 -> 26.8 us). Measured and not kept:
Dormand and Prince's DOP853 with Hairer's error estimator (a prototype on the first arm move: at
equal rtol as many evaluations as rkf78 and a six times smaller error, but 11 new stage times per
step against 9, so no fewer shape evaluations at equal error); Gustafsson's predictive step
control again (-3 % to +6 % evaluations across the examples, errors up to 40 % larger); shape
batches padded to whole vectors, the stage derivative inlined into the stepper, vector loads of
the stage state (no change in time). The one-arm dive's final error (1.3e-9 rad at rtol 1e-10)
comes from the first arm move: integrating that move alone at 1e-14 leaves 1.6e-10; the twisting
stage after it amplifies the move's error about sixfold.

On 2026-12-18, for motions nobody tuned (the benchmark set's dives at rtol 1e-11, the fastest of
runs in one process, A and B builds alternately; whole-body dives as formulas, the 14-segment
human with 10-12 coordinates on their own timings): the general path evaluates all of a step's
stage times at once, the moving composites posed by Rodrigues' formula on structures of arrays
(`detail/posed_bodies.hpp`: ~500 -> ~255 us per dive; random trees 1.6-2x faster), and it
replaces the fitted swung limbs wherever the common angle does not apply (the same cost per
evaluation and nothing to fit, 3 % faster); the stages' set-up poses the segments without their
velocities, sums about one point fixed for the dive and keeps each segment's pose and sums while
its angles stay (~255 -> ~195 us); the moves' profiles and the angles' sines through local
arrays, so that they vectorise (1.4 %); measured angles as one cubic between knots, the spans
between knots of a stage keeping the stage's bodies (the measured arm 52 -> 31 us, the sampled
human set ~600 -> ~330 us). Measured and not kept: exactly nine lanes for rkf78's nine new stage
times instead of twelve (2.6 % slower: the scalar remainder costs more than three idle lanes);
skipping identity offset rotations in the poses (no gain).

The machines differ: this one-arm dive took 47 us on 2026-12-12's machine and 79-87 us on
2026-12-16's with the same code, and on the latter a loop of dependent integer additions (one
cycle each) ran at 0.6 to 1.3 G iterations per second within one hour, so wall times there are
only comparable within one process and one run; instruction counts are comparable everywhere.

Tried and measured, not kept: Chebyshev interpolation of I^-1(t) and I^-1 A(t) per moving stage
(more segment sums to fit than the integration makes); Boost.Odeint's variable-order
Adams-Bashforth-Moulton (as many evaluations as rkf78 here, three times the time); Gustafsson's
PI step-size controller (no rejections, but more steps for a smaller error: no gain at rtol
1e-10); `-march=native` (5 % before the inertia terms were batched; 17 % and kept since
2026-12-17); SLEEF's scalar sine-cosine (Debian's libsleef 3.5: 38 ns at 1 ulp
against glibc's 28 ns here); Prince and Dormand's RK8(7)13M pair through odeint's generic stepper
(as many evaluations as rkf78 for the same error on the one-arm dive, 548 at rtol 1e-10 for
3.1e-10 rad against rkf78's 509 at 1e-11 for 2.6e-10 rad, and 11 new stage times per step
against 9); a more cautious step increase than odeint's (safety factor 0.8 instead of 0.9, fewer
rejections: 6 % fewer evaluations at rtol 1e-10 but more at 1e-12 and larger errors at 1e-8, the
same work-precision curve). Verner's 9(8) pair was not tried: its 16 stages fall on 15 distinct
times.
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build", help="the CMake build folder (default build)")
    ap.add_argument("--quick", action="store_true",
                    help="fewer repetitions: a quick check of the script, not numbers to publish")
    ap.add_argument("--no-simbody", action="store_true", help="skip the Simbody comparison")
    ap.add_argument("--out", default=str(ROOT / "docs" / "performance.md"))
    ap.add_argument("--image", default=str(ROOT / "docs" / "images" / "work_precision"))
    ap.add_argument("--raw", help="also write every measured number to this JSON file")
    ap.add_argument("--only-dive-set", action="store_true",
                    help=f"measure only the benchmark set and replace its section "
                         f"(\"{DIVE_SET_HEADING[3:]}\") in the page, leaving the rest as it is")
    args = ap.parse_args()
    build = Path(args.build)
    if not build.is_absolute():
        build = ROOT / build
    perf_set = build / "bench" / "salto_perf_set"
    dive_set_image = ROOT / "docs" / "images" / "dive_set"
    global DEFAULT_RTOL
    if (build / "apps" / "salto").exists():
        DEFAULT_RTOL = default_rtol(build / "apps" / "salto")
    if args.only_dive_set:
        if not perf_set.exists():
            sys.exit(f"performance.py: {perf_set} is missing: build it first")
        progress("the benchmark set (salto_perf_set)")
        section, dives = dive_set_section(perf_set, machine(build), args.quick, dive_set_image)
        page = Path(args.out).read_text()
        page = splice_section(page, DIVE_SET_HEADING, reflow(section),
                              "## Stages without moves in closed form")
        Path(args.out).write_text(page.rstrip() + "\n")
        if args.raw:
            Path(args.raw).write_text(json.dumps({"dive_set": dives}, indent=1))
        progress(f"wrote the benchmark set's section of {args.out} and {dive_set_image}.png/.svg")
        return
    salto = build / "apps" / "salto"
    salto_bench = build / "bench" / "salto_bench"
    simbody_bench = build / "bench" / "salto_simbody_bench"
    for b in (salto, salto_bench):
        if not b.exists():
            sys.exit(f"performance.py: {b} is missing: build first (make perf does)")

    info = machine(build)
    load_before = os.getloadavg()[0]
    names = integrators(salto)
    examples = sorted((ROOT / "examples").glob("*.yaml"))
    repeat = 5 if args.quick else 40

    progress(f"work-precision sweep: {len(examples)} examples x {names} x {len(RTOLS)} rtol")
    points = sweep(salto, examples, names, repeat)

    simbody = None
    if not args.no_simbody and simbody_bench.exists():
        progress("salto against Simbody (a few minutes)")
        # three examples, and a whole-body dive of the benchmark set (every limb on its own
        # timing; the random trees' linear moves Simbody cannot prescribe)
        files = [ROOT / "examples" / f for f in
                 ("default.yaml", "one_arm_1.5_somersaults_2_twists.yaml",
                  "human_pike_two_and_half.yaml")]
        perf_set = build / "bench" / "salto_perf_set"
        with tempfile.TemporaryDirectory() as tmp:
            if perf_set.exists():
                for seed in (1,):
                    files += [Path(line) for line in run(
                        [perf_set, "--kind", "human", "--seed", str(seed), "--humans", "2",
                         "--trees", "0", "--write", tmp]).split()]
            simbody = json.loads(run([simbody_bench, "--json", "--rounds",
                                      "3" if args.quick else "9"] + [str(f) for f in files]))

    plot(points, names, simbody, Path(args.image))

    progress("Google Benchmark: Simulate, RhsEvaluation")
    min_time = "0.05" if args.quick else None
    gb = google_benchmark(salto_bench, "Simulate/|RhsEvaluation", min_time or "0.2",
                          repetitions=2 if args.quick else 15)
    sims = [b for b in gb if b["name"].startswith("Simulate/")]
    rhs = [b for b in gb if b["name"].startswith("RhsEvaluation/")]
    segments = {p["example"]: (p["segments"], p["duration"]) for p in points}
    sim_rows = []
    for b in sims:
        example = b["name"].split("/")[1]
        seg, dur = segments.get(example, ("?", None))
        sim_rows.append([f"`{example}` ({dur:.2f} s)" if dur else f"`{example}`", seg,
                         fmt_us(b["cpu_time"]), fmt_us(b.get("fastest_cpu_time", b["cpu_time"])),
                         fmt_us(b["real_time"]),
                         fmt_n(b.get("rhs_evaluations")), f"{sci(b.get('error_rad'))} rad"])
    simulate_table = table(["dive (flight)", "segments", "CPU time per dive", "fastest",
                            "wall time",
                            "rhs evaluations", "error vs rtol 1e-14"], sim_rows)

    def ns(x):
        return f"{x / 1000:.2f} us" if x >= 1000 else f"{x:.0f} ns"
    rhs_table = table(["segments"] + [str(int(b["segments"])) for b in rhs],
                      [["one rhs evaluation during a move (CPU)"] + [ns(b["cpu_time"]) for b in rhs]])

    threads_runs = []
    if any(n.startswith("ScanThreads") for n in listed(salto_bench)):
        progress("Google Benchmark: ScanThreads, BatchThreads")
        threads_runs = google_benchmark(salto_bench, "ScanThreads|BatchThreads", min_time)
    design_runs = []
    if any(n.startswith("Design/") for n in listed(salto_bench)):
        progress("Google Benchmark: Design")
        design_runs = google_benchmark(salto_bench, "Design/", min_time)

    progress("closed form against integrating the stages without moves")
    closed_form_table = closed_form_section(salto, examples, "rkf78", repeat)

    wp_text, wp_summary, winners = work_precision_section(points, names)
    default_note = ""
    default_name = names[0] if names else None
    help_text = run([salto, "bench", "--help"])
    m = re.search(r"(\w+) \([^()]*, the default\)", help_text)
    if m:
        default_name = m.group(1)
    if winners.get(1e-10):
        best = winners[1e-10][0][1]
        default_note = (f" The default integrator is `{default_name}`"
                        + (", the cheapest at the default tolerance's accuracy."
                           if best == default_name else
                           f"; at 1e-10 rad `{best}` is cheaper on these dives."))

    simbody_table, ratios = simbody_section(simbody)
    simbody_summary = ""
    target_status = ""
    if ratios:
        simbody_summary = "Ratios against Simbody's fastest integrator: " + "; ".join(
            f"`{e}` at {t}: {r:.0f} times ({i})" for e, t, i, r in ratios) + "."
        worst = min(r for *_, r in ratios)
        target_status = (f": met on every dive and target measured here (the smallest ratio is "
                         f"{worst:.0f})" if worst >= 1000 else
                         f": not met on every dive measured here (the smallest ratio is {worst:.0f})")
    set_ratios = [r for e, _, _, r in ratios if re.fullmatch(r"human_\d+", e)] if ratios else []
    set_ratio_status = (
        f" on the set's whole-body dive `human_1` (here {min(set_ratios):.0f} to "
        f"{max(set_ratios):.0f} times over the two targets, "
        + ("met" if min(set_ratios) >= 2000 else "not met") + ")"
        if set_ratios else "")
    speed_status, human_status = "", ""
    humans = [(b["cpu_time"], b["name"].split("/")[1]) for b in sims
              if segments.get(b["name"].split("/")[1], (0,))[0] in (14, 15)]
    if humans:
        worst_us, worst_name = max(humans)
        human_status = (f" (here at most {fmt_us(worst_us)} of CPU, `{worst_name}`, over the "
                        f"{len(humans)} human examples: "
                        + ("met" if worst_us <= 150 else "not met on every one") + ")")
    progress("callgrind: instructions per dive")
    instructions_table, per_dive = instructions_section(
        salto, [(p.stem, str(p)) for p in examples])
    for b in sims:
        if b["name"].split("/")[1] == "one_arm_1.5_somersaults_2_twists":
            n = per_dive.get("one_arm_1.5_somersaults_2_twists")
            fastest = b.get("fastest_cpu_time", b["cpu_time"])
            speed_status = (f" (here {fmt_us(fastest)} of CPU per dive at the defaults in the "
                            f"fastest of the repetitions, at the machine's full speed, and "
                            f"{fmt_us(b['cpu_time'])} in their median"
                            + (f"; {n / 1e3:.0f} k instructions" if n else "") + ": "
                            + ("met" if fastest <= 30 else "not met") + ")")

    dive_set, dives = (f"{DIVE_SET_HEADING}\n\nNot measured: `{perf_set}` is not built.", [])
    if perf_set.exists():
        progress("the benchmark set (salto_perf_set)")
        dive_set, dives = dive_set_section(perf_set, info, args.quick, dive_set_image)

    load_after = os.getloadavg()[0]
    page = TEMPLATE.format(
        **info, default_rtol=f"{DEFAULT_RTOL:g}", load_before=f"{load_before:.1f}", load_after=f"{load_after:.1f}", repeat=repeat,
        work_precision=wp_text, wp_summary="; ".join(wp_summary) or "no integrator reached the targets",
        default_note=default_note, simulate_table=simulate_table, rhs_table=rhs_table,
        simbody_table=simbody_table, simbody_summary=simbody_summary,
        threads_table=threads_section(threads_runs), design_table=design_section(design_runs), target_status=target_status,
        set_ratio_status=set_ratio_status, speed_status=speed_status, human_status=human_status,
        closed_form_table=closed_form_table, instructions_table=instructions_table,
        dive_set=dive_set)
    Path(args.out).write_text(reflow(page).rstrip() + "\n")
    if args.raw:  # every measured number, for whoever wants to replot
        Path(args.raw).write_text(json.dumps(
            {"machine": info, "load": [load_before, load_after], "salto_bench": points,
             "simbody": simbody, "google_benchmark": gb + threads_runs, "dive_set": dives},
            indent=1))
    progress(f"wrote {args.out} and {args.image}.png/.svg")


if __name__ == "__main__":
    main()
