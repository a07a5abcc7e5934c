"""The config's YAML read strictly, and the one error type of a bad config value.

A missing file, invalid YAML, a key given twice in one mapping, aliases that expand past
:data:`MAX_VALUES` values, NaN or infinity anywhere: each is one :class:`ConfigError` line
naming the file or the key.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Mapping

import yaml

__all__ = ["ConfigError", "check_finite", "load_yaml"]


class ConfigError(ValueError):
    """A config value is invalid; the message is one line naming key and value."""

    def __init__(self, key: str, value: Any, problem: str):
        self.key, self.value, self.problem = key, value, problem
        shown = "" if value is _MISSING else f" = {value!r}"
        super().__init__(f"config error: {key}{shown}: {problem}")


_MISSING = object()


def check_finite(value: Any, key: str = "<config>", _seen: set | None = None) -> None:
    """Reject NaN and infinity anywhere in a config (YAML's .nan and .inf are floats, and a
    JSON schema's number bounds do not catch them). A mapping or list shared by YAML aliases is
    visited once."""
    seen = set() if _seen is None else _seen
    if isinstance(value, (Mapping, list, tuple)):
        if id(value) in seen:
            return
        seen.add(id(value))
    if isinstance(value, Mapping):
        for k, v in value.items():
            check_finite(v, f"{key}.{k}" if key != "<config>" else str(k), seen)
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            check_finite(v, f"{key}[{i}]", seen)
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(key, value, "must be a finite number")
    elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > MAX_INTEGER:
        # Past a double's range no stage can compute with it (and Python refuses to print it).
        raise ConfigError(key, f"<a {len(str(abs(value)))}-digit integer>", f"must be at most {MAX_INTEGER:.3g} in size")


#: The largest integer a config may hold: the largest a double represents exactly.
MAX_INTEGER = 2**53

#: The largest config file read (a config is a few kilobytes; /dev/zero is endless).
MAX_CONFIG_BYTES = 10 * 2**20

#: The most values a config may hold once its YAML aliases are expanded.
MAX_VALUES = 10**6


def _expanded_size(node: yaml.Node, seen: dict) -> int:
    """The number of values under ``node`` with every alias expanded, each shared node counted
    once and multiplied by its uses (so that nine levels of ten aliases cost ninety visits)."""
    key = id(node)
    if key in seen:
        return seen[key]
    seen[key] = 1  # a recursive alias counts once
    if isinstance(node, yaml.MappingNode):
        total = 1 + sum(_expanded_size(k, seen) + _expanded_size(v, seen) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        total = 1 + sum(_expanded_size(v, seen) for v in node.value)
    else:
        total = 1
    seen[key] = total
    return total


# libyaml's parser where PyYAML has it: ten times faster, and parsing is most of a no-op run's config check
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_SafeLoader):
    """YAML's safe loader that refuses a key given twice in one mapping."""


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise ConfigError(f"{key}", _MISSING, f"duplicate key at line {key_node.start_mark.line + 1} "
                              f"(first at line {seen[key]}): YAML would silently keep the last value")
        seen[key] = key_node.start_mark.line + 1
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load_yaml(path: str | Path) -> Any:
    """Parse a YAML config file strictly: a missing file, invalid YAML or a duplicate key is a
    one-line :class:`ConfigError` naming the file (and the key and its line)."""
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise ConfigError("config file", str(path), exc.strerror or "cannot be read") from None
    if len(data) > MAX_CONFIG_BYTES:
        raise ConfigError("config file", str(path), f"is larger than {MAX_CONFIG_BYTES // 2**20} MiB: no config is")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError("config file", str(path), f"is not UTF-8 text (byte {exc.start}): a config is YAML") from None
    try:
        loader = _StrictLoader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                return None
            size = _expanded_size(node, {})
            if size > MAX_VALUES:
                raise ConfigError("config file", str(path), f"expands to {size:.3g} values through its YAML aliases "
                                  f"(more than {MAX_VALUES:g}): an alias bomb is refused before it is expanded")
            try:
                return loader.construct_document(node)
            except ValueError as exc:  # an integer past Python's 4300 digits
                raise ConfigError("config file", str(path), f"holds a value that cannot be read ({exc})") from None
        finally:
            loader.dispose()
    except ConfigError as exc:
        if exc.key == "config file":
            raise

        raise ConfigError(f"config file {path}: {exc.key}", _MISSING, exc.problem) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        raise ConfigError("config file", str(path), f"is not valid YAML{where}") from None
