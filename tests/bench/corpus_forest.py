"""The corpus benchmark's reference column (docs/corpus.md): a 100-tree random forest trained on
exactly the painted samples the network trained on, with the same raw inputs, both exported by
volpaint-bench-corpus --export. Predicts over every voxel's feature row, scores Dice at p >= 0.5
against the same mask, and prints the forest's figures beside the network's (read from the
bench's summary CSV). A reference only: nothing in the product runs Python.

Results are cached by a hash of the samples, labels and input names, so a rerun with other
training options for the network costs no forest time.

Usage: /usr/bin/python3 tests/bench/corpus_forest.py EXPORT_DIR NETWORK_CSV CACHE_CSV [--k 20] [--k 0]
Needs Debian's python3-numpy and python3-sklearn."""
import argparse
import csv
import hashlib
import json
import os
import time

import numpy as np
from sklearn.ensemble import RandomForestClassifier

CHUNK = 1 << 20  # voxels predicted at a time: bounds the memory of predict_proba


def dice(predicted, truth):
    both = np.count_nonzero(predicted & truth)
    total = np.count_nonzero(predicted) + np.count_nonzero(truth)
    return 2.0 * both / total if total else 1.0


def sample_key(export, run, names, trees):
    h = hashlib.sha1()
    for suffix in (".samples.f32", ".labels.u8"):
        with open(os.path.join(export, run + suffix), "rb") as f:
            h.update(f.read())
    h.update(json.dumps([names, trees]).encode())
    return h.hexdigest()


def read_run(export, run, inputs):
    """A run's painted samples (rows of `inputs` raw values) and their labels."""
    x = np.fromfile(os.path.join(export, run + ".samples.f32"), np.float32).reshape(-1, inputs)
    y = np.fromfile(os.path.join(export, run + ".labels.u8"), np.uint8)
    return x, y


def read_truth(export, task):
    return np.fromfile(os.path.join(export, task + ".truth.u8"), np.uint8) > 0


def fit_and_score(x, y, volume, truth, trees, jobs, seed, columns=None):
    """Dice over the whole volume of a forest fitted to (x, y); `columns` picks some inputs."""
    if columns is not None:
        x = x[:, columns]
    forest = RandomForestClassifier(n_estimators=trees, n_jobs=jobs, random_state=seed).fit(x, y)
    material = list(forest.classes_).index(1)
    predicted = np.empty(len(volume), bool)
    for start in range(0, len(volume), CHUNK):
        rows = volume[start:start + CHUNK]
        rows = np.ascontiguousarray(rows if columns is None else rows[:, columns])
        predicted[start:start + CHUNK] = forest.predict_proba(rows)[:, material] >= 0.5
    return dice(predicted, truth)


def forest_dice(export, run, task, volume, trees, jobs, seed):
    x, y = read_run(export, run, volume.shape[1])
    return fit_and_score(x, y, volume, read_truth(export, task), trees, jobs, seed)


def read_cache(path):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {row["key"]: float(row["rf_dice"]) for row in csv.DictReader(f)}


def write_cache(path, cache):
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["key", "rf_dice"])
        for key, value in sorted(cache.items()):
            out.writerow([key, f"{value:.6f}"])


def task_means(rows, column):
    sums = {}
    for row in rows:
        sums.setdefault(row["task"], []).append(row[column])
    return {task: sum(v) / len(v) for task, v in sums.items()}


def figure_prefix(k):
    """The bench's names: K 0 is the drags corpus (scripts/strokes/drags/)."""
    return "corpus_drags" if k == 0 else f"corpus_k{k}"


def report(rows, k):
    net, rf = task_means(rows, "dice"), task_means(rows, "rf_dice")
    prefix = figure_prefix(k)
    print(f"\n{prefix}, mean over seeds: task, network Dice, forest Dice, network - forest")
    for task in net:
        print(f"  {task:<16} {net[task]:.3f}  {rf[task]:.3f}  {net[task] - rf[task]:+.3f}")
    for task in net:
        print(f"figure {prefix}_rf_dice_{task} {rf[task]:.4f} dice")
    print(f"figure {prefix}_rf_dice_mean {sum(rf.values()) / len(rf):.4f} dice")
    margins = [net[t] - rf[t] for t in net]
    print(f"figure {prefix}_worst_margin {min(margins):.4f} dice")
    print(f"figure {prefix}_mean_margin {sum(margins) / len(margins):.4f} dice")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("export")
    parser.add_argument("network_csv")
    parser.add_argument("cache_csv")
    parser.add_argument("--k", type=int, action="append",
                        help="K values to run (default 20; 0: the drags corpus)")
    parser.add_argument("--trees", type=int, default=100)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    ks = args.k or [20]
    with open(os.path.join(args.export, "volume.json")) as f:
        meta = json.load(f)
    count = meta["dims"][0] * meta["dims"][1] * meta["dims"][2]
    volume = np.memmap(os.path.join(args.export, "volume.f32"), np.float32, "r",
                       shape=(count, meta["inputs"]))
    cache = read_cache(args.cache_csv)
    with open(args.network_csv) as f:
        runs = [r for r in csv.DictReader(f) if int(r["k"]) in ks]
    rows = []
    for run in runs:
        key = sample_key(args.export, run["run"], meta["names"], args.trees)
        if key not in cache:
            start = time.time()
            cache[key] = forest_dice(args.export, run["run"], run["task"], volume, args.trees,
                                     args.jobs, args.seed)
            write_cache(args.cache_csv, cache)
            print(f"  forest {run['run']:<28} dice {cache[key]:.3f}  ({time.time() - start:.0f} s)",
                  flush=True)
        rows.append({"task": run["task"], "k": int(run["k"]), "dice": float(run["dice"]),
                     "rf_dice": cache[key]})
    for k in ks:
        report([r for r in rows if r["k"] == k], k)


if __name__ == "__main__":
    main()
