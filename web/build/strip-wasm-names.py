#!/usr/bin/env python3
"""Trunk post-build hook: removes the `name` custom section (function names, for debuggers and
profilers: 6.6 MB raw, 1.2 MB gzipped of burn's wasm) from the built wasm, and writes the new
file's SRI hash into index.html's preload link. PT_KEEP_NAMES=1 keeps the names (profiling).

A wasm module is an 8-byte header and sections, each an id byte, a LEB128 size and the body; a
custom section (id 0) starts its body with a LEB128-prefixed name.
"""
import base64
import hashlib
import os
import pathlib
import re
import sys


def leb128(data, at):
    """The unsigned LEB128 number at `at`, and where it ends."""
    value = shift = 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, at


def without_name_section(data):
    """The module `data` with its `name` custom section left out."""
    if data[:4] != b"\0asm":
        sys.exit("strip-wasm-names: not a wasm module")
    kept, at = [data[:8]], 8
    while at < len(data):
        start = at
        section = data[at]
        size, body = leb128(data, at + 1)
        at = body + size
        if section == 0:
            length, name_at = leb128(data, body)
            if data[name_at:name_at + length] == b"name":
                continue
        kept.append(data[start:at])
    return b"".join(kept)


def main():
    if os.environ.get("PT_KEEP_NAMES") == "1":
        return
    staging = pathlib.Path(os.environ.get("TRUNK_STAGING_DIR") or sys.exit("must run as a Trunk hook"))
    index = staging / "index.html"
    html = index.read_text()
    for wasm in staging.glob("*_bg.wasm"):
        before = wasm.read_bytes()
        after = without_name_section(before)
        wasm.write_bytes(after)
        digest = base64.b64encode(hashlib.sha384(after).digest()).decode()
        link = re.compile(r'(<link rel="preload" href="/' + re.escape(wasm.name) + r'"[^>]*integrity=")sha384-[^"]+')
        html, count = link.subn(lambda m: m.group(1) + "sha384-" + digest, html)
        # The WebGPU module (web_gpu) is fetched by the network worker, not preloaded by the page.
        expected = 0 if wasm.name.startswith("web_gpu") else 1
        if count != expected:
            sys.exit(f"strip-wasm-names: {count} preload links with an integrity for {wasm.name}")
        print(f"{wasm.name}: {len(before)} B, {len(after)} B without its name section")
    index.write_text(html)


main()
