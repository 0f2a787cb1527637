//! The README's commands, as written (issue 13, points 1 and 7): the install step names this
//! crate and its `sitstand` binary; every example command after it runs, from the repository's
//! layout, with `sitstand` found on the `PATH`; every flag the command table shows exists.
//!
//! The install step itself (`cargo install --path …`) cannot run inside `cargo test` (it would
//! wait for the build directory `cargo test` holds): the test command's last stage
//! (scripts/test.sh, "README install step") runs it as written into a temporary root. Here the
//! binary `cargo install` would copy, `CARGO_BIN_EXE_sitstand`, stands on the `PATH` in its place.

use std::path::{Path, PathBuf};
use std::process::Command;

const README: &str = include_str!("../../../README.md");

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The fenced ```sh blocks of a README section (`## title` up to the next `## `).
fn sh_blocks(section: &str) -> Vec<Vec<String>> {
    let start = README
        .find(&format!("\n## {section}\n"))
        .unwrap_or_else(|| panic!("README has a section '{section}'"));
    let body = &README[start + 1..];
    let body = &body[..body[3..].find("\n## ").map_or(body.len(), |e| e + 3)];
    body.split("```sh\n")
        .skip(1)
        .map(|b| {
            b.split("```")
                .next()
                .unwrap()
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .map(String::from)
                .collect()
        })
        .collect()
}

#[test]
fn the_install_step_installs_this_binary() {
    let blocks = sh_blocks("Other commands");
    let install = blocks
        .iter()
        .flatten()
        .find(|l| l.starts_with("cargo install"))
        .expect("the section gives the install step");
    assert_eq!(install, "cargo install --path crates/sitstand-cli --locked");
    // The path is this crate, and its binary is the `sitstand` the commands call.
    let manifest = std::fs::read_to_string(repo().join("crates/sitstand-cli/Cargo.toml")).unwrap();
    assert!(
        manifest.contains("[[bin]]\nname = \"sitstand\""),
        "{manifest}"
    );
    assert!(Path::new(env!("CARGO_BIN_EXE_sitstand")).ends_with("sitstand"));
}

#[test]
fn the_readme_commands_run_as_written() {
    let blocks = sh_blocks("Other commands");
    let examples: Vec<&String> = blocks
        .iter()
        .flatten()
        .filter(|l| l.starts_with("sitstand "))
        .collect();
    assert!(examples.len() >= 8, "{examples:?}");
    // A working folder laid out like the repository (the examples read tests/fixtures), with
    // `sitstand` on the PATH as the install step puts it there.
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_sitstand"), bin.join("sitstand")).unwrap();
    let work = dir.path().join("work");
    std::fs::create_dir(&work).unwrap();
    std::os::unix::fs::symlink(repo().join("tests"), work.join("tests")).unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    for line in &examples {
        let o = Command::new("sh")
            .arg("-c")
            .arg(line)
            .current_dir(&work)
            .env("PATH", &path)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{line}: exit {:?}\n{}",
            o.status.code(),
            String::from_utf8_lossy(&o.stderr)
        );
        let words: Vec<&str> = line.split_whitespace().collect();
        if let Some(i) = words.iter().position(|w| *w == "--out") {
            let out = work.join(words[i + 1]);
            assert!(
                std::fs::read_dir(&out).unwrap().next().is_some(),
                "{line}: nothing in {}",
                out.display()
            );
        } else {
            assert!(!o.stdout.is_empty(), "{line} prints nothing");
        }
    }
}

/// Every `sitstand SUBCOMMAND … --flag` of the README's command table names a flag that
/// subcommand's `--help` lists.
#[test]
fn every_flag_of_the_command_table_exists() {
    let start = README.find("\n## Other commands\n").unwrap();
    let table = README[start..]
        .lines()
        .filter(|l| l.starts_with("| `sitstand"));
    let mut checked = 0;
    for row in table {
        let cell = row.split('`').nth(1).unwrap();
        let words: Vec<&str> = cell.split_whitespace().collect();
        let sub = words[1];
        let help_args: Vec<&str> = if sub == "…" {
            vec!["--help"]
        } else {
            vec![sub, "--help"]
        };
        let o = Command::new(env!("CARGO_BIN_EXE_sitstand"))
            .args(&help_args)
            .output()
            .unwrap();
        assert!(o.status.success(), "{cell}");
        let help = String::from_utf8_lossy(&o.stdout);
        for w in &words {
            let flag = w.trim_start_matches('[').trim_end_matches(']');
            let flag = flag.split('=').next().unwrap();
            if flag.starts_with("--") {
                assert!(
                    help.contains(&format!("{flag} ")) || help.contains(&format!("{flag}\n")),
                    "README: `{cell}`: {flag} is not an option of `sitstand {sub}`"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 20, "{checked} flags checked");
}
