"""stagesim: stage-based electrospray propulsion design for CubeSats, from Python.

The same library the ``stagesim`` command line runs: a scenario is a dict (the TOML scenario
format's sections and keys; a partial dict is laid over the embedded default, as a partial file
is), every analysis is called by its subcommand's name with the subcommand's flags as keyword
arguments (``--mc-samples`` is ``mc_samples``), and its result is the dict the subcommand prints
with ``--json``, number for number. Two conversions make results easy to compute with:

* a list of numbers comes back as a NumPy array;
* a list of records (dicts of numbers with the same keys, e.g. a time series of snapshots)
  comes back as a dict of NumPy arrays, one per key.

(``mission`` is the one command whose ``--json`` wraps its result: ``{"mission": ...,
"figures_skipped": [...]}``, the figures ``--out`` could not draw; Python gives the result.)

Errors are :class:`StagesimError` with the message the command line prints.

>>> import stagesim
>>> m = stagesim.analyse("mission", {"stages": {"count": 6}}, mc_samples=20_000)
>>> round(m["achieves"]["delta_v_capability_m_s"])  # doctest: +SKIP
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Mapping, Optional, Union

import numpy as np

from . import _stagesim
from ._stagesim import StagesimError

__all__ = [
    "ANALYSES",
    "StagesimError",
    "analyse",
    "arrays",
    "default_scenario",
    "design",
    "load_scenario",
    "report",
    "resolve",
    "scenario_toml",
    "sweep",
]

#: The analyses :func:`analyse` runs, by the ``stagesim`` subcommand that prints them.
ANALYSES: tuple = tuple(_stagesim.ANALYSES)

Scenario = Mapping[str, Any]
PathLike = Union[str, "os.PathLike[str]"]


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def arrays(value: Any) -> Any:
    """The result conversion :func:`analyse` applies: lists of numbers become NumPy arrays,
    lists of same-keyed numeric records become dicts of arrays; everything else is kept."""
    if isinstance(value, dict):
        return {k: arrays(v) for k, v in value.items()}
    if isinstance(value, list):
        if value and all(_is_number(x) for x in value):
            return np.asarray(value, dtype=np.float64 if any(isinstance(x, float) for x in value) else np.int64)
        if (
            value
            and all(isinstance(x, dict) for x in value)
            and all(x.keys() == value[0].keys() for x in value)
            and all(_is_number(v) or v is None for x in value for v in x.values())
        ):
            return {
                k: np.asarray([np.nan if x[k] is None else x[k] for x in value], dtype=np.float64)
                for k in value[0]
            }
        return [arrays(x) for x in value]
    return value


def _plain(x: Any) -> Any:
    """NumPy scalars and arrays as the Python numbers and lists JSON takes."""
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"{type(x).__name__} is not a number, a string, a list or a dict")


def _json(value: Any) -> str:
    try:
        return json.dumps(value, default=_plain)
    except (TypeError, ValueError) as e:
        raise StagesimError(f"not representable as JSON: {e}") from None


def _scenario_json(scenario: Optional[Scenario]) -> str:
    return _json({} if scenario is None else dict(scenario))


def default_scenario() -> dict:
    """The embedded default scenario (the 3U CubeSat baseline of paper Table 1), complete."""
    return json.loads(_stagesim.default_scenario())


def load_scenario(path_or_toml_text: Union[PathLike, str]) -> dict:
    """A scenario from a TOML file, or from TOML text, validated and completed from the
    default. A ``str`` is a path when it is one line with no ``=`` or ``[`` (TOML text has
    them), or a file of that name exists."""
    source = path_or_toml_text
    if isinstance(source, os.PathLike) or (
        isinstance(source, str)
        and "\n" not in source
        and (not any(c in source for c in "=[") or Path(source).is_file())
    ):
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as e:
            raise StagesimError(f"reading the scenario file {path}: {e}") from None
        try:
            return json.loads(_stagesim.load_scenario_toml(text))
        except StagesimError as e:
            raise StagesimError(f"scenario file {path}: {e}") from None
    return json.loads(_stagesim.load_scenario_toml(str(source)))


def scenario_toml(scenario: Optional[Scenario] = None) -> str:
    """The scenario as the TOML text a file would hold (every key)."""
    return _stagesim.scenario_toml(_scenario_json(scenario))


def resolve(scenario: Optional[Scenario] = None) -> dict:
    """The design the scenario resolves to: every derived value (effective thrust, fuel, stage
    count, Delta-V target) with the rule that gave it."""
    return json.loads(_stagesim.resolve(_scenario_json(scenario)))


def analyse(name: str, scenario: Optional[Scenario] = None, /, *, raw: bool = False, **options: Any) -> dict:
    """Runs analysis ``name`` (one of :data:`ANALYSES`) on ``scenario`` (``None``: the default)
    with the subcommand's flags as keyword arguments; ``psd=`` (modes) and ``mjcf=`` (eject) are
    file paths, as on the command line. ``raw=True`` gives the JSON as parsed, without the array
    conversion. The GIL is released while it runs."""
    if name not in ANALYSES:
        raise StagesimError(f"no analysis `{name}`: expected one of {', '.join(ANALYSES)}")
    psd = options.pop("psd", None)
    mjcf = options.pop("mjcf", None)
    text = _stagesim.analyse(
        name,
        _scenario_json(scenario),
        _json(options),
        None if psd is None else os.fspath(psd),
        None if mjcf is None else os.fspath(mjcf),
    )
    result = json.loads(text)
    return result if raw else arrays(result)


def design(scenario: Optional[Scenario] = None, /, **options: Any) -> dict:
    """Design synthesis (``stagesim design``): the lightest (or smallest) design within the
    scenario's ``[design]`` bounds that passes every check, with the changes to make."""
    return analyse("design", scenario, **options)


def report(scenario: Optional[Scenario], out_dir: PathLike, quick: bool = False, seed: int = 1) -> dict:
    """Writes the design review into ``out_dir`` (``index.html``, the figures, ``report.json``,
    ``scenario.toml``) as ``stagesim report --out DIR`` does, and gives ``report.json``."""
    return json.loads(_stagesim.report(_scenario_json(scenario), os.fspath(out_dir), quick, seed))


def _table(t: dict) -> dict:
    rows = t["rows"]
    columns: dict = {"point": np.asarray([r["point"]["index"] for r in rows], dtype=np.int64)}
    for i, key in enumerate(t["keys"]):
        values = [r["point"]["values"][i][1] for r in rows]
        columns[key] = arrays(values) if all(_is_number(v) for v in values) else values
    for j, name in enumerate(t["collect"]):
        columns[name] = np.asarray([np.nan if r["values"][j] is None else r["values"][j] for r in rows], dtype=np.float64)
    return {
        "keys": t["keys"],
        "collect": t["collect"],
        "columns": columns,
        "errors": [r["error"] for r in rows],
    }


def sweep(spec: Mapping[str, Any], scenario: Optional[Scenario] = None) -> dict:
    """A trade study (``stagesim sweep``): ``spec`` is the sweep spec as a dict (``analyses``,
    ``options``, ``vary``, ``sample``, ``collect``, as in the TOML file), run on ``scenario``
    (``None``: the default) with the points in parallel on this machine. The table: ``keys``
    (the varied scenario keys), ``collect`` (the figures of merit), ``columns`` (``point``, each
    key and each figure of merit as an array; NaN where a point failed) and ``errors`` (None, or
    why the point gave no values). ``pandas.DataFrame(t["columns"])`` is the table as a frame.
    :func:`stagesim.dask.sweep` runs the same spec on a cluster, with the same numbers."""
    return _table(json.loads(_stagesim.sweep(_scenario_json(scenario), _json(dict(spec)))))
