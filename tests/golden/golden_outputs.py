#!/usr/bin/env python3
"""Records every output of the main job and of the scene renders, and compares two recordings.

A refactoring must not change what specshade computes. This script runs one `specshade`
binary over a fixed set of commands (the README's main job, and every scene in
data/scenes/ rendered on every path, compared and converted) and writes a manifest of
what they produced; `compare` then says, file by file, whether two recordings agree.

    golden_outputs.py record BUILD_DIR/cli/specshade OUT_DIR
    golden_outputs.py compare OLD_DIR NEW_DIR

compare exits 1 when a file differs.

What "the same" means, per kind of file:
  - EXR, CSV, JSON, SVG, text: the bytes; where the bytes differ, CSV and JSON files count as
    "equal to 1e-12" when only their numbers differ, each by at most 1e-12 relative (a
    formula merely reordered);
  - PNG: the decoded pixels, the image size and format, and the text chunks (an encoder
    may compress the same image to other bytes);
  - HTML: the bytes once every embedded PNG (data:image/png;base64,...) is replaced by the
    digest of its decoded pixels and the render times a report states ("spectral 0.040 s")
    by "T s".
Figure contact sheets carry their labels in the pixels, so a change of the label renderer
shows as a pixel difference there and nowhere else.

Standard library only (Debian's python3): PNGs are decoded here (8- and 16-bit, any colour
type, no interlace, which is what specshade writes).
"""
import base64
import hashlib
import json
import os
import re
import struct
import subprocess
import sys
import zlib

SCENES = ["paper_colours_under_A", "paper_metals_under_D65_and_A", "paper_translucency_under_F11"]
PATHS = ["rgb", "spectral", "exact", "auto"]


def commands(binary, repo, out):
    """(name, argv) of every recorded run; outputs go below out/name."""
    runs = [
        ("colour", [binary, "colour", "-o", f"{out}/colour/colorchecker.csv"]),
        ("colour", [binary, "colour", "--format", "json", "-o", f"{out}/colour/colorchecker.json"]),
        ("colour", [binary, "colour", "--illuminant", "A", "--interval", "10", "--range", "380-780",
                    "--space", "cie-rgb", "-o", f"{out}/colour/colorchecker_A_10nm.csv"]),
        ("figures", [binary, "figures", "--out", f"{out}/figures"]),
        ("atlas", [binary, "atlas", "--out", f"{out}/atlas", "--json", f"{out}/atlas_metrics.json"]),
    ]
    for scene in SCENES:
        path = f"{repo}/data/scenes/{scene}.json"
        for render_path in PATHS:
            argv = [binary, "render", path, "--path", render_path, "-o", f"{out}/render/{scene}_{render_path}.exr",
                    "--png", f"{out}/render/{scene}_{render_path}.png"]
            if render_path == "spectral":
                argv += ["--spectral-exr", f"{out}/render/{scene}_{render_path}_spectral.exr"]
            runs.append(("render", argv))
        runs.append(("render", [binary, "render", path, "--path", "rgb", "--display", "colorimetric",
                                "-o", f"{out}/render/{scene}_rgb_half.exr", "--half",
                                "--png", f"{out}/render/{scene}_rgb_colorimetric.png"]))
        for lights in ["white", "main", "actual"]:
            runs.append(("compare", [binary, "compare", path, "--lights", lights,
                                     "--report", f"{out}/compare/{scene}_{lights}",
                                     "--json", f"{out}/compare/{scene}_{lights}.json"]))
    return runs


def png_digest(data):
    """Digest of a PNG's size, format, decoded pixels and text chunks."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, texts, header = 8, [], [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind in (b"tEXt", b"iTXt", b"zTXt"):
            texts.append(kind + (zlib.decompress(body.split(b"\0", 2)[-1][1:]) if kind == b"zTXt" else body))
        elif kind == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = struct.unpack(">IIBBBBB", header)
    if interlace:
        raise ValueError("interlaced PNG")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour_type]
    bpp = max(1, channels * depth // 8)
    stride = (width * channels * depth + 7) // 8
    raw = zlib.decompress(b"".join(idat))
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    digest = hashlib.sha256(header[:10])
    digest.update(b"".join(rows))
    for text in sorted(texts):
        digest.update(text)
    return "png:" + digest.hexdigest()


DATA_URI = re.compile(rb"data:image/png;base64,([A-Za-z0-9+/=]+)")
RENDER_TIME = re.compile(rb"\b[0-9]+\.[0-9]+ s\b")


def file_digest(path):
    data = open(path, "rb").read()
    if path.endswith(".png"):
        return png_digest(data)
    if path.endswith(".html"):
        data = DATA_URI.sub(lambda m: png_digest(base64.b64decode(m.group(1))).encode(), data)
        data = RENDER_TIME.sub(b"T s", data)
        return "html:" + hashlib.sha256(data).hexdigest()
    return "bytes:" + hashlib.sha256(data).hexdigest()


def record(binary, out):
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    binary = os.path.abspath(binary)
    out = os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    for sub in ["colour", "render", "compare"]:
        os.makedirs(f"{out}/{sub}", exist_ok=True)
    stdout = {}
    for name, argv in commands(binary, repo, out):
        run = subprocess.run(argv, capture_output=True, text=True, cwd=repo)
        if run.returncode != 0:
            sys.exit(f"golden_outputs: {' '.join(argv[1:])} exited {run.returncode}:\n{run.stderr}")
        key = " ".join(a.replace(out, "OUT").replace(repo, "REPO") for a in argv[1:])
        stdout[key] = hashlib.sha256(run.stdout.replace(out, "OUT").encode()).hexdigest()
    manifest = {"stdout": stdout, "files": {}}
    for root, _, files in os.walk(out):
        for f in files:
            path = os.path.join(root, f)
            rel = os.path.relpath(path, out)
            if rel != "manifest.json":
                manifest["files"][rel] = file_digest(path)
    with open(f"{out}/manifest.json.tmp", "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
    os.replace(f"{out}/manifest.json.tmp", f"{out}/manifest.json")
    print(f"golden_outputs: {len(manifest['files'])} files and {len(stdout)} runs recorded in {out}")


NUMBER = re.compile(r"-?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


def numbers_close(old_path, new_path, tolerance):
    """Whether two text files are the same but for numbers within tolerance (relative, with
    an absolute floor of tolerance): the largest relative difference, or None if the text
    around the numbers differs."""
    a, b = open(old_path).read(), open(new_path).read()
    if NUMBER.sub("#", a) != NUMBER.sub("#", b):
        return None
    worst = 0.0
    for x, y in zip(NUMBER.findall(a), NUMBER.findall(b)):
        if x != y:
            x, y = float(x), float(y)
            worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1.0))
    return worst if worst <= tolerance else None


def compare(old_dir, new_dir, tolerance=1e-12):
    """Files identical, or (CSV, JSON) equal to `tolerance` where a formula is reordered."""
    old = json.load(open(f"{old_dir}/manifest.json"))
    new = json.load(open(f"{new_dir}/manifest.json"))
    differ = close = 0
    for section in ["files", "stdout"]:
        for key in sorted(set(old[section]) | set(new[section])):
            a, b = old[section].get(key), new[section].get(key)
            if a == b:
                continue
            if a is not None and b is not None and section == "files" and key.endswith((".csv", ".json")):
                worst = numbers_close(f"{old_dir}/{key}", f"{new_dir}/{key}", tolerance)
                if worst is not None:
                    close += 1
                    print(f"{section}: {key}: equal to {tolerance:g} (largest relative difference {worst:.3g})")
                    continue
            differ += 1
            state = "missing in new" if b is None else "new" if a is None else "differs"
            print(f"{section}: {key}: {state}")
    same = len(old["files"]) + len(old["stdout"]) - differ - close
    print(f"golden_outputs: {same} identical, {close} equal to {tolerance:g}, {differ} different")
    return 1 if differ else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "record":
        record(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    else:
        sys.exit(__doc__)
