//! What a rule sees of one shader.

use std::path::Path;

use crate::sema::resolve::Resolution;
use crate::sema::tables::{tables, Tables, VersionRow};
use crate::sema::version::ShaderVersion;
use crate::syntax::directives::DirectiveScan;
use crate::syntax::parse::ParseOutput;
use crate::syntax::stage::StageSource;
use crate::syntax::{SourceMap, Stage};

use super::settings::Settings;

/// The cost model of a shader and the uniformity of its branches.
pub struct Costing {
    pub cost: crate::flow::cost::ShaderCost,
    /// By branch statement: `None` uniform, or the cause chain.
    pub uniformity: crate::sema::ids::NodeMap<Option<Vec<(crate::syntax::Span, String)>>>,
}

pub struct LintContext<'a> {
    pub path: &'a Path,
    pub stage: Option<Stage>,
    pub stage_source: Option<StageSource>,
    pub sources: &'a SourceMap,
    /// The directive scan of the main file.
    pub scan: &'a DirectiveScan,
    pub parse: &'a ParseOutput,
    pub version: ShaderVersion,
    pub settings: &'a Settings,
    /// Name resolution, when the file parsed.
    pub resolution: Option<&'a Resolution>,
    /// The extensions the shader enables (`DirectiveScan::enabled_extensions`).
    pub enabled_extensions: std::collections::HashSet<String>,
    /// What expression typing found, when the file parsed.
    pub type_problems: &'a [crate::sema::typecheck::TypeProblem],
    /// Definite assignment and reachability, computed on first use ([`Self::flow`]).
    pub flow: std::cell::OnceCell<crate::sema::definite::Findings>,
    /// The minimum-version analysis, computed once on first use (`--min-version`).
    pub minimum: std::cell::OnceCell<Option<crate::lint::minimum::VersionReport>>,
    /// The uniformity analysis, computed once on first use (only the rules of
    /// some stages ask).
    pub uniformity: std::cell::OnceCell<Option<crate::flow::uniformity::Analysis>>,
    /// The type of each expression, by node (`Unknown` where not modelled).
    pub expression_types: &'a crate::sema::ids::NodeMap<crate::sema::types::Ty>,
    /// The folded value of each layout value that is a constant expression
    /// (not a literal), by node (`sema::typecheck::TypeFacts::folded`).
    pub folded:
        &'a std::collections::HashMap<crate::sema::ids::NodeId, crate::sema::consteval::Value>,
    /// The cost model with branch uniformity and cause chains, computed on first use.
    pub cost: std::cell::OnceCell<Option<Costing>>,
    /// The static call graph, computed on first use ([`Self::call_graph`]).
    pub calls: std::cell::OnceCell<Option<crate::sema::calls::CallGraph>>,
    /// The calls between overloads and the definition each goes to,
    /// computed on first use ([`Self::overload_call_graph`],
    /// [`Self::call_targets`]).
    pub overload_calls: std::cell::OnceCell<Option<crate::sema::calls::OverloadCalls>>,
    /// Dead values, computed on first use (`dead-value` and the cost model).
    pub dead: std::cell::OnceCell<Option<crate::sema::dead::DeadValues>>,
    /// Declarations out of place (`sema::placement`), computed on first use.
    pub placement: std::cell::OnceCell<Option<crate::sema::placement::Placement>>,
    /// `precise_redeclarations()`.
    pub precise_redeclarations: std::cell::OnceCell<crate::sema::ids::NodeSet>,
    /// Component and transform feedback layouts (`sema::interface_layout`),
    /// computed on first use.
    pub interface_layout: std::cell::OnceCell<Option<Vec<crate::sema::interface_layout::Finding>>>,
    /// Uses of arrays declared without a size (`sema::implicit_arrays`),
    /// computed on first use.
    pub implicit_arrays: std::cell::OnceCell<Vec<crate::sema::implicit_arrays::Finding>>,
    /// The value-range analysis, computed on first use (only the numeric rules ask).
    pub ranges: std::cell::OnceCell<Option<crate::flow::ranges::Analysis>>,
}

impl LintContext<'_> {
    pub fn tables(&self) -> &'static Tables {
        tables()
    }

    /// The table row of the version the shader is compiled as.
    pub fn version_row(&self) -> Option<&'static VersionRow> {
        tables().version(self.version.number, self.version.is_es())
    }

    /// The lowest version that accepts the shader, and its needless extensions:
    /// re-checks the shader at every version, so it is computed once and only
    /// for the rules that ask.
    pub fn minimum_report(&self) -> Option<&crate::lint::minimum::VersionReport> {
        self.minimum
            .get_or_init(|| {
                let probe = crate::lint::engine::Input {
                    path: self.path.to_path_buf(),
                    bytes: self.text().as_bytes().to_vec(),
                    stage: self.stage,
                    directory: self
                        .path
                        .parent()
                        .filter(|p| !p.as_os_str().is_empty())
                        .unwrap_or(Path::new("."))
                        .to_path_buf(),
                };
                crate::lint::minimum::analyse(&probe, self.settings)
            })
            .as_ref()
    }

    /// The uniformity analysis of the shader's functions; `None` when the file
    /// did not parse cleanly, because the paths through a recovered tree are
    /// not the author's.
    pub fn uniformity(&self) -> Option<&crate::flow::uniformity::Analysis> {
        self.uniformity
            .get_or_init(|| {
                if !self.parse.errors.is_empty() {
                    return None;
                }
                let unit = self.parse.unit.as_ref()?;
                // With the per-statement facts: the cost model reads them too.
                Some(crate::flow::uniformity::analyse_with_calls(
                    unit,
                    self.resolution?,
                    &self.parse.renames,
                    true,
                    self.call_graph()?,
                    self.call_targets(),
                ))
            })
            .as_ref()
    }

    /// Definite assignment and reachability, computed once; empty when the file
    /// did not parse cleanly, because recovery blanks statements and the paths
    /// through a recovered tree are not the author's.
    pub fn flow(&self) -> &crate::sema::definite::Findings {
        self.flow
            .get_or_init(|| match (&self.parse.unit, self.resolution) {
                (Some(unit), Some(resolution)) if self.parse.errors.is_empty() => {
                    crate::sema::definite::analyse(unit, resolution, &self.parse.renames)
                }
                _ => crate::sema::definite::Findings::default(),
            })
    }

    /// Calls from each defined function to the functions the shader defines
    /// (`sema::calls::call_graph`), computed once; `None` without a tree.
    pub fn call_graph(&self) -> Option<&crate::sema::calls::CallGraph> {
        self.calls
            .get_or_init(|| {
                let unit = self.parse.unit.as_ref()?;
                Some(crate::sema::calls::call_graph(unit, &self.parse.renames))
            })
            .as_ref()
    }

    /// Calls between the shader's overloads, each pinned to one by the
    /// typer's argument types (`sema::calls::overload_calls`), computed once
    /// with [`Self::call_targets`]; `None` without a tree.
    pub fn overload_call_graph(&self) -> Option<&crate::sema::calls::CallGraph> {
        self.overload_calls().map(|calls| &calls.graph)
    }

    /// The function definition each call of the shader's own functions goes
    /// to, by call node, from the same walk as [`Self::overload_call_graph`];
    /// `None` without a tree.
    pub fn call_targets(&self) -> Option<&crate::sema::ids::NodeMap<usize>> {
        self.overload_calls().map(|calls| &calls.targets)
    }

    fn overload_calls(&self) -> Option<&crate::sema::calls::OverloadCalls> {
        self.overload_calls
            .get_or_init(|| {
                let unit = self.parse.unit.as_ref()?;
                Some(crate::sema::calls::overload_calls(
                    unit,
                    &self.parse.renames,
                    self.expression_types,
                ))
            })
            .as_ref()
    }

    /// The locals whose values are never used (`sema::dead`), computed once;
    /// `None` when the file did not parse cleanly.
    pub fn dead(&self) -> Option<&crate::sema::dead::DeadValues> {
        self.dead
            .get_or_init(|| {
                if !self.parse.errors.is_empty() {
                    return None;
                }
                let unit = self.parse.unit.as_ref()?;
                Some(crate::sema::dead::analyse(
                    unit,
                    self.resolution?,
                    &self.parse.renames,
                ))
            })
            .as_ref()
    }

    /// The `Invariant` declarations of the tree that are `precise x;`
    /// redeclarations (`sema::qualifiers::precise_redeclarations`), computed once.
    pub fn precise_redeclarations(&self) -> &crate::sema::ids::NodeSet {
        self.precise_redeclarations
            .get_or_init(|| match &self.parse.unit {
                Some(unit) => crate::sema::qualifiers::precise_redeclarations(
                    unit,
                    &self.parse.precise_redeclarations,
                ),
                None => Default::default(),
            })
    }

    /// Where declarations stand (`sema::placement`), computed once; `None`
    /// when there is no tree.
    pub fn placement(&self) -> Option<&crate::sema::placement::Placement> {
        self.placement
            .get_or_init(|| {
                let unit = self.parse.unit.as_ref()?;
                Some(crate::sema::placement::analyse(
                    unit,
                    self.precise_redeclarations(),
                ))
            })
            .as_ref()
    }

    /// The problems of the interface's `component` and transform feedback
    /// layouts (`sema::interface_layout`), computed once; empty when the file
    /// did not parse.
    pub fn interface_layout(&self) -> &[crate::sema::interface_layout::Finding] {
        self.interface_layout
            .get_or_init(|| {
                let unit = self.parse.unit.as_ref()?;
                Some(crate::sema::interface_layout::analyse(unit))
            })
            .as_deref()
            .unwrap_or(&[])
    }

    /// The uses of arrays declared without a size that need one, and their
    /// redeclarations (`sema::implicit_arrays`), computed once; empty when the
    /// file did not parse.
    pub fn implicit_arrays(&self) -> &[crate::sema::implicit_arrays::Finding] {
        self.implicit_arrays
            .get_or_init(|| match (self.parse.unit.as_ref(), self.resolution) {
                (Some(unit), Some(resolution)) => {
                    crate::sema::implicit_arrays::analyse(unit, resolution, self.expression_types)
                }
                _ => Vec::new(),
            })
    }

    /// The cost model for the configured profile, with each branch's
    /// uniformity and cause chain; `None` when the file did not parse cleanly.
    pub fn cost(&self) -> Option<&Costing> {
        self.cost
            .get_or_init(|| {
                if !self.parse.errors.is_empty() {
                    return None;
                }
                let unit = self.parse.unit.as_ref()?;
                let resolution = self.resolution?;
                let profile = crate::flow::cost::profiles()
                    .iter()
                    .find(|p| p.name == self.settings.cost_profile)
                    .or_else(|| crate::flow::cost::profiles().first())?;
                let uniformity = crate::flow::branch_uniformity(unit, self.uniformity()?);
                let dead = self.dead()?;
                let calls = self.call_graph()?;
                let cost = crate::flow::cost::analyse(
                    unit,
                    resolution,
                    &self.parse.renames,
                    self.expression_types,
                    &crate::flow::cost::Options {
                        profile,
                        uniform: &|node| uniformity.get(&node).map(Option::is_none),
                        loops_once: false,
                        dead: &dead.statements,
                        calls,
                    },
                );
                Some(Costing { cost, uniformity })
            })
            .as_ref()
    }

    /// The value ranges of the shader's functions (`flow::ranges`), computed
    /// once, on the first call; `None` when the file did not parse cleanly.
    /// Ranges come from the tables, literals and constants, `glint: range`
    /// comments and `ranges` in `glint.toml` (the comments win).
    pub fn ranges(&self) -> Option<&crate::flow::ranges::Analysis> {
        self.ranges
            .get_or_init(|| {
                if !self.parse.errors.is_empty() {
                    return None;
                }
                let unit = self.parse.unit.as_ref()?;
                let mut given = self.settings.ranges.clone();
                given.extend(crate::flow::ranges::annotations(self.text()));
                Some(crate::flow::ranges::analyse_shader(
                    unit,
                    self.resolution?,
                    &self.parse.renames,
                    self.expression_types,
                    &given,
                    crate::flow::ranges::ShaderFacts {
                        es: self.version.is_es(),
                        version: self.version.number,
                        stage: self.stage,
                    },
                ))
            })
            .as_ref()
    }

    /// The text of the main file.
    pub fn text(&self) -> &str {
        &self.sources.main().text
    }

    /// The main file's text at `span` (a keyword, a name); empty for a span
    /// in another file or off the text.
    pub fn text_at(&self, span: crate::syntax::Span) -> &str {
        if span.file != 0 {
            return "";
        }
        self.text()
            .get(span.start as usize..span.end as usize)
            .unwrap_or("")
    }
}
