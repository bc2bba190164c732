#!/usr/bin/env python3
"""Measure how much the optimizer and instance specialization cut the work of shading.

For every standard shader (stdlib/*.sl) and every course-notes shader that
compiles (../shared/seed-shaders/*.sl, minus the ones EXPECTATIONS.tsv says
must be rejected), compile at -O0 and -O2 and run each on a 64x64 grid with
slrun, unspecialized (--no-specialize) and specialized.  Each run is repeated
5 times; the instruction count per point comes from slrun --stats and the
time is the median ns/point.  The result is written as a markdown table to
docs/optimizer-counts.md.

Usage: python3 bench/instruction_counts.py [--bin build/bin] [--out docs/optimizer-counts.md]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRID = ["-g", "64", "64"]
RUNS = 5
STATS = re.compile(r"([\d.]+) ns/point.*?([\d.]+) per point")

# Parameter values bound by the seed scenes (../shared/seed-scenes); every
# other shader runs with its defaults.  (label, file stem, slrun arguments).
SCENE_BINDINGS = {
    # bakepass.rib line 16: LightSource "ambientlight" 1 "intensity" [1]
    "ambientlight": [("ambientlight", ["--param", "intensity", "1"])],
    # bakepass.rib line 8: Option "user" "string pass" [""]; line 17:
    # Attribute "identifier" "name" ["card"]; line 18:
    # Surface "expensive" "Ka" [1] "Kd" [0] "Ks" [0]
    "expensive": [("expensive (bake pass off)",
                   ["--param", "Ka", "1", "--param", "Kd", "0", "--param", "Ks", "0",
                    "--option", "user:pass", "", "--attribute", "identifier:name", "card"])],
    # lightbinding.rib line 12: Surface "matte" "Ka" [0] "Kd" [1]
    "matte": [("matte", ["--param", "Ka", "0", "--param", "Kd", "1"])],
    # lightbinding.rib line 14: LightSource "spotlight" 1234 "intensity" [400]
    #   "from" [0 0 -20] "to" [0 0 0] "coneangle" [1.2]
    "spotlight": [("spotlight", ["--param", "intensity", "400", "--param", "from", "0", "0", "-20",
                                 "--param", "to", "0", "0", "0", "--param", "coneangle", "1.2"])],
    # Extra row (not a scene): plastic with the highlight switched off.
    "plastic": [("plastic", []), ("plastic (Ks=0)", ["--param", "Ks", "0"])],
}
CONFIGS = [("O0", False), ("O0", True), ("O2", False), ("O2", True)]


def describe(args):
    """Render slrun arguments as a compact 'name=value' list for the table."""
    out, i = [], 0
    while i < len(args):
        j = i + 2
        while j < len(args) and not args[j].startswith("--"):
            j += 1
        name, vals = args[i + 1], args[i + 2:j]
        out.append("%s=%s" % (name, " ".join(vals) if vals != [""] else '""'))
        i = j
    return ", ".join(out) or "defaults"


def message(text):
    """The first error line of a tool's stderr (else its last line), fit for a table cell."""
    lines = [l.strip() for l in text.splitlines() if l.strip()]
    errors = [l for l in lines if "error" in l.lower()]
    return (errors or lines or ["no output"])[0 if errors else -1].replace("|", "\\|")[:120]


def measure(slrun, slo, args):
    """Run every config RUNS times, interleaved so that bursts of machine noise hit all alike.

    Returns {config: (per-point instructions, median ns/point)} or {config: error string}.
    """
    result, times = {}, {c: [] for c in CONFIGS}
    for _ in range(RUNS):
        for level, spec in CONFIGS:
            if isinstance(result.get((level, spec)), str):
                continue
            cmd = [slrun, "--stats"] + GRID + list(args) + ([] if spec else ["--no-specialize"]) + [slo[level]]
            p = subprocess.run(cmd, capture_output=True, text=True)
            m = STATS.search(p.stderr)
            if p.returncode != 0 or not m:
                result[(level, spec)] = "error (exit %d): %s" % (p.returncode, message(p.stderr))
                continue
            times[(level, spec)].append(float(m.group(1)))
            result[(level, spec)] = float(m.group(2))
    return {c: r if isinstance(r, str) else (r, statistics.median(times[c])) for c, r in result.items()}


def shaders(seed_dir):
    """Yield (stem, source path, include dirs) for every shader to measure; also return skipped ones."""
    expect = {}
    with open(os.path.join(seed_dir, "EXPECTATIONS.tsv")) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                name, what = line.split("\t")[:2]
                expect[name] = what
    found, skipped = [], []
    std = os.path.join(ROOT, "stdlib")
    for f in sorted(os.listdir(std)):
        if f.endswith(".sl"):
            found.append((f[:-3], os.path.join(std, f), []))
    for f in sorted(os.listdir(seed_dir)):
        if f.endswith(".sl"):
            if expect.get(f) == "error":
                skipped.append((f, "expected to fail (EXPECTATIONS.tsv)"))
            else:
                found.append((f[:-3], os.path.join(seed_dir, f), ["-I", seed_dir]))
    return found, skipped


def pct(a, b):
    return "%.0f%%" % (100 * (1 - a / b)) if b else "n/a"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"), help="folder holding slc and slrun")
    ap.add_argument("--seed", default=os.path.join(ROOT, "..", "shared", "seed-shaders"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "optimizer-counts.md"))
    opt = ap.parse_args()
    slc, slrun = os.path.join(opt.bin, "slc"), os.path.join(opt.bin, "slrun")

    found, skipped = shaders(os.path.abspath(opt.seed))
    rows, goals = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for n, (stem, src, inc) in enumerate(found):
            slo = {}
            for level in ("O0", "O2"):
                slo[level] = os.path.join(tmp, "%d-%s-%s.slo" % (n, stem, level))
                p = subprocess.run([slc, "-" + level, "-o", slo[level], src] + inc, capture_output=True, text=True)
                if p.returncode != 0:
                    slo = None
                    skipped.append((os.path.basename(src), "does not compile: " + message(p.stderr)))
                    break
            if slo is None:
                continue
            for label, args in SCENE_BINDINGS.get(stem, [(stem, [])]):
                print("measuring", label, file=sys.stderr)
                r = measure(slrun, slo, args)
                cell = lambda k, i: r[k][i] if isinstance(r[k], str) else ("%.2f" % r[k][i] if i == 0 else "%.0f" % r[k][i])
                cut = lambda lv: "error" if any(isinstance(r[(lv, s)], str) for s in (False, True)) \
                    else pct(r[(lv, True)][0], r[(lv, False)][0])
                rows.append([label, describe(args)] + [cell(k, 0) for k in CONFIGS] +
                            [cell(("O0", False), 1), cell(("O2", False), 1), cell(("O2", True), 1),
                             cut("O2"), cut("O0")])
                if label in ("expensive (bake pass off)", "plastic (Ks=0)"):
                    goals.append((label, rows[-1]))

    cpu = subprocess.run("lscpu | grep 'Model name'", shell=True, capture_output=True, text=True).stdout
    cpu = cpu.split(":", 1)[-1].strip() or "unknown CPU"
    ncpu = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    head = ["shader", "params", "-O0", "-O0 spec", "-O2", "-O2 spec",
            "ns/pt -O0", "ns/pt -O2", "ns/pt -O2 spec", "spec cut -O2", "spec cut -O0"]
    doc = [
        "# Optimizer and specialization instruction counts",
        "",
        "Generated by `python3 bench/instruction_counts.py`; do not edit the numbers by hand,",
        "rerun the script instead.",
        "",
        "Each shader is compiled with `slc -O0` and `slc -O2` and run by `slrun --stats` on a",
        "64x64 grid (4096 points, single thread), once as compiled (`--no-specialize`) and once",
        "specialized (slrun folds the constant parameter values and the `--option` values into the",
        "instance before running).",
        "The ns/pt columns are the median of %d runs; the -O0 and -O2 timings are unspecialized." % RUNS,
        "Machine: %s, %s CPUs (`nproc`). It is a noisy 2-core Xeon, so treat" % (cpu, ncpu),
        "the timings as rough (the four ways of running a shader are interleaved, so noise hits them",
        "alike); the instruction counts do not depend on the machine. They are slrun's \"per point\"",
        "figure: point-instructions executed over the grid divided by the number of points.",
        "Spec cut is 1 - specialized/unspecialized instructions per point at that level.",
        "Parameters are the defaults except where a seed scene (`../shared/seed-scenes/*.rib`)",
        "binds the shader, plus one extra row for plastic with Ks = 0.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "|".join("---" if i < 2 else "---:" for i in range(len(head))) + "|",
    ]
    doc += ["| " + " | ".join(r) + " |" for r in rows]
    doc.append("")
    for label, r in goals:
        doc.append("- `%s`: specialization cuts the instructions per point by %s at -O2 (%s to %s) "
                   "and by %s at -O0 (%s to %s)." % (label, r[9], r[4], r[5], r[10], r[2], r[3]))
    if skipped:
        doc += ["", "Not measured:", ""] + ["- `%s`: %s" % s for s in skipped]
    with open(opt.out, "w") as f:
        f.write("\n".join(doc) + "\n")
    print("wrote", opt.out, file=sys.stderr)


if __name__ == "__main__":
    main()
