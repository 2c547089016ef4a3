#!/usr/bin/env python3
"""Builds the browser app into `dist/`: the folder that `scripts/serve` serves and the end-to-end
tests load. Usage: `python3 web/build/build_app.py [--dist DIR]`; `PT_KEEP_NAMES=1` keeps the wasm's
function names (for profiling); `--compile-only` stops after step 1 (scripts/setup.sh compiles the
modules so, beside its other builds).

The steps, each a function below:
1. cargo compiles the app's two wasm modules, `web_cpu` (the page's) and `web_gpu` (the WebGPU
   one), one at a time in the `wasm` profile.
2. wasm-bindgen turns each into an ES module and its wasm, without the wasm's `name` section
   (function names: 6.6 MB raw, 1.2 MB gzipped of burn's). The page's files are named after their
   content (`web_cpu-<hash>.js`, `web_cpu-<hash>_bg.wasm`), so that a browser never keeps an old
   one; the WebGPU module's keep their names (`web_gpu.js`, `web_gpu_bg.wasm`), which the network
   worker asks for (web/src/network_client.rs).
3. `public/` is copied in, the stylesheet beside it under a content-hashed name.
4. `index.html` is `web/index.html` with the stylesheet, the page's module (started by an inline
   script) and its preload links written before `</head>`, each with its SRI hash. The page finds
   its own module's URLs in those preload links.
5. The service worker gets its precache list and version (write-service-worker.sh).
Everything is built in a staging folder beside DIR, which then takes DIR's place.
"""
import argparse
import base64
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys

WEB = pathlib.Path(__file__).resolve().parent.parent
REPO = WEB.parent
TARGET = "wasm32-unknown-unknown"
PROFILE = "wasm"


def run(command, capture=False):
    """Runs `command`, stopping the build if it fails; returns its output when `capture`."""
    try:
        done = subprocess.run(command, check=True, cwd=REPO, capture_output=capture, text=capture)
    except FileNotFoundError:
        sys.exit(f"build_app: `{command[0]}` is not installed (scripts/serve installs it)")
    except subprocess.CalledProcessError as failed:
        hint = ""
        if command[0] == "wasm-bindgen":
            hint = ": it must be Cargo.lock's version of wasm-bindgen (scripts/serve installs it)"
        sys.exit(f"build_app: `{' '.join(command)}` failed (exit code {failed.returncode}){hint}")
    return done.stdout


def compile_modules():
    """Step 1: the wasm of `web_cpu` and of `web_gpu`, compiled by cargo one at a time (in one build,
    cargo would give each the other's features); returns their paths."""
    metadata = run(["cargo", "metadata", "--format-version", "1", "--no-deps"], capture=True)
    built = pathlib.Path(json.loads(metadata)["target_directory"]) / TARGET / PROFILE
    for crate in ("web_cpu", "web_gpu"):
        print(f"build_app: compiling the app's module {crate} for wasm32", flush=True)
        run(["cargo", "build", "--lib", "--target", TARGET, "--profile", PROFILE, "-p", crate])
    return built / "web_cpu.wasm", built / "web_gpu.wasm"


def content_hash(data):
    """The 16 hex digits that name a file after its content."""
    return hashlib.sha256(data).hexdigest()[:16]


def sri(path):
    """The file's subresource-integrity value (sha384, as the browser checks it)."""
    return "sha384-" + base64.b64encode(hashlib.sha384(path.read_bytes()).digest()).decode()


def bind_module(wasm, out_name, stage):
    """Step 2: wasm-bindgen's ES module `out_name.js` and `out_name_bg.wasm` in `stage`."""
    command = ["wasm-bindgen", "--target", "web", "--no-typescript", "--out-dir", str(stage),
               "--out-name", out_name, str(wasm)]
    if os.environ.get("PT_KEEP_NAMES") != "1":
        command.append("--remove-name-section")
    run(command)


def copy_assets(stage):
    """Step 3: `public/` as it is, and the stylesheet under a content-hashed name (returned)."""
    shutil.copytree(REPO / "public", stage, dirs_exist_ok=True)
    css = (WEB / "style.css").read_bytes()
    style = stage / f"style-{content_hash(css)}.css"
    style.write_bytes(css)
    return style


def head_tags(stage, style, page_module, snippets):
    """Step 4's tags: the stylesheet, the script that starts the page's module, and its preloads."""
    js, wasm = f"/{page_module}.js", f"/{page_module}_bg.wasm"
    tags = [
        f'<link rel="stylesheet" href="/{style.name}" integrity="{sri(style)}"/>',
        '<script type="module">',
        f"import init from '{js}';",
        f"await init({{ module_or_path: '{wasm}' }});",
        "</script>",
        f'<link rel="modulepreload" href="{js}" crossorigin="anonymous" '
        f'integrity="{sri(stage / js[1:])}">',
    ]
    for snippet in snippets:
        href = "/" + snippet.relative_to(stage).as_posix()
        tags.append(f'<link rel="modulepreload" href="{href}" crossorigin="anonymous" '
                    f'integrity="{sri(snippet)}">')
    tags.append(f'<link rel="preload" href="{wasm}" crossorigin="anonymous" '
                f'integrity="{sri(stage / wasm[1:])}" as="fetch" type="application/wasm">')
    return "\n    ".join(tags)


def write_index(stage, tags):
    """Step 4: `web/index.html` with `tags` before `</head>`."""
    page = (WEB / "index.html").read_text()
    if page.count("</head>") != 1:
        sys.exit("build_app: web/index.html needs exactly one </head>")
    (stage / "index.html").write_text(page.replace("</head>", f"  {tags}\n  </head>"))


def build(dist):
    """Every step, in a staging folder that then replaces `dist`."""
    cpu_wasm, gpu_wasm = compile_modules()
    stage = dist.with_name(dist.name + ".staging")
    shutil.rmtree(stage, ignore_errors=True)
    stage.mkdir(parents=True)
    page_module = f"web_cpu-{content_hash(cpu_wasm.read_bytes())}"
    bind_module(cpu_wasm, page_module, stage)
    # The page's inline JavaScript (wasm-bindgen's snippets), preloaded with its module.
    snippets = sorted((stage / "snippets").rglob("*.js"))
    bind_module(gpu_wasm, "web_gpu", stage)
    style = copy_assets(stage)
    write_index(stage, head_tags(stage, style, page_module, snippets))
    run(["bash", str(WEB / "build" / "write-service-worker.sh"), str(stage)])
    # The staging folder takes the old build's place.
    old = dist.with_name(dist.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if dist.exists():
        dist.rename(old)
    stage.rename(dist)
    shutil.rmtree(old, ignore_errors=True)
    print(f"build_app: the app is in {dist}")


def main():
    parser = argparse.ArgumentParser(description="Builds the browser app into a folder.")
    parser.add_argument("--dist", type=pathlib.Path, default=REPO / "dist",
                        help="the folder to build into (default: dist/ in the checkout)")
    parser.add_argument("--compile-only", action="store_true",
                        help="compile the two wasm modules, and build nothing else")
    args = parser.parse_args()
    if args.compile_only:
        compile_modules()
    else:
        build(args.dist.resolve())


main()
