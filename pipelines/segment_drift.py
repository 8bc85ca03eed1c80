#!/usr/bin/env python3
"""Is each bed stationary? (issue 15: the catalog pools a bed's segments as one run, which is
only sound while the scene does not drift.)

  pipelines/segment_drift.py [--bin bin] [--beds r1 r2] [--out results/base/segment-drift.md]

One row per segment of each bed whose series is on this machine (runs/results/rN/seg-NNN.series.h5):
the spring force's mean and standard deviation, the slider's mean height y and tilt angle, the
median power (the creep floor, over every sample), and the events per 100 s at the catalog's
Udot_c (results/base/parts/part-1.catalog.h5's @threshold, kept for every part). The force, y
and angle are means over every k-th sample (gs-export --decimation stride, at most 20 000 rows a
segment). Where the segment's final state (seg-NNN.state.h5) is here too, its bow wave
(gs-bow-wave: the grains heaped against the slider's leading face, the heap's top and the bed
ahead, above the slider's base) closes the row; else "—". Standard library only; gs-events,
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


def bow_wave_cells(bin_dir, state, tmp):
    """The heap at the segment's end: grains, its top and the bed ahead above the base [mm]."""
    if not os.path.exists(state):
        return "— | — | —", None
    txt = os.path.join(tmp, "bow-wave.txt")
    cr.run(f"{bin_dir}/gs-bow-wave", "-i", state, "-o", txt, "-q")
    (row,) = cr.table(txt)
    face, grains, peak, ahead = row[4], row[5], row[6], row[10]
    ahead_cell = "—" if math.isnan(ahead) else f"{1e3 * ahead:.1f}"  # no grain ahead in a short box
    return f"{grains:.0f} | {1e3 * peak:.1f} | {ahead_cell}", face


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--beds", nargs="+", default=["r1", "r2"])
    ap.add_argument("--out", default="results/base/segment-drift.md")
    a = ap.parse_args()
    cr.BIN = a.bin
    if not os.path.exists(THRESHOLD_FROM):
        raise SystemExit(f"segment_drift: {THRESHOLD_FROM} is missing (scripts/results-collect.sh writes it)")
    threshold = cr.attrs(THRESHOLD_FROM)["threshold"]
    lines = [f"Each bed segment by segment (`pipelines/segment_drift.py`): the series on this machine, "
             f"events at Udot_c = {float(threshold):.4g} W; force, y and angle are means over up to 20 000 "
             "evenly strided samples per segment; the last three columns are the segment's final state's bow "
             "wave (`gs-bow-wave`: grains heaped within 4 cm of the slider's leading face, the heap's top and "
             "the mean bed surface over the 10 cm beyond it, heights above the slider's base).", ""]
    with tempfile.TemporaryDirectory() as tmp:
        for bed in a.beds:
            found = sorted(glob.glob(f"runs/results/{bed}/seg-[0-9][0-9][0-9].series.h5"))
            if not found:
                raise SystemExit(f"segment_drift: no series of bed {bed} under runs/results/{bed}/")
            lines += [f"**{bed}**", "",
                      "| segment | force mean ± sd [N] | slider y [mm] | angle [mrad] | median power [W] | "
                      "events per 100 s | heap at the end [grains] | its top [mm] | bed ahead [mm] |",
                      "|---|---|---|---|---|---|---|---|---|"]
            faces = set()
            for series in found:
                k = int(os.path.basename(series)[4:7])
                r = segment_row(a.bin, series, threshold, tmp)
                heap, face = bow_wave_cells(a.bin, series.replace(".series.h5", ".state.h5"), tmp)
                if face is not None:
                    faces.add(f"{1e3 * face:.1f}")
                lines.append(f"| {k} | {r['force']:.3f} ± {r['force_sd']:.3f} | {1e3 * r['y']:.2f} | "
                             f"{1e3 * r['angle']:.1f} | {r['floor']:.2g} | {r['rate']:.1f} | {heap} |")
            if faces:
                lines += ["", f"(The slider's leading face stands {' / '.join(sorted(faces))} mm above its base.)"]
            lines.append("")
    cr.write_table(a.out, lines[:-1])


if __name__ == "__main__":
    sys.exit(main())
