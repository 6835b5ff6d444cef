# Checksums (issue 18, item 11): a flipped byte anywhere in an archive is
# either harmless (the stream and maps read back identical) or refused with
# exit 65 and a message naming the file -- never a silently different
# value, never a crash.  A byte inside a numeric chunk fails its Fletcher32
# checksum, a byte of text its column's text_crc32: both name the dataset.
# Known hole: variable-length strings (netCDF-4's NC_STRING) keep their
# references in unfiltered chunks (HDF5 refuses Fletcher32 on them) and
# their bytes in HDF5's global heap, whose object headers HDF5 1.10.8
# trusts (H5HG_read copies the size a header or reference gives): a flip in
# a reference or a heap object header can crash any HDF5 reader, h5py and
# netCDF-C included.  Those positions are counted, not tried; a flip in the
# text itself is caught by text_crc32.
fail() { echo "FAIL: $*"; exit 1; }
# (Under make asan, what HDF5 keeps on its failure paths is left out of
# LeakSanitizer's report by tests/tools/lsan.supp; other leaks still fail.)
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "skip: python3 h5py not installed"; exit 77; }
command -v seat-convert >/dev/null || { echo "skip: seat-convert not built"; exit 77; }
seat-segment --recline 100,130 | seat-forces | seat-contact | seat-map -o run.h5 ||
    fail "writing run.h5"
"$py" - <<'PY' || exit 1
import os, subprocess, sys
import h5py

def read_back(path):
    """The stream and the maps as seat-convert gives them back."""
    out = subprocess.run(["seat-convert", "-i", path], capture_output=True)
    if out.returncode != 0:
        return out.returncode, out.stderr.decode(), None
    cp = path + ".copy.h5"
    mp = subprocess.run(["seat-convert", "-i", path, "-o", cp],
                        capture_output=True)
    if mp.returncode != 0:
        return mp.returncode, mp.stderr.decode(), None
    maps = b"no maps"
    with h5py.File(cp, "r") as f:
        if "maps" in f:
            maps = f["maps/pressure"][()].tobytes() + b"|" + \
                b",".join(s.encode() for s in f["maps/case"].asstr()[()])
    os.remove(cp)
    return 0, "", out.stdout + b"||" + maps

good = open("run.h5", "rb").read()
st, msg, want = read_back("run.h5")
assert st == 0, msg

def flipped(pos, bit=0x10):
    b = bytearray(good)
    b[pos] ^= bit
    open("bad.h5", "wb").write(b)
    return read_back("bad.h5")

def refuse(pos, dataset):
    st, msg, got = flipped(pos)
    assert st == 65, (pos, st, msg)
    assert "bad.h5" in msg and dataset in msg and "checksum" in msg, msg

# 1. a byte inside a chunk of a numeric column, and of the maps
with h5py.File("run.h5", "r") as f:
    for name in ["records/force/fn_N", "records/segment/mass_kg",
                 "maps/pressure"]:
        info = f[name].id.get_chunk_info(0)
        refuse(info.byte_offset + info.size // 2, "/" + name)
# 2. a byte of text (the strings live in HDF5's global heap)
pos = good.find(b"pelvis")
assert pos > 0
refuse(pos + 3, "/records/")

# the size fields of the global heap's objects: "GCOL", version, 3
# reserved, collection size (8); objects: index (2), references (2),
# reserved (4), size (8), data padded to 8; index 0 is the free space
def heap_size_fields(data):
    skip = set()
    at = data.find(b"GCOL")
    while at >= 0:
        end = at + int.from_bytes(data[at + 8:at + 16], "little")
        skip.update(range(at, at + 16))
        p = at + 16
        while p + 16 <= end:
            idx = int.from_bytes(data[p:p + 2], "little")
            size = int.from_bytes(data[p + 8:p + 16], "little")
            skip.update(range(p, p + 16))
            if idx == 0:
                break
            p += 16 + (size + 7) // 8 * 8
        at = data.find(b"GCOL", at + 4)
    return skip

skip = heap_size_fields(good)
assert skip, "no global heap found"
def string_chunks(f):
    out = set()
    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "O" and obj.chunks:
            for i in range(obj.id.get_num_chunks()):
                c = obj.id.get_chunk_info(i)
                out.update(range(c.byte_offset, c.byte_offset + c.size))
    f.visititems(visit)
    return out
with h5py.File("run.h5", "r") as f:
    skip |= string_chunks(f)

# 3. about 300 bytes spread over the file, one at a time
silent, refused, same = [], 0, 0
for pos in range(5, len(good), max(1, len(good) // 300) | 1):
    if pos in skip:
        continue
    st, msg, got = flipped(pos)
    if st == 0:
        if got != want:
            silent.append(pos)
        else:
            same += 1
    elif 64 <= st <= 78 and "bad.h5" in msg:
        refused += 1
    else:
        print("position %d: exit %d: %s" % (pos, st, msg))
        sys.exit(1)
if silent:
    print("silently different at %d positions: %s" % (len(silent), silent[:20]))
    sys.exit(1)
print("ok: %d refused, %d harmless; %d bytes of %d (string references, heap "
      "headers) not tried"
      % (refused, same, len(skip), len(good)))
PY
