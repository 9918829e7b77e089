"""Type stubs of the stagesim package (see __init__.py for what each call does)."""

import os
from typing import Any, Literal, Mapping, Optional, Union

Scenario = Mapping[str, Any]
PathLike = Union[str, os.PathLike[str]]
Analysis = Literal[
    "mission", "degrade", "fuse", "modes", "escape", "eject", "study", "simulate", "nea", "design"
]

ANALYSES: tuple[str, ...]

class StagesimError(Exception):
    """What stagesim refused, with the message the command line prints."""

def arrays(value: Any) -> Any: ...
def default_scenario() -> dict[str, Any]: ...
def load_scenario(path_or_toml_text: Union[PathLike, str]) -> dict[str, Any]: ...
def scenario_toml(scenario: Optional[Scenario] = None) -> str: ...
def resolve(scenario: Optional[Scenario] = None) -> dict[str, Any]: ...
def analyse(
    name: Analysis, scenario: Optional[Scenario] = None, /, *, raw: bool = False, **options: Any
) -> dict[str, Any]: ...
def design(scenario: Optional[Scenario] = None, /, **options: Any) -> dict[str, Any]: ...
def report(
    scenario: Optional[Scenario], out_dir: PathLike, quick: bool = False, seed: int = 1
) -> dict[str, Any]: ...
