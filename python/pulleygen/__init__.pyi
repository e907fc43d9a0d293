from os import PathLike
from typing import Any

class SpecError(ValueError):
    """A spec the library refuses; the message is the CLI's, located in the file."""

def check(text: str, file: str = "spec.yaml", budget: bool = True) -> dict[str, Any]: ...
def check_file(path: str | PathLike[str], budget: bool = True) -> dict[str, Any]: ...
