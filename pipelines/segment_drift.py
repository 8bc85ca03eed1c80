#!/usr/bin/env python3
"""Is each bed stationary? (issue 15: the catalog pools a bed's segments as one run, which is
only sound while the scene does not drift.)

  pipelines/segment_drift.py [--bin bin] [--beds r1 r2] [--out results/base/segment-drift.md]
                             [--table results/base/segment-drift.txt]

One row per segment of each bed whose series is on this machine (runs/results/rN/seg-NNN.series.h5),
and, for a segment whose series is not here (a run on another machine, a lost work folder), the row
the existing --table file holds for it, kept as it was: the table only grows, a new machine never
drops what an old one measured. Each row:
the spring force's mean and standard deviation, the slider's mean height y and tilt angle, the
median power (the creep floor, over every sample), and the events per 100 s at the catalog's
Udot_c (results/base/parts/part-1.catalog.h5's @threshold, kept for every part). The force, y
and angle are means over every k-th sample (gs-export --decimation stride, at most 20 000 rows a
segment). Where the segment's final state (seg-NNN.state.h5) is here too, its bow wave
(gs-bow-wave: the grains heaped against the slider's leading face, the heap's top and the bed
ahead, above the slider's base) closes the row; else "—". --table writes the same numbers as
a plain text table (SI units, one block per bed; NaN for a dash) for figures/segment-drift.gp. Standard library only; gs-events,
gs-export and gs-bow-wave do the reading.
"""

import argparse
import glob
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402

THRESHOLD_FROM = "results/base/parts/part-1.catalog.h5"


def segment_row(bin_dir, series, threshold, tmp):
    cat = os.path.join(tmp, "segment.catalog.h5")
    cr.run(f"{bin_dir}/gs-events", "-i", series, "--threshold", threshold, "-o", cat, "-q")
    got = cr.attrs(cat)
    txt = os.path.join(tmp, "segment.txt")
    cr.run(f"{bin_dir}/gs-export", "series", "-i", series, "-o", txt, "--columns", "force,y,angle",
           "--max-rows", "20000", "--decimation", "stride", "-q")
    rows = cr.table(txt)
    if not rows:
        raise SystemExit(f"segment_drift: {series} has no samples")
    n = len(rows)
    force = sum(r[0] for r in rows) / n
    return dict(force=force, force_sd=math.sqrt(sum((r[0] - force) ** 2 for r in rows) / n),
                y=sum(r[1] for r in rows) / n, angle=sum(r[2] for r in rows) / n,
                floor=float(got["power_median"]), rate=100 * float(got["count"]) / float(got["span"]))


def bow_waves(bin_dir, states, tmp):
    """Each state's heap: face height, grains, top and bed ahead [m] (NaN: no such state here).
    One gs-bow-wave call for all of a bed's states (a row each, in the order given)."""
    missing = dict(face=math.nan, grains=math.nan, top=math.nan, ahead=math.nan)
    present = [s for s in states if os.path.exists(s)]
    rows = {}
    if present:
        txt = os.path.join(tmp, "bow-wave.txt")
        cr.run(f"{bin_dir}/gs-bow-wave", "-i", *present, "-o", txt, "-q")
        got = cr.table(txt)
        if len(got) != len(present):
            raise SystemExit(f"segment_drift: gs-bow-wave gave {len(got)} rows for {len(present)} states")
        rows = {s: dict(face=r[4], grains=r[5], top=r[6], ahead=r[10]) for s, r in zip(present, got)}
    return [rows.get(s, missing) for s in states]


def mm(v):
    return "—" if math.isnan(v) else f"{1e3 * v:.1f}"  # no state, or no grain ahead in a short box


# The plain table beside the markdown (gnuplot: one block per bed, `index`).
TABLE_COLUMNS = ("segment [1] force_mean [N] force_sd [N] slider_y [m] angle [rad] power_median [W] "
                 "events_per_100s [1] heap_grains [1] heap_top [m] bed_ahead [m]")


def read_table(path):
    """The --table file's rows: {bed: {segment: the nine numbers after it}} (its '# rN:' lines
    open each bed's block)."""
    beds, bed = {}, None
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("# ") and ":" in line and not line.startswith("# columns"):
                bed = line[2:].split(":")[0]
                beds.setdefault(bed, {})
            elif line.strip() and not line.startswith("#"):
                cells = line.split()
                if bed is None or len(cells) != 10:
                    raise SystemExit(f"segment_drift: {path}:{n}: not a row of the segment table")
                beds[bed][int(cells[0])] = tuple(float(c) for c in cells[1:])
    return beds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--beds", nargs="+", default=["r1", "r2"])
    ap.add_argument("--out", default="results/base/segment-drift.md")
    ap.add_argument("--table", default="results/base/segment-drift.txt",
                    help="the same numbers as a plain text table, a block per bed (SI units)")
    a = ap.parse_args()
    cr.BIN = a.bin
    if not os.path.exists(THRESHOLD_FROM):
        raise SystemExit(f"segment_drift: {THRESHOLD_FROM} is missing (scripts/results-collect.sh writes it)")
    threshold = cr.attrs(THRESHOLD_FROM)["threshold"]
    committed = read_table(a.table) if os.path.exists(a.table) else {}
    lines = [f"Each bed segment by segment (`pipelines/segment_drift.py`): events at Udot_c = "
             f"{float(threshold):.4g} W; force, y and angle are means over up to 20 000 evenly strided "
             "samples per segment; the last three columns are the segment's final state's bow wave "
             "(`gs-bow-wave`: grains heaped within 4 cm of the slider's leading face, the heap's top and "
             "the mean bed surface over the 10 cm beyond it, heights above the slider's base). Rows are "
             "measured from the series on the machine that last ran the script, or kept from the "
             "committed table where that series is gone.", ""]
    plain = []
    with tempfile.TemporaryDirectory() as tmp:
        for bed in a.beds:
            found = sorted(glob.glob(f"runs/results/{bed}/seg-[0-9][0-9][0-9].series.h5"))
            rows = dict(committed.get(bed, {}))
            if not found and not rows:
                raise SystemExit(f"segment_drift: no series of bed {bed} under runs/results/{bed}/ "
                                 f"and no rows of it in {a.table}")
            faces = set()
            heaps = bow_waves(a.bin, [s.replace(".series.h5", ".state.h5") for s in found], tmp)
            for series, h in zip(found, heaps):
                r = segment_row(a.bin, series, threshold, tmp)
                if not math.isnan(h["face"]):
                    faces.add(f"{1e3 * h['face']:.1f}")
                k = int(os.path.basename(series)[4:7])
                heap = (h["grains"], h["top"], h["ahead"])
                if math.isnan(h["face"]) and k in rows:
                    heap = rows[k][6:]  # the final state is gone but was measured before
                rows[k] = tuple(float(r[c]) for c in ("force", "force_sd", "y", "angle", "floor", "rate")) + heap
            lines += [f"**{bed}**", "",
                      "| segment | force mean ± sd [N] | slider y [mm] | angle [mrad] | median power [W] | "
                      "events per 100 s | heap at the end [grains] | its top [mm] | bed ahead [mm] |",
                      "|---|---|---|---|---|---|---|---|---|"]
            plain.append(f"# {bed}: each segment (pipelines/segment_drift.py; {a.out})\n# columns: {TABLE_COLUMNS}")
            for k in sorted(rows):
                force, force_sd, y, angle, floor, rate, grains, top, ahead = rows[k]
                lines.append(f"| {k} | {force:.3f} ± {force_sd:.3f} | {1e3 * y:.2f} | {1e3 * angle:.1f} | "
                             f"{floor:.2g} | {rate:.1f} | {'—' if math.isnan(grains) else f'{grains:.0f}'} | "
                             f"{mm(top)} | {mm(ahead)} |")
                plain.append(" ".join("nan" if math.isnan(v) else f"{v:.10g}" for v in (k,) + rows[k]))
            plain.append("\n")
            if faces:
                lines += ["", f"(The slider's leading face stands {' / '.join(sorted(faces))} mm above its base.)"]
            lines.append("")
    cr.write_table(a.out, lines[:-1])
    with open(a.table + ".partial", "w") as f:
        f.write("\n".join(plain).rstrip("\n") + "\n")
    os.replace(a.table + ".partial", a.table)


if __name__ == "__main__":
    sys.exit(main())
