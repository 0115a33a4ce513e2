"""Reading ``.npz`` files (weights, the model-error GP) safely: never pickle, every array
read (so a bad CRC or a cut file shows here, not at first use), and every way a file can
be broken one ValueError that names the file and what is wrong with it.

numpy reports a broken file as EOFError (zero bytes), zipfile.BadZipFile (cut, bad CRC),
zlib.error (damaged compressed data), a bare ndarray (a ``.npy`` renamed ``.npz``),
ValueError (pickled object arrays) or OSError; callers see only :class:`NpzFileError`.
"""
from __future__ import annotations

import zipfile
import zlib
from pathlib import Path

import numpy as np

READ_ERRORS = (EOFError, zipfile.BadZipFile, zlib.error, ValueError, OSError, KeyError,
               TypeError, RuntimeError)


class NpzFileError(ValueError):
    """An ``.npz`` file that is missing, not an npz archive, or damaged (one line)."""


def load_npz(path: str | Path, what: str = 'npz file') -> dict[str, np.ndarray]:
    """Every array of the ``.npz`` at ``path``, read in full (``what``: the kind of file,
    for the message, e.g. 'SZN weight file')."""
    path = Path(path)
    if not path.is_file():
        raise NpzFileError(f'{what} {path} does not exist' + (
            ' (it is a directory)' if path.is_dir() else ''))
    size = path.stat().st_size
    if size == 0:
        raise NpzFileError(f'{what} {path} is empty (0 bytes)')
    try:
        loaded = np.load(path, allow_pickle=False)
    except READ_ERRORS as exc:
        raise NpzFileError(f'{what} {path} is not a readable .npz archive '
                           f'({_describe(exc)})') from None
    if not isinstance(loaded, np.lib.npyio.NpzFile):
        raise NpzFileError(f'{what} {path} is a single .npy array, not an .npz archive')
    try:
        with loaded:
            return {name: loaded[name] for name in loaded.files}
    except READ_ERRORS as exc:
        raise NpzFileError(f'{what} {path} is damaged ({_describe(exc)}): cut short or '
                           'corrupted; copy it again') from None


def _describe(exc: BaseException) -> str:
    text = ' '.join(str(exc).split())
    text = text if len(text) <= 100 else text[:97] + '...'
    return f'{type(exc).__name__}: {text}' if text else type(exc).__name__
