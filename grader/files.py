"""Files read with one-line errors, files written whole or not at all, and the grader's text
catalogues (``grader/texts/<name>.yaml``).

The one implementation of the atomic write (a temporary file in the same folder, fsync,
``os.replace``) for the grader and for exgen: a reader never sees half a file, and a failed
write leaves the old file and no temporary one behind.
"""

from __future__ import annotations

import functools
import os
import tempfile
from pathlib import Path

__all__ = ["FileError", "read_bytes", "atomic_write", "TEXTS_DIR", "LANGS", "read_texts"]

TEXTS_DIR = Path(__file__).with_name("texts")
LANGS = ("en", "pt")


class FileError(Exception):
    """A file that cannot be read: one line, starting with its path."""


def read_bytes(path, what: str) -> bytes:
    """The bytes of ``path``; a FileError such as ``PATH: no such file`` or ``PATH: is a
    directory, not a WHAT`` when they cannot be read."""
    path = Path(path)
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise FileError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise FileError(f"{path}: is a directory, not a {what}") from None
    except OSError as exc:
        raise FileError(f"{path}: cannot read: {exc.strerror or exc}") from None


def atomic_write(path, data: bytes | str, *, if_changed: bool = False, sync: bool = True) -> Path:
    """Write ``data`` (``str`` as UTF-8) to ``path``, creating its folder: through a temporary
    file in the same folder, flushed to disk, then moved into place with ``os.replace``. With
    ``if_changed`` a file that already holds these bytes is left as it is. ``sync=False`` skips
    the fsync (readers still never see half a file; a crash may lose the new file, which suits
    outputs that the next run rewrites whole, thousands at a time). Returns ``path``."""
    path = Path(path)
    if isinstance(data, str):
        data = data.encode("utf-8")
    path.parent.mkdir(parents=True, exist_ok=True)
    if if_changed:
        try:
            if path.is_file() and path.read_bytes() == data:
                return path
        except OSError:
            pass
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            if sync:
                fh.flush()
                os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path


@functools.cache
def read_texts(name: str) -> dict[str, dict[str, str]]:
    """The catalogue ``grader/texts/<name>.yaml``: key -> ``{"en": template, "pt": template}``
    (``str.format`` templates), read once, when first asked for (PyYAML is imported then)."""
    import yaml

    path = TEXTS_DIR / f"{name}.yaml"
    with path.open(encoding="utf-8") as fh:
        texts = yaml.load(fh, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)) or {}
    for key, by_lang in texts.items():
        if not isinstance(by_lang, dict) or set(by_lang) != set(LANGS) or not all(
                isinstance(v, str) for v in by_lang.values()):
            raise ValueError(f"{path}: {key!r} must give one text per language {LANGS}")
    return texts
