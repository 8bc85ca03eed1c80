#!/usr/bin/env python3
"""The base case's replicas side by side after their loading transients (issue 15, "Cheaper
loading": do the statistics after loading depend on the protocol?).

  pipelines/compare_replicas.py [--results results] [--out FILE]

Reads results/base/catalog.h5 (one Udot_c for every event, so that an event means the same in
every column) and which bed and segments each of its runs is: results/base/catalog.segments
("rN FIRST LAST" per run, in the catalog's run order; scripts/results-collect.sh writes it
with the join).
Per bed (rN, its loading protocol; its pieces pooled, tau never crossing a seam): segments,
span (the segments' own @span), events and their rate, the fraction of time inside events,
the sizes' median and largest, the median duration and inter-event time; between each bed and
the first, two-sample Kolmogorov-Smirnov tests of the sizes, durations and inter-event times
(asymptotic p); the events per segment (mean, its standard error and the sd against Poisson's,
and Welch's t against the first bed), each event placed by its onset in the segment it
started in. Catalogs do not carry segment times: segment k of a bed ends at
t_K - (K - k) SEGMENT_S, from the time t_K of the bed's latest.state.h5, which ends its K-th
segment (K = its last seg-NNN.catalog.h5; every segment is SEGMENT_S = 100 s, 1 cm at c).
Writes a markdown table (default results/base/replicas.md). Standard library only; the tools do the reading. (Before the catalog was joined from parts this table also had
the power percentiles and the force per replica, from the series: 6974f54's replicas.md.)
"""

import argparse
import math
import os
import subprocess
import sys
import tempfile

BIN = "bin"
SEGMENT_S = 100.0


def run(*cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"compare_replicas: {' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def attrs(path):
    """gs-info's '/group @name = value [unit]' lines as {name: value}."""
    out = {}
    for line in run(f"{BIN}/gs-info", path).splitlines():
        f = line.split()
        if len(f) >= 4 and f[1].startswith("@") and f[2] == "=":
            out[f[1][1:]] = f[3]
    return out


def table(path):
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


def ks_two_sample(a, b):
    """D and its asymptotic p (Kolmogorov's series with Stephens' small-sample correction)."""
    a, b = sorted(a), sorted(b)
    if not a or not b:
        return math.nan, math.nan
    i = j = 0
    d = 0.0
    while i < len(a) and j < len(b):
        x = min(a[i], b[j])
        while i < len(a) and a[i] <= x:
            i += 1
        while j < len(b) and b[j] <= x:
            j += 1
        d = max(d, abs(i / len(a) - j / len(b)))
    ne = len(a) * len(b) / (len(a) + len(b))
    lam = (math.sqrt(ne) + 0.12 + 0.11 / math.sqrt(ne)) * d
    p = 2 * sum((-1) ** (k - 1) * math.exp(-2 * k * k * lam * lam) for k in range(1, 101))
    return d, min(max(p, 0.0), 1.0)


def median(v):
    s = sorted(v)
    if not s:
        return math.nan
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def write_table(out, lines):
    """A markdown table written whole (a .partial renamed when complete) and echoed."""
    if out:
        with open(out + ".partial", "w") as f:
            f.write("\n".join(lines) + "\n")
        os.replace(out + ".partial", out)
    print("\n".join(lines))


def segment_ends(keep):
    """{k: end time of segment k} for the bed kept in KEEP (see the module's docstring)."""
    done = sorted(int(f[4:7]) for f in os.listdir(keep) if f.startswith("seg-") and f.endswith(".catalog.h5"))
    if not done:
        raise SystemExit(f"compare_replicas: {keep} has no seg-NNN.catalog.h5")
    last = done[-1]
    t_last = float(attrs(os.path.join(keep, "latest.state.h5"))["time"])
    return {k: t_last - (last - k) * SEGMENT_S for k in range(1, last + 1)}


def mean_se_sd(v):
    n = len(v)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else math.nan
    return m, sd / math.sqrt(n), sd


def pieces(results):
    """(bed number, first segment, last segment) of each run of the catalog, in run order."""
    listed = os.path.join(results, "base", "catalog.segments")
    if not os.path.exists(listed):
        raise SystemExit(f"compare_replicas: {listed} is missing (scripts/results-collect.sh writes it)")
    out = []
    for line in open(listed):
        if line.strip():
            name, first, last = line.split()
            out.append((int(name[1:]), int(first), int(last)))
    return out


def main():
    global BIN, SEGMENT_S
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--results", default="results")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", help="markdown table (default RESULTS/base/replicas.md)")
    ap.add_argument("--segment-s", type=float, default=SEGMENT_S, help="simulated seconds per segment (default 100)")
    a = ap.parse_args()
    BIN = a.bin
    SEGMENT_S = a.segment_s
    pooled = os.path.join(a.results, "base", "catalog.h5")
    if not os.path.exists(pooled):
        raise SystemExit(f"compare_replicas: {pooled} is missing (scripts/results-collect.sh makes it)")
    info = attrs(pooled)
    runs = pieces(a.results)
    if len(runs) != int(info["replicas"]):
        raise SystemExit(f"compare_replicas: {pooled} has {info['replicas']} runs, catalog.segments lists {len(runs)}")
    with tempfile.TemporaryDirectory() as tmp:
        ev = os.path.join(tmp, "events.txt")
        run(f"{BIN}/gs-export", "catalog", "-i", pooled, "-o", ev, "--s-c", "0", "-q")
        events = table(ev)  # onset duration size peak replica tau tau_w ...
    beds = {}
    for k, (r, first, last) in enumerate(runs):
        keep = os.path.join(a.results, "base", f"r{r}")
        if r not in beds:
            beds[r] = dict(r=r, protocol=open(os.path.join(keep, "protocol")).read().strip(), segments=[], span=0.0,
                           sizes=[], durations=[], taus=[], per_segment=[], ends=segment_ends(keep))
        c = beds[r]
        c["segments"].append(f"{first}-{last}")
        for n in range(first, last + 1):
            c["span"] += float(attrs(os.path.join(keep, f"seg-{n:03d}.catalog.h5"))["span"])
        mine = [row for row in events if int(row[4]) == k]
        c["sizes"] += [row[2] for row in mine]
        c["durations"] += [row[1] for row in mine]
        c["taus"] += [row[5] for row in mine if not math.isnan(row[5])]
        ends = c["ends"]
        counts = [sum(1 for row in mine if ends[n] - SEGMENT_S <= row[0] < ends[n]) for n in range(first, last + 1)]
        if sum(counts) != len(mine):
            raise SystemExit(f"compare_replicas: run {k} (r{r} segments {first}-{last}): {len(mine)} events, "
                             f"{sum(counts)} inside the segments' times")
        c["per_segment"] += counts
    cols = [beds[r] for r in sorted(beds)]
    g = lambda v: f"{v:.3g}"
    rows = [("loading protocol", [c["protocol"] for c in cols]),
            ("segments analysed", [", ".join(c["segments"]) for c in cols]),
            ("span [s]", [f"{c['span']:.0f}" for c in cols]),
            ("events above Udot_c", [str(len(c["sizes"])) for c in cols]),
            ("events per 100 s", [f"{100 * len(c['sizes']) / c['span']:.1f}" for c in cols]),
            ("events per segment: mean ± se (sd; Poisson's)",
             [f"{m:.1f} ± {se:.1f} ({sd:.1f}; {math.sqrt(m):.1f})" for m, se, sd in map(mean_se_sd, (c["per_segment"] for c in cols))]),
            ("time inside events [%]", [f"{100 * sum(c['durations']) / c['span']:.1f}" for c in cols]),
            ("median / largest S [J]", [f"{g(median(c['sizes']))} / {g(max(c['sizes'], default=math.nan))}"
                                        for c in cols]),
            ("median T [s]", [g(median(c["durations"])) for c in cols]),
            ("median tau [s]", [g(median(c["taus"])) for c in cols])]
    for key, name in (("sizes", "S"), ("durations", "T"), ("taus", "tau")):
        cells = ["(reference)"]
        for c in cols[1:]:
            d, p = ks_two_sample(cols[0][key], c[key])
            cells.append(f"D = {d:.2f}, p = {p:.2g}")
        rows.append((f"KS vs replica {cols[0]['r']}: {name}", cells))
    cells = ["(reference)"]
    for c in cols[1:]:
        (m0, se0, _), (m1, se1, _) = mean_se_sd(cols[0]["per_segment"]), mean_se_sd(c["per_segment"])
        se = math.hypot(se0, se1)
        cells.append(f"{(m1 - m0) / se:.2f}" if se > 0 else "– (no scatter)")
    rows.append((f"Welch t of the events per segment vs replica {cols[0]['r']}", cells))
    out = a.out or os.path.join(a.results, "base", "replicas.md")
    lines = [f"Replicas after loading, at one Udot_c = {float(info['threshold']):.3g} W (results/base/catalog.h5's, "
             f"{info['replicas']} runs: each bed's pieces pooled); `pipelines/compare_replicas.py`.", "",
             "| | " + " | ".join(f"replica {c['r']}" for c in cols) + " |",
             "|---|" + "---|" * len(cols)]
    lines += [f"| {name} | " + " | ".join(cells) + " |" for name, cells in rows]
    write_table(out, lines)


if __name__ == "__main__":
    sys.exit(main())
