//! Pinned reference errors: the errors of every convergence series of the
//! quick tier, committed as JSON, so a change that keeps the order but
//! doubles the error fails a test.
//!
//! One file per test binary (`tests/data/reference-errors/<binary>.json`)
//! maps `<test> :: <series key>`, the series key being
//! `study/case/<D>D/N<degree>/<mesh>/<norm>`, to its degrees of freedom and
//! errors. [`check_pinned`] compares one test's run against that test's
//! entries at the relative tolerance [`REFERENCE_RELATIVE_TOLERANCE`] and
//! fails on a missing, extra or changed series.
//!
//! After an intended numerical change, regenerate the files with
//! `KINSPRAY_BLESS=1 cargo test --release --workspace` (the variable
//! [`BLESS_VARIABLE`] set to `1` makes [`check_pinned`] write the file
//! instead of comparing), review the diff, and say so in the CHANGELOG.

use super::ConvergenceResult;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The relative tolerance of the comparison. The arithmetic of every study
/// is deterministic: the right-hand sides write disjoint outputs (no
/// parallel reductions), error norms are summed serially in a fixed order,
/// and the transcendental functions of the pointwise physics come from
/// `libm`, the same on every platform. A run on the same code therefore
/// reproduces the errors to the last bit; $10^{-8}$ leaves room for a
/// compiler or platform that evaluates an intermediate differently (a
/// last-bit change amplified by the condition of an error norm), while any
/// change of a discretisation moves an error by far more (a changed flux or
/// a lost order changes it at the first or second digit).
pub const REFERENCE_RELATIVE_TOLERANCE: f64 = 1e-8;

/// The environment variable that turns comparison into regeneration (`1`).
pub const BLESS_VARIABLE: &str = "KINSPRAY_BLESS";

/// One pinned series.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Pinned {
    dofs: Vec<usize>,
    error: Vec<f64>,
}

/// The key of a series in a reference file.
pub fn series_key(r: &ConvergenceResult) -> String {
    format!("{}/{}/{}D/N{}/{}/{}", r.study, r.case, r.dim, r.degree, r.mesh, r.norm)
}

/// Compares `results` with the reference file `path` (see the module
/// documentation), or writes it when [`BLESS_VARIABLE`] is `1`. The error
/// lists every difference: series missing from the file or from the run,
/// other resolutions, and errors off by more than the tolerance.
pub fn check_pinned(path: &Path, test: &str, results: &[ConvergenceResult]) -> Result<(), String> {
    let prefix = format!("{test} :: ");
    let run: BTreeMap<String, Pinned> = results
        .iter()
        .map(|r| (format!("{prefix}{}", series_key(r)), Pinned { dofs: r.dofs.clone(), error: r.error.clone() }))
        .collect();
    if run.len() != results.len() {
        return Err(format!("{}: two series of the run share a key", path.display()));
    }
    // Tests of one binary run in parallel threads and share the file.
    static FILE_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = FILE_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let read = || -> Result<BTreeMap<String, Pinned>, String> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            format!("reading the reference errors {}: {e} (regenerate with {BLESS_VARIABLE}=1)", path.display())
        })?;
        serde_json::from_str(&text).map_err(|e| format!("parsing {}: {e}", path.display()))
    };
    if std::env::var(BLESS_VARIABLE).is_ok_and(|v| v == "1") {
        let mut all = if path.exists() { read()? } else { BTreeMap::new() };
        all.retain(|k, _| !k.starts_with(&prefix));
        all.extend(run);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
        }
        let text = serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?;
        return std::fs::write(path, text + "\n").map_err(|e| format!("writing {}: {e}", path.display()));
    }
    let mut pinned = read()?;
    pinned.retain(|k, _| k.starts_with(&prefix));
    let mut problems = Vec::new();
    for (key, now) in &run {
        let Some(then) = pinned.get(key) else {
            problems.push(format!("{key}: not in the reference file"));
            continue;
        };
        if then.dofs != now.dofs {
            problems.push(format!("{key}: resolutions {:?}, reference {:?}", now.dofs, then.dofs));
            continue;
        }
        for (k, (a, b)) in now.error.iter().zip(&then.error).enumerate() {
            let rel = (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
            if !(rel <= REFERENCE_RELATIVE_TOLERANCE) {
                problems.push(format!(
                    "{key}: level {k} ({} dofs) error {a:e}, reference {b:e} (relative {rel:.1e})",
                    now.dofs[k]
                ));
            }
        }
    }
    for key in pinned.keys().filter(|k| !run.contains_key(*k)) {
        problems.push(format!("{key}: in the reference file but not in the run"));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} differs from the pinned reference errors (tolerance {REFERENCE_RELATIVE_TOLERANCE:e}; after an intended change regenerate with {BLESS_VARIABLE}=1 and say so in the CHANGELOG):\n  {}",
            path.display(),
            problems.join("\n  ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(error: Vec<f64>) -> ConvergenceResult {
        ConvergenceResult::new(
            "s",
            "c",
            2,
            3,
            "cartesian",
            "L2",
            vec![0.5, 0.25, 0.125],
            vec![16, 64, 256],
            error,
            4.0,
            3.8,
        )
    }

    #[test]
    fn a_doubled_error_at_the_same_order_fails() {
        let dir = std::env::temp_dir().join(format!("kinspray-pinned-{}", std::process::id()));
        let path = dir.join("t.json");
        std::fs::create_dir_all(&dir).unwrap();
        let base = series(vec![1e-3, 6.25e-5, 3.90625e-6]);
        let text = serde_json::to_string(&BTreeMap::from([(
            format!("t :: {}", series_key(&base)),
            Pinned { dofs: base.dofs.clone(), error: base.error.clone() },
        )]))
        .unwrap();
        std::fs::write(&path, text).unwrap();
        assert_eq!(check_pinned(&path, "t", std::slice::from_ref(&base)), Ok(()));
        let nearly = series(base.error.iter().map(|e| e * (1.0 + 1e-10)).collect());
        assert_eq!(check_pinned(&path, "t", &[nearly]), Ok(()));
        let doubled = series(base.error.iter().map(|e| 2.0 * e).collect());
        assert!((doubled.observed_order - base.observed_order).abs() < 1e-12);
        let e = check_pinned(&path, "t", &[doubled]).unwrap_err();
        assert!(e.contains("level 0") && e.contains("relative 1.0e0"), "{e}");
        let mut other = base.clone();
        other.norm = "L1".into();
        let e = check_pinned(&path, "t", &[other]).unwrap_err();
        assert!(e.contains("not in the reference file") && e.contains("not in the run"), "{e}");
        let mut nan = base.clone();
        nan.error[1] = f64::NAN;
        assert!(check_pinned(&path, "t", &[nan]).is_err());
        assert!(
            check_pinned(&dir.join("missing.json"), "t", std::slice::from_ref(&base))
                .unwrap_err()
                .contains(BLESS_VARIABLE)
        );
        // Another test's entries in the same file are not this test's business.
        assert_eq!(check_pinned(&path, "u", &[]), Ok(()));
        std::fs::remove_dir_all(&dir).ok();
    }
}
