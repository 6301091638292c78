//! `kinspray-verify`: the convergence and work-precision studies of kinspray.
//!
//! ```text
//! kinspray-verify list                    # the studies
//! kinspray-verify run advection [--json]  # one study, markdown or JSON lines
//! kinspray-verify report                  # every study -> docs/verification/
//! kinspray-verify report --only a,b        # those studies' pages (index rows kept)
//! ```
//!
//! `--quick` runs the fast subsets that the test suite asserts.

mod plot;
mod report;

use kinspray_verification::studies;
use kinspray_verification::study::Tier;

use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "kinspray-verify", version, about = "Convergence and work-precision studies of kinspray")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the studies.
    List,
    /// Run one study and print its results.
    Run {
        /// Study name (see `list`).
        study: String,
        /// One JSON object per result line instead of markdown.
        #[arg(long)]
        json: bool,
        /// The fast subset asserted by the test suite.
        #[arg(long)]
        quick: bool,
    },
    /// Run every study and write the reports.
    Report {
        /// Output folder.
        #[arg(long, default_value = "docs/verification")]
        out: PathBuf,
        /// The fast subsets only.
        #[arg(long)]
        quick: bool,
        /// Run only these studies (comma-separated); the index keeps the other rows.
        #[arg(long, value_delimiter = ',')]
        only: Vec<String>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            let mut stdout = std::io::stdout().lock();
            for s in studies::all() {
                if writeln!(stdout, "{:<18} {}", s.name(), s.description()).is_err() {
                    break;
                }
            }
            Ok(true)
        }
        Command::Run { study, json, quick } => match studies::find(&study) {
            None => Err(format!(
                "unknown study `{study}`; studies: {}",
                studies::all().iter().map(|s| s.name()).collect::<Vec<_>>().join(", ")
            )),
            Some(s) => s.run(if quick { Tier::Quick } else { Tier::Full }).map(|out| {
                // A closed pipe (`| head`) ends the output quietly instead of panicking.
                let mut stdout = std::io::stdout().lock();
                let _ = if json {
                    out.results
                        .iter()
                        .map(|r| serde_json::to_string(r).expect("results serialise"))
                        .chain(out.json_rows.iter().map(|r| r.to_string()))
                        .try_for_each(|line| writeln!(stdout, "{line}"))
                } else {
                    writeln!(stdout, "{}", report::study_markdown(s.as_ref(), &out, None))
                };
                out.results.iter().all(|r| r.passes())
            }),
        },
        Command::Report { out, quick, only } => {
            if let Some(bad) = only.iter().find(|n| studies::find(n).is_none()) {
                Err(format!("unknown study `{bad}` (see `kinspray-verify list`)"))
            } else {
                report::write_all(&out, quick, &only)
            }
        }
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("kinspray-verify: some observed orders are below their requirement (marked ❌)");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("kinspray-verify: {e}");
            ExitCode::from(2)
        }
    }
}
