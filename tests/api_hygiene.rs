//! API hygiene. The module layering of `docs/architecture.md`: a module imports only
//! modules before it in [`ORDER`] (doc comments may link anywhere); mode
//! enums print their names.

use std::path::{Path, PathBuf};

/// The layering order of the library's top-level modules.
const ORDER: [&str; 15] = [
    "real",
    "quadrature",
    "basis",
    "mesh",
    "gas",
    "equations",
    "riemann",
    "ode",
    "io",
    "dg",
    "particles",
    "materials",
    "hydro",
    "verify",
    "error",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The `crate::<module>` references in the code (not the comments) of `text`.
fn code_references(text: &str) -> Vec<(usize, String)> {
    let mut refs = Vec::new();
    for (line_no, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let tail = &rest[i + "crate::".len()..];
            let name: String = tail.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
            refs.push((line_no + 1, name));
            rest = tail;
        }
    }
    refs
}

#[test]
fn modules_import_only_modules_before_them() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let rank = |m: &str| ORDER.iter().position(|o| *o == m);
    let mut upward = Vec::new();
    let mut checked = 0;
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let first = rel.components().next().unwrap().as_os_str().to_string_lossy().trim_end_matches(".rs").to_string();
        if first == "lib" {
            continue;
        }
        let own = rank(&first).unwrap_or_else(|| panic!("module `{first}` ({}) is not in ORDER", rel.display()));
        for (line, dep) in code_references(&std::fs::read_to_string(file).unwrap()) {
            let Some(r) = rank(&dep) else { continue };
            checked += 1;
            if r > own {
                upward.push(format!("{}:{line}: `{first}` uses `crate::{dep}`", rel.display()));
            }
        }
    }
    assert!(checked > 100, "only {checked} references found: is the scan broken?");
    assert!(upward.is_empty(), "upward imports (see docs/architecture.md, Layering):\n{}", upward.join("\n"));
}

#[test]
fn the_scan_sees_code_and_skips_comments() {
    let refs =
        code_references("use crate::dg::Dg;\n/// [`crate::io`]\nlet x = crate::gas::IdealGas::AIR; // crate::verify\n");
    assert_eq!(refs, vec![(1, "dg".to_string()), (3, "gas".to_string())]);
}

#[test]
fn mode_enums_print_their_names() {
    use kinspray::dg::Parallelism;
    use kinspray::equations::WaveSpeedEstimate;
    use kinspray::ode::{AbmMode, StiffnessPolicy};
    use kinspray::particles::tracker::{DragModel, HeatModel};
    let modes: Vec<String> =
        [AbmMode::Explicit, AbmMode::Pec, AbmMode::Pece, AbmMode::Iterated(3)].iter().map(|m| m.to_string()).collect();
    assert_eq!(modes, ["AB", "PEC", "PECE", "P(EC)^3E"]);
    assert_eq!(AbmMode::Iterated(3).corrections(), 3);
    assert_eq!(StiffnessPolicy::Detect.to_string(), "detect");
    assert_eq!(Parallelism::Serial.to_string(), "serial");
    assert_eq!(WaveSpeedEstimate::GuermondPopov.to_string(), "Guermond-Popov");
    assert_eq!(DragModel::Loth.to_string(), kinspray::particles::drag::DragLaw::name(&kinspray::particles::drag::Loth));
    assert!(!HeatModel::RanzMarshall.to_string().is_empty());
    use kinspray::hydro::impact::{CvOutcome, ImpactOutcome};
    assert_eq!(ImpactOutcome::Deposits.to_string(), "deposits");
    assert_eq!(CvOutcome::ReboundsAtEveryVelocity.to_string(), "rebounds-at-every-velocity");
}
