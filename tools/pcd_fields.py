"""The fields of a binary PCD as a numpy structured array, read from the file's own header
(Trellis's clouds and prediction clouds, as PCL writes them). Used by the tools' inline Python."""
import sys

import numpy as np

_KINDS = {("F", "4"): "<f4", ("F", "8"): "<f8", ("U", "1"): "<u1", ("U", "2"): "<u2", ("U", "4"): "<u4",
          ("I", "1"): "<i1", ("I", "2"): "<i2", ("I", "4"): "<i4"}


def read_pcd(path):
    with open(path, "rb") as f:
        header = {}
        while True:
            line = f.readline().decode("ascii").strip()
            if not line or line.startswith("#"):
                continue
            key, _, value = line.partition(" ")
            header[key] = value.split()
            if key == "DATA":
                break
        if header["DATA"][0] != "binary":
            sys.exit(f"{path}: DATA {header['DATA'][0]} is not supported (binary PCDs only, generate's default)")
        fields = zip(header["FIELDS"], header["TYPE"], header["SIZE"], header["COUNT"])
        dtype = np.dtype([(name if name != "_" else f"_pad{i}", _KINDS[(kind, size)], (int(n),) if int(n) > 1 else ())
                          for i, (name, kind, size, n) in enumerate(fields)])
        return np.frombuffer(f.read(), dtype=dtype, count=int(header["POINTS"][0]))
