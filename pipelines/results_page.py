#!/usr/bin/env python3
"""make results: fills docs/results.md.in with the numbers of the analysis outputs.

Every number on the page comes from a file make results wrote (gs-info of the catalog, the
shuffles and the exponents; gs-exponents' table; gs-stats' summary.txt per null model;
gs-spectrum's and gs-export's table headers); none is typed into the template. Template
tokens, {{...}}:
  {{NAME}}                a fact below (events, replicas, threshold, span, ...)
  {{q:QUANTITY}}          summary.txt's "value ± error" (%.3g ± %.2g, as gs-exponents prints)
                          of the paper's-shuffle analysis; {{q:QUANTITY@whole-event}} the other
  {{p:QUANTITY}}          a p-value or plain number of summary.txt (%.2g); @whole-event as above
  {{fig:NAME}}            the path of figure NAME.png relative to the page (the file must exist)
  {{exponents_table}}     gs-exponents' rows, both null models side by side
  {{tests_table}}         the actual-versus-shuffled tests of each null model
An unknown token, a missing figure or a missing input is an error (exit 2): the page is
never half filled. A quantity gs-stats skipped (too few events) reads "– (not in gs-stats'
summary)", with a warning on stderr; {{skipped}} lists what gs-stats skipped and why.

  results_page.py --template T --build DIR --results DIR --figures DIR -o OUT
Standard library only.
"""
import argparse
import math
import os
import re
import sys

MODELS = ["paper", "whole-event"]
MODEL_TEXT = {"paper": "the paper's shuffle", "whole-event": "whole-event shuffle"}


class PageError(Exception):
    pass


def read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise PageError(f"{path}: {e.strerror}")


def info_attrs(text, group):
    """'  /events @count = 6000 [1]' -> {'count': '6000'} for group /events (gs-info)."""
    out = {}
    for m in re.finditer(r"^\s*" + re.escape(group) + r" @(\w+) = (.*?)(?: \[[^\]]*\])?$", text, re.M):
        out[m.group(1)] = m.group(2).strip()
    return out


def info_provenance(text):
    out = {}
    for key in ("tool", "granseis_version", "command_line", "seed", "finished_utc"):
        m = re.search(r"^  " + key + r": (.*)$", text, re.M)
        if m:
            out[key] = m.group(1).strip()
    return out


def read_summary(path):
    """summary.txt: 'name value error range_lo range_hi' per line; '#' lines are notes."""
    rows, notes = {}, []
    for line in read(path).splitlines():
        if line.startswith("#"):
            notes.append(line[1:].strip())
            continue
        w = line.split()
        if len(w) == 5:
            rows[w[0]] = [float(x) for x in w[1:]]
    if "events" not in rows:
        raise PageError(f"{path}: no 'events' row (not a gs-stats summary)")
    return rows, notes


def g(fmt, v):
    return "nan" if math.isnan(v) else fmt % v


def num3(text):
    return "–" if text is None else g("%.3g", float(text))


def value_error(row):
    v, e = row[0], row[1]
    if math.isnan(v):
        return "–"
    return g("%.3g", v) if math.isnan(e) else g("%.3g", v) + " ± " + g("%.2g", e)


def read_exponents(table_path, info_path):
    """gs-exponents' text table (one block per study) joined to its quantity names (gs-info
    of exponents.h5 names each quantity's label): {study: [(quantity, label, paper, value,
    range)]} in the table's order."""
    info = read(info_path)
    label_of = {m.group(1): m.group(2).strip()
                for m in re.finditer(r"^\s*/exponents/(\S+) @label = (.*)$", info, re.M)}
    quantity_of = {v: k for k, v in label_of.items()}
    blocks, study = {}, None
    for line in read(table_path).splitlines():
        m = re.match(r"^# (\S+): fitted exponents", line)
        if m:
            study = m.group(1)
            blocks[study] = []
            continue
        if line.startswith("#") or not line.strip() or study is None:
            continue
        # format_exponent_table pads label to 33 shown characters, paper to 11, value to 25
        label, paper, value, rng = line[2:35].rstrip(), line[35:46].strip(), line[46:71].strip(), line[71:].strip()
        if label == "events":
            blocks[study].append(("events", "events", "–", value, ""))
            continue
        if label not in quantity_of:
            raise PageError(f"{table_path}: row '{line.strip()}' has no quantity in {info_path}")
        blocks[study].append((quantity_of[label], label, paper, value, rng))
    for m in MODELS:
        if m + "-shuffle" not in blocks:
            raise PageError(f"{table_path}: no block for {m}-shuffle")
    return blocks


def exponents_table(blocks):
    a, b = blocks["paper-shuffle"], blocks["whole-event-shuffle"]
    if [r[0] for r in a] != [r[0] for r in b]:
        raise PageError("exponents.txt: the two null models list different quantities")
    lines = ["| quantity | gs-exponents row | paper | ours, paper's shuffle | fit range | ours, whole-event shuffle | fit range |",
             "|---|---|---|---|---|---|---|"]
    for ra, rb in zip(a, b):
        label = re.sub(r"\s+", " ", ra[1])
        lines.append(f"| `{ra[0]}` | {label} | {ra[2]} | {ra[3]} | {ra[4]} | {rb[3]} | {rb[4]} |")
    return "\n".join(lines)


# The actual-versus-shuffled tests (gs-stats summary names; the file's own null model is
# "shuffled" in each summary) and what each row says.
TESTS = [
    ("ratio_R_ks_uniform_p", "P(R): KS p against uniform (Poisson)"),
    ("ratio_R_ks_shuffled_p", "P(R): KS p against the shuffles (conservative)"),
    ("ratio_R_ks_rank_p", "P(R): rank p of the KS distance (calibrated)"),
    ("ratio_Rw_ks_uniform_p", "P(R_w): KS p against uniform (Poisson)"),
    ("ratio_Rw_ks_shuffled_p", "P(R_w): KS p against the shuffles (conservative)"),
    ("ratio_Rw_ks_rank_p", "P(R_w): rank p of the KS distance (calibrated)"),
    ("c0", "c(0) of the catalog"),
    ("c0_shuffled", "c(0) of the shuffles"),
    ("alpha", "α of the catalog"),
    ("alpha_shuffled", "α of the shuffles (pooled)"),
    ("productivity_vs_shuffled_rank_p", "productivity: rank p, actual vs shuffles"),
    ("productivity_vs_shuffled_chi2_p", "productivity: χ² p (indicative)"),
    ("omori_vs_shuffled_rank_p_all_classes", "Omori rates, all classes: rank p"),
]


def tests_table(summaries):
    lines = ["| test (gs-stats summary) | what | paper's shuffle | whole-event shuffle |", "|---|---|---|---|"]
    names = [t for t in TESTS]
    classes = sorted({int(m.group(1)) for s, _ in summaries.values() for k in s
                      for m in [re.match(r"omori_vs_shuffled_rank_p_class(\d+)$", k)] if m})
    names += [(f"omori_vs_shuffled_rank_p_class{k}", f"Omori rates, class {k}: rank p") for k in classes]
    for name, what in names:
        cells = []
        for m in MODELS:
            row = summaries[m][0].get(name)
            if row is None:
                cells.append("–")
            elif name.endswith("_p") or "_p_" in name:
                cells.append(g("%.2g", row[0]))
            else:
                cells.append(value_error(row))
        lines.append(f"| `{name}` | {what} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


def spectrum_fit(path):
    m = re.search(r"fit delta = (\S+) \+- (\S+) over \[(\S+), (\S+)\] Hz", read(path))
    if not m:
        raise PageError(f"{path}: no 'fit delta = ... over [...] Hz' header (not gs-spectrum --table output)")
    d, e, lo, hi = (float(x) for x in m.groups())
    return f"{g('%.3g', d)} ± {g('%.2g', e)}", f"[{g('%.3g', lo)}, {g('%.3g', hi)}] Hz"


def series_facts(path):
    """gs-export series header: samples, speed; the excerpt's time span from its rows."""
    text = read(path)
    m = re.search(r"^# series .*?: (\d+) of (\d+) samples.*; speed (\S+) m/s", text, re.M)
    if not m:
        raise PageError(f"{path}: no gs-export series header")
    t = [float(line.split()[0]) for line in text.splitlines() if line.strip() and not line.startswith("#")]
    if not t:
        raise PageError(f"{path}: no rows")
    return {"rows": m.group(1), "samples": m.group(2), "speed_mm": g("%.4g", float(m.group(3)) * 1e3),
            "window": f"{g('%.6g', t[0])} – {g('%.6g', t[-1])} s"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--template", required=True)
    ap.add_argument("--build", required=True, help="make results' analysis folder (build/results)")
    ap.add_argument("--results", required=True, help="the committed inputs (results/)")
    ap.add_argument("--figures", required=True, help="folder of the page's PNGs")
    ap.add_argument("-o", "--out", required=True)
    a = ap.parse_args()
    try:
        page = fill(a)
    except PageError as e:
        print(f"results_page: error: {e}", file=sys.stderr)
        return 2
    tmp = a.out + ".partial"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(tmp, a.out)
    return 0


def fill(a):
    b = a.build
    cat_text = read(os.path.join(b, "catalog-info.txt"))
    cat = info_attrs(cat_text, "/events")
    prov = info_provenance(cat_text)
    for k in ("count", "replicas", "threshold"):
        if k not in cat:
            raise PageError(f"{b}/catalog-info.txt: no /events @{k}")
    summaries = {m: read_summary(os.path.join(b, m, "tables", "summary.txt")) for m in MODELS}
    shuffles, stats_seed = {}, {}
    for m in MODELS:
        t = read(os.path.join(b, m, "shuffles-info.txt"))
        shuffles[m] = dict(info_attrs(t, "/shuffles"), seed=info_provenance(t).get("seed", "?"))
        stats_seed[m] = info_provenance(read(os.path.join(b, m, "stats-info.txt"))).get("seed", "?")
    if stats_seed["paper"] != stats_seed["whole-event"]:
        raise PageError(f"the two gs-stats runs used different seeds: {stats_seed}")
    blocks = read_exponents(os.path.join(b, "exponents.txt"), os.path.join(b, "exponents-info.txt"))
    base = series_facts(os.path.join(a.results, "base", "series.txt"))
    fast = series_facts(os.path.join(a.results, "fast", "series.txt"))
    zoom = series_facts(os.path.join(a.results, "base", "zoom.txt"))
    d_base, d_base_range = spectrum_fit(os.path.join(a.results, "base", "spectrum.txt"))
    d_fast, d_fast_range = spectrum_fit(os.path.join(a.results, "fast", "spectrum.txt"))
    stats_note = [n for n in summaries["paper"][1] if n.startswith("null model")]
    skipped = [f"{MODEL_TEXT[m]}: {n[len('skipped '):]}" for m in MODELS for n in summaries[m][1]
               if n.startswith("skipped ")]
    span = cat.get("span")
    facts = {
        "events": cat["count"],
        "replicas": cat["replicas"],
        "threshold": g("%.4g", float(cat["threshold"])),
        "active_percent": g("%.3g", 100 * float(cat["active_fraction"])) if "active_fraction" in cat else "not recorded",
        "span": (g("%.6g", float(span)) + " s") if span else "not recorded in this catalog (written before gs-events recorded @span)",
        "censored": cat.get("censored_dropped", "not recorded"),
        "power_percentiles": (" / ".join(num3(cat.get(k)) for k in ("power_p10", "power_median", "power_p90")) + " W"
                              if "power_median" in cat else
                              "not pooled: the catalog is joined from parts (gs-join), each part's own are in "
                              "`gs-info results/base/parts/*.catalog.h5`"),
        "stats_seed": stats_seed["paper"],
        "catalog_tool": prov.get("tool", "?"), "catalog_version": prov.get("granseis_version", "?"),
        "catalog_command": prov.get("command_line", "?"), "catalog_written": prov.get("finished_utc", "?"),
        "stats_events": g("%.0f", summaries["paper"][0]["events"][0]),
        "shuffles_paper": shuffles["paper"].get("count", "?"), "seed_paper": shuffles["paper"]["seed"],
        "shuffles_whole_event": shuffles["whole-event"].get("count", "?"), "seed_whole_event": shuffles["whole-event"]["seed"],
        "stats_null_note": stats_note[0] if stats_note else "",
        "skipped": "; ".join(skipped) if skipped else "none",
        "base_speed_mm": base["speed_mm"], "base_window": base["window"], "base_samples": base["samples"],
        "fast_speed_mm": fast["speed_mm"], "fast_window": fast["window"], "fast_samples": fast["samples"],
        "zoom_window": zoom["window"],
        "delta_base": d_base, "delta_base_range": d_base_range, "delta_fast": d_fast, "delta_fast_range": d_fast_range,
        "exponents_table": exponents_table(blocks),
        "tests_table": tests_table(summaries),
    }
    page_dir = os.path.dirname(os.path.abspath(a.out))

    def token(m):
        key = m.group(1)
        kind, _, name = key.partition(":")
        if not name:
            if key not in facts:
                raise PageError(f"{a.template}: unknown token {{{{{key}}}}}")
            return facts[key]
        if kind == "fig":
            png = os.path.join(a.figures, name + ".png")
            if not os.path.isfile(png):
                raise PageError(f"{a.template}: figure {png} does not exist")
            return os.path.relpath(os.path.abspath(png), page_dir)
        if kind in ("q", "p"):
            q, _, model = name.partition("@")
            model = model or "paper"
            if model not in summaries:
                raise PageError(f"{a.template}: {{{{{key}}}}}: no null model {model}")
            row = summaries[model][0].get(q)
            if row is None:  # a statistic gs-stats skipped (the page lists why), or a typo
                print(f"results_page: warning: {{{{{key}}}}}: no {q} in {model}'s summary.txt", file=sys.stderr)
                return "– (not in gs-stats' summary)"
            return value_error(row) if kind == "q" else g("%.2g", row[0])
        raise PageError(f"{a.template}: unknown token {{{{{key}}}}}")

    return re.sub(r"\{\{([^{}]+)\}\}", token, read(a.template))


if __name__ == "__main__":
    sys.exit(main())
