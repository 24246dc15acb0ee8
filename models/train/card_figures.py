#!/usr/bin/python3
"""Example figures for the model card (models/simplifier.md): input | output | target triples from
the held-out test split, and the bunny's rough drawing beside its simplification. Runs the model
through OpenCV DNN, as the C++ code does.

    /usr/bin/python3 models/train/card_figures.py --data /tmp/suiboku-simplifier-data --model models/simplifier.onnx
"""
import argparse
import glob
import json
import os

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run(net, gray, mean, std, threshold):
    h, w = gray.shape
    H, W = (h + 7) // 8 * 8, (w + 7) // 8 * 8
    padded = cv2.copyMakeBorder(gray, 0, H - h, 0, W - w, cv2.BORDER_CONSTANT, value=255)
    net.setInput(cv2.dnn.blobFromImage(padded, 1.0 / (255.0 * std), (W, H), 255.0 * mean))
    out = net.forward()[0, 0, :h, :w]
    return np.where(out < threshold, 0, 255).astype(np.uint8)


def label(img, text):
    img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR) if img.ndim == 2 else img
    cv2.putText(img, text, (10, 28), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 0, 200), 2, cv2.LINE_AA)
    return img


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--model", default=os.path.join(ROOT, "models/simplifier.onnx"))
    ap.add_argument("--out", default=os.path.join(ROOT, "models"))
    ap.add_argument("--bunny", default="", help="rough bunny drawing (PNG) to simplify as well")
    args = ap.parse_args()
    meta = json.load(open(os.path.splitext(args.model)[0] + ".json"))
    mean, std, thr = meta["input_mean"], meta["input_std"], meta.get("threshold", 0.5)
    net = cv2.dnn.readNetFromONNX(args.model)

    rows = []
    inputs = sorted(glob.glob(os.path.join(args.data, "test", "*_input.png")))
    stems = []
    for path in inputs:
        stem = os.path.basename(path).rsplit("_", 2)[0]
        if stem not in stems:
            stems.append(stem)
    for stem in stems[:4]:
        path = os.path.join(args.data, "test", f"{stem}_003_input.png")
        if not os.path.exists(path):
            path = sorted(glob.glob(os.path.join(args.data, "test", f"{stem}_*_input.png")))[0]
        rough = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        target = cv2.imread(path.replace("_input.png", "_target.png"), cv2.IMREAD_GRAYSCALE)
        out = run(net, rough, mean, std, thr)
        tiles = [label(cv2.resize(t, (384, 384), interpolation=cv2.INTER_AREA), f"{name} ({stem})")
                 for t, name in ((rough, "input"), (out, "output"), (target, "target"))]
        rows.append(np.hstack(tiles))
    if rows:
        cv2.imwrite(os.path.join(args.out, "simplifier_examples.png"), np.vstack(rows))
    if args.bunny:
        rough = cv2.imread(args.bunny, cv2.IMREAD_GRAYSCALE)
        out = run(net, rough, mean, std, thr)
        pair = np.hstack([label(cv2.resize(rough, (640, 640), interpolation=cv2.INTER_AREA), "rough OC+SC+AR"),
                          label(cv2.resize(out, (640, 640), interpolation=cv2.INTER_AREA), "simplified")])
        cv2.imwrite(os.path.join(args.out, "simplifier_bunny.png"), pair)


if __name__ == "__main__":
    main()
