"""Exception hierarchy: every error this package raises derives from :class:`MpcError`."""

from __future__ import annotations


class MpcError(Exception):
    """Base class of all errors raised by ``mpc``."""


class ConfigError(MpcError):
    """Invalid configuration: names the source file, the field and what is allowed.

    Attributes:
        source: file (or ``--set`` flag) the value came from, or ``None``.
        field: dotted field path, e.g. ``gait.speed_mps``, or ``None``.
        reason: what is wrong and what is allowed.
    """

    def __init__(self, reason: str, *, source: str | None = None, field: str | None = None):
        self.source = source
        self.field = field
        self.reason = reason
        super().__init__(self._format())

    def _format(self) -> str:
        where = []
        if self.source:
            where.append(str(self.source))
        if self.field:
            where.append(f"field '{self.field}'")
        prefix = ": ".join(where)
        return f"{prefix}: {self.reason}" if prefix else self.reason

    def with_context(self, *, source: str | None = None, field_prefix: str | None = None):
        """Return a copy with the source filled in and/or the field path prefixed."""
        field = self.field
        if field_prefix:
            field = f"{field_prefix}.{field}" if field else field_prefix
        return ConfigError(self.reason, source=self.source or source, field=field)


class ScenarioNotFoundError(ConfigError):
    """A scenario name or path that does not resolve to a file."""


class SolverError(MpcError):
    """A numerical solver failed; wraps the underlying solver's error."""
