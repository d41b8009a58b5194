use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::builtins::builtins;
use crate::sema::memory::MemoryQualifier;

declare_rule! {
    /// ## What it does
    /// Reports image declarations whose format layout qualifier breaks the
    /// specification's rules:
    /// - a format on a variable that is not an image (`layout(rgba8) uniform vec4 v;`);
    /// - a format whose component type does not match the image type
    ///   (`layout(rgba32f) uniform iimage2D`): float formats go with `image*`,
    ///   signed integer formats with `iimage*`, unsigned with `uimage*`;
    /// - an image uniform without a format that is not `writeonly` (desktop
    ///   GLSL, unless `GL_EXT_shader_image_load_formatted` is enabled), or any
    ///   image variable without a format (GLSL ES);
    /// - in GLSL ES, an image that is neither `readonly` nor `writeonly` with a
    ///   format other than `r32f`, `r32i` and `r32ui`.
    ///
    /// The facts come from `rules/layout.toml` (`image_format`,
    /// `es_read_write`) and `rules/language.toml` (`unformatted-writeonly-images`,
    /// `unformatted-image-loads`, `read-write-images`).
    ///
    /// ## Why is this bad?
    /// Each is a compile-time error. The format tells the compiler how texels
    /// are converted on load; an image that can be loaded from must have one,
    /// and it must describe data of the image's component type.
    ///
    /// ## Example
    /// ```glsl
    /// // file: blur.comp
    /// #version 430
    /// layout(local_size_x = 8, local_size_y = 8) in;
    /// layout(rgba32f) uniform iimage2D counts;
    /// uniform image2D source;
    /// void main() {
    ///     ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ///     imageStore(counts, p, ivec4(imageLoad(source, p)));
    /// }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: blur.comp
    /// #version 430
    /// layout(local_size_x = 8, local_size_y = 8) in;
    /// layout(rgba32i) uniform iimage2D counts;
    /// layout(rgba8) readonly uniform image2D source;
    /// void main() {
    ///     ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ///     imageStore(counts, p, ivec4(imageLoad(source, p)));
    /// }
    /// ```
    ///
    /// ## References
    /// GLSL 4.20 §4.4.6.2 and GLSL 4.60 §4.4.8 "Format Layout Qualifiers" ("It is
    /// a compile-time error to declare an image variable where the format
    /// qualifier does not match the image variable type"; "Uniforms not
    /// qualified with writeonly must have a format layout qualifier"); ESSL 3.10
    /// §4.4.7 ("Any image variable must specify a format layout qualifier") and
    /// §4.9 ("Except for image variables qualified with the format qualifiers
    /// r32f, r32i, and r32ui, image variables must specify either memory
    /// qualifier readonly or the memory qualifier writeonly");
    /// EXT_shader_image_load_formatted.
    pub static IMAGE_FORMAT = {
        code: "GL0247",
        name: "image-format",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(placement) = context.placement() else {
        return;
    };
    if placement.images.is_empty() {
        return;
    }
    let target = crate::lint::names::target(context, &context.enabled_extensions);
    let tables = builtins();
    let unformatted_writeonly = tables.feature("unformatted-writeonly-images", &target);
    let unformatted_loads = tables.feature("unformatted-image-loads", &target);
    let read_write = tables.feature("read-write-images", &target);
    for image in &placement.images {
        let row = image
            .format
            .as_ref()
            .and_then(|(name, span)| tables.image_format(name).map(|row| (name, *span, row)));
        match (image.component, &row) {
            (None, Some((name, span, _))) => out.push(
                Diagnostic::new(
                    &IMAGE_FORMAT,
                    *span,
                    format!("`{name}` is an image format, and `{}` is not an image type", image.type_name),
                )
                .note("a format layout qualifier gives the format of an image variable, and only of one")
                .help("remove the format, or declare an image"),
            ),
            (Some(component), Some((name, span, row))) => {
                let kind = row.image_format.as_deref().unwrap_or("any");
                if kind != "any" && kind != component.word() {
                    let fitting = match kind {
                        "int" => "iimage",
                        "uint" => "uimage",
                        _ => "image",
                    };
                    out.push(
                        Diagnostic::new(
                            &IMAGE_FORMAT,
                            *span,
                            format!(
                                "`{name}` is a{} {kind} format, and `{}` holds {} components",
                                if kind == "int" { "n" } else { "" },
                                image.type_name,
                                component.word()
                            ),
                            )
                        .note(format!("a {kind} format goes with `{fitting}*` types; `{}*` needs a {} format", component.prefix(), component.word()))
                        .help(format!("use a {} format, or a `{fitting}*` type", component.word())),
                    );
                }
            }
            _ => {}
        }
        if image.component.is_none() || image.parameter {
            continue;
        }
        let writeonly = image.memory.has(MemoryQualifier::WriteOnly);
        let readonly = image.memory.has(MemoryQualifier::ReadOnly);
        if image.format.is_none() && !unformatted_loads && !(writeonly && unformatted_writeonly) {
            let note = if unformatted_writeonly {
                "an image uniform that is not `writeonly` must be declared with a format layout qualifier".to_owned()
            } else {
                format!(
                    "every image variable must be declared with a format layout qualifier in {}",
                    crate::lint::names::spelled(context)
                )
            };
            out.push(
                Diagnostic::new(
                    &IMAGE_FORMAT,
                    image.ty,
                    format!("the image `{}` has no format layout qualifier", image.type_name),
                )
                .note(note)
                .help("give the format of the image's data, as in `layout(rgba8)`, or declare it `writeonly`"),
            );
            continue;
        }
        let any_format = row.as_ref().is_some_and(|(_, _, row)| row.es_read_write);
        if !read_write && !readonly && !writeonly && !any_format && row.is_some() {
            out.push(
                Diagnostic::new(
                    &IMAGE_FORMAT,
                    image.ty,
                    format!("the image `{}` is neither `readonly` nor `writeonly`", image.type_name),
                )
                .note(format!(
                    "in {}, only images with the format `r32f`, `r32i` or `r32ui` may be both read and written",
                    crate::lint::names::spelled(context)
                ))
                .help("declare it `readonly` or `writeonly`"),
            );
        }
    }
}
