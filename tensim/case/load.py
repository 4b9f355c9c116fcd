"""Read a case file: safe YAML, ``extends:``, ``--set`` overrides, strict validation.

``load_case(path, overrides)`` returns a frozen :class:`~tensim.case.schema.Case` in SI, or
raises :class:`~tensim.errors.CaseError` with one line per problem, each naming the file,
the field and the value (DESIGN rule 5). The user's dictionaries are never mutated.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from tensim.case.schema import Case
from tensim.errors import CaseError

#: Keys whose string values are paths relative to the case file that sets them.
PATH_KEYS: tuple[tuple[str, ...], ...] = (("platform", "hydro_database"),)

_MAX_EXTENDS_DEPTH = 16


def read_yaml(path: Path) -> dict[str, Any]:
    """Parse one YAML mapping safely (no object-construction tags)."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CaseError(f"{path}: file not found") from None
    except OSError as exc:
        raise CaseError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark
        where = f" at line {mark.line + 1}" if mark else ""
        raise CaseError(f"{path}: unsafe or unknown YAML tag{where}: {exc.problem}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or "unparsable"
        raise CaseError(f"{path}: invalid YAML{where}: {problem}") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise CaseError(
            f"{path}: a case file must be a mapping of sections (got {type(data).__name__})"
        )
    return data


def _resolve_paths(data: dict[str, Any], base: Path) -> dict[str, Any]:
    for keys in PATH_KEYS:
        node: Any = data
        for key in keys[:-1]:
            node = node.get(key) if isinstance(node, dict) else None
        if isinstance(node, dict) and isinstance(node.get(keys[-1]), str):
            value = Path(node[keys[-1]])
            if not value.is_absolute():
                node[keys[-1]] = str((base / value).resolve())
    return data


def deep_merge(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """A new dict: ``override`` merged into ``base`` (mappings merge, other values replace)."""
    merged = copy.deepcopy(dict(base))
    for key, value in override.items():
        if isinstance(value, Mapping) and isinstance(merged.get(key), Mapping):
            merged[key] = deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def _read_with_extends(path: Path, depth: int = 0) -> dict[str, Any]:
    if depth > _MAX_EXTENDS_DEPTH:
        raise CaseError(f"{path}: extends: chain deeper than {_MAX_EXTENDS_DEPTH} (a cycle?)")
    data = _resolve_paths(read_yaml(path), path.parent)
    parents = data.pop("extends", None)
    if parents is None:
        return data
    if isinstance(parents, str):
        parents = [parents]
    if not isinstance(parents, list) or not all(isinstance(p, str) for p in parents):
        raise CaseError(f"{path}: extends: must be a file path or a list of them (got {parents!r})")
    merged: dict[str, Any] = {}
    for parent in parents:
        parent_path = (path.parent / parent).resolve()
        if not parent_path.is_file():
            raise CaseError(f"{path}: extends: file not found (got {parent!r} -> {parent_path})")
        merged = deep_merge(merged, _read_with_extends(parent_path, depth + 1))
    return deep_merge(merged, data)


def parse_override(text: str) -> tuple[list[str], Any]:
    """Split ``key.path=value`` into its path and its YAML-parsed value."""
    key, sep, raw = text.partition("=")
    parts = key.strip().split(".")
    if not sep or not all(p.strip() and p.strip().isidentifier() for p in parts):
        raise CaseError(f"--set {text!r}: expected key.path=value with a dotted key path")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError:
        raise CaseError(f"--set {text!r}: value is not valid YAML") from None
    return [p.strip() for p in parts], value


def apply_overrides(data: Mapping[str, Any], overrides: Iterable[str]) -> dict[str, Any]:
    """A new dict with each ``key.path=value`` set (sections created when absent)."""
    result = copy.deepcopy(dict(data))
    for text in overrides:
        parts, value = parse_override(text)
        node = result
        for i, part in enumerate(parts[:-1]):
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                where = ".".join(parts[: i + 1])
                raise CaseError(f"--set {text!r}: {where} is not a section (it is {child!r})")
            node = child
        node[parts[-1]] = value
    return result


def _format_value(value: Any) -> str:
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def validation_problems(source: str, error: ValidationError) -> list[str]:
    """One line per pydantic error: ``source: field.path: message (got value)``."""
    lines = []
    for item in error.errors(include_url=False):
        loc = ".".join(str(p) for p in item["loc"] if not _is_union_tag(p)) or "(case)"
        message = str(item["msg"]).removeprefix("Value error, ")
        if item["type"] == "extra_forbidden":
            message = "unknown key"
        elif item["type"] == "missing":
            message = "required field is missing"
        value = item.get("input")
        skip = item["type"] == "missing" or "(got" in message or isinstance(value, dict)
        got = "" if skip else f" (got {_format_value(value)})"
        lines.append(f"{source}: {loc}: {message}{got}")
    return lines


def _is_union_tag(part: Any) -> bool:
    text = str(part)
    return text in {"float", "int", "str", "none", "bool"} or text.startswith(
        ("function-", "constrained-", "tuple[")
    )


def validate(data: Mapping[str, Any], source: str) -> Case:
    """Validate a case dictionary; ``source`` names it in messages."""
    try:
        case = Case.model_validate(dict(data))
    except ValidationError as exc:
        raise CaseError(validation_problems(source, exc)) from None
    case._source = source
    return case


def case_dict(path: str | Path, overrides: Iterable[str] | None = None) -> dict[str, Any]:
    """The merged, overridden, not yet validated case dictionary of ``path``."""
    case_path = Path(path)
    data = _read_with_extends(case_path.resolve() if case_path.exists() else case_path)
    data.setdefault("name", case_path.stem)
    return apply_overrides(data, overrides or ())


def load_case(path: str | Path, overrides: Iterable[str] | None = None) -> Case:
    """Load, merge, override and validate a case file (docs/user-guide.md#case-files)."""
    return validate(case_dict(path, overrides), str(path))
