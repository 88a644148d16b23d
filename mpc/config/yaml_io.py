"""YAML for scenario files and ``--set`` values: numbers in every spelling, no duplicates.

PyYAML follows YAML 1.1, where ``1e-3`` and ``1e30`` (no dot) are strings; here they are
numbers, as in YAML 1.2 and Python (``1e-3``, ``.5``, ``+2``, ``1_000``, ``0x1F``,
``0o17``, ``.inf``). A key given twice in one mapping is an error (PyYAML keeps the
last silently).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from mpc.errors import ConfigError

_FLOAT = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?[0-9][0-9_]*\.(?:[0-9_]*)?(?:[eE][-+]?[0-9]+)?
        |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
    re.X,
)
_INT = re.compile(r"^(?:[-+]?[0-9][0-9_]*|[-+]?0x[0-9a-fA-F_]+|[-+]?0o[0-7_]+|[-+]?0b[01_]+)$")
_NUMBER_START = list("-+0123456789.")


class ScenarioYamlLoader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 numbers and an error on duplicate keys."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise ConfigError(
                    f"key {key!r} is given twice (lines {seen[key]} and {line}); give each "
                    "field once"
                )
            seen[key] = line
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        text = str(self.construct_scalar(node)).replace("_", "")
        sign = -1 if text.startswith("-") else 1
        digits = text.lstrip("+-").lower()
        for prefix, base in (("0x", 16), ("0o", 8), ("0b", 2)):
            if digits.startswith(prefix):
                return sign * int(digits[2:], base)
        return sign * int(digits, 10)


_NUMBER_TAGS = ("tag:yaml.org,2002:float", "tag:yaml.org,2002:int")
# Own copies of the resolver table, so SafeLoader itself is left as it was.
ScenarioYamlLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in _NUMBER_TAGS]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
ScenarioYamlLoader.add_implicit_resolver("tag:yaml.org,2002:int", _INT, _NUMBER_START)
ScenarioYamlLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, _NUMBER_START)
ScenarioYamlLoader.add_constructor("tag:yaml.org,2002:int", ScenarioYamlLoader.construct_yaml_int)


def load_yaml(text: str) -> Any:
    """Parse YAML text (raises ``yaml.YAMLError`` or :class:`ConfigError`)."""
    return yaml.load(text, Loader=ScenarioYamlLoader)


def read_yaml_file(path: Path) -> Any:
    """A YAML file's data; an unreadable file or bad YAML is a :class:`ConfigError`
    naming the file."""
    source = str(path)
    try:
        return load_yaml(path.read_text())
    except (OSError, UnicodeDecodeError) as err:
        raise ConfigError(f"cannot read file: {err}", source=source) from None
    except yaml.YAMLError as err:
        raise ConfigError(f"not valid YAML: {err}".replace("\n", " "), source=source) from None
    except ConfigError as err:
        raise err.with_context(source=source) from None
