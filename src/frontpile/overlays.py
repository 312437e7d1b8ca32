"""The overlays of a results tree: which config files were run into it, in the order applied.

An overlay (``config/sensitivity.yaml``, ``config/extended.yaml``, ...) adds scenes and figures to a
finished run.  A results tree remembers the overlays run into it in ``<outdir>/overlays.txt`` (one
config file a line, as given, relative to the workflow's working directory), and every later
Snakemake call on that tree (the paper, any overlay, the report, ``workflow/stale.py``) runs with the
base config plus all of them, so their points stay planned, counted and out of the stale list.

    python -m frontpile.overlays                                   # --configfile ... for results/
    python -m frontpile.overlays --add config/sensitivity.yaml     # register it, then the same
    python -m frontpile.overlays --drop config/sensitivity.yaml    # forget it (its files stay)
    python -m frontpile.overlays --outdir results/quick --base config/quick.yaml --list
    python -m frontpile.overlays --with my.yaml                    # my.yaml last, not registered (a preview)

A tree also remembers its *base* config files (``--base``: ``make quick`` gives ``config/quick.yaml``;
recorded here for a tree that exists, else by the workflow once it has planned the run), as
``base: FILE`` lines of the same registry, so a later call on that tree without ``--base`` (``make
stale``, ``make prune``, an overlay target, ``workflow/stale.py``) judges and runs it against the
config it was made with; a ``--base`` that differs from the recorded one replaces it.

The printed arguments are one ``--configfile`` list (Snakemake keeps only the last ``--configfile``
option given): the base files, then the overlays, then any ``--with`` files.  Nothing is printed
when there is none.  The registry is rewritten atomically.  An overlay file that does not exist is
a one-line error, naming it, before anything is written.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

__all__ = ["REGISTRY", "OverlayError", "registry_path", "read", "recorded_bases", "set_bases", "add", "drop",
           "configfiles", "snakemake_args", "merge_args", "main"]

#: the registry's file name under the results tree
REGISTRY = "overlays.txt"
#: prefix of a registry line naming a base config file of the tree
BASE = "base:"
PROG = "overlays"


class OverlayError(ValueError):
    """A named overlay file is missing, or a registry entry names one that no longer exists."""


def registry_path(outdir: str | Path, base: str | Path | None = None) -> Path:
    """``<base>/<outdir>/overlays.txt`` (``base``: the workflow's working directory, default the cwd)."""
    return Path(base or ".") / outdir / REGISTRY


def _norm(path: str | Path) -> str:
    return os.path.normpath(str(path))


def _lines(outdir: str | Path, base: str | Path | None) -> tuple[list[str], list[str]]:
    """(base files, overlays) of the registry, each in order and once."""
    reg = registry_path(outdir, base)
    bases_, entries = [], []
    if reg.is_file():
        for line in reg.read_text(encoding="utf-8").splitlines():
            line = line.split("#", 1)[0].strip()
            into = bases_ if line.startswith(BASE) else entries
            line = line.removeprefix(BASE).strip()
            if line and line not in into:
                into.append(line)
    return bases_, entries


def recorded_bases(outdir: str | Path, base: str | Path | None = None) -> list[str]:
    """The base config files the tree was made with (``--base``), [] if none was recorded."""
    return _lines(outdir, base)[0]


def read(outdir: str | Path, base: str | Path | None = None, check: bool = True) -> list[str]:
    """The overlays of the tree, in the order applied ([] for a tree without a registry).  With
    ``check``, an entry whose file is gone raises :class:`OverlayError` naming it."""
    reg = registry_path(outdir, base)
    entries = _lines(outdir, base)[1]
    if check:
        for e in entries:
            if not (Path(base or ".") / e).is_file():
                raise OverlayError(f"{reg}: overlay {e} does not exist (remove it from the tree with "
                                   f"`make drop-overlay OVERLAY={e}`)")
    return entries


def _write(outdir: str | Path, base: str | Path | None, entries: list[str], bases_: list[str] | None = None) -> None:
    reg = registry_path(outdir, base)
    reg.parent.mkdir(parents=True, exist_ok=True)
    bases_ = _lines(outdir, base)[0] if bases_ is None else bases_
    tmp = reg.with_name(f".{reg.name}.{os.getpid()}.tmp")
    text = ("# overlays run into this results tree, in the order applied (frontpile.overlays)\n"
            + "".join(f"{BASE} {b}\n" for b in bases_) + "".join(f"{e}\n" for e in entries))
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, reg)
    finally:
        tmp.unlink(missing_ok=True)


def add(outdir: str | Path, overlays, base: str | Path | None = None) -> list[str]:
    """Register ``overlays`` (in order; one already listed keeps its place); return the registry."""
    overlays = [_norm(o) for o in overlays]
    for o in overlays:
        if not (Path(base or ".") / o).is_file():
            raise OverlayError(f"overlay {o}: no such config file")
    entries = read(outdir, base)
    new = entries + [o for o in overlays if o not in entries]
    if new != entries:
        _write(outdir, base, new)
    return new


def set_bases(outdir: str | Path, files, base: str | Path | None = None) -> list[str]:
    """Record ``files`` as the tree's base config files (in place of any recorded before)."""
    files = [_norm(f) for f in files]
    if files != recorded_bases(outdir, base):
        _write(outdir, base, read(outdir, base, check=False), files)
    return files


def drop(outdir: str | Path, overlay: str | Path, base: str | Path | None = None) -> list[str]:
    """Remove ``overlay`` from the registry (its result files stay: ``make stale`` lists them)."""
    o = _norm(overlay)
    entries = read(outdir, base, check=False)
    if o not in entries:
        listed = ", ".join(entries) or "none"
        raise OverlayError(f"overlay {o}: not run into {Path(outdir)} (its overlays: {listed})")
    new = [e for e in entries if e != o]
    _write(outdir, base, new)
    return new


def configfiles(outdir: str | Path, bases=(), base: str | Path | None = None, extra=()) -> list[str]:
    """The config files a Snakemake call on the tree takes: ``bases`` (none given: those the tree
    recorded), then the tree's overlays, then ``extra`` (files taken once, not registered)."""
    bases = [_norm(b) for b in bases] or recorded_bases(outdir, base)
    files = bases + [o for o in read(outdir, base) if o not in bases]
    return files + [e for e in (_norm(x) for x in extra) if e not in files]


def snakemake_args(outdir: str | Path, bases=(), base: str | Path | None = None, extra=()) -> list[str]:
    """``["--configfile", ...]`` for :func:`configfiles`, or [] when there are none."""
    files = configfiles(outdir, bases, base, extra)
    return ["--configfile", *files] if files else []


def merge_args(smk_args: list[str], outdir: str | Path, base: str | Path | None = None) -> list[str]:
    """Snakemake arguments with the tree's overlays appended to their ``--configfile`` list (added as
    one if there is none): the files already named stay first."""
    args = list(smk_args)
    names = ("--configfile", "--configfiles")
    idx = [i for i, a in enumerate(args) if a in names]
    if not idx:  # no config file given: the tree's recorded base files, then its overlays
        return args + snakemake_args(outdir, (), base)
    i = idx[-1]
    j = i + 1
    while j < len(args) and not args[j].startswith("-"):
        j += 1
    given = args[i + 1:j]
    extra = [o for o in read(outdir, base) if _norm(o) not in {_norm(g) for g in given}]
    return args[:j] + extra + args[j:]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    ap.add_argument("--outdir", default="results", help="the results tree (the config's outdir; default results)")
    ap.add_argument("--base", action="append", default=[], help="a config file that comes first (repeatable)")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--add", action="append", default=[], metavar="FILE", help="register an overlay (repeatable)")
    g.add_argument("--drop", metavar="FILE", help="forget an overlay (its files stay; make stale lists them)")
    g.add_argument("--list", action="store_true", help="print the tree's overlays, one a line")
    ap.add_argument("--with", dest="extra", action="append", default=[], metavar="FILE",
                    help="take FILE last without registering it (a preview; repeatable)")
    a = ap.parse_args(argv)
    try:
        for b in [*a.base, *a.extra]:
            if not Path(b).is_file():
                raise OverlayError(f"config file {_norm(b)}: no such file")
        if a.base and Path(a.outdir).is_dir() and not (a.drop or a.list):
            set_bases(a.outdir, a.base)  # an existing tree remembers the config it is made with (a new
            # one is recorded by the workflow once planned: rules/common.smk, register_overlays)
        if a.drop:
            left = drop(a.outdir, a.drop)
            print(f"{PROG}: dropped {_norm(a.drop)} from {a.outdir} (left: {', '.join(left) or 'none'}); its "
                  "result files stay: `make stale` lists them, `make prune` moves them aside", file=sys.stderr)
            return 0
        if a.add:
            add(a.outdir, a.add)
        if a.list:
            print("\n".join(read(a.outdir)))
            return 0
        print(" ".join(snakemake_args(a.outdir, a.base, extra=a.extra)))
    except OverlayError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
