#!/usr/bin/python3
"""Heat maps of the saturation study (docs/saturation-study.md) from `snarc sweep --study` output.

Reads DIR/compare.csv (ratios reference / other per cell, joint and index, paired by draw) and
DIR/terms.csv (rms of the terms of (10)); writes DIR/heatmap_<index>.png (log2 ratio; rows =
cells, columns = other x joint; blue favours the reference), DIR/claim.md (e_f and rms(u) of
the reference against each other, per cell) and DIR/terms.png (share of each term of (10) in
rms(u) of the reference, per cell). Every number comes from the CSVs.

Usage: saturation_study.py DIR
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: saturation_study.py DIR (the -o folder of snarc sweep --study)")
    d = sys.argv[1]
    with open(os.path.join(d, "compare.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("saturation_study: %s/compare.csv has no rows" % d)
    cells = list(dict.fromkeys(r["label"] for r in rows))
    others = list(dict.fromkeys(r["other"] for r in rows))
    joints = sorted(set(int(r["joint"]) for r in rows))
    indices = list(dict.fromkeys(r["index"] for r in rows))
    mark = {"lower": "<", "higher": ">", "within": "~", "n/a": "?"}
    tp = os.path.join(d, "terms.csv")
    ref = "reference"
    if os.path.exists(tp):
        with open(tp) as f:
            ref = next(csv.DictReader(f))["controller"]
    for idx in indices:
        cols = ["%s j%d" % (o, j) for o in others for j in joints]
        m = np.full((len(cells), len(cols)), np.nan)
        txt = [["" for _ in cols] for _ in cells]
        for r in rows:
            if r["index"] != idx:
                continue
            ci = cells.index(r["label"])
            k = others.index(r["other"]) * len(joints) + joints.index(int(r["joint"]))
            q = float(r["ratio"]) if r["ratio"] else math.nan
            if q > 0 and math.isfinite(q):
                m[ci, k] = math.log2(q)
                txt[ci][k] = "%s%.2f" % (mark[r["verdict"]], q)
        fig, ax = plt.subplots(figsize=(1.2 * len(cols) + 2.5, 0.38 * len(cells) + 1.6))
        lim = max(0.05, float(np.nanmax(np.abs(m)))) if np.isfinite(m).any() else 1.0
        im = ax.imshow(m, cmap="RdBu_r", vmin=-lim, vmax=lim, aspect="auto")
        for ci in range(len(cells)):
            for k in range(len(cols)):
                if txt[ci][k]:
                    ax.text(k, ci, txt[ci][k], ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(cols)), cols, rotation=30, ha="right")
        ax.set_yticks(range(len(cells)), cells)
        ax.set_title("log2(%s / other): %s (blue: %s lower)" % (ref, idx, ref))
        fig.colorbar(im, ax=ax)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "heatmap_%s.png" % idx), dpi=90)
        plt.close(fig)
    # The claim table: per cell, e_f and rms(u) of the reference against each other, both joints.
    by = {(r["label"], r["other"], r["index"], int(r["joint"])): r for r in rows}
    head = "| cell | " + " | ".join("%s / %s %s" % (ref, o, i) for o in others for i in ("e_f", "rms_u")) + " |"
    md = ["# %s against the others: e_f and rms(u), joints %s (mark ratio; `<` lower, `>` higher, `~` within)\n"
          % (ref, " / ".join(str(j) for j in joints)), head, "|---" * (1 + 2 * len(others)) + "|"]
    for c in cells:
        parts = []
        for o in others:
            for i in ("e_f", "rms_u"):
                parts.append(" / ".join("%s %.3f" % (mark[by[(c, o, i, j)]["verdict"]], float(by[(c, o, i, j)]["ratio"]))
                                        if by.get((c, o, i, j)) and by[(c, o, i, j)]["ratio"] else "?" for j in joints))
        md.append("| %s | %s |" % (c, " | ".join(parts)))
    with open(os.path.join(d, "claim.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    # Terms of (10): share of rms(u) of the first controller listed (the reference).
    if os.path.exists(tp):
        with open(tp) as f:
            t = list(csv.DictReader(f))
        keys = [k for k in t[0] if k.startswith("rms_u_")]
        total = [k for k in t[0] if k.startswith("rms_u[")][0]
        fig, axes = plt.subplots(1, len(joints), figsize=(5 * len(joints), 0.3 * len(cells) + 1.8), sharey=True)
        axes = np.atleast_1d(axes)
        for ji, j in enumerate(joints):
            sel = [r for r in t if r["controller"] == ref and int(r["joint"]) == j]
            y = np.arange(len(sel))
            left = np.zeros(len(sel))
            for k, colr in zip(keys, ["tab:orange", "tab:blue", "tab:red"]):
                v = np.array([float(r[k]) / float(r[total]) if r[k] else np.nan for r in sel])
                axes[ji].barh(y, v, left=left, color=colr, label=k.split("[")[0].replace("rms_u_", ""))
                left = left + np.nan_to_num(v)
            axes[ji].set_yticks(y, [r["label"] for r in sel])
            axes[ji].set_xlabel("rms(term) / rms(u), joint %d" % j)
        axes[0].legend(loc="lower right", fontsize=8)
        fig.suptitle("%s: the terms of (10) (robust term: red, invisible when dead)" % ref)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "terms.png"), dpi=90)
        plt.close(fig)


if __name__ == "__main__":
    main()
