#!/usr/bin/env python3
"""Paired tests of an `oabench run` result folder: each avoider against a reference avoider.

usage: paired_tests.py DIR [--reference AVOIDER] [--plot]

Every avoider of a suite runs on the same scenes with the same seeds, so two avoiders' episodes
pair up on (variant, scene, repetition). Per variant, scene family and avoider, over the
solvable episodes that both avoiders ran:
  McNemar's exact test on success: the discordant pairs (the reference succeeds and the avoider
    does not, or the reverse) against a fair coin (scipy.stats.binomtest);
  Wilcoxon's signed-rank test on the path-length ratio and on the time to goal over the pairs
    both solved (scipy.stats.wilcoxon: zero differences dropped; up to 50 nonzero differences
    scipy's exact distribution, which does not correct for tied ranks, the normal approximation
    beyond), with the median difference avoider minus reference.
Each variant also gets a family `all`: every pair of its families together.
p-values are two-sided; a Holm-adjusted column controls the family-wise error over every test in
the file. A test with nothing to rank (no discordant pair, no nonzero difference) has no p-value.

The reference is --reference, else `orm` when the suite runs it, else the suite's first avoider.
A shard's folder holds some avoiders only: its tests cover those; `oabench merge` writes the
full ones. Writes DIR/paired.csv and DIR/paired.md in place (a later `run` or `merge` writes
them again against the default reference) and, with --plot, DIR/plots/paired_outcomes.png: per
variant, every episode's outcome (columns: scene and repetition, grouped by family; rows: the
avoiders, the reference first), so the pairs behind each test can be read off.
"""

import csv
import os
import statistics
import sys

try:
    from scipy import stats
except ImportError:
    sys.stderr.write("paired_tests.py: needs scipy (Debian: python3-scipy, which scripts/setup "
                     "installs for /usr/bin/python3)\n")
    sys.exit(2)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from result_files import number, read_csv  # noqa: E402

OUTCOME_COLOURS = {"success": "#2e7d32", "timeout": "#f9a825", "collision": "#c62828"}
OTHER_COLOUR = "#9e9e9e"  # error, or anything a later outcome adds

COLUMNS = [
    "variant", "family", "avoider", "reference", "pairs", "both_success", "reference_only",
    "avoider_only", "neither", "mcnemar_p", "mcnemar_p_holm",
    "path_pairs", "path_ratio_median_difference", "path_wilcoxon_p", "path_wilcoxon_p_holm",
    "time_pairs", "time_median_difference_s", "time_wilcoxon_p", "time_wilcoxon_p_holm",
]
TESTS = ("mcnemar_p", "path_wilcoxon_p", "time_wilcoxon_p")


def ordered(values):
    seen = []
    for value in values:
        if value not in seen:
            seen.append(value)
    return seen


def choose_reference(rows, requested):
    avoiders = ordered(row["avoider"] for row in rows)
    if requested is not None:
        if requested not in avoiders:
            raise ValueError("--reference %s: the result set's avoiders are %s"
                             % (requested, ", ".join(avoiders)))
        return requested
    return "orm" if "orm" in avoiders else (avoiders[0] if avoiders else None)


def episodes_by_pair_key(rows):
    """{avoider: {(variant, scene, repetition): row}} over the solvable episodes."""
    table = {}
    for row in rows:
        if row["reference_status"] == "unsolvable":
            continue
        key = (row["variant"], row["scene"], row["repetition"])
        table.setdefault(row["avoider"], {})[key] = row
    return table


def mcnemar_p(reference_only, avoider_only):
    discordant = reference_only + avoider_only
    if discordant == 0:
        return None
    return stats.binomtest(avoider_only, discordant, 0.5).pvalue


def wilcoxon(differences):
    """(p, median difference) of the signed-rank test; p is None with no nonzero difference."""
    if not differences:
        return None, None
    median = statistics.median(differences)
    nonzero = [d for d in differences if d != 0]  # Wilcoxon's rule for zero differences
    if not nonzero:
        return None, median
    return stats.wilcoxon(nonzero).pvalue, median


def paired_row(variant, family, avoider, reference, pairs):
    """One line of paired.csv from the (reference row, avoider row) pairs of one cell."""
    counts = {"both_success": 0, "reference_only": 0, "avoider_only": 0, "neither": 0}
    path_differences, time_differences = [], []
    for ref, other in pairs:
        ref_ok, other_ok = ref["outcome"] == "success", other["outcome"] == "success"
        counts[("both_success" if other_ok else "reference_only") if ref_ok else
               ("avoider_only" if other_ok else "neither")] += 1
        if not (ref_ok and other_ok):
            continue
        for differences, column in ((path_differences, "path_length_ratio"),
                                    (time_differences, "time_to_goal_s")):
            a, b = number(other[column]), number(ref[column])
            if a is not None and b is not None:
                differences.append(a - b)
    path_p, path_median = wilcoxon(path_differences)
    time_p, time_median = wilcoxon(time_differences)
    return dict(variant=variant, family=family, avoider=avoider, reference=reference,
                pairs=len(pairs), **counts,
                mcnemar_p=mcnemar_p(counts["reference_only"], counts["avoider_only"]),
                path_pairs=len(path_differences), path_ratio_median_difference=path_median,
                path_wilcoxon_p=path_p, time_pairs=len(time_differences),
                time_median_difference_s=time_median, time_wilcoxon_p=time_p)


def paired_rows(rows, reference):
    table = episodes_by_pair_key(rows)
    variants = ordered(row["variant"] for row in rows)
    families = ordered(row["family"] for row in rows)
    out = []
    for variant in variants:
        for family in families + (["all"] if len(families) > 1 else []):
            for avoider in ordered(row["avoider"] for row in rows):
                if avoider == reference:
                    continue
                pairs = [(ref, table.get(avoider, {})[key])
                         for key, ref in table.get(reference, {}).items()
                         if key[0] == variant and family in (ref["family"], "all")
                         and key in table.get(avoider, {})]
                if pairs:
                    out.append(paired_row(variant, family, avoider, reference, pairs))
    holm_adjust(out)
    return out


def holm_adjust(out):
    """Holm's step-down adjustment over every p-value of the file, into the *_holm columns."""
    tests = sorted(((row[name], i, name) for i, row in enumerate(out) for name in TESTS
                    if row[name] is not None))
    running = 0.0
    for rank, (p, i, name) in enumerate(tests):
        running = max(running, min(1.0, (len(tests) - rank) * p))
        out[i][name + "_holm"] = running
    for row in out:
        for name in TESTS:
            row.setdefault(name + "_holm", None)


def cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same number
    return str(value)


def p_text(p, p_holm):
    return "–" if p is None else "%.2g (%.2g)" % (p, p_holm)


def difference_text(median, digits):
    return "–" if median is None else "%+.*f" % (digits, median)


def write_atomically(path, write):
    """Writes through a temporary file and a rename, so a reader never sees half a file."""
    temporary = path + ".tmp-%d" % os.getpid()
    with open(temporary, "w", newline="") as f:
        write(f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, path)


def write_csv(f, out):
    writer = csv.writer(f, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in out:
        writer.writerow([cell(row[column]) for column in COLUMNS])


def write_markdown(f, out, reference, suite):
    f.write("# Paired tests of suite %s against %s\n\n" % (suite, reference))
    f.write(
        "Episodes pair up on (variant, scene, repetition): same scene, same seeds. Success: "
        "pairs, how many both solved, the discordant pairs (%s only, avoider only) and McNemar's "
        "exact p. Path ratio and time: over the pairs both solved, n (the test drops the zero "
        "differences among them), the median difference (avoider minus %s) and Wilcoxon's "
        "signed-rank p. Every p is two-sided, with its Holm "
        "adjustment over the %d tests of this file in brackets; – when there is nothing to test. "
        "Columns in paired.csv; written by experiments/plots/paired_tests.py.\n\n"
        % (reference, reference, sum(row[name] is not None for row in out for name in TESTS)))
    f.write("| variant | family | avoider | pairs | both | %s only | avoider only | McNemar p "
            "| path n | path ratio diff | Wilcoxon p | time n | time diff s | Wilcoxon p |\n"
            % reference)
    f.write("|" + "---|" * 14 + "\n")
    for row in out:
        f.write("| %s | %s | %s | %d | %d | %d | %d | %s | %d | %s | %s | %d | %s | %s |\n" % (
            row["variant"], row["family"], row["avoider"], row["pairs"], row["both_success"],
            row["reference_only"], row["avoider_only"],
            p_text(row["mcnemar_p"], row["mcnemar_p_holm"]), row["path_pairs"],
            difference_text(row["path_ratio_median_difference"], 3),
            p_text(row["path_wilcoxon_p"], row["path_wilcoxon_p_holm"]), row["time_pairs"],
            difference_text(row["time_median_difference_s"], 1),
            p_text(row["time_wilcoxon_p"], row["time_wilcoxon_p_holm"])))


def plot_outcomes(rows, reference, path):
    """One panel per variant: a cell per (avoider, scene and repetition), coloured by outcome."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    table = episodes_by_pair_key(rows)
    avoiders = [reference] + [a for a in ordered(row["avoider"] for row in rows) if a != reference]
    variants = ordered(row["variant"] for row in rows)
    outcomes = list(OUTCOME_COLOURS)
    colours = ListedColormap(["white"] + list(OUTCOME_COLOURS.values()) + [OTHER_COLOUR])
    columns_of = {v: ordered((row["family"], key[1:]) for key, row in table[reference].items()
                             if key[0] == v) for v in variants}
    widest = max(len(c) for c in columns_of.values())
    fig, axes = plt.subplots(len(variants), 1, squeeze=False,
                             figsize=(min(40, max(9, 3 + 0.08 * widest)),
                                      1.0 + (0.9 + 0.3 * len(avoiders)) * len(variants)))
    for ax, variant in zip(axes[:, 0], variants):
        columns = columns_of[variant]
        grid = [[0] * len(columns) for _ in avoiders]
        for r, avoider in enumerate(avoiders):
            for c, (_, (scene, repetition)) in enumerate(columns):
                row = table.get(avoider, {}).get((variant, scene, repetition))
                if row is not None:
                    grid[r][c] = (outcomes.index(row["outcome"]) + 1
                                  if row["outcome"] in outcomes else len(outcomes) + 1)
        ax.imshow(grid, aspect="auto", interpolation="nearest", cmap=colours,
                  vmin=0, vmax=len(outcomes) + 1)
        ax.set_yticks(range(len(avoiders)))
        ax.set_yticklabels(avoiders, fontsize="small")
        families = [family for family, _ in columns]
        starts = [c for c in range(len(columns)) if c == 0 or families[c] != families[c - 1]]
        for start in starts[1:]:
            ax.axvline(start - 0.5, color="black", linewidth=1)
        ax.set_xticks([(s + e - 1) / 2 for s, e in zip(starts, starts[1:] + [len(columns)])])
        ax.set_xticklabels([families[s] for s in starts], fontsize="small")
        ax.axhline(0.5, color="black", linewidth=1)
        ax.set_title("paired outcomes per scene (variant: %s; columns: scene and repetition)"
                     % variant, fontsize="medium")
    handles = [Patch(color=c, label=o) for o, c in OUTCOME_COLOURS.items()]
    handles.append(Patch(color=OTHER_COLOUR, label="error"))
    fig.legend(handles=handles, loc="upper right", ncol=len(handles), fontsize="small")
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv):
    if len(argv) < 2 or "-h" in argv[1:] or "--help" in argv[1:]:
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    directory = argv[1]
    reference, plot = None, False
    rest = argv[2:]
    while rest:
        if rest[0] == "--reference":
            if len(rest) < 2:
                sys.stderr.write("paired_tests.py: --reference: expected an avoider id after it\n")
                return 2
            reference, rest = rest[1], rest[2:]
        elif rest[0] == "--plot":
            plot, rest = True, rest[1:]
        else:
            sys.stderr.write("paired_tests.py: unknown argument %s (see --help)\n" % rest[0])
            return 2
    episodes_path = os.path.join(directory, "episodes.csv")
    try:
        rows = read_csv(episodes_path)
        reference = choose_reference(rows, reference)
    except (OSError, KeyError, ValueError) as error:
        sys.stderr.write("paired_tests.py: %s: %s\n" % (episodes_path, error))
        return 2
    out = paired_rows(rows, reference) if reference is not None else []
    suite = os.path.basename(os.path.normpath(directory))
    with open(episodes_path) as f:
        for line in f:
            if line.startswith("# suite: "):
                suite = line[len("# suite: "):].strip()
                break
    write_atomically(os.path.join(directory, "paired.csv"), lambda f: write_csv(f, out))
    write_atomically(os.path.join(directory, "paired.md"),
                     lambda f: write_markdown(f, out, reference, suite))
    if plot and reference is not None:
        os.makedirs(os.path.join(directory, "plots"), exist_ok=True)
        plot_outcomes(rows, reference, os.path.join(directory, "plots", "paired_outcomes.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
