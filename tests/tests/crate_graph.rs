//! The workspace's crate graph, read from `cargo metadata`: dependencies point one way, the
//! page reaches the network only through `predict`, training stays out of `model` and of the
//! browser build (both its modules), the WebGPU module compiles the page module's crates as that
//! module does, and the README's layout table names every crate.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::process::Command;

use e2e::checkout_dir;
use serde_json::Value;

/// What `cargo ARGS` prints in the checkout, failing the test with cargo's message if it fails.
fn cargo_output(args: &[&str]) -> Vec<u8> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args(args)
        .current_dir(checkout_dir())
        .output()
        .expect("cargo runs");
    assert!(
        output.status.success(),
        "cargo {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&output.stderr)
    );
    output.stdout
}

/// `cargo metadata` of the workspace, as `Cargo.lock` pins it (the first run on a machine
/// downloads the manifests of the packages that no build here needs, such as Android's).
fn metadata() -> Value {
    let output = cargo_output(&["metadata", "--format-version", "1", "--locked"]);
    serde_json::from_slice(&output).expect("cargo metadata writes JSON")
}

/// One workspace crate: its folder and its dependencies on other workspace crates.
struct Member {
    folder: String,
    /// Normal (and build) dependencies on workspace crates.
    uses: BTreeSet<String>,
    /// Dev-dependencies on workspace crates.
    tests_use: BTreeSet<String>,
}

/// The workspace crates by name.
fn members(metadata: &Value) -> BTreeMap<String, Member> {
    let ids: BTreeSet<&str> = metadata["workspace_members"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let packages: Vec<&Value> = metadata["packages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| ids.contains(p["id"].as_str().unwrap()))
        .collect();
    let names: BTreeSet<String> = packages
        .iter()
        .map(|p| p["name"].as_str().unwrap().to_string())
        .collect();
    packages
        .iter()
        .map(|p| {
            let manifest = PathBuf::from(p["manifest_path"].as_str().unwrap());
            let folder = manifest
                .parent()
                .and_then(|d| d.file_name())
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap();
            let mut uses = BTreeSet::new();
            let mut tests_use = BTreeSet::new();
            for dep in p["dependencies"].as_array().unwrap() {
                let name = dep["name"].as_str().unwrap().to_string();
                if !names.contains(&name) {
                    continue;
                }
                match dep["kind"].as_str() {
                    Some("dev") => tests_use.insert(name),
                    _ => uses.insert(name),
                };
            }
            let name = p["name"].as_str().unwrap().to_string();
            (
                name,
                Member {
                    folder,
                    uses,
                    tests_use,
                },
            )
        })
        .collect()
}

/// Every crate `name` depends on, directly or not, through normal dependencies.
fn reachable(members: &BTreeMap<String, Member>, name: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![name.to_string()];
    while let Some(next) = todo.pop() {
        for dep in &members[&next].uses {
            if seen.insert(dep.clone()) {
                todo.push(dep.clone());
            }
        }
    }
    seen
}

#[test]
fn dependencies_point_one_way_and_the_page_reaches_the_network_through_predict() {
    let members = members(&metadata());
    for name in members.keys() {
        assert!(
            !reachable(&members, name).contains(name),
            "{name} depends on itself through other crates"
        );
    }
    let web = &members["web"];
    assert!(web.uses.contains("predict"));
    assert!(
        !web.uses.contains("model") && !web.tests_use.contains("model"),
        "web imports model"
    );
    assert!(
        !reachable(&members, "web").contains("training"),
        "the browser build carries training code"
    );
    let web_cpu = &members["web_cpu"];
    assert_eq!(
        web_cpu.uses,
        BTreeSet::from(["web".to_string()]),
        "the page's module is the web crate as it is, nothing else"
    );
    let web_gpu = &members["web_gpu"];
    assert_eq!(
        web_gpu.uses,
        BTreeSet::from(["web".to_string()]),
        "the WebGPU module is the web crate with one more feature, nothing else"
    );
    let below_model = reachable(&members, "model");
    for crate_above in ["training", "predict", "design", "drape", "web", "tailor"] {
        assert!(
            !below_model.contains(crate_above),
            "model depends on {crate_above}"
        );
    }
    assert!(!reachable(&members, "pattern").contains("model"));
    assert!(reachable(&members, "tailor").contains("training"));
}

#[test]
fn only_the_training_crate_enables_the_optimizer() {
    let metadata = metadata();
    let packages = metadata["packages"].as_array().unwrap();
    let burn_features = |crate_name: &str| -> Vec<String> {
        let package = packages
            .iter()
            .find(|p| p["name"] == crate_name)
            .unwrap_or_else(|| panic!("no crate {crate_name}"));
        package["dependencies"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|d| d["name"] == "burn")
            .flat_map(|d| d["features"].as_array().unwrap().clone())
            .filter_map(|f| f.as_str().map(String::from))
            .collect()
    };
    assert!(burn_features("training").contains(&"optim".to_string()));
    let model = burn_features("model");
    assert!(!model.is_empty(), "model uses burn");
    assert!(
        !model.iter().any(|f| f == "optim" || f == "autodiff"),
        "model enables {model:?}"
    );
}

/// The crates that building app module `module` for wasm32 compiles, each with the feature sets
/// it is compiled with (`cargo tree`, build dependencies and proc macros included).
fn module_crates(module: &str) -> BTreeMap<String, BTreeSet<String>> {
    let output = cargo_output(&[
        "tree",
        "--locked",
        "-p",
        module,
        "--target",
        "wasm32-unknown-unknown",
        "-e",
        "normal,build",
        "--prefix",
        "none",
        "-f",
        "{p}|{f}",
    ]);
    let mut crates: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in String::from_utf8_lossy(&output).lines() {
        // `name vX.Y.Z [(path)]|feature,feature`, with ` (*)` after a crate shown before.
        let line = line.trim_end_matches(" (*)");
        if let Some((package, features)) = line.split_once('|') {
            let name = package.split(' ').next().unwrap_or(package).to_string();
            crates.entry(name).or_default().insert(features.to_string());
        }
    }
    crates
}

#[test]
fn the_webgpu_module_compiles_the_page_modules_crates_with_the_same_features() {
    // Cargo resolves each module's features apart: a crate compiled with other features in the
    // second build is compiled again there, with every crate above it. Only burn's WebGPU
    // chain and the crates above it should differ (the web crate's manifest lines up the rest).
    let webgpu_chain = [
        "burn",
        "burn-backend",
        "burn-core",
        "burn-dispatch",
        "burn-tensor",
        "model",
        "predict",
        "web",
    ];
    let page = module_crates("web_cpu");
    let webgpu = module_crates("web_gpu");
    assert!(page.contains_key("leptos") && webgpu.contains_key("wgpu"));
    let differing: Vec<String> = page
        .iter()
        .filter(|(name, _)| !webgpu_chain.contains(&name.as_str()))
        .filter_map(|(name, sets)| {
            let other = webgpu.get(name)?;
            (!sets.is_subset(other)).then(|| format!("{name}: {sets:?} against {other:?}"))
        })
        .collect();
    assert!(
        differing.is_empty(),
        "compiled with other features for the WebGPU module (turn them on in \
         web/Cargo.toml): {differing:#?}"
    );
}

#[test]
fn the_readme_layout_table_names_every_crate() {
    let members = members(&metadata());
    let readme = std::fs::read_to_string(checkout_dir().join("README.md")).unwrap();
    for member in members.values() {
        let row = format!("| `{}/` |", member.folder);
        assert!(readme.contains(&row), "README has no row {row}");
    }
}
