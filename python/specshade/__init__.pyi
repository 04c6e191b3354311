# Type stubs of the specshade package (python/specshade/__init__.py); PEP 561 (py.typed).
import os
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Array = npt.ArrayLike
_Float64 = npt.NDArray[np.float64]

def spectra_to_XYZ(
    values: _Array,
    wavelengths: _Array,
    illuminant: Union[str, Tuple[_Array, _Array]] = ...,
    observer: str = ...,
    method: str = ...,
    interval: Optional[float] = ...,
    range_nm: Optional[Tuple[float, float]] = ...,
) -> _Float64: ...
def XYZ_to_xy(XYZ: _Array, black_xy: Optional[Sequence[float]] = ...) -> _Float64: ...
def XYZ_to_Lab(XYZ: _Array, white: Optional[_Array] = ...) -> _Float64: ...
def delta_E(Lab1: _Array, Lab2: _Array, method: str = ...) -> _Float64: ...
def illuminant(name: str) -> Tuple[_Float64, _Float64]: ...
def illuminant_names() -> list[str]: ...
def dataset(name: str) -> Tuple[_Float64, _Float64, list[str]]: ...
def dataset_names() -> list[str]: ...
def render(
    scene: Union[str, os.PathLike[str], dict[str, Any]],
    path: str = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
) -> npt.NDArray[np.float32]: ...
