"""``shadelab warmup`` (compile every kernel ahead of time) and ``shadelab cache``
(where the compiled kernels are, how big, and emptying it)."""

from __future__ import annotations

import argparse

__all__ = ["add_warmup_parser", "run_warmup", "add_cache_parser", "run_cache"]


def add_warmup_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add the ``warmup`` subcommand to an argparse ``subparsers``."""
    from ..warmup import JOURNEYS
    p = subparsers.add_parser(
        "warmup", help="compile shadelab's kernels ahead of time, in parallel processes "
                       "(for CI images and classrooms)")
    p.add_argument("journeys", nargs="*", metavar="JOURNEY",
                   help=f"what to prepare: some of {', '.join(JOURNEYS)} (default: all)")
    p.add_argument("--processes", type=int, default=None,
                   help="worker processes (default: as many as can work apart, at most the CPUs)")
    return p


def run_warmup(args: argparse.Namespace) -> int:
    """Run ``shadelab warmup``; returns the exit status."""
    from ..kernel_cache import cache_dir
    from ..warmup import warmup
    print(f"compiling into {cache_dir()}")
    warmup(args.journeys or None, processes=args.processes)    # and the journeys' markers
    return 0


def add_cache_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add the ``cache`` subcommand to an argparse ``subparsers``."""
    p = subparsers.add_parser("cache", help="show (or --clear) the compiled-kernel cache")
    p.add_argument("--clear", action="store_true",
                   help="delete every compiled kernel (the next runs compile again)")
    return p


def run_cache(args: argparse.Namespace) -> int:
    """Run ``shadelab cache``; returns the exit status."""
    from .. import kernel_cache
    root = kernel_cache.cache_root()
    if args.clear:
        freed = kernel_cache.clear()
        print(f"cleared {root} ({freed / 2 ** 20:.1f} MiB)")
        return 0
    files = [f for f in root.rglob("*") if f.is_file()] if root.exists() else []
    size = sum(f.stat().st_size for f in files)
    print(f"{root}: {sum(1 for f in files if f.suffix == '.nbc')} compiled kernels, "
          f"{size / 2 ** 20:.1f} MiB")
    print(f"this Python, Numba, llvmlite and NumPy: {kernel_cache.cache_dir().name}")
    return 0
