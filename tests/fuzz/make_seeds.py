#!/usr/bin/env python3
"""Writes the seed corpora of the file-reader fuzzers (pcd, png, recording), the daemon config
fuzzer and the sample-handler fuzzers (query_sample, frame_sample) into corpus/<name>/. Run once
when the formats change; the seeds are committed. Uses only
the standard library and protoc (Debian's protobuf-compiler, in scripts/install-deps)."""
import os, struct, subprocess, zlib

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))


def put(name, file, data):
    d = os.path.join(here, "corpus", name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, file), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# --- PCD: organized 4x4 clouds, x y z rgb (ascii and binary), one with a label field.
def pcd(binary, label=False, w=4, h=4):
    fields = "x y z rgb" + (" label" if label else "")
    n = 5 if label else 4
    head = (f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {fields}\n"
            f"SIZE {' '.join(['4'] * n)}\nTYPE F F F {'U' if not label else 'U U'}\n"
            f"COUNT {' '.join(['1'] * n)}\nWIDTH {w}\nHEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\n"
            f"POINTS {w * h}\nDATA {'binary' if binary else 'ascii'}\n")
    body = b"" if binary else ""
    for v in range(h):
        for u in range(w):
            z = 1.0 + 0.01 * u
            x, y = (u - 2) * z / 4.0, (v - 2) * z / 4.0
            rgb = (200 << 16) | (30 * u << 8) | (40 * v)
            if binary:
                body += struct.pack("<fffI", x, y, z, rgb) + (struct.pack("<I", u % 2) if label else b"")
            else:
                body += f"{x} {y} {z} {rgb}" + (f" {u % 2}" if label else "") + "\n"
    return head.encode() + (body if binary else body.encode())


put("pcd", "ascii_4x4", pcd(False))
put("pcd", "binary_4x4", pcd(True))
put("pcd", "ascii_labels_4x4", pcd(False, label=True))
put("pcd", "nan_point", pcd(False).replace(b"\n1.0 ", b"\nnan ", 1))


# --- PNG: a 4x4 RGB8 and a 4x4 16-bit grey depth (mm), framed as the png fuzzer reads them.
def png(width, height, bit_depth, colour_type, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\x00" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


rgb = png(4, 4, 8, 2, [b"".join(bytes([60 * u, 50 * v, 100]) for u in range(4)) for v in range(4)])
depth = png(4, 4, 16, 0, [b"".join(struct.pack(">H", 1000 + 10 * u) for u in range(4)) for v in range(4)])
put("png", "rgb_and_depth_4x4", struct.pack("<I", len(rgb)) + rgb + depth)
put("png", "depth_with_holes", struct.pack("<I", len(rgb)) + rgb +
    png(4, 4, 16, 0, [b"\x00\x00" * 4 for _ in range(4)]))
put("png", "rgb_as_depth", struct.pack("<I", len(rgb)) + rgb + rgb)

# --- Recordings: header + frames, each a varint-delimited protobuf message (protoc --encode).
proto_dir = os.path.join(root, "engine", "recording")


def encode(message, text):
    return subprocess.run(["protoc", f"--proto_path={proto_dir}", f"--encode=sherlock.recording_pb.{message}",
                           "recording.proto"], input=text.encode(), capture_output=True, check=True).stdout


def delimited(b):
    n, out = len(b), b""
    while True:
        byte = n & 0x7F
        n >>= 7
        out += bytes([byte | (0x80 if n else 0)])
        if not n:
            return out + b


def frame_text(stamp, pose=True, truth=False):
    rgb_bytes = "".join(f"\\{c:03o}" for c in bytes(range(48)))
    depth_bytes = "".join(f"\\{c:03o}" for c in struct.pack("<16f", *[1.0 + 0.1 * i for i in range(16)]))
    t = (f'stamp_ns: {stamp} sensor_id: "seed" intrinsics {{ fx: 4 fy: 4 cx: 2 cy: 2 width: 4 height: 4 }} '
         f'rgb: "{rgb_bytes}" depth_m: "{depth_bytes}" ')
    if pose:
        t += "X_WC { " + " ".join(f"rows: {v}" for v in [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]) + " } "
    if truth:
        labels = "".join(f"\\{c:03o}" for c in struct.pack("<16H", *([0, 1] * 8)))
        t += f'has_ground_truth: true labels: "{labels}" objects {{ label: 1 class_name: "Cup" color: "red" }} '
        t += ('hypotheses { id: 1 pixels: [1, 3, 5] roi_x: 0 roi_y: 0 roi_width: 4 roi_height: 2 '
              'annotations { type_name: "SemanticColor" source: "Color" confidence: 0.9 '
              'fields { name: "color" value { text: "red" } } } }')
    return t


header = delimited(encode("RecordingHeader", 'magic: "sherlock-recording" format_version: 1 description: "seed"'))
f1 = delimited(encode("Frame", frame_text(1000)))
f2 = delimited(encode("Frame", frame_text(2000, pose=False, truth=True)))
put("recording", "two_frames", header + f1 + f2)
put("recording", "header_only", header)
put("recording", "truncated_frame", header + f1 + f2[: len(f2) // 2])
put("recording", "newer_version",
    delimited(encode("RecordingHeader", 'magic: "sherlock-recording" format_version: 2')) + f1)

# --- Daemon configs: the image's, the documented keys, and typical mistakes.
with open(os.path.join(root, "docker", "sherlockd.yaml")) as f:
    put("daemon_config", "docker_image", f.read())
put("daemon_config", "every_section",
    "source: {type: scene, scene: breakfast, seed: 3, cached_frames: 2}\npipeline: preprocessing\n"
    "rate_hz: 2.5\nannotator_timeout_ms: 100\nrobot: pr2\nsemantic_map: maps/robosherlock-kitchen.yaml\n"
    "knowledge_base: [a.ttl, b.ttl]\npersistence_dir: /tmp/x\n"
    "queries: {workers: 2, max_queued: 8, default_deadline_ms: 1000}\n"
    "dds: {domain: 7, config_file: dds/loopback.xml}\nbelief:\n  filters: {blur: false}\n")
put("daemon_config", "pcd_source", "source:\n  type: pcd\n  path: /data/x.pcd\n")
put("daemon_config", "rate_out_of_range", "rate_hz: 100\n")
put("daemon_config", "typo", "sorce: {type: scene}\n")
put("daemon_config", "wrong_type", "rate_hz: fast\nqueries: [1, 2]\n")
put("daemon_config", "anchors_and_tags", "a: &x {type: scene}\nsource: *x\nrate_hz: !!float 3\n")
# --- Samples as DDS delivers them (layouts in query_sample_fuzz.cc and frame_sample_fuzz.cc).
def query_sample(text, client="host-12-0-0000abcd", version=1, deadline=0, qid=1):
    c = client.encode()
    return struct.pack("<HIQB", version, deadline, qid, len(c)) + c + text.encode()


put("query_sample", "detect", query_sample("(detect (an object (color red)))"))
put("query_sample", "inspect", query_sample("(inspect #obj-3 :pose :color)", deadline=250, qid=7))
put("query_sample", "track_stop", query_sample("(track (an object (id #obj-1)) (command stop))"))
put("query_sample", "wildcard_client", query_sample("(detect (an object))", client="*"))
put("query_sample", "empty_client", query_sample("(detect (an object))", client=""))
put("query_sample", "old_version", query_sample("(detect (an object))", version=0))


def frame_sample(w, h, k=(4.0, 4.0, 1.5, 1.0), pose=None, rgb=None, depth=None, payload=b""):
    rgb = 3 * w * h if rgb is None else rgb
    depth = w * h if depth is None else depth
    p = pose or (0, 0, 0, 0, 0, 0, 1)
    return (struct.pack("<HHH", 1, w, h) + struct.pack("<4d", *k) + struct.pack("<B", pose is not None)
            + struct.pack("<7d", *p) + struct.pack("<II", rgb, depth) + payload)


put("frame_sample", "valid_4x3", frame_sample(4, 3, payload=bytes([200, 30, 40, 0xe8, 0x03])))
put("frame_sample", "with_pose", frame_sample(4, 3, pose=(0.1, 0.2, 1.3, 0, 0, 0.7071, 0.7071),
                                             payload=b"\x10\x27"))
put("frame_sample", "rgb_short", frame_sample(4, 3, rgb=35))
put("frame_sample", "too_large", frame_sample(641, 480))
put("frame_sample", "zero_focal", frame_sample(2, 2, k=(0.0, 4.0, 1.0, 1.0)))
print("seeds written under", os.path.join(here, "corpus"))
