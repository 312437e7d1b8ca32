"""frontpile: adhesive friction with re-attachment, FE + stochastic adhesive springs."""

from .params import ModelStateError, ParameterError, Params, make_params  # noqa: F401


def __getattr__(name: str):
    """``frontpile.__version__``, read from the installed metadata when first asked for (importing
    importlib.metadata costs every process a few tens of milliseconds)."""
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("frontpile")
        except PackageNotFoundError:  # pragma: no cover - running from a source tree
            return "0.1.0"
    raise AttributeError(f"module 'frontpile' has no attribute {name!r}")
