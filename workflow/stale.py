"""List (or move aside) result files that the current config no longer produces.

When a grid value, a batch size or a scene changes, the files of the old points stay under
``results/data/`` (Snakemake never deletes outputs it no longer plans). The workflow itself reads
only the files it plans, but a reader of the Hive dataset (``pyarrow.dataset.dataset(
"results/data/peaks", partitioning="hive")``) would see the old points too. This asks Snakemake
which files under ``<outdir>/data/`` and ``<outdir>/operators/`` no rule of the current workflow
uses (``snakemake --list-untracked``), prints them, and with ``--move`` moves them (nothing is
deleted) to ``<outdir>/stale/<UTC time>/``, keeping their paths.

    python workflow/stale.py                       # list: config/config.yaml + the tree's overlays
    python workflow/stale.py --move                # move them aside
    python workflow/stale.py --outdir results/quick   # the quick tree, by the base it recorded

The config is the Snakefile's plus the base config files and overlays the results tree was run with
(``<outdir>/overlays.txt``, :mod:`frontpile.overlays`; ``make quick`` records ``config/quick.yaml``),
appended to any ``--configfile`` list given, so an overlay's outputs are not stale while the tree
holds it.  A config whose ``outdir`` is not the tree judged (a tree that recorded no base, judged
against the paper's config) stops with one line before anything is listed or moved.
Everything after ``--`` goes to Snakemake (config files,
``--directory``, ``--snakefile``); the paths printed are relative to the workflow's working directory.
"""

from __future__ import annotations

import argparse
import datetime as dt
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def snakemake_exe() -> str:
    exe = Path(sys.executable).with_name("snakemake")
    return str(exe) if exe.exists() else "snakemake"


def workdir(smk_args: list[str]) -> Path:
    return Path(smk_args[smk_args.index("--directory") + 1]) if "--directory" in smk_args else ROOT


def config_outdir(smk_args: list[str]) -> str:
    """The ``outdir`` the Snakefile's config plus the ``--configfile`` list of ``smk_args`` give."""
    import yaml

    base = workdir(smk_args)
    files = ["config/config.yaml"]
    names = ("--configfile", "--configfiles")
    for i, a in enumerate(smk_args):
        if a in names:
            j = i + 1
            while j < len(smk_args) and not smk_args[j].startswith("-"):
                files.append(smk_args[j])
                j += 1
    out = "results"
    for f in files:
        path = Path(f) if Path(f).is_absolute() else base / f
        data = yaml.safe_load(path.read_text()) if path.is_file() else None
        if isinstance(data, dict) and data.get("outdir"):
            out = str(data["outdir"])
    return out.rstrip("/")


def stale_files(outdir: str, smk_args: list[str]) -> list[str]:
    from frontpile.overlays import merge_args

    smk_args = merge_args(smk_args, outdir, workdir(smk_args))
    judged = config_outdir(smk_args)
    if judged != outdir.rstrip("/"):
        raise SystemExit(f"stale: error: the config given writes to {judged}/, not to the tree {outdir}/: "
                         f"name its config (-- --configfile FILE) or let its target record it (make quick)")
    cmd = [snakemake_exe(), "--list-untracked", "--quiet", "all", *smk_args]
    if "--snakefile" not in smk_args and "-s" not in smk_args:
        cmd += ["--snakefile", str(ROOT / "Snakefile")]
    res = subprocess.run(cmd, capture_output=True, text=True, cwd=workdir(smk_args))  # config files are relative to it
    if res.returncode != 0:
        tail = (res.stderr or res.stdout).strip().splitlines()[-1:] or ["(no output)"]
        raise SystemExit(f"stale: snakemake --list-untracked failed: {tail[0]}")
    prefixes = tuple(f"{outdir.rstrip('/')}/{sub}/" for sub in ("data", "operators"))
    return sorted(line.strip() for line in res.stdout.splitlines() if line.strip().startswith(prefixes))


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    smk_args = []
    if "--" in argv:
        i = argv.index("--")
        argv, smk_args = argv[:i], argv[i + 1 :]
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--outdir", default="results", help="the config's outdir (results; the quick set: results/quick)")
    ap.add_argument("--move", action="store_true", help="move the stale files to <outdir>/stale/<UTC time>/")
    a = ap.parse_args(argv)
    from frontpile.overlays import OverlayError

    try:
        files = stale_files(a.outdir, smk_args)
    except OverlayError as e:
        raise SystemExit(f"stale: error: {e}") from None
    if not files:
        print(f"stale: nothing under {a.outdir}/data or {a.outdir}/operators that the workflow does not use")
        return 0
    base = workdir(smk_args)
    dest = Path(a.outdir) / "stale" / dt.datetime.now(dt.timezone.utc).strftime("%Y%m%dT%H%M%S")
    for f in files:
        if a.move:
            target = base / dest / f
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(str(base / f), str(target))
            print(f"moved {f} -> {dest / f}")
        else:
            print(f)
    if not a.move:
        print(f"stale: {len(files)} file(s); `--move` moves them to {dest.parent}/<UTC time>/", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
