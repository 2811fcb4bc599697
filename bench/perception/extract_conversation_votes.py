#!/usr/bin/env python3
"""Writes the perceptual labels that workers gave in the training-phase dialogs
of a study as an `oidx,predicate,label` CSV, one row per vote (a repeated
(object, predicate) row is one more vote, as LoadLabelFile reads it).

  bench/perception/extract_conversation_votes.py ../shared/data/study/icra2019 > votes.csv

Reads fold{0,1,2}/train/user_data/<uid>.json: element 2 is the list of
[predicate, oidx, 0/1] labels the original agent extracted from the dialog.
"""
import glob
import json
import re
import sys


def main():
    root = sys.argv[1]
    rows = []
    for fold in range(3):
        for path in sorted(glob.glob(f"{root}/fold{fold}/train/user_data/*.json")):
            try:
                doc = json.load(open(path))
            except (ValueError, OSError):
                continue
            if len(doc) < 3:
                continue
            for pred, oidx, label in doc[2]:
                if not re.fullmatch(r"[a-z_-]+", pred) or label not in (0, 1):
                    continue
                rows.append((int(oidx), pred, int(label)))
    print("oidx,predicate,label")
    for oidx, pred, label in rows:
        print(f"{oidx},{pred},{label}")


if __name__ == "__main__":
    main()
