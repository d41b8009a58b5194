//! A rule's record: declared once, read by the engine, `glint explain`,
//! `glint rules` and the JSON/SARIF output.

use serde::Serialize;

use super::context::LintContext;
use super::diagnostic::{Diagnostic, Severity};
use crate::syntax::Stage;

/// The category sets the default severity, and whether findings make the shader invalid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Category {
    /// The grammar or the preprocessor rejects the shader.
    Syntax,
    /// The specification makes it a compile error.
    Semantic,
    /// The specification makes it a link error: an error, but the shader's
    /// compile verdict stays `accept`.
    Link,
    /// Allowed by the specification, but the result is undefined or almost surely wrong.
    Correctness,
    /// Allowed and well-defined, but likely a mistake.
    Suspicious,
    /// Valid, but compilers or drivers are known to differ.
    Portability,
    /// Deprecated by the specification, still accepted.
    Deprecated,
    /// Costs run time.
    Perf,
    /// Facts worth knowing, not problems.
    Notice,
    /// Stricter checks most projects do not want; off by default.
    Pedantic,
}

impl Category {
    pub const ALL: [Category; 10] = [
        Category::Syntax,
        Category::Semantic,
        Category::Link,
        Category::Correctness,
        Category::Suspicious,
        Category::Portability,
        Category::Deprecated,
        Category::Perf,
        Category::Notice,
        Category::Pedantic,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Syntax => "syntax",
            Category::Semantic => "semantic",
            Category::Link => "link",
            Category::Correctness => "correctness",
            Category::Suspicious => "suspicious",
            Category::Portability => "portability",
            Category::Deprecated => "deprecated",
            Category::Perf => "perf",
            Category::Notice => "notice",
            Category::Pedantic => "pedantic",
        }
    }

    pub fn parse(word: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == word)
    }

    pub fn default_severity(self) -> Severity {
        match self {
            Category::Syntax | Category::Semantic | Category::Link => Severity::Error,
            Category::Correctness
            | Category::Suspicious
            | Category::Portability
            | Category::Deprecated
            | Category::Perf => Severity::Warning,
            Category::Notice => Severity::Info,
            Category::Pedantic => Severity::Hint,
        }
    }

    pub fn enabled_by_default(self) -> bool {
        self != Category::Pedantic
    }

    /// Findings of these categories make a conforming compiler reject the shader:
    /// the compile verdict. Link findings are errors too, of the program the
    /// shader belongs to, but a compiler accepts the shader itself.
    pub fn rejects(self) -> bool {
        matches!(self, Category::Syntax | Category::Semantic)
    }

    /// Findings of these categories are errors the specification requires a
    /// compiler or linker to report.
    pub fn is_spec_error(self) -> bool {
        matches!(self, Category::Syntax | Category::Semantic | Category::Link)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FixAvailability {
    None,
    Sometimes,
    Always,
}

/// What a rule looks at: one shader, or a whole program (`lint::program`).
#[derive(Clone, Copy)]
pub enum Check {
    File(fn(&LintContext<'_>, &mut Vec<Diagnostic>)),
    Program(fn(&crate::lint::program::ProgramContext<'_>, &mut Vec<Diagnostic>)),
    /// Reported by another part of glint, named here (the engine when a check
    /// panics, the suppression pass, the oracles): no check of its own.
    Reported(&'static str),
}

impl Check {
    pub fn is_program(self) -> bool {
        matches!(self, Check::Program(_))
    }
}

/// Everything about a rule, declared by [`declare_rule!`](crate::declare_rule).
pub struct Rule {
    pub code: &'static str,
    pub name: &'static str,
    pub category: Category,
    /// `None`: every stage, and files whose stage is unknown.
    pub stages: Option<&'static [Stage]>,
    pub fix: FixAvailability,
    /// Markdown with the sections *What it does*, *Why is this bad?*, *Example*,
    /// *Use instead* and *References*.
    pub docs: &'static str,
    pub check: Check,
}

impl std::fmt::Debug for Rule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.code, self.name)
    }
}

impl Rule {
    pub fn default_severity(&self) -> Severity {
        self.category.default_severity()
    }

    /// The one-line summary: the first paragraph of *What it does*.
    pub fn summary(&self) -> String {
        self.section("What it does")
            .unwrap_or_default()
            .split("\n\n")
            .next()
            .unwrap_or("")
            .replace('\n', " ")
            .trim()
            .to_owned()
    }

    /// The documentation as Markdown: the doc comment without the space after `///`.
    pub fn documentation(&self) -> String {
        self.docs
            .lines()
            .map(|line| line.strip_prefix(' ').unwrap_or(line))
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// The body of a `## Title` section of the docs.
    pub fn section(&self, title: &str) -> Option<String> {
        let docs = self.documentation();
        let heading = format!("## {title}");
        let start = docs.find(&heading)? + heading.len();
        let rest = &docs[start..];
        let end = rest.find("\n## ").unwrap_or(rest.len());
        Some(rest[..end].trim().to_owned())
    }

    /// The first fenced `glsl` block of a section.
    pub fn example(&self, title: &str) -> Option<String> {
        let section = self.section(title)?;
        let start = section.find("```glsl")? + "```glsl".len();
        let rest = &section[start..];
        let end = rest.find("```")?;
        Some(rest[..end].trim_start_matches('\n').to_owned())
    }

    pub fn url(&self) -> String {
        format!("https://glint.dev/rules/{}", self.name)
    }

    pub fn applies_to(&self, stage: Option<Stage>) -> bool {
        match (self.stages, stage) {
            (None, _) => true,
            (Some(stages), Some(stage)) => stages.contains(&stage),
            (Some(_), None) => false,
        }
    }
}

/// Declares a rule in its own file: the doc comment is its documentation.
#[macro_export]
macro_rules! declare_rule {
    (
        $(#[doc = $doc:literal])*
        $vis:vis static $ident:ident = {
            code: $code:literal,
            name: $name:literal,
            category: $category:ident,
            stages: $stages:expr,
            fix: $fix:ident,
            check: $check:path $(,)?
        }
    ) => {
        $vis static $ident: $crate::lint::rule::Rule = $crate::lint::rule::Rule {
            code: $code,
            name: $name,
            category: $crate::lint::rule::Category::$category,
            stages: $stages,
            fix: $crate::lint::rule::FixAvailability::$fix,
            docs: concat!($($doc, "\n"),*),
            check: $crate::lint::rule::Check::File($check),
        };
    };
    (
        $(#[doc = $doc:literal])*
        $vis:vis static $ident:ident = {
            code: $code:literal,
            name: $name:literal,
            category: $category:ident,
            stages: $stages:expr,
            fix: $fix:ident,
            reported_by: $by:literal $(,)?
        }
    ) => {
        $vis static $ident: $crate::lint::rule::Rule = $crate::lint::rule::Rule {
            code: $code,
            name: $name,
            category: $crate::lint::rule::Category::$category,
            stages: $stages,
            fix: $crate::lint::rule::FixAvailability::$fix,
            docs: concat!($($doc, "\n"),*),
            check: $crate::lint::rule::Check::Reported($by),
        };
    };
    (
        $(#[doc = $doc:literal])*
        $vis:vis static $ident:ident = {
            code: $code:literal,
            name: $name:literal,
            category: $category:ident,
            fix: $fix:ident,
            program_check: $check:path $(,)?
        }
    ) => {
        $vis static $ident: $crate::lint::rule::Rule = $crate::lint::rule::Rule {
            code: $code,
            name: $name,
            category: $crate::lint::rule::Category::$category,
            stages: None,
            fix: $crate::lint::rule::FixAvailability::$fix,
            docs: concat!($($doc, "\n"),*),
            check: $crate::lint::rule::Check::Program($check),
        };
    };
}
