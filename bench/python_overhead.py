#!/usr/bin/env python3
"""What shading from Python costs over the C++ API: the course notes'
velvet on a flat batch of 1,000,000 points under one distant light, timed
through the `sheen` module and through sheen_batch_bench's
BM_VelvetBatchInPlace (the same steps in C++: instance, specialization, the
globals bound as views, Ci bound in place, the light, the run), alternating, ROUNDS times each. Prints the medians and the
ratio (docs/benchmarks.md, "Python overhead").

    PYTHONPATH=build/python python3 bench/python_overhead.py build [--points N] [--rounds R]
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import sheen


def plane_inputs(n):
    """bench_batch.cpp's inputs: P (and I) on a sqrt(n)-wide patch at z = 1, N = (0, 0, -1)."""
    side = int(np.ceil(np.sqrt(n)))
    i = np.arange(n)
    P = np.stack([(i % side) / side, (i // side) / side, np.ones(n)], axis=1).astype(np.float32)
    N = np.tile(np.float32([0, 0, -1]), (n, 1))
    return {"P": P, "I": P, "N": N, "Ng": N}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build")
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    slo = os.path.join(args.build, "bench", "shaders")
    velvet = sheen.load(os.path.join(slo, "velvet.slo"))
    light = sheen.Light(sheen.load(os.path.join(slo, "distantlight.slo")), {"to": (0.3, 0.2, 1)})
    inputs = plane_inputs(args.points)
    bench = os.path.join(args.build, "bin", "sheen_batch_bench")
    py, cpp = [], []
    for _ in range(args.rounds):
        start = time.perf_counter()
        out = velvet.shade(args.points, lights=[light], **inputs)
        py.append(time.perf_counter() - start)
        assert out["Ci"].shape == (args.points, 3)
        run = subprocess.run([bench, f"--points={args.points}", "--benchmark_format=json",
                              "--benchmark_filter=^BM_VelvetBatchInPlace/",
                              "--benchmark_min_time=2"], check=True, capture_output=True, text=True)
        cpp.append(json.loads(run.stdout)["benchmarks"][0]["real_time"] / 1e3)  # ms to s
    p, c = statistics.median(py), statistics.median(cpp)
    print(f"velvet, {args.points} points, one distant light; medians of {args.rounds}")
    print(f"  Python: {p * 1e3:.1f} ms   C++: {c * 1e3:.1f} ms   ratio {p / c:.3f}")


if __name__ == "__main__":
    main()
