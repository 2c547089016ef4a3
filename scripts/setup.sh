# Sourced by scripts/serve and scripts/test: installs whatever of the toolchain is missing.
# Everything comes from crates.io or Debian's packages; nothing is downloaded from elsewhere.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# `cargo install` puts the tools in $CARGO_HOME/bin; rustup's proxies may stay in ~/.cargo/bin.
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PATH"
# One build cache per machine, outside any checkout, so that every clone builds warm.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/personaltailor/target}"

# Each step's heading with the time since set-up began, to see where a cold run waits.
say() { printf '\033[1m==> [%s] %s\033[0m\n' "$(date -u -d "@$((SECONDS))" +%H:%M:%S)" "$*"; }

apt_install() {
  if [ -z "${apt_updated:-}" ]; then
    apt-get update -qq
    apt_updated=1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null
}

# The wasm32 target: rustup's first; Debian's rustc-web with -Zbuild-std where rustup cannot fetch it.
ensure_wasm_target() {
  if rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
    return
  fi
  say "adding the wasm32-unknown-unknown target"
  if rustup target add wasm32-unknown-unknown; then
    return
  fi
  say "rustup could not fetch it: using Debian's rustc-web and building std from source"
  apt_install rustc-web cargo-web rust-web-src lld-22
  local shim="$repo_root/target/debian-wasm-shim"
  mkdir -p "$shim"
  cat >"$shim/cargo" <<'SHIM'
#!/usr/bin/env bash
# Debian's cargo for wasm32 builds, which then need the standard library built from source.
export RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1
if [[ " $* " == *wasm32-unknown-unknown* ]]; then
  exec /usr/bin/cargo "$1" -Zbuild-std=std,panic_abort "${@:2}"
fi
exec /usr/bin/cargo "$@"
SHIM
  chmod +x "$shim/cargo"
  export PATH="$shim:$PATH"
}

# wasm-bindgen-cli, which turns the app's modules into the page's (web/build/build_app.py) and runs
# the web crate's wasm tests: at the version of Cargo.lock's wasm-bindgen, which it must equal.
# Without its TLS stack (aws-lc, minutes of C): its test runner talks plain HTTP to ChromeDriver.
# At opt-level 1 rather than its release profile's 3, to compile in less time: 188 s alone on 2
# cores, and it binds the app's two modules in 6.5 s. At opt-level 0 it compiled in 87 s but took
# 24 s to bind them, which every build of the app would pay.
ensure_wasm_bindgen() {
  local wanted
  wanted=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' "$repo_root/Cargo.lock")
  if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wanted" ] ||
    ! command -v wasm-bindgen-test-runner >/dev/null; then
    say "installing wasm-bindgen-cli $wanted"
    CARGO_PROFILE_RELEASE_OPT_LEVEL=1 \
      cargo install wasm-bindgen-cli --version "$wanted" --no-default-features --force
  fi
}

ensure_chromium() {
  if [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; then
    say "installing Debian's Chromium and ChromeDriver"
    apt_install chromium chromium-driver
  fi
}

# Debian's Slurm and munge, for the test that runs scripts/slurm/ on a single-node cluster.
ensure_slurm() {
  # The daemons live in sbin, which a user's PATH may leave out (local-cluster adds it too).
  local PATH="$PATH:/usr/sbin:/sbin"
  if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
    ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
    say "installing Debian's slurm-wlm and munge"
    apt_install slurm-wlm munge
  fi
}

# Python's ezdxf, the second reader of the DXF-ASTM export in the tests.
EZDXF_VERSION="1.4.5"
ezdxf_version() { "$1" -c 'import ezdxf; print(ezdxf.__version__)' 2>/dev/null; }
ensure_ezdxf() {
  if [ "$(ezdxf_version python3)" = "$EZDXF_VERSION" ]; then
    return
  fi
  # Debian's own Python refuses pip installs (PEP 668), so ezdxf goes into a virtual environment
  # of ours, whose python3 then comes first on PATH for the tests.
  local venv="$HOME/.cache/personaltailor/python"
  if [ "$(ezdxf_version "$venv/bin/python3")" != "$EZDXF_VERSION" ]; then
    say "installing ezdxf $EZDXF_VERSION (in $venv)"
    python3 -m venv "$venv" 2>/dev/null || { apt_install python3-venv && python3 -m venv "$venv"; }
    "$venv/bin/python3" -m pip install --quiet "ezdxf==$EZDXF_VERSION"
  fi
  export PATH="$venv/bin:$PATH"
}

# The app's two wasm modules, compiled by the app's build itself (its first step), so that
# building the app afterwards finds them built.
build_app_modules() {
  say "compiling the app's modules for wasm32"
  python3 "$repo_root/web/build/build_app.py" --compile-only
}

# On a cold machine, installing the tools, compiling the app and compiling the native crates run
# side by side, so that each fills the idle time the others leave (one large crate at a time, a
# link, a download). Measured cold, that gain was small: the builds keep both cores busy anyway. Cargo locks its target folder per profile: the `wasm` profile's builds and the
# native test build do not wait for each other.
#   beside NAME COMMAND...  runs COMMAND in the background, its output kept in a log;
#   joined NAME [shown]     waits for it, prints its headings (its whole log when `shown`), or
#                           its log and stops if it failed.
beside_logs="$(mktemp -d)"
# On the way out: whatever still runs beside (after a failure) stops, and the logs go.
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$beside_logs"' EXIT
beside() {
  local name="$1"
  shift
  ("$@") >"$beside_logs/$name.log" 2>&1 &
  printf '%s' "$!" >"$beside_logs/$name.pid"
}
joined() {
  local name="$1"
  if ! wait "$(cat "$beside_logs/$name.pid")"; then
    cat "$beside_logs/$name.log"
    say "$name failed (its output is above)"
    exit 1
  fi
  if [ "${2:-}" = shown ]; then
    cat "$beside_logs/$name.log"
  else
    grep -a '==>' "$beside_logs/$name.log" || true
  fi
}

ensure_wasm_target
cd "$repo_root"
