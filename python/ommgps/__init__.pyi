# Type stubs of the package ommgps (the API lives in _api.py, imported on first use).
import os
from typing import Any, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

PathLike = Union[str, os.PathLike]
Paths = Union[PathLike, Sequence[PathLike]]
Time = Union[str, Tuple[int, float]]
ParamValue = Union[str, float, int, bool]

class InputError(ValueError): ...

class MatchResult:
    tables: Dict[str, Any]  # name -> pandas.DataFrame or geopandas.GeoDataFrame
    report: Dict[str, Any]
    crs: str
    positions: Any
    raw_fixes: Any
    postprocessed: Any
    beacons: Any
    def __getattr__(self, name: str) -> Any: ...

def match(route: PathLike, dtm: Optional[PathLike] = ..., obs: Optional[PathLike] = ...,
          nav: Optional[Paths] = ..., fixes: Optional[PathLike] = ...,
          odometer: Optional[PathLike] = ..., beacons: Optional[PathLike] = ...,
          truth: Optional[PathLike] = ..., params: Optional[Mapping[str, ParamValue]] = ...,
          estimator: Optional[str] = ..., *, fix_time_field: str = ...,
          pulses_per_metre: Optional[float] = ..., config: Optional[PathLike] = ...,
          postprocess: bool = ..., layer: Optional[str] = ..., shape_id: Optional[str] = ...,
          reverse: bool = ..., crs: Optional[str] = ..., geoid: Optional[Union[str, float]] = ...,
          proj_paths: Paths = ..., geo: Optional[bool] = ...) -> MatchResult: ...

class Engine:
    columns: List[str]
    def __init__(self, route: PathLike, dtm: Optional[PathLike] = ..., nav: Optional[Paths] = ...,
                 params: Optional[Mapping[str, ParamValue]] = ..., estimator: Optional[str] = ...,
                 *, config: Optional[PathLike] = ..., layer: Optional[str] = ...,
                 shape_id: Optional[str] = ..., reverse: bool = ..., crs: Optional[str] = ...,
                 geoid: Optional[Union[str, float]] = ..., proj_paths: Paths = ...,
                 smooth: bool = ...) -> None: ...
    def push(self, time: Time, observations: Optional[Mapping[str, Mapping[str, float]]] = ...,
             fix: Optional[Mapping[str, Optional[float]]] = ...,
             odometer_m: Optional[float] = ...) -> Dict[str, Any]: ...
    def smoothed(self) -> List[Dict[str, Any]]: ...
    def raw_fixes(self) -> List[Dict[str, Any]]: ...
    def finish(self) -> List[Dict[str, Any]]: ...
    @property
    def crs(self) -> str: ...

def epochs(obs: Optional[PathLike] = ..., fixes: Optional[PathLike] = ...,
           odometer: Optional[PathLike] = ..., params: Optional[Mapping[str, ParamValue]] = ...,
           *, fix_time_field: str = ..., pulses_per_metre: Optional[float] = ...,
           config: Optional[PathLike] = ...) -> Iterator[Dict[str, Any]]: ...

def params() -> List[Dict[str, str]]: ...

def simulate(route: PathLike, out: PathLike, preset: str = ..., seed: Optional[int] = ...,
             start: Optional[str] = ..., dtm: Optional[PathLike] = ...,
             params: Optional[Mapping[str, float]] = ...) -> Dict[str, float]: ...

def classFactory(iface: Any) -> Any: ...
