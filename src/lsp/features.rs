//! Requests answered from a document's latest analysis: code actions, hover,
//! go to definition, document symbols and completion.

use std::collections::{HashMap, HashSet};

use lsp_types::{
    CodeAction, CodeActionKind, CodeActionOrCommand, CompletionItem, CompletionItemKind,
    DocumentSymbol, GotoDefinitionResponse, Hover, HoverContents, Location, MarkupContent,
    MarkupKind, Position, Range, SymbolKind, TextEdit, Url, WorkspaceEdit,
};

use super::analysis::{self, Analysis, Ranges};
use super::position;
use crate::lint::diagnostic::Applicability;
use crate::sema::builtins::{builtins, Lookup, Missing, Presence, Target};
use crate::sema::qualifiers::Storage;
use crate::sema::resolve::{Symbol, SymbolKind as GlslSymbol};
use crate::syntax::Span;

fn spelled(number: u16) -> String {
    format!("{}.{:02}", number / 100, number % 100)
}

fn target(analysis: &Analysis) -> Option<Target<'_>> {
    let first = analysis.reports.first()?;
    Some(Target {
        version: first.version,
        stage: first.stage,
        extensions: &analysis.enabled_extensions,
        arb_compatibility: analysis.arb_compatibility,
    })
}

/// The identifier under (or just before) byte `offset`, and its byte range.
fn word_at(text: &str, offset: usize) -> Option<(std::ops::Range<usize>, &str)> {
    let is_word = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let offset = offset.min(text.len());
    let start = text[..offset]
        .char_indices()
        .rev()
        .take_while(|(_, c)| is_word(*c))
        .last()
        .map_or(offset, |(i, _)| i);
    let end = text[offset..]
        .char_indices()
        .find(|(_, c)| !is_word(*c))
        .map_or(text.len(), |(i, _)| offset + i);
    let word = &text[start..end];
    (!word.is_empty() && !word.starts_with(|c: char| c.is_ascii_digit()))
        .then_some((start..end, word))
}

fn contains(span: Span, offset: usize) -> bool {
    span.file == 0 && (span.start as usize) <= offset && offset <= span.end as usize
}

/// The user symbol a use or declaration at `offset` names.
fn symbol_at(analysis: &Analysis, offset: usize) -> Option<&Symbol> {
    let resolution = analysis.resolution.as_ref()?;
    if let Some(&(_, index)) = resolution
        .use_sites
        .iter()
        .find(|(span, _)| contains(*span, offset))
    {
        return resolution.symbols.get(index);
    }
    if let Some(symbol) = resolution.symbols.iter().find(|s| contains(s.span, offset)) {
        return Some(symbol);
    }
    // Function calls are resolved by name: functions are global.
    let (_, word) = word_at(&analysis.text, offset)?;
    resolution
        .symbols
        .iter()
        .find(|s| s.kind == GlslSymbol::Function && s.name == word && s.depth == 0)
}

fn location(analysis: &Analysis, uri: &Url, span: Span) -> Option<Location> {
    let sources = &analysis.parse.sources;
    if span.file as usize >= sources.files().len() {
        return None;
    }
    let target = if span.file == 0 {
        uri.clone()
    } else {
        analysis::file_uri(&sources.get(span.file).path)?
    };
    Some(Location::new(target, Ranges::new(sources).range(span)))
}

pub fn definition(analysis: &Analysis, uri: &Url, at: Position) -> Option<GotoDefinitionResponse> {
    let offset = position::offset(&analysis.text, &analysis.line_starts, at);
    // `#include "file"`: the file.
    for include in &analysis.scan.includes {
        if !contains(include.span, offset) {
            continue;
        }
        let name = include.path.as_ref()?.text.clone();
        let sources = &analysis.parse.sources;
        let file = sources
            .files()
            .iter()
            .skip(1)
            .find(|f| f.path.ends_with(&name))
            .map(|f| f.path.clone())
            .or_else(|| {
                let beside = analysis.path.parent()?.join(&name);
                beside.is_file().then_some(beside)
            })?;
        let uri = analysis::file_uri(&file)?;
        return Some(GotoDefinitionResponse::Scalar(Location::new(
            uri,
            Range::default(),
        )));
    }
    let symbol = symbol_at(analysis, offset)?;
    let resolution = analysis.resolution.as_ref()?;
    // A function's definition rather than its prototype, when it has one.
    let span = if symbol.kind == GlslSymbol::Function {
        resolution
            .functions_anywhere
            .get(&symbol.name)
            .copied()
            .unwrap_or(symbol.span)
    } else {
        symbol.span
    };
    location(analysis, uri, span).map(GotoDefinitionResponse::Scalar)
}

fn markdown(value: String) -> Hover {
    Hover {
        contents: HoverContents::Markup(MarkupContent {
            kind: MarkupKind::Markdown,
            value,
        }),
        range: None,
    }
}

pub fn hover(analysis: &Analysis, at: Position) -> Option<Hover> {
    let offset = position::offset(&analysis.text, &analysis.line_starts, at);
    let (range, word) = word_at(&analysis.text, offset)?;
    if matches!(word, "if" | "switch" | "for" | "while" | "do") {
        return branch_hover(analysis, range.start, word).map(markdown);
    }
    if let Some(symbol) = symbol_at(analysis, offset) {
        return Some(markdown(symbol_hover(analysis, symbol)));
    }
    builtin_hover(analysis, word).map(markdown)
}

fn symbol_hover(analysis: &Analysis, symbol: &Symbol) -> String {
    let sources = &analysis.parse.sources;
    let file = sources.get(symbol.span.file);
    let line = file.line_of(symbol.span.start as usize);
    let declaration = file.line_text(line).trim();
    let kind = match symbol.kind {
        GlslSymbol::Variable if symbol.depth == 0 => "global variable",
        GlslSymbol::Variable => "local variable",
        GlslSymbol::Parameter => "parameter",
        GlslSymbol::Function => "function",
        GlslSymbol::Struct => "struct",
        GlslSymbol::Block => "interface block",
    };
    let storage = analysis
        .resolution
        .as_ref()
        .and_then(|r| {
            let index = r.symbols.iter().position(|s| s == symbol)?;
            r.storage.get(&index).copied()
        })
        .map(|s| format!(" `{s}`"))
        .unwrap_or_default();
    let ty = if symbol.ty.is_known() {
        match symbol.kind {
            GlslSymbol::Function => format!(", returns `{}`", symbol.ty),
            GlslSymbol::Struct | GlslSymbol::Block => String::new(),
            _ => format!(" of type `{}`", symbol.ty),
        }
    } else {
        String::new()
    };
    let place = if symbol.span.file == 0 {
        format!("line {}", line + 1)
    } else {
        format!(
            "`{}` line {}",
            file.path
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
            line + 1
        )
    };
    format!(
        "```glsl\n{declaration}\n```\n{kind}{storage} `{}`{ty}, declared at {place}",
        symbol.name
    )
}

/// Where a builtin row exists, from its presence columns.
fn presence_text(presence: &Presence) -> String {
    let mut parts = Vec::new();
    if let Some(from) = presence.desktop {
        let mut text = match presence.desktop_until {
            Some(until) => format!(
                "GLSL {} until {} (gone there)",
                spelled(from),
                spelled(until)
            ),
            None => format!("GLSL {} and later", spelled(from)),
        };
        if let Some(deprecated) = presence.deprecated_in {
            text += &format!("; deprecated in {}", spelled(deprecated));
        }
        if let Some(removed) = presence.removed_in_core {
            text += &format!("; removed in {} core", spelled(removed));
        }
        parts.push(text);
    }
    if let Some(from) = presence.es {
        parts.push(match presence.es_until {
            Some(until) => format!("GLSL ES {} until {}", spelled(from), spelled(until)),
            None => format!("GLSL ES {} and later", spelled(from)),
        });
    }
    if !presence.extensions.is_empty() {
        parts.push(format!("with {}", presence.extensions.join(" or ")));
    }
    if !presence.stages.is_empty() {
        parts.push(format!("{} only", presence.stages.join(", ")));
    }
    let mut text = parts.join("; ");
    if !presence.spec.is_empty() {
        text += &format!(" ({})", presence.spec);
    }
    text
}

fn missing_text(missing: &Missing, target: &Target<'_>) -> String {
    match missing {
        Missing::NotInFamily if target.version.is_es() => "not in GLSL ES".into(),
        Missing::NotInFamily => "not in desktop GLSL".into(),
        Missing::TooOld { from } => format!("needs {}", spelled(*from)),
        Missing::Gone { since } => format!("gone since {}", spelled(*since)),
        Missing::NotInCore { since } => {
            format!("not in the core profile since {}", spelled(*since))
        }
        Missing::WrongStage { stages } => format!("only in {}", stages.join(", ")),
    }
}

fn verdict_text(lookup: Lookup, target: &Target<'_>) -> String {
    let here = format!(
        "GLSL {} {}{}",
        target.version.spelled(),
        if target.version.is_es() {
            ""
        } else {
            target.version.profile.name()
        },
        target
            .stage
            .map_or_else(String::new, |s| format!(", {}", s.name()))
    );
    match lookup {
        Lookup::Available => format!("available here ({})", here.replace("  ", " ")),
        Lookup::Unavailable(reasons) => format!(
            "not available here ({}): {}",
            here.replace("  ", " "),
            reasons
                .iter()
                .map(|m| missing_text(m, target))
                .collect::<Vec<_>>()
                .join("; ")
        ),
        Lookup::Unknown => String::new(),
    }
}

const MAX_SIGNATURES: usize = 12;

fn builtin_hover(analysis: &Analysis, word: &str) -> Option<String> {
    let target = target(analysis)?;
    let tables = builtins();
    let mut out = Vec::new();
    let functions: Vec<_> = tables.function_rows(word).collect();
    let variables: Vec<_> = tables.variable_rows(word).collect();
    let types: Vec<_> = tables.types.iter().filter(|t| t.name == word).collect();
    if functions.is_empty() && variables.is_empty() && types.is_empty() {
        return None;
    }
    let mut signatures = Vec::new();
    let mut availability = Vec::new();
    let mut lookup = Lookup::Unknown;
    if !functions.is_empty() {
        // Those available here first.
        let mut rows = functions.clone();
        rows.sort_by_key(|r| r.presence.available(&target).is_err());
        for row in &rows {
            let signature = format!("{} {}({})", row.returns, row.name, row.params.join(", "));
            if !signatures.contains(&signature) {
                signatures.push(signature);
            }
        }
        availability.extend(functions.iter().map(|r| presence_text(&r.presence)));
        lookup = tables.function(word, &target);
    }
    if !variables.is_empty() {
        for row in &variables {
            signatures.push(
                format!("{} {} {}", row.storage, row.ty, row.name)
                    .trim()
                    .to_owned(),
            );
            availability.push(presence_text(&row.presence));
        }
        lookup = tables.variable(word, &target);
    }
    for row in &types {
        signatures.push(format!("{} ({})", row.name, row.kind));
        availability.push(presence_text(&row.presence));
        if lookup == Lookup::Unknown {
            lookup = match row.presence.available(&target) {
                Ok(()) => Lookup::Available,
                Err(missing) => Lookup::Unavailable(vec![missing]),
            };
        }
    }
    let more = signatures.len().saturating_sub(MAX_SIGNATURES);
    signatures.truncate(MAX_SIGNATURES);
    out.push(format!("```glsl\n{}\n```", signatures.join("\n")));
    if more > 0 {
        out.push(format!("and {more} more overloads"));
    }
    let mut seen = HashSet::new();
    availability.retain(|a| seen.insert(a.clone()));
    out.push(format!("`{word}`: {}", availability.join(" · ")));
    let verdict = verdict_text(lookup, &target);
    if !verdict.is_empty() {
        out.push(verdict);
    }
    if let Some(row) = tables.deprecation(word) {
        out.push(format!(
            "deprecated: use `{}` ({})",
            row.replacement, row.spec
        ));
    }
    Some(out.join("\n\n"))
}

fn branch_hover(analysis: &Analysis, keyword_start: usize, keyword: &str) -> Option<String> {
    let costed = analysis.cost.as_ref()?;
    let (index, branch) = costed
        .cost
        .branches
        .iter()
        .enumerate()
        .find(|(_, b)| b.span.file == 0 && b.span.start as usize == keyword_start)?;
    let verdict = match branch.uniform {
        Some(true) => "uniform: every invocation takes the same way",
        Some(false) => "may diverge",
        None => "uniformity not known",
    };
    let mut out = format!(
        "**`{keyword}` in `{}`** ({} profile): costs {:.1} if uniform, {:.1} if divergent (+{:.1}); {verdict}",
        branch.function,
        costed.cost.profile,
        branch.if_uniform,
        branch.if_divergent,
        branch.extra(),
    );
    if let Some(causes) = costed.causes.get(index) {
        for (line, text) in causes {
            out.push_str(&format!("\n\n- line {line}: {text}"));
        }
    }
    Some(out)
}

pub fn document_symbols(analysis: &Analysis) -> Vec<DocumentSymbol> {
    let Some(resolution) = &analysis.resolution else {
        return Vec::new();
    };
    let mut ranges = Ranges::new(&analysis.parse.sources);
    let mut out = Vec::new();
    for (index, symbol) in resolution.symbols.iter().enumerate() {
        if symbol.depth != 0 || symbol.span.file != 0 || symbol.kind == GlslSymbol::Parameter {
            continue;
        }
        let storage = resolution.storage.get(&index).copied();
        let kind = match symbol.kind {
            GlslSymbol::Function => SymbolKind::FUNCTION,
            GlslSymbol::Struct => SymbolKind::STRUCT,
            GlslSymbol::Block => SymbolKind::INTERFACE,
            _ if storage == Some(Storage::Const) => SymbolKind::CONSTANT,
            _ => SymbolKind::VARIABLE,
        };
        let range = ranges.range(symbol.span);
        let detail = [
            storage.map(|s| s.keyword().to_owned()),
            symbol.ty.is_known().then(|| symbol.ty.to_string()),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join(" ");
        #[allow(deprecated)]
        out.push(DocumentSymbol {
            name: symbol.name.clone(),
            detail: (!detail.is_empty()).then_some(detail),
            kind,
            tags: None,
            deprecated: None,
            range,
            selection_range: range,
            children: None,
        });
    }
    out
}

pub fn completion(analysis: &Analysis, at: Position) -> Vec<CompletionItem> {
    let offset = position::offset(&analysis.text, &analysis.line_starts, at);
    let prefix = word_at(&analysis.text, offset)
        .filter(|(range, _)| range.end >= offset)
        .map_or("", |(range, _)| &analysis.text[range.start..offset]);
    let mut items: HashMap<String, CompletionItem> = HashMap::new();
    let mut add = |label: &str, kind, detail: String| {
        if label.starts_with(prefix) && !items.contains_key(label) {
            items.insert(
                label.to_owned(),
                CompletionItem {
                    label: label.to_owned(),
                    kind: Some(kind),
                    detail: (!detail.is_empty()).then_some(detail),
                    ..Default::default()
                },
            );
        }
    };
    if let Some(resolution) = &analysis.resolution {
        for symbol in &resolution.symbols {
            let visible = symbol.depth == 0 || (symbol.span.start as usize) < offset;
            if symbol.span.file == 0 && !visible {
                continue;
            }
            let kind = match symbol.kind {
                GlslSymbol::Function => CompletionItemKind::FUNCTION,
                GlslSymbol::Struct => CompletionItemKind::STRUCT,
                GlslSymbol::Block => CompletionItemKind::INTERFACE,
                _ => CompletionItemKind::VARIABLE,
            };
            let detail = if symbol.ty.is_known() {
                symbol.ty.to_string()
            } else {
                String::new()
            };
            add(&symbol.name, kind, detail);
        }
    }
    if let Some(target) = target(analysis) {
        let tables = builtins();
        for name in tables.available_functions(&target) {
            let detail = tables
                .function_rows(name)
                .find(|r| r.presence.available(&target).is_ok())
                .map(|r| format!("{} {}({})", r.returns, r.name, r.params.join(", ")))
                .unwrap_or_default();
            add(name, CompletionItemKind::FUNCTION, detail);
        }
        for name in tables.available_variables(&target) {
            let detail = tables
                .variable_rows(name)
                .find(|r| r.presence.available(&target).is_ok())
                .map(|r| format!("{} {}", r.storage, r.ty).trim().to_owned())
                .unwrap_or_default();
            add(name, CompletionItemKind::VARIABLE, detail);
        }
        for row in &tables.types {
            if row.presence.available(&target).is_ok() {
                add(&row.name, CompletionItemKind::CLASS, row.kind.clone());
            }
        }
    }
    let mut items: Vec<CompletionItem> = items.into_values().collect();
    items.sort_by(|a, b| a.label.cmp(&b.label));
    items
}

fn overlaps(a: Range, b: Range) -> bool {
    a.start <= b.end && b.start <= a.end
}

pub fn code_actions(
    analysis: &Analysis,
    uri: &Url,
    range: Range,
    only: Option<&[CodeActionKind]>,
) -> Vec<CodeActionOrCommand> {
    if only.is_some_and(|kinds| {
        !kinds
            .iter()
            .any(|k| CodeActionKind::QUICKFIX.as_str().starts_with(k.as_str()))
    }) {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut suppressed = HashSet::new();
    for report in &analysis.reports {
        let mut ranges = Ranges::new(&report.sources);
        for diagnostic in &report.diagnostics {
            if diagnostic.span.file != 0 {
                continue;
            }
            let Some((_, converted)) =
                analysis::convert(diagnostic, &report.sources, uri, &mut ranges)
            else {
                continue;
            };
            if !overlaps(converted.range, range) {
                continue;
            }
            if let Some(fix) = &diagnostic.fix {
                let mut changes: HashMap<Url, Vec<TextEdit>> = HashMap::new();
                for edit in &fix.edits {
                    let target = if edit.span.file == 0 {
                        Some(uri.clone())
                    } else {
                        analysis::file_uri(&report.sources.get(edit.span.file).path)
                    };
                    if let Some(target) = target {
                        changes.entry(target).or_default().push(TextEdit {
                            range: ranges.range(edit.span),
                            new_text: edit.replacement.clone(),
                        });
                    }
                }
                let safe = fix.applicability == Applicability::Safe;
                out.push(CodeActionOrCommand::CodeAction(CodeAction {
                    title: if safe {
                        fix.message.clone()
                    } else {
                        format!("{} (may change meaning)", fix.message)
                    },
                    kind: Some(CodeActionKind::QUICKFIX),
                    diagnostics: Some(vec![converted.clone()]),
                    edit: Some(WorkspaceEdit {
                        changes: Some(changes),
                        ..Default::default()
                    }),
                    is_preferred: Some(safe),
                    ..Default::default()
                }));
            }
            let line = converted.range.start.line;
            if suppressed.insert((line, diagnostic.rule.code)) {
                if let Some(edit) = suppression_edit(analysis, line as usize, diagnostic.rule.code)
                {
                    out.push(CodeActionOrCommand::CodeAction(CodeAction {
                        title: format!(
                            "suppress `{}` ({}) on this line",
                            diagnostic.rule.code, diagnostic.rule.name
                        ),
                        kind: Some(CodeActionKind::QUICKFIX),
                        diagnostics: Some(vec![converted]),
                        edit: Some(WorkspaceEdit {
                            changes: Some(HashMap::from([(uri.clone(), vec![edit])])),
                            ..Default::default()
                        }),
                        is_preferred: Some(false),
                        ..Default::default()
                    }));
                }
            }
        }
    }
    out
}

/// `// glint-disable-next-line CODE` above `line` (0-based), with its
/// indentation; added to the comment already there, if there is one.
fn suppression_edit(analysis: &Analysis, line: usize, code: &str) -> Option<TextEdit> {
    use crate::syntax::directives::SuppressionKind;
    let text = &analysis.text;
    let starts = &analysis.line_starts;
    if line > 0 {
        if let Some(comment) = analysis
            .scan
            .suppressions
            .iter()
            .find(|c| c.kind == SuppressionKind::NextLine && c.line == line - 1)
        {
            // An empty list already covers every rule.
            let last = comment.codes.last()?;
            let at = position::position(text, starts, last.span.end as usize);
            return Some(TextEdit {
                range: Range::new(at, at),
                new_text: format!(", {code}"),
            });
        }
    }
    let start = *starts.get(line)?;
    let indent: String = text[start..]
        .chars()
        .take_while(|c| *c == ' ' || *c == '\t')
        .collect();
    let at = Position::new(line as u32, 0);
    Some(TextEdit {
        range: Range::new(at, at),
        new_text: format!("{indent}// glint-disable-next-line {code}\n"),
    })
}
