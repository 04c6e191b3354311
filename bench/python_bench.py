#!/usr/bin/python3
"""In-process Python against C++: specshade.spectra_to_XYZ on an image, and per call (issue 13).

1. Throughput on a (1024, 1024, 81) float32 array (380-780 nm at 5 nm, uniform random
   reflectances; the module's defaults: D65, CIE 1931 2°, ASTM E308 on 360-780 nm at 5 nm):
   the median of --runs calls, against the C++ benchmark BM_PackedFloat32Image
   (bench/tristimulus_bench.cpp: the same library call, XYZ_from_packed, on the same data
   layout, grid and weights, one thread) run by this script just before, in --rounds rounds.
   Goal: Python >= 0.8 x C++.
2. Per-call time of one 81-band spectrum (float64 and float32), the median of --calls calls
   each timed alone with perf_counter_ns (whose own cost, ~0.05 µs, is included). Goal: <= 5 µs.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py --bench build/bench/specshade_bench

The machine's load average is printed first: other processes on its cores slow both sides,
and on a loaded machine the CPU-time ratio (time on the core, not time waiting for one) is the
one to read.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import specshade

PIXELS = 1024 * 1024
BANDS = 81


def cpp_seconds(bench, runs):
    """Median wall-clock and CPU seconds of one BM_PackedFloat32Image conversion over runs
    repetitions (each the mean of its iterations)."""
    out = json.loads(subprocess.run([bench, "--benchmark_filter=^BM_PackedFloat32Image/",
                                     f"--benchmark_repetitions={runs}", "--benchmark_format=json",
                                     "--benchmark_min_time=0.5"],
                                    check=True, capture_output=True, text=True).stdout)
    runs = [b for b in out["benchmarks"] if b.get("run_type") == "iteration"]
    if not runs:
        sys.exit(f"{bench}: no BM_PackedFloat32Image result")
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[runs[0]["time_unit"]]
    return (statistics.median(b["real_time"] for b in runs) * unit,
            statistics.median(b["cpu_time"] for b in runs) * unit)


def python_seconds(values, wavelengths, runs):
    """Median wall-clock and CPU seconds of one call (the conversion runs on the calling
    thread, without the GIL, so the thread's CPU time is the conversion's)."""
    specshade.spectra_to_XYZ(values, wavelengths)  # builds and caches the weights
    wall, cpu = [], []
    for _ in range(runs):
        t0, c0 = time.perf_counter(), time.thread_time()
        XYZ = specshade.spectra_to_XYZ(values, wavelengths)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
    assert XYZ.shape == (1024, 1024, 3)
    return statistics.median(wall), statistics.median(cpu)


def per_call_us(spectrum, wavelengths, calls):
    f = specshade.spectra_to_XYZ
    for _ in range(1000):
        f(spectrum, wavelengths)
    clock = time.perf_counter_ns
    times = []
    for _ in range(calls):
        t0 = clock()
        f(spectrum, wavelengths)
        times.append(clock() - t0)
    return statistics.median(times) / 1e3


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bench", default=os.environ.get("SPECSHADE_BENCH", "build/bench/specshade_bench"),
                        help="the Google Benchmark program (default: build/bench/specshade_bench)")
    parser.add_argument("--runs", type=int, default=5, help="runs of each side in a round (default 5)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of C++ then Python (default 3)")
    parser.add_argument("--calls", type=int, default=20000, help="single-spectrum calls timed (default 20000)")
    args = parser.parse_args()

    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} cores; "
          f"specshade from {os.path.dirname(specshade.__file__)}")
    wavelengths = np.arange(380.0, 781.0, 5.0)
    assert wavelengths.size == BANDS
    values = np.random.default_rng(42).random((1024, 1024, BANDS), dtype=np.float32)

    # Rounds of C++ then Python, each side --runs times: the machine's load changes over a
    # minute, so each round's ratio compares runs made seconds apart; the ratio reported is
    # the median of the rounds'.
    rounds = []
    for _ in range(args.rounds):
        rounds.append((cpp_seconds(args.bench, args.runs), python_seconds(values, wavelengths, args.runs)))

    def rate(seconds):
        return f"{seconds * 1e3:7.1f} ms {PIXELS / seconds / 1e6:6.2f} M spectra/s"

    print(f"(1024, 1024, {BANDS}) float32, D65, CIE 1931 2°, ASTM E308 360-780 nm at 5 nm, one thread; "
          f"medians of {args.runs} runs a side in each of {args.rounds} rounds:")
    print(f"  {'':40s} {'wall clock':>29s}   {'CPU time':>29s}")
    for k, (cpp, python) in enumerate(rounds, 1):
        print(f"  {f'round {k}: C++ XYZ_from_packed':40s} {rate(cpp[0])}   {rate(cpp[1])}")
        print(f"  {f'round {k}: Python spectra_to_XYZ':40s} {rate(python[0])}   {rate(python[1])}")
    for what, i in (("wall clock", 0), ("CPU time", 1)):
        ratios = [cpp[i] / python[i] for cpp, python in rounds]
        ratio = statistics.median(ratios)
        print(f"  Python / C++ throughput by {what}: {ratio:.3f} (rounds: {', '.join(f'{r:.3f}' for r in ratios)}; "
              f"goal >= 0.8): {'met' if ratio >= 0.8 else 'NOT met'}")

    spectrum = values[0, 0].astype(np.float64)
    us64 = per_call_us(spectrum, wavelengths, args.calls)
    us32 = per_call_us(values[0, 0].copy(), wavelengths, args.calls)
    print(f"one {BANDS}-band spectrum, median of {args.calls} calls: float64 {us64:.2f} µs, float32 {us32:.2f} µs "
          f"(goal <= 5 µs): {'met' if max(us64, us32) <= 5.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
