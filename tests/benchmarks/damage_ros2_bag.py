#!/usr/bin/python3
"""Damages a copy of a ROS 2 recording the way a failing disk or a killed
recorder does, to measure what the readers recover (issue #28's damage
must-show):

  damage_ros2_bag.py mcap IN.mcap OUT.mcap K
      cuts the file after its data end record (no summary, no footer: the
      reader must scan) and overwrites K chunk records, spread evenly over
      the file, whole with noise (their framing too);
  damage_ros2_bag.py db3 IN_FOLDER OUT_FOLDER K
      copies a rosbag2 folder and overwrites K table leaf pages (B-tree page
      type 0x0d) of its .db3, spread evenly, with noise.

Prints what it damaged: for MCAP each chunk's position and the log times of
its messages (so that the messages lost can be counted from the stamps), for
db3 the page numbers. The noise is seeded: the same input gives the same
output. Pure Python.
"""
import os
import random
import shutil
import struct
import sys

MCAP_MAGIC_SIZE = 8
OP_CHUNK, OP_DATA_END = 0x06, 0x0F
TABLE_LEAF_PAGE = 0x0D


def spread(count, k):
    """k indexes spread evenly over range(count), none at the ends."""
    return [count * (i + 1) // (k + 1) for i in range(k)]


def damage_mcap(source, target, k):
    data = bytearray(open(source, 'rb').read())
    position, chunks, data_end = MCAP_MAGIC_SIZE, [], None
    while position + 9 <= len(data):
        op = data[position]
        (length,) = struct.unpack_from('<Q', data, position + 1)
        if op == OP_CHUNK:
            chunks.append((position, 9 + length))
        position += 9 + length
        if op == OP_DATA_END:
            data_end = position
            break
    if data_end is None:
        sys.exit('%s: no data end record' % source)
    data = data[:data_end]
    noise = random.Random(7)
    for index in spread(len(chunks), k):
        at, size = chunks[index]
        start, end = struct.unpack_from('<QQ', data, at + 9)
        print('chunk %d of %d at byte %d (%d bytes): log times %d to %d ns' %
              (index, len(chunks), at, size, start, end))
        data[at:at + size] = bytes(noise.randrange(256) for _ in range(size))
    open(target, 'wb').write(data)


def damage_db3(source, target, k):
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(source, target)
    names = sorted(f for f in os.listdir(target) if f.endswith('.db3'))
    if not names:
        sys.exit('%s: no .db3 file' % source)
    path = os.path.join(target, names[0])
    data = bytearray(open(path, 'rb').read())
    page_size = (data[16] << 8) | data[17]
    page_size = 65536 if page_size == 1 else page_size
    leaves = [page for page in range(1, len(data) // page_size)
              if data[page * page_size] == TABLE_LEAF_PAGE]
    noise = random.Random(5)
    picks = [leaves[i] for i in spread(len(leaves), k)]
    for page in picks:
        at = page * page_size
        data[at:at + page_size] = bytes(
            noise.randrange(256) for _ in range(page_size))
    open(path, 'wb').write(data)
    print('%s: page size %d, %d table leaf pages; overwrote pages %s' %
          (names[0], page_size, len(leaves), picks))


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in ('mcap', 'db3'):
        sys.exit(__doc__)
    kind, source, target, k = sys.argv[1], sys.argv[2], sys.argv[3], int(
        sys.argv[4])
    (damage_mcap if kind == 'mcap' else damage_db3)(source, target, k)


if __name__ == '__main__':
    main()
