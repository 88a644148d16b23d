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

    def __init__(
        self,
        reason: str,
        *,
        source: str | None = None,
        field: str | None = None,
        also: tuple[str, ...] = (),
    ):
        self.source = source
        self.field = field
        self.also = tuple(also)  # other fields the reason involves (a cross-field check)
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

    def with_context(
        self, *, source: str | None = None, field_prefix: str | None = None
    ) -> ConfigError:
        """A copy with the source filled in (if unset) and/or the field paths prefixed."""

        def prefixed(name: str | None) -> str | None:
            if not field_prefix:
                return name
            return f"{field_prefix}.{name}" if name else field_prefix

        return type(self)(
            self.reason,
            source=self.source or source,
            field=prefixed(self.field),
            also=tuple(prefixed(a) or "" for a in self.also),
        )

    def blamed_on(self, source: str, field: str | None) -> ConfigError:
        """The same error attributed to ``source`` and ``field``."""
        others = tuple(f for f in (self.field, *self.also) if f and f != field)
        return type(self)(self.reason, source=source, field=field, also=others)


class ScenarioNotFoundError(ConfigError):
    """A scenario name or path that does not resolve to a file."""


class OutputError(MpcError):
    """An output path ``mpc`` must not or cannot write (checked before any work).

    Attributes:
        source: the flag or argument that named the path (``--out``), or ``None``.
        reason: what is wrong and what to do instead.
    """

    def __init__(self, reason: str, *, source: str | None = None):
        self.source = source
        self.reason = reason
        super().__init__(f"{source}: {reason}" if source else reason)


class SolverError(MpcError):
    """A numerical solver failed; wraps the underlying solver's error."""
