#!/usr/bin/python3
"""The exact / RGB shading ratio of `specshade bench --sections scaling`, quiet and with a
competing CPU-bound process (`yes > /dev/null`, one per core asked for), side by side.

    bench/ratio_under_load.py build/cli/specshade [--repeats 5] [--competitors 1] [--width 256 --height 160]

Prints, per thread count and number of lights, the median exact / RGB ratio of the wall time
and of the CPU time (within each interleaved round, then the median over the rounds) in both
runs and how far the loaded ratio is from the quiet one (issue 15: within 10 %).
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile


def scaling_ratios(cli, args, out_json):
    subprocess.run([cli, "bench", "--sections", "scaling", "--repeats", str(args.repeats), "--width", str(args.width),
                    "--height", str(args.height), "--json", out_json], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    with open(out_json) as f:
        rows = json.load(f)["scaling"]
    ratios = {}
    for r in rows:
        if r["path"] == "exact" and r["width"] == args.width:
            ratios[(r["threads"], r["lights"])] = (r["exact_over_rgb"]["median"], r["exact_over_rgb_cpu"]["median"])
    return ratios


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli", help="the specshade program")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--competitors", type=int, default=1, help="CPU-bound processes running in the loaded run")
    parser.add_argument("--width", type=int, default=256)
    parser.add_argument("--height", type=int, default=160)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        quiet = scaling_ratios(args.cli, args, os.path.join(tmp, "quiet.json"))
        competitors = [subprocess.Popen(["yes"], stdout=subprocess.DEVNULL) for _ in range(args.competitors)]
        try:
            loaded = scaling_ratios(args.cli, args, os.path.join(tmp, "loaded.json"))
        finally:
            for p in competitors:
                p.send_signal(signal.SIGTERM)
                p.wait()
    print(f"exact / RGB shading time, median of {args.repeats} interleaved rounds, {args.width} x {args.height}; "
          f"loaded: {args.competitors} x `yes` running")
    print(f"{'threads':>7} {'lights':>6} {'wall quiet':>10} {'loaded':>8} {'change':>8} {'CPU quiet':>10} {'loaded':>8} {'change':>8}")
    worst = 0.0
    for key in sorted(quiet):
        (wq, cq), (wl, cl) = quiet[key], loaded[key]
        dw, dc = wl / wq - 1, cl / cq - 1
        worst = max(worst, abs(dc))
        print(f"{key[0]:>7} {key[1]:>6} {wq:>10.3f} {wl:>8.3f} {dw:>+8.1%} {cq:>10.3f} {cl:>8.3f} {dc:>+8.1%}")
    print(f"largest change of the CPU-time ratio: {worst:.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
