"""Type stubs of stagesim.dask (see dask.py)."""

from typing import Any, Mapping, Optional

def sweep(
    spec: Mapping[str, Any],
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    points_per_task: Optional[int] = None,
) -> dict[str, Any]: ...
def study(
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    shards: Optional[int] = None,
    raw: bool = False,
    **options: Any,
) -> dict[str, Any]: ...
def degrade(
    client: Any,
    scenario: Optional[Mapping[str, Any]] = None,
    shards: Optional[int] = None,
    raw: bool = False,
    **options: Any,
) -> dict[str, Any]: ...
