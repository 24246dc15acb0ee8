#!/usr/bin/python3
"""Writes the malformed simplifier models of tests/core/simplify/test_simplifier.cpp: valid ONNX
files (protobuf written by hand, no onnx package needed) whose networks answer the wrong shape,
the wrong number of channels, values that are not finite, or want three input channels.

    tests/data/onnx/make_bad_models.py   (writes *.onnx beside itself)
"""
import os
import struct


def varint(n):
    out = b""
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out += bytes([b | 0x80])
        else:
            return out + bytes([b])


def field(number, wire, payload):
    key = varint(number << 3 | wire)
    if wire == 0:
        return key + varint(payload)
    return key + varint(len(payload)) + payload


def s(number, text):
    return field(number, 2, text.encode() if isinstance(text, str) else text)


def tensor_type(dims):
    shape = b"".join(s(1, s(2, d) if isinstance(d, str) else field(1, 0, d)) for d in dims)
    return s(1, field(1, 0, 1) + s(2, shape))  # elem_type FLOAT


def value_info(name, dims):
    return s(1, name) + s(2, tensor_type(dims))


def attr_ints(name, values):
    return s(1, name) + field(20, 0, 7) + b"".join(field(8, 0, v) for v in values)


def node(op, inputs, outputs, attrs=b""):
    return b"".join(s(1, i) for i in inputs) + b"".join(s(2, o) for o in outputs) + \
        s(3, op.lower()) + s(4, op) + attrs


def initializer(name, dims, values):
    return b"".join(field(1, 0, d) for d in dims) + field(2, 0, 1) + \
        s(4, struct.pack("<%df" % len(values), *values)) + s(8, name)


def model(nodes, channels_in=1, inits=()):
    graph = b"".join(s(1, n) for n in nodes) + s(2, "bad") + \
        b"".join(s(5, i) for i in inits) + \
        s(11, value_info("x", [1, channels_in, "H", "W"])) + \
        s(12, value_info("y", [1, "C", "h", "w"]))
    return field(1, 0, 7) + s(7, graph) + s(8, s(1, "") + field(2, 0, 11))


MODELS = {
    # Half the input's size: the old code read past the output buffer.
    "half_size": model([node("MaxPool", ["x"], ["y"],
                             s(5, attr_ints("kernel_shape", [2, 2])) +
                             s(5, attr_ints("strides", [2, 2])))]),
    "two_channels": model([node("Concat", ["x", "x"], ["y"],
                                s(5, s(1, "axis") + field(20, 0, 2) + field(3, 0, 1)))]),
    # log of a negative input (its sidecar's mean makes every input negative): NaN.
    "not_finite": model([node("Log", ["x"], ["y"])]),
    "three_channels_in": model([node("Conv", ["x", "w"], ["y"],
                                     s(5, attr_ints("kernel_shape", [1, 1])))], channels_in=3,
                               inits=[initializer("w", [1, 3, 1, 1], [1.0, 1.0, 1.0])]),
}

if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for name, data in MODELS.items():
        with open(os.path.join(here, name + ".onnx"), "wb") as f:
            f.write(data)
        mean = 2.0 if name == "not_finite" else 0.5
        with open(os.path.join(here, name + ".json"), "w") as f:
            f.write('{"input_mean": %s, "input_std": 1.0}\n' % mean)
