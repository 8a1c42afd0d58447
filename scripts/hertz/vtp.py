"""Minimal reader of csph's raw-appended .vtp frames (UInt64 headers), no numpy:
read(path) -> (time, {name: list of values or of tuples})."""
import array
import re
import struct

_T = {"Float64": "d", "Int32": "i", "UInt8": "B", "Int64": "q", "Float32": "f"}


def read(path):
    raw = open(path, "rb").read()
    head_end = raw.index(b"<AppendedData")
    head = raw[:head_end].decode()
    start = raw.index(b"_", raw.index(b">", head_end)) + 1
    t = float(re.search(r'Name="TimeValue"[^>]*>([^<]+)<', head).group(1))
    out = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)"([^>]*)offset="(\d+)"', head):
        typ, name, rest, off = m.group(1), m.group(2), m.group(3), int(m.group(4))
        nc = re.search(r'NumberOfComponents="(\d+)"', rest)
        nc = int(nc.group(1)) if nc else 1
        nbytes = struct.unpack("<Q", raw[start + off:start + off + 8])[0]
        a = array.array(_T[typ])
        a.frombytes(raw[start + off + 8:start + off + 8 + nbytes])
        out[name] = list(a) if nc == 1 else [tuple(a[k:k + nc]) for k in range(0, len(a), nc)]
    return t, out
