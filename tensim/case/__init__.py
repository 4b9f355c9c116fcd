"""Case files: schema, loading, units."""

from tensim.case.load import load_case
from tensim.case.schema import Case

__all__ = ["Case", "load_case"]
