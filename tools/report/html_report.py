#!/usr/bin/env python3
"""`spinfin report DIR [--out FILE]`: one self-contained HTML page (default DIR/report.html) a
reviewer can open offline: the question and its answer in one paragraph, the inputs, the results
(the pictures `spinfin plot DIR` draws, embedded as data: URIs, and the tables), validity and
provenance. DIR: a study, nested study, optimization or flight folder; anything else exits 2
naming it and the folders accepted. The same folder gives the same bytes."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from html_page import page, picture  # noqa: E402
from safe_output import check_writable, run, write_atomically  # noqa: E402
from study_data import Flight, FolderError, Optimization, open_folder  # noqa: E402

ACCEPTED = ("a study folder (results.csv + study.json), an optimization folder (history.csv), "
            "or a flight folder (`spinfin fly`: trajectory.csv + summary.json)")


def report_of(thing):
    if isinstance(thing, Flight):
        from report_flight import FlightReport
        return FlightReport(thing), "flight"
    if isinstance(thing, Optimization):
        from report_optimization import OptimizationReport
        return OptimizationReport(thing), "optimization"
    from report_study import StudyReport
    return StudyReport(thing), "study"


def main(argv):
    parser = argparse.ArgumentParser(prog="spinfin report", description=__doc__.splitlines()[0])
    parser.add_argument("folder", metavar="DIR")
    parser.add_argument("--out", help="HTML file (default DIR/report.html)")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.folder):
        raise FolderError(f"DIR {args.folder}: no such folder; spinfin report takes {ACCEPTED}")
    if os.path.exists(os.path.join(args.folder, "tradeoff.csv")) and \
            not os.path.exists(os.path.join(args.folder, "history.csv")):
        raise FolderError(f"DIR {args.folder}: a trade-curve folder (tradeoff.csv): report each target's optimization "
                          f"folder, {os.path.join(args.folder, 'target-<t>')}; `spinfin plot {args.folder}` draws the curve")
    try:
        thing = open_folder(args.folder)
    except FolderError as e:
        if " holds no " in str(e):  # none of the kinds: say which are
            raise FolderError(f"DIR {args.folder}: not an output folder; spinfin report takes {ACCEPTED}") from None
        raise FolderError(f"DIR {args.folder}: {e}") from None  # a kind, but a file of it unreadable
    out = args.out or os.path.join(args.folder, "report.html")
    if os.path.splitext(out)[1].lower() not in (".html", ".htm"):
        raise FolderError(f"--out {out}: not an .html file (the report is one HTML page)")
    check_writable(out)  # a link or an unwritable folder is refused before anything is drawn
    report, kind = report_of(thing)
    import report_pictures
    drawn = report_pictures.pictures(thing)
    figures = "".join(picture(png, name, caption) for name, png, caption in drawn)
    title = f"spinfin report: {thing.name} ({kind})"
    text = page(title, report.sections(figures, out))
    write_atomically(out, lambda f: f.write(text.encode("utf-8")))
    print(out, flush=True)
    print(f"spinfin report: {out}: {kind} {thing.name}, {len(drawn)} pictures, {len(text) // 1024} KiB",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(run(lambda: main(sys.argv[1:]), "spinfin report", (FolderError,)))
