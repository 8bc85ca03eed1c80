#!/usr/bin/env python3
"""Segments of the full bed at two time steps, side by side (issue 15, docs/results-runs.md
"The time step"): replica 1's segments from 12 on at dt (the base run) and again from the
same state at dt/2 (scripts/results-dt-check.sh), both sampled at the same times and cut at
one Udot_c (results/base/catalog.h5's).

  pipelines/compare_dt_segment.py --series BASE1.h5,BASE2.h5 OTHER1.h5,OTHER2.h5 \\
      --catalogs BASE.h5 OTHER.h5 [--names dt dt/2] [--out FILE]

Each --series is one column's series (comma-separated segments), each --catalog its catalog.

Rows: events and their rate, time above Udot_c, the power's percentiles, the force's mean and
spread, the sizes' median and largest, the median duration; the floor rule's Udot_c where a
`*.floor-catalog.h5` sits beside a catalog; two-sample KS tests of S, T and tau (asymptotic p).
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--series", nargs="+", required=True)
    ap.add_argument("--catalogs", nargs="+", required=True)
    ap.add_argument("--names", nargs="+")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out")
    a = ap.parse_args()
    cr.BIN = a.bin
    names = a.names or [os.path.basename(s) for s in a.series]
    if not (len(a.series) == len(a.catalogs) == len(names) >= 2):
        raise SystemExit("compare_dt_segment: give as many --series, --catalogs and --names, at least two")
    with tempfile.TemporaryDirectory() as tmp:
        cols = [column(s, c, tmp, k) for k, (s, c) in enumerate(zip(a.series, a.catalogs))]
    if len({c["threshold"] for c in cols}) != 1:
        raise SystemExit("compare_dt_segment: the catalogs are cut at different Udot_c: "
                         + ", ".join(f"{c['threshold']:.6g}" for c in cols))
    g = lambda v: f"{v:.3g}"
    rows = [("span [s]", [f"{c['span']:.0f}" for c in cols]),
            ("events above Udot_c", [str(c["events"]) for c in cols]),
            ("events per 100 s", [f"{c['rate']:.1f}" for c in cols]),
            ("time above Udot_c [%]", [f"{c['active']:.2f}" for c in cols]),
            ("floor rule's own Udot_c [W]", [g(c["floor"]) for c in cols]),
            ("Udot 10 / 50 / 90 % [W]", [f"{g(c['p10'])} / {g(c['p50'])} / {g(c['p90'])}" for c in cols]),
            ("force mean ± sd [N]", [f"{c['force']:.4f} ± {c['force_sd']:.4f}" for c in cols]),
            ("median / largest S [J]", [f"{g(cr.median(c['sizes']))} / {g(max(c['sizes'], default=math.nan))}"
                                        for c in cols]),
            ("median / longest T [s]", [f"{g(cr.median(c['durations']))} / {g(max(c['durations'], default=math.nan))}"
                                        for c in cols])]
    for key, name in (("sizes", "S"), ("durations", "T"), ("taus", "tau")):
        cells = ["(reference)"]
        for c in cols[1:]:
            d, p = cr.ks_two_sample(cols[0][key], c[key])
            cells.append(f"D = {d:.2f}, p = {p:.2g}")
        rows.append((f"KS vs {names[0]}: {name}", cells))
    lines = [f"One segment at two time steps, at one Udot_c = {cols[0]['threshold']:.4g} W; "
             "`pipelines/compare_dt_segment.py`.", "",
             "| | " + " | ".join(names) + " |", "|---|" + "---|" * len(cols)]
    lines += [f"| {name} | " + " | ".join(cells) + " |" for name, cells in rows]
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
