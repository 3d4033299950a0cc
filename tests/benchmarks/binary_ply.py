"""Reads the vertices of a binary little-endian PLY file (thermal_map.ply,
wall_truth.ply): float and uchar properties only, as our writers produce."""

import struct


def read_vertices(path):
    """Returns (property names, one tuple of values per vertex)."""
    with open(path, 'rb') as f:
        data = f.read()
    end = data.index(b'end_header\n') + len(b'end_header\n')
    count, props = 0, []
    for line in data[:end].decode().splitlines():
        p = line.split()
        if p[:2] == ['element', 'vertex']:
            count = int(p[2])
        elif p and p[0] == 'property':
            props.append((p[2], 'f' if p[1] in ('float', 'float32') else 'B'))
    fmt = '<' + ''.join(t for _, t in props)
    size = struct.calcsize(fmt)
    rows = [struct.unpack_from(fmt, data, end + i * size) for i in range(count)]
    return [name for name, _ in props], rows
