#!/usr/bin/python3
"""specshade.dask.convert on a LocalCluster of 1 and then 2 worker processes (issue 13).

Makes an archive of float32 spectra under DIR (a Zarr group of --cubes arrays of --size x
--size pixels x 81 bands, 380-780 nm at 5 nm, chunks (--chunk, --chunk, 81), zarr's default
Blosc-LZ4 compressor; 7 cubes of 1024 x 1024 by default: 2.38 GB of spectra), converts it to
XYZ with a distributed.LocalCluster(n_workers=N, threads_per_worker=1, processes=True) for
N = 1 and N = 2, and prints for each the wall time of the conversion (cluster already started
and warmed up), the throughput in GB/s of input spectra and the speed-up of 2 workers over 1
(goal: >= 1.6 x on 2 cores). Each output is checked against the in-process
specshade.spectra_to_XYZ of the same cubes with np.array_equal. The archive and the outputs
are deleted at the end (--keep keeps them).

    PYTHONPATH=build/python /usr/bin/python3 bench/dask_convert_bench.py /tmp/specshade-bench

The CPU time of the workers and of this process (client and scheduler) is printed beside the
wall time. The scheduler costs ~4 ms of CPU per task (distributed 2022.12) on the same 2 cores
as the workers, against ~190 ms of work in a task of 512 x 512 pixels (the default) and ~47 ms
in one of 256 x 256 (--chunk 256), where it shows in the speed-up; and when other processes
hold a core, 2 workers cannot halve the wall time.

The spectra are random mixtures of the 24 ColorChecker reflectances, so that they look like
reflectances (smooth, in [0, 1]) and do not compress to nothing. The machine's load average is
printed before each run: other processes on the 2 cores slow the 2-worker run most.
"""

import argparse
import importlib
import os
import shutil
import sys
import time
import warnings

import numpy as np

import distributed
import zarr

import specshade
import specshade.dask

WAVELENGTHS = np.arange(380.0, 781.0, 5.0)  # 81 bands


def load():
    return "load average " + " ".join(f"{v:.2f}" for v in os.getloadavg())


def make_archive(path, cubes, size, chunk, seed=13):
    """The archive: cube0, cube1, ... (size, size, 81) float32 in chunks (chunk, chunk, 81),
    written by strips of 256 rows."""
    w, R, _ = specshade.dataset("colorchecker")
    basis = np.stack([np.interp(WAVELENGTHS, w, r) for r in R]).astype(np.float32)  # (24, 81)
    rng = np.random.default_rng(seed)
    group = zarr.open_group(path, mode="w")
    group.attrs[specshade.dask.WAVELENGTHS_ATTR] = WAVELENGTHS.tolist()
    for c in range(cubes):
        array = group.create(f"cube{c}", shape=(size, size, WAVELENGTHS.size),
                             chunks=(chunk, chunk, WAVELENGTHS.size), dtype=np.float32)
        for y in range(0, size, 256):
            rows = min(256, size - y)
            weights = rng.dirichlet(np.full(24, 0.3), size=(rows, size)).astype(np.float32)
            array[y:y + rows] = weights @ basis
    return group


def convert_with_workers(archive, out, workers):
    """(wall seconds, CPU seconds of the workers, CPU seconds of this process (client and
    scheduler), chunks) of one conversion on a fresh LocalCluster of `workers` processes."""
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        client.run(importlib.import_module, "specshade.dask")  # imports out of the timing
        workers_cpu = sum(client.run(time.process_time).values())
        start, cpu = time.perf_counter(), time.process_time()
        written = specshade.dask.convert(archive, out, scheduler=client, quiet=True)
        seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
        workers_cpu = sum(client.run(time.process_time).values()) - workers_cpu
    return seconds, workers_cpu, cpu, sum(len(keys) for keys in written.values())


def main():
    # The scheduler's HTTP server falls back to a free port when 8787 is taken; no need to say so.
    warnings.filterwarnings("ignore", message="Port 8787 is already in use")
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("directory", help="where to make the archive (deleted afterwards unless --keep)")
    parser.add_argument("--cubes", type=int, default=7)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--chunk", type=int, default=512,
                        help="the archive's chunks (and so the conversion's tasks and output chunks) are "
                             "CHUNK x CHUNK pixels (default 512: 85 MB of spectra a task)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs of each worker count, alternated (1, 2, 1, 2, ...); the fastest of each is kept")
    parser.add_argument("--keep", action="store_true")
    args = parser.parse_args()

    created = not os.path.exists(args.directory)
    os.makedirs(args.directory, exist_ok=True)
    archive = os.path.join(args.directory, "archive.zarr")
    outputs = []
    try:
        print(f"making {archive} ({load()})", flush=True)
        start = time.perf_counter()
        group = make_archive(archive, args.cubes, args.size, args.chunk)
        names = sorted(name for name, _ in group.arrays())
        input_bytes = sum(group[name].nbytes for name in names)
        stored = sum(group[name].nbytes_stored for name in names)
        print(f"  {len(names)} cubes of {args.size} x {args.size} x {WAVELENGTHS.size} float32 in chunks of "
              f"{args.chunk} x {args.chunk} pixels: "
              f"{input_bytes / 1e9:.2f} GB of spectra ({stored / 1e9:.2f} GB stored) in "
              f"{time.perf_counter() - start:.1f} s", flush=True)

        # The in-process reference (one thread), also a baseline.
        start = time.perf_counter()
        reference = {name: specshade.spectra_to_XYZ(group[name][...], WAVELENGTHS) for name in names}
        print(f"in-process reference (read + spectra_to_XYZ, one thread): {time.perf_counter() - start:.2f} s",
              flush=True)

        seconds = {1: [], 2: []}
        for _ in range(args.repeat):
            for workers in (1, 2):
                out = os.path.join(args.directory, f"xyz-{workers}-workers.zarr")
                if out not in outputs:
                    outputs.append(out)
                shutil.rmtree(out, ignore_errors=True)
                print(f"{workers} worker process{'es' if workers > 1 else ''} ({load()})", flush=True)
                wall, workers_cpu, own_cpu, chunks = convert_with_workers(archive, out, workers)
                seconds[workers].append(wall)
                result = zarr.open_group(out, mode="r")
                equal = all(np.array_equal(result[name][...], reference[name]) for name in names)
                print(f"  {chunks} chunks in {wall:.2f} s: {input_bytes / 1e9 / wall:.3f} GB/s of input; "
                      f"CPU {workers_cpu:.2f} s in the workers, {own_cpu:.2f} s in the client and scheduler; "
                      f"equal to in-process: {equal}", flush=True)
                if not equal:
                    sys.exit("the result differs from the in-process specshade.spectra_to_XYZ")
        best = {workers: min(times) for workers, times in seconds.items()}
        print(f"fastest: 1 worker {best[1]:.2f} s ({input_bytes / 1e9 / best[1]:.3f} GB/s), 2 workers {best[2]:.2f} s "
              f"({input_bytes / 1e9 / best[2]:.3f} GB/s); speed-up, 2 workers over 1: {best[1] / best[2]:.2f} x "
              f"(goal >= 1.6 x)")
    finally:
        if not args.keep:
            for path in [archive] + outputs:
                shutil.rmtree(path, ignore_errors=True)
            if created:
                os.rmdir(args.directory)


if __name__ == "__main__":  # the workers are spawned processes, which import this file again
    main()
