# Type stubs of specshade.dask (python/specshade/dask.py); PEP 561 (py.typed).
import os
from typing import Any, Optional, Sequence, Tuple, Union

import dask.array
import numpy.typing as npt

_Array = Union[dask.array.Array, npt.ArrayLike]
_Path = Union[str, os.PathLike[str]]

WAVELENGTHS_ATTR: str
SETTINGS_ATTR: str

def spectra_to_XYZ(
    array: _Array,
    wavelengths: npt.ArrayLike,
    illuminant: Union[str, Tuple[npt.ArrayLike, npt.ArrayLike]] = ...,
    observer: str = ...,
    method: str = ...,
    interval: Optional[float] = ...,
    range_nm: Optional[Tuple[float, float]] = ...,
) -> dask.array.Array: ...
def XYZ_to_RGB(
    XYZ: _Array,
    space: str = ...,
    illuminant_white: Optional[npt.ArrayLike] = ...,
    adaptation: str = ...,
) -> dask.array.Array: ...
def convert(
    source: _Path,
    target: _Path,
    *,
    scheduler: Any = ...,
    chunks: Optional[Sequence[int]] = ...,
    illuminant: str = ...,
    observer: str = ...,
    method: str = ...,
    interval: Optional[float] = ...,
    range_nm: Optional[Tuple[float, float]] = ...,
    output: str = ...,
    space: Optional[str] = ...,
    quiet: bool = ...,
) -> dict[str, list[str]]: ...
def main(argv: Optional[Sequence[str]] = ...) -> int: ...
