"""The HTML of `spinfin report DIR`: one self-contained page (inline style, pictures as data: URIs,
no script, font or address outside the file). Every text taken from a folder goes through esc():
a study name or description is data, never markup.
"""
import base64
import html
import io
import math

STYLE = """
body{font-family:sans-serif;max-width:1100px;margin:1.5em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:1.6em}
h3{font-size:1.05em}
p.answer{font-size:1.1em;background:#eef4fb;border-left:4px solid #1f77b4;padding:.6em .8em}
p.question{font-style:italic}
table{border-collapse:collapse;margin:.5em 0 1em;font-size:.9em}
th,td{border:1px solid #bbb;padding:.2em .5em;text-align:left;vertical-align:top}
th{background:#f0f0f0}td.num{text-align:right;font-variant-numeric:tabular-nums}
.pass{color:#176117;font-weight:bold}.fail{color:#a01010;font-weight:bold}
figure{margin:1em 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.85em;font-style:italic;color:#444}
code{background:#f4f4f4;padding:0 .2em}pre{background:#f4f4f4;padding:.5em;overflow-x:auto}
"""


def esc(value):
    return html.escape(str(value), quote=True)


def number(value, digits=4):
    """A number as an engineer reads it: 4 significant digits, integers as integers."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "—"
        if value == int(value) and abs(value) < 1e9:
            return str(int(value))
        return f"{value:.{digits}g}"
    return str(value)


def percent(p, digits=3):
    return f"{100.0 * p:.{digits}g} %"


def cell(value):
    if isinstance(value, bool):
        return f"<td>{'true' if value else 'false'}</td>"
    if isinstance(value, Raw):
        return f"<td>{value.markup}</td>"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return f'<td class="num">{esc(number(value))}</td>'
    return f"<td>{esc(value)}</td>"


class Raw:
    """Markup built here (already escaped), to be put into a table cell as it is."""

    def __init__(self, markup):
        self.markup = markup


def table(header, rows, caption=None):
    head = "".join(f"<th>{esc(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(cell(v) for v in row) + "</tr>\n" for row in rows)
    cap = f"<caption>{esc(caption)}</caption>" if caption else ""
    return f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>\n{body}</tbody></table>\n"


def pairs(items):
    """A two-column table of (name, value) pairs."""
    return table(["", ""], items).replace("<thead><tr><th></th><th></th></tr></thead>", "")


def para(text, css=None):
    attribute = f' class="{esc(css)}"' if css else ""
    return f"<p{attribute}>{esc(text)}</p>\n"


def code(text):
    return f"<pre><code>{esc(text)}</code></pre>\n"


def link(href, text):
    return f'<a href="{esc(href)}">{esc(text)}</a>'


def verdict(ok, yes="certified", no="not certified"):
    return Raw(f'<span class="{"pass" if ok else "fail"}">{esc(yes if ok else no)}</span>')


def figure_png(fig, dpi):
    """The figure as a PNG in memory (no timestamp in matplotlib's PNG: the same bytes each run)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight", pad_inches=0.1,
                metadata={"Software": None})
    return buffer.getvalue()


def picture(png, name, caption):
    data = base64.b64encode(png).decode("ascii")
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{esc(name)}" data-picture="{esc(name)}">'
            f"<figcaption>{esc(caption)}</figcaption></figure>\n")


def page(title, sections):
    """sections: [(heading, id, markup)]; the first (the answer) has no heading."""
    body = []
    for heading, anchor, markup in sections:
        if heading:
            body.append(f'<section id="{esc(anchor)}"><h2>{esc(heading)}</h2>\n{markup}</section>\n')
        else:
            body.append(f'<section id="{esc(anchor)}">\n{markup}</section>\n')
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
            "style-src 'unsafe-inline'\">\n"
            f"<title>{esc(title)}</title>\n<style>{STYLE}</style></head>\n<body>\n<h1>{esc(title)}</h1>\n"
            + "".join(body) + "</body></html>\n")
