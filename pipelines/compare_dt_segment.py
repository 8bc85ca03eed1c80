#!/usr/bin/env python3
"""Segments of the full bed run two ways, side by side (issue 15, docs/results-runs.md
"The time step"): replica 1's segments from 12 on as the base run made them and again from
the same state at another time step or damping mode (scripts/results-dt-check.sh), both
sampled at the same times and cut at one Udot_c (results/base/catalog.h5's).

  pipelines/compare_dt_segment.py --series BASE1.h5,BASE2.h5 OTHER1.h5,OTHER2.h5 \\
      --catalogs BASE.h5 OTHER.h5 [--names dt dt/2] [--title TEXT] [--out FILE]

--title says what the columns are when they are not one stretch run two ways (e.g. two
stretches of one bed). Each --series is one column's series (comma-separated segments), each --catalog its catalog.
--spread SEG13.h5 SEG14.h5 ... adds a column of other segments of the base run, each cut alone
at the same Udot_c: every row's mean ± standard deviation over them, the segment-to-segment
spread that a one-segment difference must exceed to mean anything (the KS row: the range of p
of those segments against the base column).

Rows: events and their rate, time above Udot_c, the power's percentiles, the force's mean and
spread, the sizes' median and largest, the median duration; the duration at fixed size (mean
of log10 T - 0.55 log10 S: 0.55 = 1/gamma of the base catalog) and the unbinned least-squares
slope of log10 T on log10 S (1/gamma), each ± its standard error; the floor rule's Udot_c where
a `*.floor-catalog.h5` sits beside a catalog; two-sample KS tests of S, T and tau (asymptotic p).
Writes a markdown table (default: stdout only). Standard library only; the tools do the reading.
"""

import argparse
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402


def column(series, catalog, tmp, k):
    a = cr.attrs(catalog)
    ev = os.path.join(tmp, f"{k}.events.txt")
    cr.run(f"{cr.BIN}/gs-export", "catalog", "-i", catalog, "-o", ev, "--s-c", "0", "-q")
    rows = cr.table(ev)  # onset duration size peak replica tau tau_w ...
    force = []
    for j, one in enumerate(series.split(",")):
        txt = os.path.join(tmp, f"{k}.{j}.force.txt")
        cr.run(f"{cr.BIN}/gs-export", "series", "-i", one, "-o", txt, "--columns", "t,force", "--max-rows", "100000",
               "--decimation", "stride", "-q")
        force += [row[1] for row in cr.table(txt)]
    mean_f = sum(force) / len(force)
    floor = catalog.replace(".catalog.h5", ".floor-catalog.h5")
    span = float(a["span"])
    return dict(span=span, events=int(a["count"]), rate=int(a["count"]) / span * 100,
                active=100 * float(a["active_fraction"]), threshold=float(a["threshold"]),
                floor=float(cr.attrs(floor)["threshold"]) if os.path.exists(floor) and floor != catalog else math.nan,
                p10=float(a["power_p10"]), p50=float(a["power_median"]), p90=float(a["power_p90"]),
                force=mean_f, force_sd=math.sqrt(sum((f - mean_f) ** 2 for f in force) / len(force)),
                sizes=[r[2] for r in rows], durations=[r[1] for r in rows],
                taus=[r[5] for r in rows if not math.isnan(r[5])])


def duration_at_fixed_size(sizes, durations, slope=0.55):
    """Mean and standard error of log10 T - slope log10 S."""
    r = [math.log10(t) - slope * math.log10(s) for s, t in zip(sizes, durations)]
    if len(r) < 2:
        return math.nan, math.nan
    m = sum(r) / len(r)
    return m, math.sqrt(sum((x - m) ** 2 for x in r) / (len(r) - 1) / len(r))


def log_slope(sizes, durations):
    """Least-squares slope of log10 T on log10 S and its standard error."""
    x = [math.log10(s) for s in sizes]
    y = [math.log10(t) for t in durations]
    n = len(x)
    if n < 3:
        return math.nan, math.nan
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((u - mx) ** 2 for u in x)
    b = sum((u - mx) * (v - my) for u, v in zip(x, y)) / sxx
    resid = sum((v - my - b * (u - mx)) ** 2 for u, v in zip(x, y))
    return b, math.sqrt(resid / (n - 2) / sxx)


# Each row: its label, a function of one column giving its numbers, their format, and whether
# those numbers are (value, standard error).
def rows():
    g = "{:.3g}"
    return [
        ("span [s]", lambda c: (c["span"],), "{:.0f}", False),
        ("events above Udot_c", lambda c: (c["events"],), "{:.0f}", False),
        ("events per 100 s", lambda c: (c["rate"],), "{:.1f}", False),
        ("time above Udot_c [%]", lambda c: (c["active"],), "{:.2f}", False),
        ("floor rule's own Udot_c [W]", lambda c: (c["floor"],), g, False),
        ("Udot 10 / 50 / 90 % [W]", lambda c: (c["p10"], c["p50"], c["p90"]), g, False),
        ("force mean [N]", lambda c: (c["force"],), "{:.4f}", False),
        ("force sd [N]", lambda c: (c["force_sd"],), "{:.4f}", False),
        ("median / largest S [J]", lambda c: (cr.median(c["sizes"]), max(c["sizes"], default=math.nan)), g, False),
        ("median / longest T [s]", lambda c: (cr.median(c["durations"]), max(c["durations"], default=math.nan)), g,
         False),
        ("log10 T − 0.55 log10 S (duration at fixed size), mean ± se",
         lambda c: duration_at_fixed_size(c["sizes"], c["durations"]), "{:.2f}", True),
        ("slope of log10 T on log10 S (1/γ, all events, unbinned) ± se",
         lambda c: log_slope(c["sizes"], c["durations"]), "{:.2f}", True)]


def cell(values, fmt, with_se):
    """One column's numbers: 'a / b / c', or 'a ± se' for a row of (value, se)."""
    if with_se:
        return f"{fmt.format(values[0])} ± {fmt.format(values[1])}"
    return " / ".join(fmt.format(v) for v in values)


def spread_cell(per_segment, fmt, with_se):
    """mean ± sd over segments of each number of a row (its se dropped: the sd is the spread)."""
    per_segment = [v[:1] if with_se else v for v in per_segment]
    out = []
    for k in range(len(per_segment[0])):
        x = [v[k] for v in per_segment if not math.isnan(v[k])]
        m = sum(x) / len(x) if x else math.nan
        sd = math.sqrt(sum((u - m) ** 2 for u in x) / (len(x) - 1)) if len(x) > 1 else math.nan
        out.append(f"{fmt.format(m)} ± {fmt.format(sd)}")
    return " / ".join(out)


def spread_columns(series, threshold, tmp):
    """Each base segment on its own, cut at the common Udot_c (and by the floor rule)."""
    cols = []
    for j, one in enumerate(series):
        cat = os.path.join(tmp, f"spread{j}.catalog.h5")
        cr.run(f"{cr.BIN}/gs-events", "-i", one, "--threshold", repr(threshold), "-o", cat, "-q")
        cr.run(f"{cr.BIN}/gs-events", "-i", one, "--threshold-rule", "floor", "-o",
               cat.replace(".catalog.h5", ".floor-catalog.h5"), "-q")
        cols.append(column(one, cat, tmp, f"spread{j}"))
    return cols


def caption(title, names, span, threshold):
    """The table's first line: what the columns are (--title, else the time-step check's)."""
    what = title or f"The same stretch of replica 1 ({span:.0f} s) run two ways ({names[0]}; {names[1]})"
    return f"{what}, at one Udot_c = {threshold:.4g} W; `pipelines/compare_dt_segment.py`."


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--series", nargs="+", required=True)
    ap.add_argument("--catalogs", nargs="+", required=True)
    ap.add_argument("--names", nargs="+")
    ap.add_argument("--spread", nargs="*", default=[],
                    help="more segments of the base run, one series each: a last column, mean ± sd over them")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out")
    ap.add_argument("--title", help="what the columns are (the caption's start; default: the time-step check's)")
    a = ap.parse_args()
    cr.BIN = a.bin
    names = a.names or [os.path.basename(s) for s in a.series]
    if not (len(a.series) == len(a.catalogs) == len(names) >= 2):
        raise SystemExit("compare_dt_segment: give as many --series, --catalogs and --names, at least two")
    if len(a.spread) == 1:
        raise SystemExit("compare_dt_segment: --spread needs two segments or more for a standard deviation")
    with tempfile.TemporaryDirectory() as tmp:
        cols = [column(s, c, tmp, k) for k, (s, c) in enumerate(zip(a.series, a.catalogs))]
        if len({c["threshold"] for c in cols}) != 1:
            raise SystemExit("compare_dt_segment: the catalogs are cut at different Udot_c: "
                             + ", ".join(f"{c['threshold']:.6g}" for c in cols))
        spread = spread_columns(a.spread, cols[0]["threshold"], tmp)
    table = []
    for label, values, fmt, with_se in rows():
        cells = [cell(values(c), fmt, with_se) for c in cols]
        if spread:
            cells.append(spread_cell([values(c) for c in spread], fmt, with_se))
        table.append((label, cells))
    for key, name in (("sizes", "S"), ("durations", "T"), ("taus", "tau")):
        cells = ["(reference)"]
        for c in cols[1:]:
            d, p = cr.ks_two_sample(cols[0][key], c[key])
            cells.append(f"D = {d:.2f}, p = {p:.2g}")
        if spread:
            ps = sorted(cr.ks_two_sample(cols[0][key], c[key])[1] for c in spread)
            cells.append(f"p from {ps[0]:.2g} to {ps[-1]:.2g}")
        table.append((f"KS vs {names[0]}: {name}", cells))
    heads = names + ([f"{len(spread)} other base segments, mean ± sd"] if spread else [])
    lines = [caption(a.title, names, cols[0]["span"], cols[0]["threshold"]), "",
             "| | " + " | ".join(heads) + " |", "|---|" + "---|" * len(heads)]
    lines += [f"| {label} | " + " | ".join(cells) + " |" for label, cells in table]
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
