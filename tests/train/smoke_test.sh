#!/usr/bin/env bash
# Runs models/train/train.py --smoke (two views, two iterations) into a temporary directory and
# checks that it produced a loadable model, its sidecar and the C++ test's reference pairs.
set -euo pipefail
cli=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 "$root/models/train/train.py" --smoke --cli "$cli" --data "$tmp/data" --out "$tmp/out"
for f in simplifier.onnx simplifier.json simplifier_reference/96x128_input.png simplifier_reference/160x120_output.png; do
  [ -s "$tmp/out/$f" ] || { echo "smoke test: $f was not written"; exit 1; }
done
/usr/bin/python3 - "$tmp/out/simplifier.onnx" <<'PY'
import sys, cv2, numpy as np
net = cv2.dnn.readNetFromONNX(sys.argv[1])
net.setInput(np.zeros((1, 1, 64, 48), np.float32))
out = net.forward()
assert out.shape == (1, 1, 64, 48), out.shape
assert np.isfinite(out).all() and out.min() >= 0.0 and out.max() <= 1.0
print("smoke test: model loads in OpenCV DNN and maps 64x48 to", out.shape)
PY
echo "smoke test: passed"
