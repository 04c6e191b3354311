"""Tests of specshade.dask (python/specshade/dask.py): Dask arrays and the archive converter, on
Dask's threaded scheduler and on a real distributed.LocalCluster of two worker processes, with
real Zarr stores. Run by CTest as part of python_tests.

Every result is compared with the in-process specshade.spectra_to_XYZ with np.array_equal: the
blocks are computed by the same library on the same spectra, so nothing may differ by a bit.
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import cloudpickle
import dask
import dask.array as da
import distributed
import numpy as np
import pytest
import zarr

import specshade
import specshade.dask as sdask

# Functions of this module sent to the workers (client.run) travel by value: the workers
# cannot import the test module.
cloudpickle.register_pickle_by_value(sys.modules[__name__])

H, W = 48, 64  # the test image: 48 x 64 pixels of 36 bands, 442 kB of float32


@pytest.fixture(scope="module")
def spectra():
    """(wavelengths, image float32 (H, W, bands)): the ColorChecker's spectra tiled into an image,
    each pixel scaled by its own factor so that every pixel (and chunk) differs."""
    wavelengths, values, _ = specshade.dataset("colorchecker")
    tiled = np.tile(values, (H * W // len(values), 1)).reshape(H, W, -1)
    scale = np.random.default_rng(13).uniform(0.5, 1.0, size=(H, W, 1))
    return wavelengths, (tiled * scale).astype(np.float32)


@pytest.fixture(scope="module")
def reference(spectra):
    wavelengths, image = spectra
    return specshade.spectra_to_XYZ(image, wavelengths)


@pytest.fixture(scope="module")
def zarr_input(spectra, tmp_path_factory):
    """A Zarr array store of the image, chunked (16, 16, 12) (the band axis split in three), with
    its wavelengths in attrs["wavelengths_nm"]."""
    wavelengths, image = spectra
    path = str(tmp_path_factory.mktemp("input") / "image.zarr")
    array = zarr.open_array(path, mode="w", shape=image.shape, chunks=(16, 16, 12), dtype=np.float32)
    array[...] = image
    array.attrs[sdask.WAVELENGTHS_ATTR] = wavelengths.tolist()
    return path


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                       dashboard_address=None)
    client = distributed.Client(cluster, set_as_default=False)  # other tests keep the local schedulers
    yield client
    client.close()
    cluster.close()


def chunk_files(store):
    """The chunk keys present (not the metadata, not zarr's temporary files)."""
    return sorted(e for e in os.listdir(store) if not e.startswith(".") and not e.endswith(".partial"))


def partial_files(store):
    return [e for e in os.listdir(store) if e.endswith(".partial")]


def all_keys(chunk_rows, chunk_cols):
    return sorted(f"{i}.{j}.0" for i in range(-(-H // chunk_rows)) for j in range(-(-W // chunk_cols)))


# ---- Dask arrays ---------------------------------------------------------------------------

def test_dask_array_equals_in_process_on_threads(spectra, reference):
    wavelengths, image = spectra
    XYZ = sdask.spectra_to_XYZ(da.from_array(image, chunks=(16, 24, -1)), wavelengths)
    assert XYZ.shape == (H, W, 3) and XYZ.dtype == np.float64
    assert XYZ.chunks == ((16, 16, 16), (24, 24, 16), (3,))
    assert np.array_equal(XYZ.compute(scheduler="threads"), reference)
    # A band axis in several chunks is rechunked into one; the result is the same.
    split = da.from_array(image, chunks=(20, 20, 10))
    XYZ = sdask.spectra_to_XYZ(split, wavelengths)
    assert split.numblocks[-1] == 4 and XYZ.numblocks == (3, 4, 1)
    assert np.array_equal(XYZ.compute(scheduler="threads"), reference)
    # The settings reach the library: other ones give their own in-process result.
    settings = dict(illuminant="A", observer="cie1964-10", method="integration", interval=10, range_nm=(380, 780))
    other = sdask.spectra_to_XYZ(split, wavelengths, **settings)
    # Computed in one graph with the default settings' result: distinct keys, distinct results.
    default, other = dask.compute(XYZ, other, scheduler="threads")
    assert np.array_equal(default, reference)
    assert np.array_equal(other, specshade.spectra_to_XYZ(image, wavelengths, **settings))
    assert not np.allclose(other, reference, atol=0.1)


def test_XYZ_to_RGB_over_dask(reference):
    XYZ = da.from_array(reference, chunks=(10, 30, 1))  # components split too: rechunked
    RGB = sdask.XYZ_to_RGB(XYZ, "rec2020", illuminant_white=(0.3457, 0.3585), adaptation="cat02")
    assert RGB.numblocks == (5, 3, 1)
    assert np.array_equal(RGB.compute(scheduler="threads"),
                          specshade.XYZ_to_RGB(reference, "rec2020", illuminant_white=(0.3457, 0.3585),
                                               adaptation="cat02"))


@pytest.mark.parametrize("call, message", [
    (lambda w, a: sdask.spectra_to_XYZ(a, w, illuminant="D56"), "did you mean"),
    (lambda w, a: sdask.spectra_to_XYZ(a, w[:-1]), "expected 36 numbers"),
    (lambda w, a: sdask.spectra_to_XYZ(a, w[::-1]), "strictly increasing"),
    (lambda w, a: sdask.spectra_to_XYZ(a.astype(np.int32), w), "float32 or float64"),
    (lambda w, a: sdask.XYZ_to_RGB(a, "srgb"), "3 values on the last axis"),
    (lambda w, a: sdask.XYZ_to_RGB(a[..., :3], "srgbx"), "space"),
])
def test_dask_array_errors_are_raised_before_computing(spectra, call, message):
    wavelengths, image = spectra
    with pytest.raises(ValueError, match=message):
        call(wavelengths, da.from_array(image, chunks=(16, 16, -1)))


def test_dask_array_on_a_local_cluster_equals_in_process(client, spectra, reference):
    wavelengths, image = spectra
    XYZ = sdask.spectra_to_XYZ(da.from_array(image, chunks=(8, 32, -1)), wavelengths)
    assert np.array_equal(client.compute(XYZ).result(), reference)
    # The blocks were computed by the worker processes, which loaded the compiled module.
    loaded = client.run(lambda: (os.getpid(), "specshade._specshade" in sys.modules))
    assert len(loaded) == 2 and all(ok and pid != os.getpid() for pid, ok in loaded.values())


# ---- convert -------------------------------------------------------------------------------

def test_convert_zarr_equals_in_process(zarr_input, reference, tmp_path):
    out = str(tmp_path / "xyz.zarr")
    written = sdask.convert(zarr_input, out, chunks=(16, 32), quiet=True)
    assert written == {"": all_keys(16, 32)}
    XYZ = zarr.open_array(out, mode="r")
    assert XYZ.shape == (H, W, 3) and XYZ.chunks == (16, 32, 3) and XYZ.dtype == np.float64
    assert np.array_equal(XYZ[...], reference)
    record = XYZ.attrs[sdask.SETTINGS_ATTR]
    assert record["quantity"] == "XYZ" and record["illuminant"] == "D65" and record["observer"] == "cie1931-2"
    assert record["source_shape"] == [H, W, 36] and record["chunks"] == [16, 32] and "Y = 100" in record["units"]
    # Linear RGB: XYZ_to_RGB of the same XYZ; the input's own chunks (16, 16) by default.
    rgb = str(tmp_path / "rgb.zarr")
    assert sdask.convert(zarr_input, rgb, output="rgb", space="display-p3", quiet=True) == {"": all_keys(16, 16)}
    assert np.array_equal(zarr.open_array(rgb, mode="r")[...], specshade.XYZ_to_RGB(reference, "display-p3"))


def test_convert_a_group_names_the_arrays(spectra, tmp_path):
    # A group: one output array per input array, the wavelengths on the group.
    wavelengths, image = spectra
    group = zarr.open_group(str(tmp_path / "in.zarr"), mode="w")
    group.attrs[sdask.WAVELENGTHS_ATTR] = wavelengths.tolist()
    group.array("left", image[:, :20], chunks=(24, 20, 36))
    group.array("right", image[:, 20:].astype(np.float64), chunks=(24, 44, 36))
    out = str(tmp_path / "out.zarr")
    assert sdask.convert(str(tmp_path / "in.zarr"), out, illuminant="F11", quiet=True) == \
        {"left": ["0.0.0", "1.0.0"], "right": ["0.0.0", "1.0.0"]}
    result = zarr.open_group(out, mode="r")
    assert np.array_equal(result["left"][...], specshade.spectra_to_XYZ(image[:, :20], wavelengths, "F11"))
    assert np.array_equal(result["right"][...], specshade.spectra_to_XYZ(image[:, 20:].astype(np.float64),
                                                                           wavelengths, "F11"))


def test_convert_on_a_local_cluster_and_by_the_command_line(client, zarr_input, reference, tmp_path):
    out = str(tmp_path / "cluster.zarr")
    assert sdask.convert(zarr_input, out, scheduler=client, chunks=(8, 16), quiet=True) == {"": all_keys(8, 16)}
    assert np.array_equal(zarr.open_array(out, mode="r")[...], reference)
    # The command line, connecting to the same cluster by its address.
    out = str(tmp_path / "cli.zarr")
    run = subprocess.run([sys.executable, "-m", "specshade.dask", "convert", zarr_input, out, "--scheduler",
                          client.scheduler.address, "--chunk", "24,32", "--illuminant", "D50"],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert "4 chunks to compute" in run.stderr and "4/4 tasks" in run.stderr
    XYZ = zarr.open_array(out, mode="r")
    assert XYZ.chunks == (24, 32, 3)
    assert np.array_equal(XYZ[...], specshade.spectra_to_XYZ(zarr.open_array(zarr_input)[...],
                                                             zarr.open_array(zarr_input).attrs["wavelengths_nm"],
                                                             illuminant="D50"))


def test_rerun_after_deleting_chunks_computes_only_those(zarr_input, reference, tmp_path):
    out = str(tmp_path / "xyz.zarr")
    sdask.convert(zarr_input, out, chunks=(8, 16), quiet=True)
    before = {k: os.stat(os.path.join(out, k)) for k in chunk_files(out)}
    deleted = ["0.3.0", "2.1.0", "5.0.0"]
    for key in deleted:
        os.remove(os.path.join(out, key))
    # What a process killed in the middle of zarr's write leaves: a temporary file, never the key.
    with open(os.path.join(out, "1.1.0.0123456789abcdef.partial"), "wb") as f:
        f.write(b"\0" * 10)
    assert sdask.convert(zarr_input, out, chunks=(8, 16), quiet=True) == {"": deleted}
    after = {k: os.stat(os.path.join(out, k)) for k in chunk_files(out)}
    assert sorted(after) == all_keys(8, 16) and not partial_files(out)
    for key, st in before.items():  # the others were not rewritten: same file, same time
        if key not in deleted:
            assert (after[key].st_ino, after[key].st_mtime_ns) == (st.st_ino, st.st_mtime_ns), key
    assert np.array_equal(zarr.open_array(out, mode="r")[...], reference)
    # Complete: a third run computes nothing.
    assert sdask.convert(zarr_input, out, chunks=(8, 16), quiet=True) == {"": []}


# The command line run in a child process whose library call is slowed down (50 ms a block),
# so that it can be killed with some chunks written and others not.
SLOW_CONVERT = """
import sys, time, specshade, specshade.dask
original = specshade.spectra_to_XYZ
def slow(*args, **kwargs):
    time.sleep(0.05)
    return original(*args, **kwargs)
specshade.spectra_to_XYZ = slow
sys.exit(specshade.dask.main(sys.argv[1:]))
"""


def test_rerun_after_killing_the_process_computes_only_the_missing_chunks(zarr_input, reference, tmp_path):
    out = str(tmp_path / "xyz.zarr")
    args = ["convert", zarr_input, out, "--chunk", "8,8", "-q"]
    child = subprocess.Popen([sys.executable, "-c", SLOW_CONVERT] + args, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and child.poll() is None:
        if os.path.isdir(out) and len(chunk_files(out)) >= 6:
            break
        time.sleep(0.005)
    child.kill()
    assert child.wait(timeout=10) == -signal.SIGKILL, child.stderr.read()
    child.stderr.close()
    done = chunk_files(out)
    total = all_keys(8, 8)
    assert 6 <= len(done) < len(total)  # killed in the middle
    before = {k: os.stat(os.path.join(out, k)) for k in done}
    written = sdask.convert(zarr_input, out, chunks=(8, 8), quiet=True)
    assert written == {"": sorted(set(total) - set(done))}
    for key, st in before.items():
        assert os.stat(os.path.join(out, key)).st_ino == st.st_ino, key
    assert chunk_files(out) == total and not partial_files(out)
    assert np.array_equal(zarr.open_array(out, mode="r")[...], reference)


def test_a_rerun_with_other_settings_is_refused(zarr_input, tmp_path):
    out = str(tmp_path / "xyz.zarr")
    sdask.convert(zarr_input, out, chunks=(24, 32), quiet=True)
    os.remove(os.path.join(out, "1.1.0"))
    with pytest.raises(ValueError, match=r"xyz.zarr: was written with illuminant \(--illuminant\) = \"D65\", "
                                         r"this run has \"A\""):
        sdask.convert(zarr_input, out, chunks=(24, 32), illuminant="A", quiet=True)
    with pytest.raises(ValueError, match=r"chunks \(--chunk\) = \[24, 32\], this run has \[16, 16\]"):
        sdask.convert(zarr_input, out, quiet=True)
    with pytest.raises(ValueError, match=r"quantity \(--output\)"):
        sdask.convert(zarr_input, out, chunks=(24, 32), output="rgb", quiet=True)
    assert "1.1.0" not in chunk_files(out)  # nothing was written by the refused runs
    # The command line says so with exit status 2.
    run = subprocess.run([sys.executable, "-m", "specshade.dask", "convert", zarr_input, out, "--chunk", "24,32",
                          "--observer", "cie1964-10"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert f"specshade.dask: error: {out}: was written with observer (--observer)" in run.stderr
    assert "Traceback" not in run.stderr


def test_bad_inputs_raise_ValueError_naming_the_file(spectra, zarr_input, tmp_path):
    wavelengths, image = spectra

    def store(name, data, attrs):
        path = str(tmp_path / name)
        array = zarr.open_array(path, mode="w", shape=data.shape, chunks=data.shape, dtype=data.dtype)
        array[...] = data
        array.attrs.update(attrs)
        return path

    out = str(tmp_path / "out.zarr")
    no_wavelengths = store("no_w.zarr", image[:4], {})
    with pytest.raises(ValueError, match=r"no_w.zarr: no 'wavelengths_nm' attribute"):
        sdask.convert(no_wavelengths, out, quiet=True)
    too_few = store("few.zarr", image[:4], {"wavelengths_nm": wavelengths[:-2].tolist()})
    with pytest.raises(ValueError, match=r"few.zarr: attribute 'wavelengths_nm': expected 36 numbers"):
        sdask.convert(too_few, out, quiet=True)
    decreasing = store("dec.zarr", image[:4], {"wavelengths_nm": wavelengths[::-1].tolist()})
    with pytest.raises(ValueError, match=r"dec.zarr: .*strictly increasing"):
        sdask.convert(decreasing, out, quiet=True)
    integers = store("int.zarr", (image[:4] * 1000).astype(np.uint16), {"wavelengths_nm": wavelengths.tolist()})
    with pytest.raises(ValueError, match=r"int.zarr: dtype uint16; expected float32 or float64"):
        sdask.convert(integers, out, quiet=True)
    nan = store("nan.zarr", np.where(image[:4] > 0.6, np.nan, image[:4]), {"wavelengths_nm": wavelengths.tolist()})
    with pytest.raises(ValueError, match=r"nan.zarr: \[0:4, 0:64\]: .*non-finite"):
        sdask.convert(nan, str(tmp_path / "nan-out.zarr"), quiet=True)
    with pytest.raises(ValueError, match=r"image.zarr: --chunk needs 2 positive sizes"):
        sdask.convert(zarr_input, out, chunks=(8,), quiet=True)
    with pytest.raises(ValueError, match=r"unknown illuminant 'D56' \(did you mean"):
        sdask.convert(zarr_input, out, illuminant="D56", quiet=True)
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "readme.txt").write_text("not spectra")
    with pytest.raises(ValueError, match=r"notes: neither a Zarr store .* nor a folder of cubes"):
        sdask.convert(str(tmp_path / "notes"), out, quiet=True)
    with pytest.raises(ValueError, match=r"notes: exists and is not a Zarr store"):
        sdask.convert(zarr_input, str(tmp_path / "notes"), quiet=True)
    assert not os.path.exists(out)  # no output was started for any of these
    run = subprocess.run([sys.executable, "-m", "specshade.dask", "convert", str(tmp_path / "missing.zarr"), out],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and f"{tmp_path / 'missing.zarr'}: no such file or directory" in run.stderr


def write_envi(stem, cube, wavelengths, interleave):
    """An ENVI float32 little-endian cube stem.hdr + stem.img, (rows, cols, bands) in the given
    interleave."""
    data = {"bip": cube, "bil": cube.transpose(0, 2, 1), "bsq": cube.transpose(2, 0, 1)}[interleave]
    np.ascontiguousarray(data, dtype="<f4").tofile(f"{stem}.img")
    rows, cols, bands = cube.shape
    with open(f"{stem}.hdr", "w") as f:
        f.write(f"ENVI\nsamples = {cols}\nlines = {rows}\nbands = {bands}\nheader offset = 0\n"
                f"file type = ENVI Standard\ndata type = 4\ninterleave = {interleave}\nbyte order = 0\n"
                f"wavelength units = Nanometers\nwavelength = {{{', '.join(map(str, wavelengths))}}}\n")


def test_convert_a_folder_of_envi_cubes(spectra, tmp_path):
    wavelengths, image = spectra
    folder = tmp_path / "cubes"
    folder.mkdir()
    write_envi(str(folder / "north"), image[:30, :40], wavelengths, "bil")
    write_envi(str(folder / "south"), image[30:], wavelengths, "bsq")
    out = str(tmp_path / "cubes.zarr")
    written = sdask.convert(str(folder), out, chunks=(8, 16), quiet=True)
    assert written == {"north": [f"{i}.{j}.0" for i in range(4) for j in range(3)],
                       "south": [f"{i}.{j}.0" for i in range(3) for j in range(4)]}
    result = zarr.open_group(out, mode="r")
    assert np.array_equal(result["north"][...], specshade.spectra_to_XYZ(image[:30, :40], wavelengths))
    assert np.array_equal(result["south"][...], specshade.spectra_to_XYZ(image[30:], wavelengths))
    assert result["north"].attrs[sdask.SETTINGS_ATTR]["source"] == str(folder / "north.hdr")
    # Resumed per chunk as for Zarr input.
    os.remove(os.path.join(out, "south", "1.2.0"))
    assert sdask.convert(str(folder), out, chunks=(8, 16), quiet=True) == {"north": [], "south": ["1.2.0"]}
    assert np.array_equal(zarr.open_group(out, mode="r")["south"][...],
                          specshade.spectra_to_XYZ(image[30:], wavelengths))
    # A truncated cube: an error naming its file, before anything is computed.
    with open(folder / "south.img", "r+b") as f:
        f.truncate(1000)
    with pytest.raises(ValueError, match=r"south"):
        sdask.convert(str(folder), str(tmp_path / "again.zarr"), quiet=True)


def test_convert_spectral_openexr_cubes_beside_envi(spectra, tmp_path):
    # A spectral OpenEXR file is decoded whole when opened, so it is one task; an ENVI cube in the
    # same folder is read by strips.
    cli = os.environ.get("SPECSHADE_CLI")
    if not cli:
        pytest.skip("SPECSHADE_CLI not set (the CLI that writes spectral OpenEXR is not built)")
    wavelengths, image = spectra
    folder = tmp_path / "cubes"
    folder.mkdir()
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({
        "image": {"width": 40, "height": 24, "levels": 32}, "camera": {"centre": [0, 0], "view_width": 4.4},
        "lights": [{"direction": [1, 1, 1.6], "spectrum": "D65"}], "background": {"constant": 0.2},
        "objects": [{"name": "red", "shape": {"sphere": {"centre": [0, 0, 0], "radius": 1}},
                     "material": {"dataset": "colorchecker", "column": "red"},
                     "model": {"type": "phong-white", "d": 0.5, "W": 1.0, "n": 10}}]}))
    subprocess.run([cli, "render", str(scene), "-o", str(tmp_path / "rgb.exr"), "--spectral-exr",
                    str(folder / "sphere.exr")], check=True, capture_output=True, timeout=60)
    write_envi(str(folder / "tiles"), image[:10, :12], wavelengths, "bip")  # after "sphere"
    out = str(tmp_path / "out.zarr")
    written = sdask.convert(str(folder), out, chunks=(8, 32), quiet=True)
    assert written == {"tiles": ["0.0.0", "1.0.0"], "sphere": ["0.0.0", "0.1.0", "1.0.0", "1.1.0", "2.0.0", "2.1.0"]}
    exr_wavelengths, exr_values = specshade.read_spectral_image(str(folder / "sphere.exr"))
    assert exr_values.shape == (24, 40, exr_wavelengths.size)
    result = zarr.open_group(out, mode="r")
    assert np.array_equal(result["sphere"][...], specshade.spectra_to_XYZ(exr_values, exr_wavelengths))
    assert np.array_equal(result["tiles"][...], specshade.spectra_to_XYZ(image[:10, :12], wavelengths))
    os.remove(os.path.join(out, "sphere", "2.1.0"))
    with pytest.raises(ValueError, match=r"sphere: was written with method \(--method\)"):
        sdask.convert(str(folder), out, chunks=(8, 32), method="integration", quiet=True)
    assert sdask.convert(str(folder), out, chunks=(8, 32), quiet=True) == {"tiles": [], "sphere": ["2.1.0"]}
    assert np.array_equal(zarr.open_group(out, mode="r")["sphere"][...],
                          specshade.spectra_to_XYZ(exr_values, exr_wavelengths))


# ---- a worker killed in the middle of a run ------------------------------------------------

def slow_library(log_path, delay):
    """Installed on the workers: every library call logs "pid first-value" and sleeps first, so
    that a worker can be killed with some chunks written and others not."""
    import specshade as library
    original = getattr(library.spectra_to_XYZ, "original", library.spectra_to_XYZ)

    def slow(values, *args, **kwargs):
        with open(log_path, "a") as f:  # one short O_APPEND write per call
            f.write(f"{os.getpid()} {float(np.asarray(values).flat[0])!r}\n")
        time.sleep(delay)
        return original(values, *args, **kwargs)
    slow.original = original
    library.spectra_to_XYZ = slow


def fast_library():
    import specshade as library
    library.spectra_to_XYZ = getattr(library.spectra_to_XYZ, "original", library.spectra_to_XYZ)


def test_a_worker_killed_mid_run_loses_and_duplicates_no_chunk(client, zarr_input, spectra, reference, tmp_path):
    # Each chunk is one task that reads its region, computes and writes its one key with zarr's
    # temporary file + rename. A task running on the killed worker is rerun elsewhere from its
    # input; one that had finished there is not (the converter releases each result as it comes
    # in), and if it were, its rewrite would put the same bytes atomically in place. So the
    # store must end up complete and equal to the in-process result, and only chunks the killed
    # worker had started may have been started twice.
    _, image = spectra
    out = str(tmp_path / "xyz.zarr")
    log = str(tmp_path / "calls.log")
    pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]
    client.run(slow_library, log, 0.05)
    at_kill = []

    def killer():
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if os.path.isdir(out) and len(chunk_files(out)) >= 6:
                at_kill.extend(chunk_files(out))
                os.kill(victim, signal.SIGKILL)
                return
            time.sleep(0.005)

    thread = threading.Thread(target=killer)
    thread.start()
    try:
        written = sdask.convert(zarr_input, out, scheduler=client, chunks=(8, 8), quiet=True)
    finally:
        thread.join()
        client.run(fast_library)
    total = all_keys(8, 8)
    assert 6 <= len(at_kill) < len(total)  # the worker died in the middle of the run
    assert victim not in client.run(os.getpid).values()
    assert written == {"": total}  # each chunk reported once
    assert chunk_files(out) == total and not partial_files(out)
    assert np.array_equal(zarr.open_array(out, mode="r")[...], reference)
    # Which worker started which chunk: a chunk is known by its first value.
    first_value = {repr(float(image[i * 8, j * 8, 0])): f"{i}.{j}.0" for i in range(H // 8) for j in range(W // 8)}
    assert len(first_value) == len(total)
    starts = {}
    with open(log) as f:
        for line in f:
            pid, value = line.split()
            starts.setdefault(first_value[value], []).append(int(pid))
    assert victim in {pid for pids in starts.values() for pid in pids}
    for key, by in starts.items():
        if len(by) > 1:
            assert by.count(victim) >= 1 and len(by) - by.count(victim) == 1, (key, by)
