#!/usr/bin/python3
"""Trains Suiboku's contour simplifier (paper §IV.B, after Simo-Serra et al. 2016).

One script for the whole job, CPU only, seeded:
  1. data:   `suiboku-cli training-pairs` renders rough/target pairs for every mesh of
             meshes.txt (split 8:1:1 by mesh), at 1024², into --data;
  2. train:  the 3-down / 17-flat / 3-up network at width/8, batch 8 of 256² patches, Adam,
             weighted l2 loss; augmentation: flips, 90° turns, blur, noise;
  3. export: batch norm folded into the convolutions, ONNX opset 11, dynamic H and W;
  4. eval:   pixel F1 (ink pixels as positives, 2 px tolerance) on every split, run through
             OpenCV DNN exactly as the C++ code runs it; writes metrics.json and a curve PNG.

    /usr/bin/python3 models/train/train.py --cli build/app/suiboku-cli --out models \\
        --data /tmp/suiboku-data --iterations 3000

A smoke run (CI) uses --smoke: two meshes, two views, a few iterations.
"""

import argparse
import json
import math
import os
import random
import subprocess
import sys
import time

import cv2
import numpy as np
import torch
import torch.nn as nn

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "models", "tools"))
from mesh_names import resolve_mesh  # noqa: E402
RESERVED = {"armadillo", "ChineseDragon-10kv", "mannequin-devil", "lion-head", "homer", "man"}

# ---------------------------------------------------------------------------------------------
# The network: Simo-Serra et al.'s layer table (Simo-Serra et al. 2016), channels ÷ 8.


def layer_table(div):
    c = lambda n: max(1, n // div)  # noqa: E731
    # (kind, kernel, stride, pad, in, out)
    return [
        ("down", 5, 2, 2, 1, c(48)), ("flat", 3, 1, 1, c(48), c(128)), ("flat", 3, 1, 1, c(128), c(128)),
        ("down", 3, 2, 1, c(128), c(256)), ("flat", 3, 1, 1, c(256), c(256)), ("flat", 3, 1, 1, c(256), c(256)),
        ("down", 3, 2, 1, c(256), c(256)), ("flat", 3, 1, 1, c(256), c(512)), ("flat", 3, 1, 1, c(512), c(1024)),
        ("flat", 3, 1, 1, c(1024), c(1024)), ("flat", 3, 1, 1, c(1024), c(1024)), ("flat", 3, 1, 1, c(1024), c(1024)),
        ("flat", 3, 1, 1, c(1024), c(512)), ("flat", 3, 1, 1, c(512), c(256)),
        ("up", 4, 2, 1, c(256), c(256)), ("flat", 3, 1, 1, c(256), c(256)), ("flat", 3, 1, 1, c(256), c(128)),
        ("up", 4, 2, 1, c(128), c(128)), ("flat", 3, 1, 1, c(128), c(128)), ("flat", 3, 1, 1, c(128), c(48)),
        ("up", 4, 2, 1, c(48), c(48)), ("flat", 3, 1, 1, c(48), c(24)), ("flat", 3, 1, 1, c(24), 1),
    ]


class Simplifier(nn.Module):
    def __init__(self, div=8, mean=0.98, std=0.1):
        super().__init__()
        self.register_buffer("mean", torch.tensor(float(mean)))
        self.register_buffer("std", torch.tensor(float(std)))
        layers = []
        table = layer_table(div)
        for i, (kind, k, s, p, cin, cout) in enumerate(table):
            conv = nn.ConvTranspose2d(cin, cout, k, s, p) if kind == "up" else nn.Conv2d(cin, cout, k, s, p)
            layers.append(conv)
            if i + 1 < len(table):
                layers += [nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]
        layers.append(nn.Sigmoid())
        self.body = nn.Sequential(*layers)

    def forward(self, x):  # x: N×1×H×W normalised input
        return self.body(x)


def fold_batch_norm(model):
    """A Sequential of Conv/ConvTranspose/ReLU/Sigmoid with every BN folded into the conv before it
    (OpenCV 4.6 fuses BN after ConvTranspose wrongly when the input size changes)."""
    out = []
    mods = list(model.body)
    i = 0
    while i < len(mods):
        m = mods[i]
        if isinstance(m, (nn.Conv2d, nn.ConvTranspose2d)) and i + 1 < len(mods) and isinstance(mods[i + 1], nn.BatchNorm2d):
            bn = mods[i + 1]
            scale = bn.weight.detach() / torch.sqrt(bn.running_var + bn.eps)
            conv = type(m)(m.in_channels, m.out_channels, m.kernel_size, m.stride, m.padding)
            w = m.weight.detach().clone()
            if isinstance(m, nn.ConvTranspose2d):
                w = w * scale.view(1, -1, 1, 1)  # (in, out, kh, kw): output channels on axis 1
            else:
                w = w * scale.view(-1, 1, 1, 1)
            b = m.bias.detach() if m.bias is not None else torch.zeros(m.out_channels)
            conv.weight.data.copy_(w)
            conv.bias.data.copy_((b - bn.running_mean) * scale + bn.bias.detach())
            out.append(conv)
            i += 2
        else:
            out.append(m)
            i += 1
    return nn.Sequential(*out).eval()


# ---------------------------------------------------------------------------------------------
# Data


def read_meshes(path):
    meshes = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        split, name = line.split()
        if split not in ("train", "val", "test"):
            sys.exit(f"{path}: unknown split '{split}'")
        stem = os.path.splitext(os.path.basename(name.replace("cgal:", "")))[0]
        if stem in RESERVED:
            sys.exit(f"{path}: {name} is reserved for independent evaluation")
        meshes.append((split, name))
    return meshes


def generate(cli, meshes, views, size, data_dir, seed):
    pairs = {"train": [], "val": [], "test": []}
    os.makedirs(data_dir, exist_ok=True)
    for k, (split, name) in enumerate(meshes):
        path = resolve_mesh(name, os.path.join(data_dir, "meshes"))
        stem = os.path.splitext(os.path.basename(path))[0] + ("_m" if name.startswith("models/") else "")
        out = os.path.join(data_dir, split)
        os.makedirs(out, exist_ok=True)
        done = all(os.path.exists(os.path.join(out, f"{stem}_{i:03d}_target.png")) for i in range(views))
        if not done:
            subprocess.run([cli, "training-pairs", path, "--views", str(views), "--seed", str(seed + k),
                            "--size", str(size), "--prefix", stem, "-o", out], check=True, stdout=subprocess.DEVNULL)
        for i in range(views):
            pairs[split].append((os.path.join(out, f"{stem}_{i:03d}_input.png"),
                                 os.path.join(out, f"{stem}_{i:03d}_target.png"), stem))
    return pairs


def load_pairs(pairs):
    return [(cv2.imread(a, cv2.IMREAD_GRAYSCALE).astype(np.float32) / 255.0,
             cv2.imread(b, cv2.IMREAD_GRAYSCALE).astype(np.float32) / 255.0, stem) for a, b, stem in pairs]


def augment_patch(rough, target, patch, rng):
    """A random patch that contains target lines; flips, 90° turns, blur and noise (paper §IV.B)."""
    h, w = rough.shape
    for _ in range(20):
        y, x = rng.randrange(0, h - patch + 1), rng.randrange(0, w - patch + 1)
        t = target[y:y + patch, x:x + patch]
        if (t < 0.5).mean() > 0.002:
            break
    r = rough[y:y + patch, x:x + patch].copy()
    t = t.copy()
    turns = rng.randrange(4)
    r, t = np.rot90(r, turns), np.rot90(t, turns)
    if rng.random() < 0.5:
        r, t = r[:, ::-1], t[:, ::-1]
    if rng.random() < 0.3:
        sigma = rng.uniform(0.3, 1.0)
        r = cv2.GaussianBlur(np.ascontiguousarray(r), (0, 0), sigma)
    if rng.random() < 0.3:
        r = r + np.random.default_rng(rng.randrange(1 << 30)).normal(0.0, rng.uniform(0.01, 0.05), r.shape).astype(np.float32)
    return np.clip(r, 0.0, 1.0), t


def batch(data, size, patch, rng, mean, std):
    xs, ys = [], []
    for _ in range(size):
        rough, target, _ = data[rng.randrange(len(data))]
        r, t = augment_patch(rough, target, patch, rng)
        xs.append((r - mean) / std)
        ys.append(t)
    x = torch.from_numpy(np.stack(xs)[:, None].astype(np.float32)).contiguous(memory_format=torch.channels_last)
    y = torch.from_numpy(np.stack(ys)[:, None].astype(np.float32))
    return x, y


def weighted_l2(out, target):
    # Ink is a few percent of the pixels: weight it so the net does not settle for grey paper.
    weight = 1.0 + 4.0 * (target < 0.5).float()
    return (weight * (out - target) ** 2).mean()


# ---------------------------------------------------------------------------------------------
# Evaluation through OpenCV DNN (the C++ path)


def run_opencv(net, gray_u8, mean, std):
    h, w = gray_u8.shape
    H, W = (h + 7) // 8 * 8, (w + 7) // 8 * 8
    padded = cv2.copyMakeBorder(gray_u8, 0, H - h, 0, W - w, cv2.BORDER_CONSTANT, value=255)
    blob = cv2.dnn.blobFromImage(padded, 1.0 / (255.0 * std), (W, H), 255.0 * mean)
    net.setInput(blob)
    return net.forward()[0, 0, :h, :w]


def f1_scores(pred_ink, target_ink, tolerance):
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * tolerance + 1, 2 * tolerance + 1))
    near_target = cv2.dilate(target_ink.astype(np.uint8), k) > 0
    near_pred = cv2.dilate(pred_ink.astype(np.uint8), k) > 0
    tp_p = np.logical_and(pred_ink, near_target).sum()
    tp_r = np.logical_and(target_ink, near_pred).sum()
    return int(pred_ink.sum()), int(tp_p), int(target_ink.sum()), int(tp_r)


def ink_components(ink):
    """Skeleton pixels and 8-connected components of a binary ink image: their ratio is the mean
    length (px) of its connected lines, the drawing's continuity."""
    skeleton = cv2.ximgproc.thinning(ink.astype(np.uint8) * 255)
    n, _ = cv2.connectedComponents(skeleton, connectivity=8)
    return np.array([int((skeleton > 0).sum()), n - 1], dtype=np.int64)


def spread_sample(data, limit):
    """At most `limit` pairs, taken evenly across the list (and so across its meshes)."""
    if limit is None or len(data) <= limit:
        return data
    step = len(data) / limit
    return [data[int(i * step)] for i in range(limit)]


def evaluate(onnx_path, data, mean, std, tolerance=2, threshold=0.5, limit=None):
    net = cv2.dnn.readNetFromONNX(onnx_path)
    totals = np.zeros(4, dtype=np.int64)
    base = np.zeros(4, dtype=np.int64)
    base_any = np.zeros(4, dtype=np.int64)
    data = spread_sample(data, limit)
    lines = {k: np.zeros(2, dtype=np.int64) for k in ("net", "half", "any", "target")}
    for rough, target, _ in data:
        out = run_opencv(net, (rough * 255.0 + 0.5).astype(np.uint8), mean, std)
        totals += f1_scores(out < threshold, target < 0.5, tolerance)
        # Baselines: the rough drawing itself as the output, binarised at half ink and at any ink
        # (the faint, faded clutter included).
        base += f1_scores(rough < 0.5, target < 0.5, tolerance)
        base_any += f1_scores(rough < 0.98, target < 0.5, tolerance)
        for key, ink in (("net", out < threshold), ("half", rough < 0.5), ("any", rough < 0.98),
                         ("target", target < 0.5)):
            lines[key] += ink_components(ink)

    def f1(t, key):
        p = t[1] / max(t[0], 1)
        r = t[3] / max(t[2], 1)
        return {"precision": float(p), "recall": float(r), "f1": float(2 * p * r / max(p + r, 1e-12)),
                "continuity_px": float(lines[key][0] / max(lines[key][1], 1))}

    return {**f1(totals, "net"), "images": len(data), "rough_input_as_output": f1(base, "half"),
            "rough_any_ink_as_output": f1(base_any, "any"),
            "target_continuity_px": float(lines["target"][0] / max(lines["target"][1], 1))}


# ---------------------------------------------------------------------------------------------


def export(model, path):
    folded = fold_batch_norm(model)
    dummy = torch.full((1, 1, 64, 64), 0.0)
    torch.onnx.export(folded, dummy, path + ".tmp", opset_version=11, input_names=["input"], output_names=["output"],
                      dynamic_axes={"input": {2: "H", 3: "W"}, "output": {2: "H", 3: "W"}})
    os.replace(path + ".tmp", path)
    return folded


def plot_curve(history, path):
    """Training curve as a PNG drawn with OpenCV (no matplotlib on the machine)."""
    W, H, m = 900, 420, 60
    img = np.full((H, W, 3), 255, np.uint8)
    its = [h["iteration"] for h in history]
    series = [("train loss (running)", "train_loss", (200, 80, 0)), ("val loss", "val_loss", (0, 0, 200))]
    vals = [h[k] for _, k, _ in series for h in history if h.get(k) is not None]
    if not its or not vals:
        cv2.imwrite(path, img)
        return
    lo, hi = math.log10(min(vals)), math.log10(max(vals))
    hi = hi if hi > lo else lo + 1
    X = lambda i: int(m + (W - 2 * m) * i / max(its[-1], 1))  # noqa: E731
    Y = lambda v: int(H - m - (H - 2 * m) * (math.log10(v) - lo) / (hi - lo))  # noqa: E731
    cv2.rectangle(img, (m, m), (W - m, H - m), (0, 0, 0), 1)
    for j, (label, key, color) in enumerate(series):
        pts = [(X(h["iteration"]), Y(h[key])) for h in history if h.get(key) is not None]
        for a, b in zip(pts, pts[1:]):
            cv2.line(img, a, b, color, 2, cv2.LINE_AA)
        cv2.putText(img, label, (m + 10, m + 20 + 20 * j), cv2.FONT_HERSHEY_SIMPLEX, 0.5, color, 1, cv2.LINE_AA)
    cv2.putText(img, f"iterations 0..{its[-1]}  (log loss {10**lo:.4f}..{10**hi:.4f})", (m, H - 20),
                cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.imwrite(path, img)


def choose_threshold(onnx_path, val, mean, std):
    """The output threshold with the best F1 on the validation split (never on the test split)."""
    best = (-1.0, 0.5)
    for thr in np.arange(0.30, 0.91, 0.05):
        f1 = evaluate(onnx_path, val, mean, std, threshold=float(thr), limit=24)["f1"]
        best = max(best, (f1, round(float(thr), 2)))
    return best[1]


def evaluate_splits(onnx_path, data, mean, std, threshold):
    """Every validation and test pair; 64 training pairs spread over the training meshes."""
    metrics = {}
    for split, limit in (("train", 64), ("val", None), ("test", None)):
        if not data.get(split):
            continue
        metrics[split] = evaluate(onnx_path, data[split], mean, std, threshold=threshold, limit=limit)
        print(split, metrics[split], flush=True)
    return metrics


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/app/suiboku-cli"))
    ap.add_argument("--meshes", default=os.path.join(HERE, "meshes.txt"))
    ap.add_argument("--data", default="/tmp/suiboku-simplifier-data")
    ap.add_argument("--out", default=os.path.join(ROOT, "models"))
    ap.add_argument("--views", type=int, default=16)
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--iterations", type=int, default=3000)
    ap.add_argument("--minutes", type=float, default=0.0, help="stop training after this long (0: no limit)")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--patch", type=int, default=256)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--div", type=int, default=8)
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--smoke", action="store_true", help="tiny run: 2 meshes, 2 views of 256², 2 iterations")
    ap.add_argument("--evaluate-only", action="store_true",
                    help="evaluate the model already in --out on the data and update its metrics")
    ap.add_argument("--keep-threshold", action="store_true",
                    help="with --evaluate-only: keep the threshold stored in simplifier.json")
    ap.add_argument("--splits", default="train,val,test",
                    help="with --evaluate-only: the splits to generate and evaluate (val is always used "
                         "for the threshold)")
    args = ap.parse_args()

    random.seed(args.seed)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    rng = random.Random(args.seed)

    meshes = read_meshes(args.meshes)
    if args.evaluate_only:
        wanted = set(args.splits.split(",")) | {"val"}
        meshes = [(split, name) for split, name in meshes if split in wanted]
    if args.smoke:
        meshes = [("train", "models/teapot.ply"), ("val", "models/bunny.ply"), ("test", "models/bunny.ply")]
        args.views, args.size, args.iterations, args.patch, args.batch = 2, 256, 2, 64, 2
    t0 = time.time()
    pairs = generate(args.cli, meshes, args.views, args.size, args.data, args.seed)
    data = {s: load_pairs(p) for s, p in pairs.items()}
    print(f"data: {', '.join(f'{s} {len(d)} pairs' for s, d in data.items())} in {time.time() - t0:.0f} s", flush=True)

    if args.evaluate_only:
        meta_path = os.path.join(args.out, "simplifier.json")
        meta = json.load(open(meta_path))
        onnx_path = os.path.join(args.out, "simplifier.onnx")
        if not args.keep_threshold:
            meta["threshold"] = choose_threshold(onnx_path, data["val"], meta["input_mean"], meta["input_std"])
        meta["metrics"].update(
            evaluate_splits(onnx_path, data, meta["input_mean"], meta["input_std"], meta["threshold"]))
        with open(meta_path + ".tmp", "w") as f:
            json.dump(meta, f, indent=1)
        os.replace(meta_path + ".tmp", meta_path)
        return

    sample = np.concatenate([d[0].ravel()[::97] for d in data["train"]])
    mean, std = float(sample.mean()), float(sample.std())
    model = Simplifier(args.div, mean, std).to(memory_format=torch.channels_last)
    params = sum(p.numel() for p in model.parameters())
    opt = torch.optim.Adam(model.parameters(), lr=args.lr)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=max(args.iterations, 1), eta_min=args.lr / 10)
    val_rng = random.Random(args.seed + 1)
    val_batches = [batch(data["val"], args.batch, args.patch, val_rng, mean, std) for _ in range(2 if args.smoke else 4)]

    history, running = [], None
    t_train = time.time()
    it = 0
    for it in range(1, args.iterations + 1):
        model.train()
        x, y = batch(data["train"], args.batch, args.patch, rng, mean, std)
        loss = weighted_l2(model(x), y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        running = loss.item() if running is None else 0.95 * running + 0.05 * loss.item()
        if it % 50 == 0 or it == args.iterations or it == 1:
            model.eval()
            with torch.no_grad():
                val = float(np.mean([weighted_l2(model(vx), vy).item() for vx, vy in val_batches]))
            history.append({"iteration": it, "train_loss": running, "val_loss": val,
                            "seconds": time.time() - t_train})
            print(f"it {it} train {running:.4f} val {val:.4f} {time.time() - t_train:.0f} s", flush=True)
        if args.minutes and time.time() - t_train > 60 * args.minutes:
            print(f"time budget reached at iteration {it}", flush=True)
            break
    train_seconds = time.time() - t_train

    os.makedirs(args.out, exist_ok=True)
    onnx_path = os.path.join(args.out, "simplifier.onnx")
    folded = export(model, onnx_path)

    # Reference output for the C++ test: the folded torch net on a fixed input at two sizes.
    ref = {}
    for h, w in ((96, 128), (160, 120)):
        gen = np.random.default_rng(7)
        img = np.full((h, w), 255, np.uint8)
        for _ in range(6):
            p = gen.integers(0, [w, h], size=(2, 2))
            cv2.line(img, tuple(int(v) for v in p[0]), tuple(int(v) for v in p[1]), 0, 2, cv2.LINE_AA)
        x = torch.from_numpy(((img.astype(np.float32) / 255.0 - mean) / std)[None, None])
        with torch.no_grad():
            out = folded(x)[0, 0].numpy()
        ref[f"{h}x{w}"] = {"input": img, "output": out}

    threshold = 0.5 if args.smoke else choose_threshold(onnx_path, data["val"], mean, std)
    metrics = {} if args.smoke else evaluate_splits(onnx_path, data, mean, std, threshold)
    report = {
        "architecture": f"Simo-Serra et al. 2016 layer table, channels / {args.div}",
        "parameters_trainable": params,
        "input_mean": mean, "input_std": std,
        "iterations": it, "batch": args.batch, "patch": args.patch, "lr": args.lr,
        "train_seconds": train_seconds, "threads": args.threads, "seed": args.seed,
        "pairs": {s: len(d) for s, d in data.items()},
        "meshes": {s: sorted({stem for _, _, stem in d}) for s, d in data.items()},
        "f1_tolerance_px": 2, "threshold": threshold,
        "metrics": metrics, "history": history,
    }
    with open(os.path.join(args.out, "simplifier.json") + ".tmp", "w") as f:
        json.dump(report, f, indent=1)
    os.replace(os.path.join(args.out, "simplifier.json") + ".tmp", os.path.join(args.out, "simplifier.json"))
    # Reference pairs for the C++ test: 8-bit input, output as 16-bit PNG (value = out · 65535).
    ref_dir = os.path.join(args.out, "simplifier_reference")
    os.makedirs(ref_dir, exist_ok=True)
    for k, v in ref.items():
        cv2.imwrite(os.path.join(ref_dir, f"{k}_input.png"), v["input"])
        cv2.imwrite(os.path.join(ref_dir, f"{k}_output.png"), np.round(v["output"] * 65535.0).astype(np.uint16))
    if not args.smoke:
        plot_curve(history, os.path.join(args.out, "simplifier_curve.png"))
    print(f"exported {onnx_path} ({os.path.getsize(onnx_path)} bytes), {params} parameters, "
          f"{it} iterations in {train_seconds:.0f} s", flush=True)


if __name__ == "__main__":
    main()
