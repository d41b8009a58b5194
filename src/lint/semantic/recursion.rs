use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::calls::recursions;

declare_rule! {
    /// ## What it does
    /// Reports a function that calls itself, directly or through other functions
    /// of the same shader, and shows the cycle.
    ///
    /// ## Why is this bad?
    /// GLSL has no call stack: recursion is not allowed, not even statically, and
    /// a cycle in the static call graph is a compile-time or link-time error (the
    /// specification lets the implementation choose; glslang reports it at link
    /// time). glint reports it at once.
    ///
    /// ## Example
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// float factorial(float n) { return n <= 1.0 ? 1.0 : n * factorial(n - 1.0); }
    /// void main() { color = vec4(factorial(4.0)); }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// #version 330 core
    /// out vec4 color;
    /// float factorial(float n) {
    ///     float result = 1.0;
    ///     for (float i = 2.0; i <= n; i += 1.0) result *= i;
    ///     return result;
    /// }
    /// void main() { color = vec4(factorial(4.0)); }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §6.1 "Function Definitions" ("Recursion is not allowed, not even statically"); GLSL 1.10 §6.1.
    pub static RECURSION = {
        code: "GL0216",
        name: "recursion",
        category: Link,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    // Overloads are nodes of their own: `f(vec2)` calling `f(vec2, float)`
    // is no cycle.
    let Some(graph) = context.overload_call_graph() else {
        return;
    };
    // `f(float)` is shown as `f` unless the shader overloads `f`.
    let name_of = |key: &str| key.split_once('(').map_or(key, |(name, _)| name).to_owned();
    let overloaded = |name: &str| graph.keys().filter(|k| name_of(k) == name).count() > 1;
    let shown = |key: &String| {
        let name = name_of(key);
        if overloaded(&name) {
            key.clone()
        } else {
            name
        }
    };
    for mut recursion in recursions(graph) {
        recursion.cycle = recursion.cycle.iter().map(shown).collect();
        let first = &recursion.cycle[0];
        let message = if recursion.cycle.len() == 2 {
            format!("`{first}` calls itself")
        } else {
            let through = &recursion.cycle[1..recursion.cycle.len() - 1];
            format!(
                "`{first}` calls itself through {}",
                shortened(through, ", ")
            )
        };
        out.push(
            Diagnostic::new(&RECURSION, recursion.call, message)
                .note(format!("the cycle: {}", shortened(&recursion.cycle, " → ")))
                .note("GLSL has no call stack, so recursion is not allowed, not even statically")
                .help("rewrite the recursion as a loop with a bounded number of iterations"),
        );
    }
}

/// The names, quoted in the message form, with the middle of a long cycle left out.
fn shortened(names: &[String], separator: &str) -> String {
    const SHOWN: usize = 8;
    let quote = separator == ", ";
    let shown = |n: &String| if quote { format!("`{n}`") } else { n.clone() };
    if names.len() <= SHOWN + 1 {
        return names.iter().map(shown).collect::<Vec<_>>().join(separator);
    }
    let head: Vec<String> = names[..SHOWN / 2].iter().map(shown).collect();
    let tail: Vec<String> = names[names.len() - SHOWN / 2..].iter().map(shown).collect();
    format!(
        "{}{separator}… {} more …{separator}{}",
        head.join(separator),
        names.len() - SHOWN,
        tail.join(separator)
    )
}
