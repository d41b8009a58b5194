//! `docs/cli.md`: the option reference, generated from the clap definitions
//! (`tests/workflow.rs` fails when the file is stale,
//! `GLINT_BLESS=1` rewrites it).

use clap::CommandFactory;

/// Every command and its options, as markdown.
pub fn markdown() -> String {
    let mut root = super::Cli::command();
    root.build();
    let mut out = String::new();
    out.push_str("# Command-line reference\n\n");
    out.push_str(
        "Generated from glint's clap definitions (`src/cli/`) by `GLINT_BLESS=1 cargo test\n\
         --test workflow`; a test fails when it is stale. Do not edit by hand.\n\n",
    );
    out.push_str("Commands:\n\n");
    for command in root
        .get_subcommands()
        .filter(|c| !c.is_hide_set() && c.get_name() != "help")
    {
        let name = command.get_name();
        out.push_str(&format!(
            "- [`glint {name}`](#glint-{name}): {}\n",
            about(command)
        ));
    }
    out.push_str(
        "\nWithout a command, `glint [OPTIONS] [PATHS]` is `glint check`.\n\n\
         Exit codes: 0 when nothing reaches the failing level, 1 when something does,\n\
         2 for a usage, config or I/O error.\n",
    );
    for command in root
        .get_subcommands()
        .filter(|c| !c.is_hide_set() && c.get_name() != "help")
    {
        section(&mut out, "glint", command);
    }
    out
}

fn about(command: &clap::Command) -> String {
    command
        .get_about()
        .map(|about| about.to_string())
        .unwrap_or_default()
        .trim_end_matches('.')
        .to_owned()
}

fn section(out: &mut String, parent: &str, command: &clap::Command) {
    let path = format!("{parent} {}", command.get_name());
    out.push_str(&format!("\n## `{path}`\n\n"));
    let long = command
        .get_long_about()
        .or(command.get_about())
        .map(|text| text.to_string())
        .unwrap_or_default();
    if !long.is_empty() {
        out.push_str(&format!("{long}\n\n"));
    }
    let mut usage = command.clone().bin_name(&path);
    out.push_str(&format!(
        "```\n{}\n```\n\n",
        usage
            .render_usage()
            .to_string()
            .trim_start_matches("Usage: ")
    ));
    let arguments: Vec<&clap::Arg> = command
        .get_arguments()
        .filter(|arg| !arg.is_hide_set() && arg.get_id() != "help" && arg.get_id() != "version")
        .collect();
    if !arguments.is_empty() {
        out.push_str("| argument | values | default | description |\n|---|---|---|---|\n");
        for arg in arguments {
            out.push_str(&format!(
                "| {} | {} | {} | {} |\n",
                spelling(arg),
                values(arg),
                defaults(arg),
                cell(
                    &arg.get_long_help()
                        .or(arg.get_help())
                        .map(|h| h.to_string())
                        .unwrap_or_default()
                )
            ));
        }
    }
    let subcommands: Vec<&clap::Command> = command
        .get_subcommands()
        .filter(|c| !c.is_hide_set() && c.get_name() != "help")
        .collect();
    for subcommand in subcommands {
        section(out, &path, subcommand);
    }
}

fn spelling(arg: &clap::Arg) -> String {
    let value = arg
        .get_value_names()
        .and_then(|names| names.first())
        .map(|name| name.to_string())
        .unwrap_or_else(|| arg.get_id().as_str().to_uppercase());
    let takes_value = arg.get_num_args().is_some_and(|n| n.takes_values());
    let mut forms = Vec::new();
    if let Some(short) = arg.get_short() {
        forms.push(format!("`-{short}`"));
    }
    if let Some(long) = arg.get_long() {
        forms.push(format!("`--{long}`"));
    }
    if forms.is_empty() {
        return format!(
            "`{value}`{}",
            if arg.is_required_set() {
                ""
            } else {
                " (optional)"
            }
        );
    }
    let forms = forms.join(", ");
    if takes_value {
        let optional = arg.get_num_args().is_some_and(|n| n.min_values() == 0);
        if optional {
            format!("{forms} `[{value}]`")
        } else {
            format!("{forms} `{value}`")
        }
    } else {
        forms
    }
}

fn values(arg: &clap::Arg) -> String {
    let possible: Vec<String> = arg
        .get_possible_values()
        .iter()
        .filter(|v| !v.is_hide_set())
        .map(|v| format!("`{}`", v.get_name()))
        .collect();
    if possible.is_empty() || arg.get_num_args().is_some_and(|n| !n.takes_values()) {
        String::new()
    } else {
        possible.join(", ")
    }
}

fn defaults(arg: &clap::Arg) -> String {
    if arg.get_num_args().is_some_and(|n| !n.takes_values()) {
        return String::new();
    }
    let defaults: Vec<String> = arg
        .get_default_values()
        .iter()
        .map(|v| format!("`{}`", v.to_string_lossy()))
        .collect();
    defaults.join(", ")
}

/// A table cell: one line, pipes escaped.
fn cell(text: &str) -> String {
    text.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace('|', "\\|")
}
