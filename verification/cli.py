"""Command line: ``python -m verification [run|list|figures|trade|errata] ...``.

``--only PATTERN`` (repeatable; a claim runs if any pattern selects it) is an fnmatch glob,
case-sensitive, over claim ids: ``'ch4.sediment.*'`` selects every claim under
``ch4.sediment``; ``'ch2.shear.rod-angle.*'`` selects that claim with all of its parts; a
pattern naming parts (``'ch2.shear.rod-angle.17pi18'``) runs the claim and reports only
those parts. For ``figures`` the glob is over figure ids; for ``errata`` over equation labels
(``'4.6*'``) or ``"<equation>: <quantity>"`` ids.

Exit status: 0 when every reported part passed (and every figure was written), 1 when
something failed, raised, or nothing ran at all, 2 for a usage or configuration error (an
unimportable claim module, a pattern that selects nothing). ``trade`` exits 1 only when a
claim raised: coarse rungs of a ladder are expected to miss their tolerance; ``errata``
exits 1 when a derivation raised or an implementation disagrees with its derivation
(an erratum in the thesis is a finding, not a failure). JSON files
are strict JSON: non-finite numbers are written as ``null`` (the row's ``note`` says why).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path

from . import errata as errata_mod
from . import registry as registry_mod
from . import report
from .figure_output import DPI, use_agg, write_figures
from .registry import FIDELITIES, ClaimModuleError, Registry
from .runner import run, run_trade

__all__ = ["COMMANDS", "DEFAULT_OUT", "UsageError", "build_parser", "cmd_run", "cmd_list",
           "cmd_figures", "cmd_trade", "cmd_errata", "main"]

COMMANDS = ("run", "list", "figures", "trade", "errata")
DEFAULT_OUT = "verification-report"


class UsageError(Exception):
    """A configuration problem reported with exit status 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m verification",
        description="Check thesis predictions against independent solver measurements. "
        "Without a sub-command: run (options: `python -m verification run --help`).",
        epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="{" + ",".join(COMMANDS) + "}")

    def only(p: argparse.ArgumentParser, what: str = "claim") -> None:
        p.add_argument("--only", action="append", metavar="PATTERN", default=[],
                       help=f"fnmatch glob over {what} ids (repeatable)")

    def out(p: argparse.ArgumentParser) -> None:
        p.add_argument("--out", type=Path, default=Path(DEFAULT_OUT), metavar="DIR",
                       help=f"output directory (default: {DEFAULT_OUT}/)")

    def fidelity(p: argparse.ArgumentParser) -> None:
        p.add_argument("--fidelity", choices=FIDELITIES, default="quick",
                       help="quick (CI, default) or paper (the thesis's resolution)")

    p = sub.add_parser("run", help="run the claims, print the table, write the report")
    fidelity(p)
    only(p)
    p.add_argument("--json", type=Path, metavar="FILE", help="also write the JSON records here")
    out(p)
    p.add_argument("--no-figures", action="store_true", help="do not render the figures")
    p.add_argument("--dpi", type=int, default=DPI, help=f"figure resolution (default {DPI})")

    p = sub.add_parser("list", help="list claims and figures")
    only(p)

    p = sub.add_parser("figures", help="write the registered figures as PNG")
    only(p, "figure")
    fidelity(p)
    out(p)
    p.add_argument("--dpi", type=int, default=DPI, help=f"figure resolution (default {DPI})")

    p = sub.add_parser("trade", help="error vs. wall time along each claim's resolution ladder")
    only(p)
    p.add_argument("--json", type=Path, metavar="FILE", help="also write the JSON rows here")
    out(p)

    p = sub.add_parser("errata", help="derive the thesis's closed forms (sympy), compare "
                       "them with the printed formulas and the implementation")
    p.add_argument("--only", action="append", metavar="PATTERN", default=[],
                   help="fnmatch glob over equation labels or '<equation>: <quantity>' ids")
    p.add_argument("--fidelity", choices=FIDELITIES, default="quick",
                   help="quick (default) or paper (also the derivations marked slow)")
    p.add_argument("--json", nargs="?", const="", default=None, metavar="FILE",
                   help="also write the JSON rows (to FILE; default DIR/errata.json)")
    out(p)
    return parser


def _now() -> str:
    return datetime.now().astimezone().isoformat(timespec="seconds")


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def _claims(reg: Registry, patterns: Sequence[str]):
    if not reg.claims:
        raise UsageError("no claims are registered")
    chosen = reg.select_claims(patterns)
    if not chosen:
        raise UsageError(f"--only {patterns} selects none of the {len(reg.claims)} claims "
                         "(see `python -m verification list`)")
    return chosen


def cmd_run(args: argparse.Namespace, reg: Registry) -> int:
    start = time.perf_counter()
    claims = _claims(reg, args.only)
    records, skipped = run(claims, args.fidelity, patterns=args.only, progress=sys.stderr)
    written = []
    if not args.no_figures:
        written = write_figures(reg.select_figures(), args.fidelity, args.out / "figures",
                                args.dpi, progress=sys.stderr)
    elapsed = time.perf_counter() - start
    print(report.table(records), end="")
    for c in skipped:
        print(f"skipped: {c.id} (no {args.fidelity!r} resolution)")
    failed_figs = [w for w in written if w.path is None]
    for w in failed_figs:
        print(f"figure {w.figure.id} failed: {w.error}")
    print(report.summary(records, skipped, elapsed)
          + (f"; {len(failed_figs)} figure(s) failed" if failed_figs else ""))
    figs = [(w.figure.id, w.figure.title, f"figures/{w.path.name}") for w in written if w.path]
    md = report.markdown(records, fidelity=args.fidelity, when=_now(),
                         machine=report.machine_info(), skipped=skipped, figures=figs,
                         elapsed=elapsed)
    data = report.to_json(records)
    paths = [_write(args.out / "report.md", md), _write(args.out / "report.json", data)]
    if args.json is not None:
        paths.append(_write(args.json, data))
    print("wrote " + ", ".join(map(str, paths)), file=sys.stderr)
    if not records:
        print(f"nothing ran at fidelity {args.fidelity!r}", file=sys.stderr)
    ok = bool(records) and all(r.passed for r in records) and not failed_figs
    return 0 if ok else 1


def cmd_list(args: argparse.Namespace, reg: Registry) -> int:
    claims = reg.select_claims(args.only)
    if args.only and not claims:
        raise UsageError(f"--only {args.only} selects no claim")
    rows = [[c.id, c.reference, ",".join(f for f in FIDELITIES if f in c.resolutions),
             f"{len(c.trade)} rungs" if c.trade else "-"] for c in claims]
    print(f"claims ({len(rows)}):")
    print(report.fixed_width(("id", "reference", "fidelities", "trade"), rows), end="")
    figs = reg.select_figures()
    print(f"\nfigures ({len(figs)}):")
    print(report.fixed_width(("id", "title"), [[f.id, f.title] for f in figs]), end="")
    return 0


def cmd_figures(args: argparse.Namespace, reg: Registry) -> int:
    figs = reg.select_figures(args.only)
    if not figs:
        if args.only or reg.figures:
            raise UsageError(f"--only {args.only} selects none of {sorted(reg.figures)}")
        print("no figures are registered", file=sys.stderr)
        return 0
    written = write_figures(figs, args.fidelity, args.out / "figures", args.dpi,
                            progress=sys.stderr)
    for w in written:
        print(w.path if w.path else f"FAILED {w.figure.id}: {w.error}")
    return 0 if all(w.path for w in written) else 1


def cmd_trade(args: argparse.Namespace, reg: Registry) -> int:
    claims = [c for c in _claims(reg, args.only) if c.trade]
    if not claims:
        raise UsageError(f"no claim selected by --only {args.only} has a trade ladder")
    records = run_trade(claims, patterns=args.only, progress=sys.stderr)
    rows = report.trade_rows(records)
    print(report.trade_table(rows), end="")
    data = report.to_json(rows)
    md = report.trade_markdown(rows, when=_now(), machine=report.machine_info())
    paths = [_write(args.out / "trade.md", md), _write(args.out / "trade.json", data)]
    if args.json is not None:
        paths.append(_write(args.json, data))
    print("wrote " + ", ".join(map(str, paths)), file=sys.stderr)
    return 1 if any(r.status == "error" for r in records) else 0


def cmd_errata(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    results = errata_mod.run(args.only, include_slow=args.fidelity == "paper",
                             progress=sys.stderr)
    if args.only and not results:
        raise UsageError(f"--only {args.only} selects no formula")
    elapsed = time.perf_counter() - start
    print(errata_mod.table(results), end="")
    print(errata_mod.summary(results, elapsed))
    md = errata_mod.markdown(results, when=_now(), machine=report.machine_info(),
                             elapsed=elapsed)
    paths = [_write(args.out / "errata.md", md)]
    if args.json is not None:
        json_path = Path(args.json) if args.json else args.out / "errata.json"
        paths.append(_write(json_path, report.to_json(errata_mod.rows(results))))
    print("wrote " + ", ".join(map(str, paths)), file=sys.stderr)
    return errata_mod.exit_status(results)


def main(argv: Sequence[str] | None = None, *, registry: Registry | None = None,
         modules: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status.

    ``registry=None`` uses :data:`verification.registry.REGISTRY` after importing
    ``modules`` (default: :func:`verification.claim_modules`, the modules of
    :data:`verification.CLAIM_PACKAGES`); a given ``registry`` is used as it is (after
    importing ``modules`` if given). Tests pass a private registry.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or (argv[0] not in COMMANDS and argv[0] not in ("-h", "--help")):
        argv.insert(0, "run")
    args = build_parser().parse_args(argv)
    use_agg()  # before any claim module can import pyplot
    try:
        if args.command == "errata":      # derivations only: no claim module is needed
            return cmd_errata(args)
        if registry is None:
            import verification

            registry_mod.load(verification.claim_modules() if modules is None else modules)
            registry = registry_mod.REGISTRY
        elif modules:
            registry_mod.load(modules)
        command = {"run": cmd_run, "list": cmd_list, "figures": cmd_figures,
                   "trade": cmd_trade}[args.command]
        return command(args, registry)
    except (ClaimModuleError, UsageError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
