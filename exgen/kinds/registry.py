"""The kinds a bank may name: one explicit import per kind, so that the layer contracts see them.

Every Kind imported below is registered: a new kind is its module (a ``Kind`` subclass and its
instance ``KIND``), one import line here, a bank and a test. Tests and worker processes replace
the set of kinds through ``install`` and ``installed``; everything else only reads it
(``get_kind``, ``kinds``).
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Any, Iterator, Mapping

from exgen.kinds.base import Kind
from exgen.kinds.actions import KIND as actions  # noqa: F401 (registered below)
from exgen.kinds.disturbance import KIND as disturbance  # noqa: F401 (registered below)
from exgen.kinds.ess import KIND as ess  # noqa: F401 (registered below)
from exgen.kinds.first_order import KIND as first_order  # noqa: F401 (registered below)
from exgen.kinds.pd import KIND as pd  # noqa: F401 (registered below)
from exgen.kinds.routh import KIND as routh  # noqa: F401 (registered below)

__all__ = ["get_kind", "kinds", "install", "installed"]

_KINDS: dict[str, Any] = {}


def install(registered: Mapping[str, Any]) -> dict[str, Any]:
    """Make `registered` (name -> kind) the kinds a bank may name; returns the previous ones.

    A kind is a ``Kind`` (exgen.kinds.base), or in tests any object with its attributes. The
    workers of ``exgen generate`` and ``exgen validate`` get their parent's kinds this way (a
    Kind pickles as a reference to its module's ``KIND``)."""
    previous = dict(_KINDS)
    _KINDS.clear()
    _KINDS.update(registered)
    return previous


@contextmanager
def installed(registered: Mapping[str, Any]) -> Iterator[dict[str, Any]]:
    """``install(registered)`` for the block, then the previous kinds again (tests)."""
    previous = install(registered)
    try:
        yield kinds()
    finally:
        install(previous)


def kinds() -> dict[str, Any]:
    """The kinds a bank may name (name -> kind), a copy."""
    return dict(_KINDS)


def get_kind(name: str):
    """The kind of a name; KeyError when no kind has it."""
    try:
        return _KINDS[name]
    except KeyError:
        raise KeyError(name) from None


#: the kinds of this package: every Kind imported above
SHIPPED: dict[str, Kind] = {k.NAME: k for k in list(globals().values()) if isinstance(k, Kind)}

install(SHIPPED)
