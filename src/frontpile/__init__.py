"""frontpile: adhesive friction with re-attachment, FE + stochastic adhesive springs."""

from importlib.metadata import PackageNotFoundError
from importlib.metadata import version as _version

try:
    __version__ = _version("frontpile")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.1.0"

from .params import ModelStateError, ParameterError, Params, make_params  # noqa: E402,F401
