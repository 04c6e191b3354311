"""specshade over Dask: spectra to colours for arrays and archives larger than memory.

Every number is computed by specshade's C++ library (:func:`specshade.spectra_to_XYZ` and
:func:`specshade.XYZ_to_RGB`, called once per block); this module only cuts the work into
blocks and hands them to whichever Dask scheduler is in use: the local threads (the C++ loops
release the GIL, so threads run in parallel), ``dask.config.set(scheduler="processes")``, or a
``distributed.Client``. Worker processes must be able to ``import specshade`` (the same build),
and for :func:`convert` they must see the same file system as the client.

Arrays
------
:func:`spectra_to_XYZ` and :func:`XYZ_to_RGB` take and return ``dask.array.Array`` objects
(a numpy array is wrapped first), bands / components on the last axis. A block's result is
exactly (bit for bit) what the in-process function gives for the same spectra.

>>> import dask.array as da, specshade, specshade.dask
>>> w, R, labels = specshade.dataset("colorchecker")
>>> image = da.from_array(R.reshape(4, 6, -1).astype("float32"), chunks=(2, 3, -1))
>>> XYZ = specshade.dask.spectra_to_XYZ(image, w)      # lazy, (4, 6, 3), chunks (2, 3, 3)
>>> XYZ.compute()                                      # numpy, Y = 100 for the perfect diffuser

Archives: ``python3 -m specshade.dask convert IN OUT``
-----------------------------------------------------
Converts a Zarr store, or a folder of ENVI (``.hdr``) / spectral OpenEXR (``.exr``) cubes, into
a Zarr store of XYZ (or linear RGB), chunk by chunk, resumably. See :func:`convert` for the
conventions and ``python3 -m specshade.dask convert --help`` for the options.
"""

import argparse
import glob
import json
import os
import sys
import threading
import time
import uuid

import numpy as np

import dask
import dask.array as da
import zarr
from zarr.storage import DirectoryStore as _DirectoryStore

import specshade

__all__ = ["spectra_to_XYZ", "XYZ_to_RGB", "convert", "main", "WAVELENGTHS_ATTR", "SETTINGS_ATTR"]

#: The attribute of an input Zarr array (or of its group) holding the bands' wavelengths in nm.
WAVELENGTHS_ATTR = "wavelengths_nm"
#: The attribute of each output array recording how it was made (checked when resuming).
SETTINGS_ATTR = "specshade"

_PROGRAM = "specshade.dask"
_FLOAT_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))


# --------------------------------------------------------------------------------------------
# Blocks: the only place the library is called. Module-level functions, so that workers
# unpickle them by reference (specshade.dask._xyz_block) rather than receiving code.

def _xyz_block(block, wavelengths, illuminant, observer, method, interval, range_nm):
    return specshade.spectra_to_XYZ(block, wavelengths, illuminant=illuminant, observer=observer,
                                    method=method, interval=interval, range_nm=range_nm)


def _rgb_block(block, space, illuminant_white, adaptation):
    return specshade.XYZ_to_RGB(block, space=space, illuminant_white=illuminant_white, adaptation=adaptation)


def _whole_last_axis(array):
    # map_blocks calls the library on whole spectra (or whole XYZ triples) only.
    if array.numblocks[-1] != 1:
        array = array.rechunk({array.ndim - 1: -1})
    return array


def _float_dask_array(array, what):
    array = da.asarray(array)
    if array.ndim < 1:
        raise ValueError(f"{what}: expected an array with at least one axis, got a scalar")
    if array.dtype not in _FLOAT_DTYPES:
        raise ValueError(f"{what}: expected float32 or float64 values, got dtype {array.dtype}")
    return array


def _check_wavelengths(wavelengths, bands, what="wavelengths"):
    w = np.asarray(wavelengths)
    if w.ndim != 1 or w.size != bands or not np.issubdtype(w.dtype, np.number):
        raise ValueError(f"{what}: expected {bands} numbers (one per band on the last axis), "
                         f"got shape {w.shape} of {w.dtype}")
    return w.astype(np.float64)


def spectra_to_XYZ(array, wavelengths, illuminant="D65", observer="cie1931-2", method="astm-e308",
                   interval=None, range_nm=None):
    """CIE XYZ of the spectra of a Dask array, block by block (lazy).

    Parameters
    ----------
    array : dask.array.Array (or numpy.ndarray), float32 or float64, shape (..., bands)
        Spectral reflectance factors (1 = the perfect diffuser), bands on the last axis, any
        leading shape (an image: (rows, cols, bands)). The band axis must be one chunk so that
        each block holds whole spectra: if it is split, it is rechunked into one chunk first
        (``array.rechunk({-1: -1})``, leading chunks unchanged; a block then holds
        chunk rows x chunk cols x all bands, so keep the leading chunks small enough).
    wavelengths : array_like, shape (bands,)
        The bands' wavelengths in nm, positive and strictly increasing.
    illuminant, observer, method, interval, range_nm
        As :func:`specshade.spectra_to_XYZ`: an illuminant name or (wavelengths_nm, values);
        "cie1931-2" or "cie1964-10"; "astm-e308" or "integration"; the interval in nm
        (default 5); the range (start, end) in nm (default (360, 780)).

    Returns
    -------
    dask.array.Array, float64, shape (..., 3)
        XYZ with the perfect diffuser under the illuminant at Y = 100; the same leading chunks
        as the (rechunked) input, 3 values in one chunk on the last axis. Each block is
        ``specshade.spectra_to_XYZ`` of the input block, bit for bit.

    The settings are checked here, on one spectrum, so that an unknown illuminant or bad
    wavelengths raise ValueError now rather than on a worker at compute time.

    Example
    -------
    >>> w, R, _ = specshade.dataset("colorchecker")
    >>> cube = da.from_array(np.tile(R, (100, 1)).reshape(40, 60, -1), chunks=(10, 60, -1))
    >>> XYZ = specshade.dask.spectra_to_XYZ(cube, w, illuminant="A")
    >>> XYZ.shape, XYZ.chunks[0]
    ((40, 60, 3), (10, 10, 10, 10))
    """
    array = _float_dask_array(array, "values")
    w = _check_wavelengths(wavelengths, array.shape[-1])
    range_nm = None if range_nm is None else tuple(float(v) for v in range_nm)
    settings = dict(wavelengths=w, illuminant=illuminant, observer=observer, method=method, interval=interval,
                    range_nm=range_nm)
    _xyz_block(np.ones((1, w.size)), **settings)  # raises ValueError for bad settings
    array = _whole_last_axis(array)
    # The key names come from dask (the function and a hash of every argument), so results of
    # other settings never share keys.
    return da.map_blocks(_xyz_block, array, dtype=np.float64, chunks=array.chunks[:-1] + ((3,),),
                         meta=np.empty((0,) * array.ndim, dtype=np.float64), **settings)


def XYZ_to_RGB(XYZ, space="srgb", illuminant_white=None, adaptation="bradford"):
    """Linear RGB of the XYZ of a Dask array, block by block (lazy).

    XYZ: dask array (or numpy), float32 or float64, shape (..., 3), on the scale of
    :func:`spectra_to_XYZ` (the perfect diffuser at Y = 100); a split last axis is rechunked into
    one chunk. space, illuminant_white, adaptation: as :func:`specshade.XYZ_to_RGB` ("srgb",
    "rec2020", ...; None = no adaptation). Returns a float64 dask array (..., 3), linear, Y = 1
    for the perfect diffuser (white (1, 1, 1)), not clipped; each block equals
    ``specshade.XYZ_to_RGB`` of the input block.

    Example
    -------
    >>> RGB = specshade.dask.XYZ_to_RGB(specshade.dask.spectra_to_XYZ(cube, w), "rec2020")
    """
    XYZ = _float_dask_array(XYZ, "XYZ")
    if XYZ.shape[-1] != 3:
        raise ValueError(f"XYZ: expected 3 values on the last axis, got {XYZ.shape[-1]}")
    _rgb_block(np.zeros(3), space, illuminant_white, adaptation)  # raises ValueError for bad settings
    XYZ = _whole_last_axis(XYZ)
    return da.map_blocks(_rgb_block, XYZ, dtype=np.float64, meta=np.empty((0,) * XYZ.ndim, dtype=np.float64),
                         space=space, illuminant_white=illuminant_white, adaptation=adaptation)


# --------------------------------------------------------------------------------------------
# convert: the archive converter.
#
# Completeness rests on one invariant: a chunk's key is present in the output store only when
# the chunk is complete. zarr 2's DirectoryStore.__setitem__ writes each key to
# "<key>.<uuid>.partial" and then os.replace()s it onto the key (zarr/storage.py, zarr 2.13),
# so a process killed mid-write leaves at most a stray ".partial" file, never a short chunk.
# _DurableDirectoryStore adds an fsync before the rename, so that after a power cut a chunk is
# either absent or whole too (the rename itself may be lost: the chunk is then recomputed).
# A rerun lists the keys present and computes the others; stray ".partial" files are removed
# before and after each run (never during one, when they may be another task's write).
#
# Chunks are written once, or again with the same bytes: a task's result depends only on its
# input region and the settings (recorded in the attrs and checked on rerun), the library is
# deterministic, and distributed re-runs a task only when its worker died before reporting it
# done; the second write replaces the first atomically with identical content.

class _DurableDirectoryStore(_DirectoryStore):
    """A DirectoryStore whose temporary file is fsync'ed before zarr renames it onto the key."""

    @staticmethod
    def _tofile(a, fn):
        with open(fn, mode="wb") as f:
            f.write(a)
            f.flush()
            os.fsync(f.fileno())


def _open_output_array(store_path, name, mode="r+"):
    return zarr.open_array(_DurableDirectoryStore(store_path), mode=mode, path=name or None,
                           write_empty_chunks=True)


def _array_dir(store_path, name):
    return os.path.join(store_path, name) if name else store_path


def _chunk_grid(shape, chunks):
    """Every chunk of the leading axes: (coords, region) with region a tuple of slices."""
    counts = [-(-n // c) for n, c in zip(shape, chunks)]
    for flat in range(int(np.prod(counts))):
        coords = np.unravel_index(flat, counts)
        yield tuple(int(i) for i in coords), tuple(slice(i * c, min((i + 1) * c, n))
                                                   for i, c, n in zip(coords, chunks, shape))


def _chunk_key(coords):
    # The key of the output chunk with these leading coordinates (the 3 components are chunk 0
    # of the last axis); "." is the dimension separator the outputs are created with.
    return ".".join(str(i) for i in coords + (0,))


def _present_keys(store_path, name):
    folder = _array_dir(store_path, name)
    try:
        return {entry for entry in os.listdir(folder) if not entry.startswith(".") and not entry.endswith(".partial")}
    except FileNotFoundError:
        return set()


def _remove_partial_files(store_path, name):
    for path in glob.glob(os.path.join(glob.escape(_array_dir(store_path, name)), "*.partial")):
        try:
            os.remove(path)
        except FileNotFoundError:
            pass


def _describe(settings):
    if settings["quantity"] == "XYZ":
        return "CIE XYZ, the perfect diffuser at Y = 100"
    return f"linear RGB in {settings['space']} (no chromatic adaptation), Y = 1 for the perfect diffuser, not clipped"


def _record(settings, source, array_name, shape, wavelengths, chunks):
    """The attrs of an output array (JSON round-tripped, so that it compares with the stored one)."""
    record = dict(settings)
    record.update(units=_describe(settings), source=source, source_array=array_name,
                  source_shape=[int(n) for n in shape], wavelengths_nm=[float(v) for v in wavelengths],
                  chunks=[int(c) for c in chunks])
    return json.loads(json.dumps(record))


# The command-line option of each recorded setting, named in the refusal to resume.
_OPTIONS = {"quantity": "--output", "illuminant": "--illuminant", "observer": "--observer", "method": "--method",
            "interval_nm": "--interval", "range_nm": "--range", "space": "--space", "chunks": "--chunk",
            "source": "IN"}


def _check_record(found, expected, where):
    """Refuses to resume an output made with other settings."""
    if not isinstance(found, dict):
        raise ValueError(f"{where}: exists but has no '{SETTINGS_ATTR}' attribute: not written by {_PROGRAM}; "
                         "give another OUT or delete it")
    def show(value):
        text = json.dumps(value)
        return text if len(text) <= 80 else text[:77] + "..."
    for key in expected:
        if found.get(key) != expected[key]:
            option = f" ({_OPTIONS[key]})" if key in _OPTIONS else ""
            raise ValueError(f"{where}: was written with {key}{option} = {show(found.get(key))}, this run has "
                             f"{show(expected[key])}; rerun with the store's settings to finish it, "
                             "or give another OUT (or delete it) to start over")


def _create_output_array(store_path, name, shape, chunks, record):
    """Creates the output array (NaN where nothing is written yet) with its attrs, or checks the
    attrs of the one already there. The attrs are written before .zarray, so an array that
    exists always says how it was made."""
    where = _array_dir(store_path, name)
    store = _DurableDirectoryStore(store_path)
    prefix = f"{name}/" if name else ""
    if prefix + ".zarray" in store:
        _check_record(zarr.open_array(store, mode="r", path=name or None).attrs.get(SETTINGS_ATTR), record, where)
        return
    if prefix + ".zgroup" in store:
        raise ValueError(f"{where}: is a Zarr group, expected an array (or nothing)")
    store[prefix + ".zattrs"] = json.dumps({SETTINGS_ATTR: record}, indent=2, sort_keys=True).encode()
    zarr.create(shape=tuple(shape) + (3,), chunks=tuple(chunks) + (3,), dtype=np.float64, fill_value=np.nan,
                store=store, path=name or None, dimension_separator=".", write_empty_chunks=True)


def _convert_block(block, settings, wavelengths):
    out = _xyz_block(block, wavelengths, settings["illuminant"], settings["observer"], settings["method"],
                     settings["interval_nm"], settings["range_nm"])
    if settings["quantity"] == "RGB":
        out = _rgb_block(out, settings["space"], None, "none")
    return out


def _region_text(region):
    return ", ".join(f"{s.start}:{s.stop}" for s in region)


def _zarr_chunk_task(source_path, source_name, out_path, out_name, coords, region, settings, wavelengths):
    """One output chunk from a Zarr input: read the region, convert, write (one chunk key)."""
    source = zarr.open_array(_DirectoryStore(source_path), mode="r", path=source_name or None)
    block = source[region + (slice(None),)]
    try:
        out = _convert_block(block, settings, np.asarray(wavelengths))
    except ValueError as e:
        raise ValueError(f"{_array_dir(source_path, source_name)}: [{_region_text(region)}]: {e}") from None
    _open_output_array(out_path, out_name)[region + (slice(None),)] = out
    return [(out_name, _chunk_key(coords))]


def _open_cube(path):
    """specshade.SpectralImageReader(path), with errors as ValueError naming the file."""
    reader_class = getattr(specshade, "SpectralImageReader", None)
    if reader_class is None:
        raise ValueError(f"{path}: this build of specshade has no SpectralImageReader (needed for cube input)")
    try:
        return reader_class(path)
    except (ValueError, RuntimeError) as e:
        message = str(e)
        raise ValueError(message if path in message else f"{path}: {message}") from None


def _cube_shape(reader):
    return (reader.height, reader.width, reader.bands)


def _write_strip_chunks(reader, cube_path, out_path, out_name, strip, settings, wavelengths):
    """The chunks of one row of the chunk grid: their rows are read once (full width, as the
    reader reads) and each chunk is converted and written."""
    r0, r1 = strip[0][1][0].start, strip[0][1][0].stop
    try:
        values = reader.read_rows(r0, r1)
    except (ValueError, RuntimeError) as e:
        raise ValueError(f"{cube_path}: rows {r0}:{r1}: {e}") from None
    target = _open_output_array(out_path, out_name)
    written = []
    for coords, region in strip:
        try:
            out = _convert_block(values[:, region[1]], settings, wavelengths)
        except ValueError as e:
            raise ValueError(f"{cube_path}: [{_region_text(region)}]: {e}") from None
        target[region + (slice(None),)] = out
        written.append((out_name, _chunk_key(coords)))
    return written


def _missing_strips(shape, chunks, present):
    """The missing chunks of a (rows, cols) grid, grouped by chunk row: [[(coords, region)...]...]."""
    strips = {}
    for coords, region in _chunk_grid(shape, chunks):
        if _chunk_key(coords) not in present:
            strips.setdefault(coords[0], []).append((coords, region))
    return [strips[row] for row in sorted(strips)]


def _envi_strip_task(cube_path, out_path, out_name, strip, settings, shape, wavelengths):
    """Missing chunks of one row of chunks of an ENVI cube: only those rows are read (pread)."""
    reader = _open_cube(cube_path)
    if _cube_shape(reader) != tuple(shape) or reader.wavelengths.tolist() != list(wavelengths):
        raise ValueError(f"{cube_path}: changed while being converted (now {_cube_shape(reader)})")
    return _write_strip_chunks(reader, cube_path, out_path, out_name, strip, settings, np.asarray(wavelengths))


def _whole_cube_task(cube_path, out_path, out_name, settings, chunks):
    """Every missing chunk of a cube whose reader decodes the whole file when opened (spectral
    OpenEXR): one task per cube, so each file is decoded once and memory is about one cube
    (float32) per running task. The output array is created here, once the shape is known."""
    reader = _open_cube(cube_path)
    shape = _cube_shape(reader)
    chunks = _chunks_for(chunks, shape, cube_path)
    record = _record(settings, cube_path, "", shape, reader.wavelengths, chunks)
    _create_output_array(out_path, out_name, shape[:-1], chunks, record)
    written = []
    for strip in _missing_strips(shape[:-1], chunks, _present_keys(out_path, out_name)):
        written += _write_strip_chunks(reader, cube_path, out_path, out_name, strip, settings, reader.wavelengths)
    return written


def _chunks_for(chunks, shape, where):
    """The output chunks of the leading axes of an input of this shape (bands last): the given
    sizes (one per leading axis), or for a cube full-width strips of about 4 Mi values (16 MB of
    float32 spectra, as specshade image reads)."""
    leading = tuple(shape[:-1])
    if chunks is None:
        return (specshade.rows_per_strip(leading[1], leading[0], shape[-1]), leading[1])
    chunks = tuple(int(c) for c in chunks)
    if len(chunks) != len(leading) or any(c < 1 for c in chunks):
        raise ValueError(f"{where}: --chunk needs {len(leading)} positive sizes (one per axis before the bands, "
                         f"shape {leading}), got {','.join(map(str, chunks))}")
    return tuple(min(c, n) if n else c for c, n in zip(chunks, leading))


class _Progress:
    """Progress lines on stderr, at most one a second (and the last)."""

    def __init__(self, total, unit, quiet):
        self.total, self.unit, self.quiet = total, unit, quiet
        self.done = 0
        self.start = self.last = time.monotonic()
        self.lock = threading.Lock()

    def step(self, n=1):
        with self.lock:
            self.done += n
            now = time.monotonic()
            if not self.quiet and (now - self.last >= 1.0 or self.done == self.total):
                self.last = now
                percent = 100.0 * self.done / max(self.total, 1)
                print(f"{_PROGRAM}: {self.done}/{self.total} {self.unit} ({percent:.0f} %), {now - self.start:.1f} s",
                      file=sys.stderr, flush=True)


# Dask's local schedulers, by the names dask.compute takes; any other string is an address.
_LOCAL_SCHEDULERS = ("threads", "processes", "synchronous", "single-threaded", "sync")


def _connect(scheduler):
    """(local scheduler name or None, distributed client or None, whether we opened the client)."""
    if scheduler is None:
        return "threads", None, False
    if isinstance(scheduler, str) and scheduler in _LOCAL_SCHEDULERS:
        return scheduler, None, False
    if isinstance(scheduler, str):
        import distributed
        try:
            return None, distributed.Client(scheduler), True
        except OSError as e:
            raise ValueError(f"--scheduler {scheduler}: cannot connect: {e}") from None
    return None, scheduler, False


def _run(tasks, local, client, progress):
    """Computes the delayed tasks on the local scheduler or the client; returns the concatenated
    written-key lists."""
    written = []
    if not tasks:
        return written
    if client is None:
        from dask.callbacks import Callback
        keys = {t.key for t in tasks}

        def posttask(key, result, dsk, state, worker_id):
            if key in keys:
                progress.step()
        with Callback(posttask=posttask):
            results = dask.compute(*tasks, scheduler=local)
        for r in results:
            written.extend(r)
    else:
        import distributed
        # No list of the futures is kept: each is released once its result is in, so that
        # a worker dying later does not make the scheduler recompute (rewrite) the chunks
        # it had finished.
        pending = distributed.as_completed(client.compute(tasks), loop=client.loop)
        try:
            for future in pending:
                written.extend(future.result())
                future.release()
                progress.step()
        except BaseException:
            client.cancel(list(pending.futures))
            raise
    return written


def _open_input(path):
    """(kind, items): kind "zarr-array", "zarr-group" or "cubes"; items a list of
    (output name, source, group) to plan."""
    if not os.path.exists(path):
        raise ValueError(f"{path}: no such file or directory")
    if not os.path.isdir(path):
        raise ValueError(f"{path}: expected a Zarr store (a directory with .zarray or .zgroup) or a folder of "
                         ".hdr / .exr cubes")
    if os.path.exists(os.path.join(path, ".zarray")) or os.path.exists(os.path.join(path, ".zgroup")):
        try:
            node = zarr.open(_DirectoryStore(path), mode="r")
        except Exception as e:  # zarr raises several types for malformed metadata
            raise ValueError(f"{path}: cannot be read as a Zarr store: {e}") from None
        if isinstance(node, zarr.Array):
            return "zarr-array", [("", node, None)]
        arrays = sorted(node.arrays())
        if not arrays:
            raise ValueError(f"{path}: the Zarr group holds no arrays")
        groups = sorted(name for name, _ in node.groups())
        if groups:
            print(f"{_PROGRAM}: note: {path}: subgroups not converted: {', '.join(groups)}", file=sys.stderr)
        return "zarr-group", [(name, array, node) for name, array in arrays]
    cubes = sorted(os.path.join(path, entry) for entry in os.listdir(path)
                   if os.path.splitext(entry)[1].lower() in (".hdr", ".exr") and not entry.startswith("."))
    if not cubes:
        raise ValueError(f"{path}: neither a Zarr store (no .zarray or .zgroup) nor a folder of cubes "
                         "(no .hdr or .exr files)")
    names = {}
    for cube in cubes:
        stem = os.path.splitext(os.path.basename(cube))[0]
        if stem in names:
            raise ValueError(f"{cube}: has the same name as {names[stem]}; both would be written to the array '{stem}'")
        names[stem] = cube
    return "cubes", [(stem, cube, None) for stem, cube in names.items()]


def _input_wavelengths(array, group, where):
    found = array.attrs.get(WAVELENGTHS_ATTR)
    if found is None and group is not None:
        found = group.attrs.get(WAVELENGTHS_ATTR)
    if found is None:
        raise ValueError(f"{where}: no '{WAVELENGTHS_ATTR}' attribute (the bands' wavelengths in nm, on the array "
                         "or its group)")
    try:
        return _check_wavelengths(found, array.shape[-1], f"{where}: attribute '{WAVELENGTHS_ATTR}'")
    except (TypeError, ValueError) as e:
        raise ValueError(str(e)) from None


def _prepare_output_root(out_path, kind):
    out_path = os.path.abspath(out_path)
    if os.path.exists(out_path):
        if not os.path.isdir(out_path):
            raise ValueError(f"{out_path}: exists and is not a directory")
        has_array = os.path.exists(os.path.join(out_path, ".zarray"))
        has_group = os.path.exists(os.path.join(out_path, ".zgroup"))
        if kind == "zarr-array" and has_group or kind != "zarr-array" and has_array:
            raise ValueError(f"{out_path}: is a Zarr {'group' if has_group else 'array'}; this input writes a Zarr "
                             f"{'array' if kind == 'zarr-array' else 'group'}: give another OUT")
        entries = [e for e in os.listdir(out_path) if e not in (".zattrs",)]
        if not has_array and not has_group and entries:
            raise ValueError(f"{out_path}: exists and is not a Zarr store written by {_PROGRAM} (not empty)")
    if kind != "zarr-array":
        zarr.open_group(_DurableDirectoryStore(out_path), mode="a")
    return out_path


def _plan_and_run(source, target, kind, items, settings, chunks, local, client, quiet):
    """convert once its arguments are checked: the output arrays, the tasks of the missing
    chunks, and their run."""
    target = _prepare_output_root(target, kind)
    run = uuid.uuid4().hex[:8]  # task keys unique to this run: a cluster never reuses an old result
    tasks = []
    chunk_count = input_bytes = whole_cubes = 0
    written = {}

    def add(function, *args, key):
        tasks.append(dask.delayed(function, pure=False)(*args, dask_key_name=f"specshade-{key}-{run}"))

    for name, item, group in items:
        written[name] = []
        _remove_partial_files(target, name)
        if kind == "cubes" and item.lower().endswith(".exr"):
            # Opening decodes the whole file, so it is opened by its task only; an output array
            # already there is checked now (the cube's shape and wavelengths by the task).
            where = _array_dir(target, name)
            if os.path.exists(os.path.join(where, ".zarray")):
                found = zarr.open_array(_DurableDirectoryStore(target), mode="r", path=name).attrs.get(SETTINGS_ATTR)
                _check_record(found, json.loads(json.dumps(dict(settings, source=item, source_array=""))), where)
                _check_record(found, {"chunks": list(_chunks_for(chunks, found["source_shape"], item))}, where)
                total = int(np.prod([-(-n // c) for n, c in zip(found["source_shape"][:-1], found["chunks"])]))
                if len(_present_keys(target, name)) >= total:
                    continue
            whole_cubes += 1
            add(_whole_cube_task, item, target, name, settings, chunks, key=f"cube-{name}")
            continue
        if kind == "cubes":  # ENVI: the header is read now, the rows by the tasks
            reader = _open_cube(item)
            where, source_path, source_array = item, item, ""
            shape, wavelengths, itemsize = _cube_shape(reader), reader.wavelengths, 4
            default_chunks = None
        else:
            array = item
            where, source_path, source_array = _array_dir(source, name), source, name
            if array.dtype not in _FLOAT_DTYPES:
                raise ValueError(f"{where}: dtype {array.dtype}; expected float32 or float64 reflectances")
            if array.ndim < 2 or array.shape[-1] < 1:
                raise ValueError(f"{where}: shape {array.shape}; expected spectra with the bands on the last axis, "
                                 "e.g. (rows, cols, bands)")
            shape, wavelengths, itemsize = array.shape, _input_wavelengths(array, group, where), array.dtype.itemsize
            default_chunks = array.chunks[:-1]
        try:
            _convert_block(np.ones((1, wavelengths.size)), settings, wavelengths)
        except ValueError as e:
            raise ValueError(f"{where}: {e}") from None
        out_chunks = _chunks_for(chunks if chunks is not None else default_chunks, shape, where)
        record = _record(settings, source_path, source_array, shape, wavelengths, out_chunks)
        _create_output_array(target, name, shape[:-1], out_chunks, record)
        present = _present_keys(target, name)
        spectrum_bytes = shape[-1] * itemsize
        if kind == "cubes":
            for strip in _missing_strips(shape[:-1], out_chunks, present):
                region = strip[0][1]
                chunk_count += len(strip)
                input_bytes += spectrum_bytes * (region[0].stop - region[0].start) * shape[1]
                add(_envi_strip_task, item, target, name, strip, settings, list(shape), wavelengths.tolist(),
                    key=f"strip-{name}-{strip[0][0][0]}")
        else:
            for coords, region in _chunk_grid(shape[:-1], out_chunks):
                key = _chunk_key(coords)
                if key in present:
                    continue
                chunk_count += 1
                input_bytes += spectrum_bytes * int(np.prod([s.stop - s.start for s in region]))
                add(_zarr_chunk_task, source, name, target, name, coords, region, settings, wavelengths.tolist(),
                    key=f"chunk-{name or 'root'}-{key}")

    progress = _Progress(len(tasks), "tasks", quiet)
    if not quiet:
        if tasks:
            what = f"{chunk_count} chunks to compute ({input_bytes / 1e6:.4g} MB of spectra) in {len(tasks)} tasks"
            if whole_cubes:
                what += f", and the missing chunks of {whole_cubes} OpenEXR cubes"
        else:
            what = "every chunk is there: nothing to compute"
        print(f"{_PROGRAM}: {source} -> {target}: {what}", file=sys.stderr, flush=True)
    for name, key in _run(tasks, local, client, progress):
        written[name].append(key)
    # Every task is over: a ".partial" file left now is a killed worker's. (After a failure the
    # next run removes them, as it starts: cancelled tasks may still be writing.)
    for name, _, _ in items:
        _remove_partial_files(target, name)
    return {name: sorted(keys) for name, keys in written.items()}


def convert(source, target, *, scheduler=None, chunks=None, illuminant="D65", observer="cie1931-2",
            method="astm-e308", interval=None, range_nm=None, output="xyz", space=None, quiet=False):
    """Converts an archive of spectra into a Zarr store of XYZ or linear RGB, chunk by chunk.

    Parameters
    ----------
    source : str or path-like
        - a Zarr store (directory) holding one array, or a group of arrays (its top-level arrays
          are converted): float32 or float64 reflectances (1 = the perfect diffuser) with the
          bands on the last axis, e.g. (rows, cols, bands), and the bands' wavelengths in nm in
          the attribute ``"wavelengths_nm"`` (a list, strictly increasing) of the array or of
          its group;
        - a folder of cubes: ENVI headers ``*.hdr`` (the data file beside each) and spectral
          OpenEXR ``*.exr`` files, read by :class:`specshade.SpectralImageReader` (values as
          float32, the reflectance scale factor applied). An ENVI cube's header is read when
          planning, and each task reads only the rows of its row of chunks (memory: one strip
          per running task). A spectral OpenEXR file is decoded whole when opened, so each is
          one task that writes all of its missing chunks (memory: about one cube of float32 per
          running task; such cubes run in parallel with each other, not within one).
    target : str or path-like
        The output Zarr store (a directory; created if absent). A Zarr array input gives an
        array at its root; a group or a folder gives a group with one array per input array
        (same name) or per cube (the file name without extension). Each output array has the
        input's leading shape plus 3 components, float64, NaN until its chunk is written, and
        the attribute ``"specshade"`` recording the settings, the source, its shape and
        wavelengths, and the chunks.
    scheduler : None, str or distributed.Client
        None or "threads": Dask's local threaded scheduler; "processes" or "synchronous": the
        other local ones; any other string: a scheduler address ("tcp://host:8786") to connect
        a ``distributed.Client`` to (closed afterwards); or a Client.
    chunks : sequence of int, optional
        Output chunk sizes of the leading axes, (rows, cols) for images: one chunk is one file,
        and one task for Zarr input (for ENVI, one task per row of chunks). Default: the input
        array's chunks on those axes (Zarr), or full-width strips of about 16 MB of float32
        spectra (cubes).
    illuminant, observer, method, interval, range_nm
        As :func:`specshade.spectra_to_XYZ` (illuminant by name).
    output : "xyz" or "rgb"
        XYZ with the perfect diffuser at Y = 100, or linear RGB in ``space`` (default "srgb"),
        Y = 1 for the perfect diffuser, not adapted, not clipped (as ``specshade colour``).
    quiet : bool
        No progress lines on stderr.

    Returns
    -------
    dict
        {output array name ("" for a root array): sorted list of the chunk keys this run
        computed} (empty lists when everything was already there).

    Resuming: a chunk's file is present only once the chunk is complete (written to a temporary
    file and renamed), so a rerun of the same command after an interruption computes only the
    missing chunks. A rerun with other settings (or another source, shape or chunks) raises
    ValueError naming the store and the differing setting. Bad inputs raise ValueError naming
    the file.

    Example
    -------
    >>> specshade.dask.convert("scans.zarr", "scans-xyz.zarr", chunks=(256, 256))
    """
    output = output.lower()
    if output not in ("xyz", "rgb"):
        raise ValueError(f"output: expected 'xyz' or 'rgb', got '{output}'")
    if output == "xyz" and space is not None:
        raise ValueError("space: applies to output 'rgb' only")
    settings = dict(quantity=output.upper(), illuminant=illuminant, observer=observer, method=method,
                    interval_nm=None if interval is None else float(interval),
                    range_nm=None if range_nm is None else [float(v) for v in range_nm],
                    space=(space or "srgb") if output == "rgb" else None)
    if not isinstance(illuminant, str):
        raise ValueError("illuminant: convert takes an illuminant name")
    # The settings themselves, checked once here (on a flat spectrum) rather than on each worker.
    _convert_block(np.ones((1, 2)), settings, np.array([400.0, 700.0]))

    source = os.path.abspath(os.fspath(source))
    kind, items = _open_input(source)
    local, client, own_client = _connect(scheduler)
    try:
        return _plan_and_run(source, os.fspath(target), kind, items, settings, chunks, local, client, quiet)
    finally:
        if own_client:
            client.close()


def _parse_range(text):
    try:
        start, end = (float(v) for v in text.split("-"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected START-END in nm (e.g. 380-780), got '{text}'") from None
    return start, end


def _parse_chunk(text):
    try:
        sizes = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROWS,COLS (positive integers), got '{text}'") from None
    if any(s < 1 for s in sizes):
        raise argparse.ArgumentTypeError(f"expected positive sizes, got '{text}'")
    return sizes


def main(argv=None):
    """``python3 -m specshade.dask convert ...``; returns the exit status (0, 1 error, 2 bad input)."""
    parser = argparse.ArgumentParser(prog=f"python3 -m {_PROGRAM}",
                                     description="specshade over Dask: spectral archives to colours.")
    commands = parser.add_subparsers(dest="command", required=True)
    c = commands.add_parser(
        "convert", help="a Zarr store or a folder of ENVI / spectral EXR cubes to a Zarr store of XYZ or RGB",
        description="Converts IN (a Zarr array or group of float32/float64 reflectances, bands last, wavelengths "
                    f"in nm in the attribute '{WAVELENGTHS_ATTR}'; or a folder of .hdr / .exr cubes) into the Zarr "
                    "store OUT (XYZ with Y = 100 for the perfect diffuser, or linear RGB with Y = 1), chunk by chunk. "
                    "Rerun the same command after an interruption: only the missing chunks are computed.")
    c.add_argument("input", metavar="IN")
    c.add_argument("output_store", metavar="OUT")
    c.add_argument("--scheduler", metavar="ADDRESS",
                   help="a Dask distributed scheduler to connect to (tcp://host:8786), or threads, processes or "
                        "synchronous for a local one; default: local threads")
    c.add_argument("--chunk", type=_parse_chunk, metavar="ROWS,COLS",
                   help="output chunk size, one file and (Zarr input) one task each; default: the input's chunks "
                        "(Zarr) or full-width strips of about 16 MB of spectra (cubes)")
    c.add_argument("--illuminant", default="D65", help="an illuminant name: D65 (default), A, F11, D5000, ...")
    c.add_argument("--observer", default="cie1931-2", help="cie1931-2 (default) or cie1964-10")
    c.add_argument("--method", default="astm-e308", help="astm-e308 (default) or integration")
    c.add_argument("--interval", type=float, metavar="NM", help="computation interval in nm (default 5)")
    c.add_argument("--range", type=_parse_range, metavar="START-END", dest="range_nm",
                   help="computation range in nm (default 360-780)")
    c.add_argument("--output", choices=("xyz", "rgb"), default="xyz",
                   help="xyz: CIE XYZ, Y = 100 for the perfect diffuser (default); rgb: linear RGB, Y = 1")
    c.add_argument("--space", help="the RGB space of --output rgb: srgb (default), rec2020, display-p3, acescg, ...")
    c.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    args = parser.parse_args(argv)
    try:
        written = convert(args.input, args.output_store, scheduler=args.scheduler, chunks=args.chunk,
                          illuminant=args.illuminant, observer=args.observer, method=args.method,
                          interval=args.interval, range_nm=args.range_nm, output=args.output, space=args.space,
                          quiet=args.quiet)
    except ValueError as e:
        print(f"{_PROGRAM}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{_PROGRAM}: interrupted; the chunks written are complete: rerun the same command to finish",
              file=sys.stderr)
        return 130
    except Exception as e:  # I/O errors, a lost scheduler: say what, without a traceback
        print(f"{_PROGRAM}: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(f"{_PROGRAM}: done: {sum(len(v) for v in written.values())} chunks written", file=sys.stderr)
    return 0


if __name__ == "__main__":
    # Run as specshade.dask, not __main__, so that the tasks' functions pickle by reference.
    from specshade import dask as _module
    sys.exit(_module.main())
