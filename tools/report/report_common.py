"""Pieces every `spinfin report DIR` page shares: counting statuses, the validity tables, the
re-fly command of one sample, and the provenance section (versions, hashes, files with links)."""
import datetime
import json
import os
import shlex

from html_page import Raw, esc, link, pairs, table

MAX_WHERE_ROWS = 15


def counts(values):
    """{value: how many}, `ok` first, then by count."""
    out = {}
    for v in values:
        out[v or "(empty)"] = out.get(v or "(empty)", 0) + 1
    return dict(sorted(out.items(), key=lambda kv: (kv[0] != "ok", -kv[1], kv[0])))


def not_ok_text(values):
    c = counts(values)
    return ", ".join(f"{n} {s}" for s, n in c.items() if s != "ok") or "none"


def validity_tables(raw, status_column, validity_columns, group_by, label_of_row, where=True):
    """The status column's counts, each X_status column's counts, and where the rows not ok lie:
    grouped by `group_by` (parameters with few values), else listed one by one (label_of_row)."""
    rows = len(raw[status_column]) if status_column in raw else 0
    out = []
    header = ["column", "rows", "ok", "not ok (by status)"]
    body = []
    for column in [status_column] + list(validity_columns):
        if column not in raw:
            continue
        cells = raw[column]
        ok = sum(1 for c in cells if c == "ok")
        body.append([column, rows, ok, not_ok_text(cells)])
    out.append(table(header, body))
    flagged = [i for i in range(rows) if any(raw[c][i] != "ok" for c in [status_column] + list(validity_columns) if c in raw)]
    if not flagged:
        out.append("<p>Every row and every outcome was decided in valid flow.</p>\n")
        return "".join(out)
    if not where:
        return "".join(out)
    messages = counts(raw["message"][i] for i in flagged) if "message" in raw else {}
    few = [p for p in group_by if 1 < len(set(raw[p])) <= 12]
    combos = {tuple(raw[p][i] for p in few) for i in range(rows)} if few else set()
    if few and rows >= 4 * len(combos):  # several rows per design (a nested study): per design
        out.append(where_per_design(raw, status_column, few, flagged, rows))
    elif few:  # one row per design: how the flags spread over each parameter's values
        body = []
        for p in few:
            for value in sorted(set(raw[p]), key=sort_key):
                of = sum(1 for i in range(rows) if raw[p][i] == value)
                hit = [i for i in flagged if raw[p][i] == value]
                body.append([p, value, f"{len(hit)} of {of}", not_ok_text([raw[status_column][i] for i in hit])])
        out.append("<h3>Where: rows with any status not ok, per parameter value</h3>\n")
        out.append(table(["parameter", "value", "rows flagged", "row status"], body))
    else:
        body = [[i, raw[status_column][i], ", ".join(f"{c} {raw[c][i]}" for c in validity_columns if raw[c][i] != "ok"),
                 label_of_row(i)] for i in flagged[:MAX_WHERE_ROWS]]
        more = f" (first {MAX_WHERE_ROWS} of {len(flagged)})" if len(flagged) > MAX_WHERE_ROWS else ""
        out.append(f"<h3>Where: rows with any status not ok{esc(more)}</h3>\n")
        out.append(table(["row", "status", "outcomes not ok", "parameters"], body))
    messages = {m: n for m, n in messages.items() if n > 1}  # one-off messages say nothing a row list does not
    if messages:
        top = list(messages.items())[:10]
        out.append("<h3>Messages of the flagged rows</h3>\n" + table(["message", "rows"], top))
    return "".join(out)


def where_per_design(raw, status_column, group_by, flagged, rows):
    groups, totals = {}, {}
    for i in range(rows):
        key = tuple(raw[p][i] for p in group_by)
        totals[key] = totals.get(key, 0) + 1
    for i in flagged:
        groups.setdefault(tuple(raw[p][i] for p in group_by), []).append(i)
    ordered = sorted(groups.items(), key=lambda kv: -len(kv[1]))
    body = [list(key) + [f"{len(idx)} of {totals[key]}", not_ok_text([raw[status_column][i] for i in idx])]
            for key, idx in ordered[:MAX_WHERE_ROWS]]
    more = f" (the {MAX_WHERE_ROWS} with most shown of {len(ordered)})" if len(ordered) > MAX_WHERE_ROWS else ""
    return (f"<h3>Where: rows with any status not ok, per design{esc(more)}</h3>\n" +
            table(list(group_by) + ["rows flagged", "row status"], body))


def sort_key(text):
    try:
        return (0, float(text), text)
    except ValueError:
        return (1, 0.0, text)


def sample_command(folder, index):
    out = os.path.join(folder, f"sample-{index}")
    return f"spinfin sample {shlex.quote(folder)} --index {index} --out {shlex.quote(out)}"


def provenance(folder, report_path, fields, command):
    """fields: [(name, value)] recorded by spinfin in the folder; command: the one that wrote it,
    as far as the folder tells. The files (with relative links) and when they were last written."""
    rows = list(fields)
    runs = recorded_runs(folder)
    if not runs:
        rows.append(["command that wrote the folder", command])
    names = sorted(n for n in os.listdir(folder) if not n.endswith(".tmp") and
                   os.path.isfile(os.path.join(folder, n)) and not n.endswith(".html"))
    newest = max((os.path.getmtime(os.path.join(folder, n)) for n in names), default=None)
    if newest is not None:
        when = datetime.datetime.fromtimestamp(newest, datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
        rows.append(["folder last written", when + " (the newest file's modification time)"])
    if not runs:
        rows.append(["machine, run time", "not recorded (no provenance.json: a folder of an older spinfin)"])
    rows.append(["this report", f"spinfin report {shlex.quote(folder)}"])
    here = os.path.dirname(os.path.abspath(report_path))
    files = []
    for n in names:
        path = os.path.join(folder, n)
        href = os.path.relpath(os.path.abspath(path), here)
        files.append([link_cell(href, n), os.path.getsize(path)])
    runs_html = ""
    if runs:
        runs_html = "<h3>Runs (provenance.json)</h3>\n" + table(
            ["command", "started (UTC)", "finished (UTC)", "wall, s", "machine", "cores", "threads", "exit", "version"],
            [[r.get("command", "—"), r.get("started_utc", "—"), r.get("finished_utc", "—"), r.get("wall_s", "—"),
              r.get("host", "—"), r.get("cores", "—"), "all" if r.get("threads") == 0 else r.get("threads", "—"),
              r.get("exit_code", "—"), r.get("spinfin_version", "—")] for r in runs])
    return pairs(rows) + runs_html + "<h3>Files</h3>\n" + table(["file (relative link)", "bytes"], files)


def recorded_runs(folder):
    """provenance.json's runs (who wrote the folder, where, how long), [] without a readable one."""
    try:
        with open(os.path.join(folder, "provenance.json"), encoding="utf-8") as f:
            runs = json.load(f).get("runs", [])
    except (OSError, ValueError, AttributeError):
        return []
    return [r for r in runs if isinstance(r, dict)]


def link_cell(href, text):
    return Raw(link(href, text))
