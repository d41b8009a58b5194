//! The tables under `rules/` are written in TOML, to be read and reviewed; at
//! build time they are converted to JSON, which glint parses in a fraction of
//! the time (the function table alone took ~10 ms to parse as TOML, the whole
//! budget of a one-file run).

use std::path::Path;

const TABLES: &[&str] = &[
    "versions.toml",
    "extensions.toml",
    "keywords.toml",
    "qualifiers.toml",
    "precision.toml",
    "language.toml",
    "layout.toml",
    "deprecations.toml",
    "migrations.toml",
    "spaces.toml",
    "builtins/types.toml",
    "builtins/variables.toml",
    "builtins/functions.toml",
    "builtins/constant_arguments.toml",
    "builtins/argument_storage.toml",
    "builtins/varying_pairs.toml",
    "builtins/memory_access.toml",
    "cost.toml",
    "uniformity.toml",
    "numeric.toml",
];

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    for table in TABLES {
        let source = Path::new("rules").join(table);
        println!("cargo:rerun-if-changed={}", source.display());
        let text = std::fs::read_to_string(&source)
            .unwrap_or_else(|e| panic!("{}: {e}", source.display()));
        let value: toml::Value =
            toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
        let json = serde_json::to_string(&value).expect("TOML values convert to JSON");
        let name = table.replace('/', "_").replace(".toml", ".json");
        std::fs::write(Path::new(&out).join(name), json).expect("OUT_DIR is writable");
    }
}
