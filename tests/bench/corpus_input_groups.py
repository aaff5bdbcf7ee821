"""Which inputs the corpus's reference forest needs (docs/corpus.md): the 100-tree random forest of
corpus_forest.py, trained on the same exported samples but given one group of inputs at a time:
every input, intensity only (value, gradient, neighbours), position only (x, y, z), and the
plain position with its square and its sin/cos encodings. A forest that does as well from
position alone as from every input shows a task defined by where it is, not by what it looks
like; the network's gap on such a task is in how it extrapolates position off the painted
slices. A reference only: nothing in the product runs Python.

Usage: /usr/bin/python3 tests/bench/corpus_input_groups.py EXPORT_DIR --task thalamus [--seed 0]
EXPORT_DIR is what scripts/bench.sh corpus exported (build/corpus/export). Needs Debian's
python3-numpy and python3-sklearn."""
import argparse
import json
import os

import numpy as np

from corpus_forest import fit_and_score, read_run, read_truth


def groups(names):
    intensity = [n for n in names if not n.startswith("pos_")]
    position = ["pos_x", "pos_y", "pos_z"]
    every_position = [n for n in names if n.startswith("pos_")]
    return {
        "every input": names,
        "intensity only": intensity,
        "position only": position,
        "every position input": every_position,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("export")
    parser.add_argument("--task", required=True)
    parser.add_argument("--k", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0, help="stroke seed")
    parser.add_argument("--trees", type=int, default=100)
    args = parser.parse_args()
    with open(os.path.join(args.export, "volume.json")) as f:
        meta = json.load(f)
    names, inputs = meta["names"], meta["inputs"]
    volume = np.memmap(os.path.join(args.export, "volume.f32"), np.float32, "r").reshape(-1, inputs)
    x, y = read_run(args.export, f"{args.task}_K{args.k}_seed{args.seed}", inputs)
    truth = read_truth(args.export, args.task)
    for group, chosen in groups(names).items():
        columns = [names.index(n) for n in chosen if n in names]
        d = fit_and_score(x, y, volume, truth, args.trees, -1, 0, columns)
        print(f"{args.task} K{args.k} seed {args.seed}  forest on {group:<21} "
              f"({len(columns):2d} inputs): Dice {d:.3f}", flush=True)


if __name__ == "__main__":
    main()
