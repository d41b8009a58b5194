use crate::declare_rule;
use crate::lint::context::LintContext;
use crate::lint::diagnostic::Diagnostic;
use crate::sema::interface_layout::Problem;

declare_rule! {
    /// ## What it does
    /// Checks the transform feedback layout of a shader's outputs
    /// (`xfb_buffer`, `xfb_offset`, `xfb_stride`) as the specification
    /// requires:
    /// - a buffer number from 0 to `gl_MaxTransformFeedbackBuffers - 1`,
    ///   counting the buffers an array of blocks takes;
    /// - a block member's `xfb_buffer` equal to its block's, and a geometry
    ///   shader block member's `stream` equal to its block's (the block's
    ///   own, or the default of the last `layout(stream = N) out;`);
    /// - one stride per buffer, a multiple of 4 (of 8 when the buffer
    ///   captures doubles), at most
    ///   `gl_MaxTransformFeedbackInterleavedComponents` × 4 bytes, whether
    ///   declared or implied by the captures;
    /// - offsets that are multiples of their first component's size, that fit
    ///   in the declared stride, and that do not overlap.
    ///
    /// A value written with an implementation limit is judged only when it is
    /// wrong whatever the implementation's limit is.
    ///
    /// ## Why is this bad?
    /// Each is a compile-time (or link-time) error in the specification: the
    /// captured outputs cannot be laid out in the buffers as declared.
    ///
    /// ## Example
    /// ```glsl
    /// // file: example.vert
    /// #version 440 core
    /// layout(xfb_buffer = 0, xfb_stride = 16) out;
    /// layout(xfb_offset = 0) out vec4 position;
    /// layout(xfb_offset = 16) out vec4 color;
    /// void main() { position = vec4(0.0); color = vec4(1.0); gl_Position = position; }
    /// ```
    ///
    /// ## Use instead
    /// ```glsl
    /// // file: example.vert
    /// #version 440 core
    /// layout(xfb_buffer = 0, xfb_stride = 32) out;
    /// layout(xfb_offset = 0) out vec4 position;
    /// layout(xfb_offset = 16) out vec4 color;
    /// void main() { position = vec4(0.0); color = vec4(1.0); gl_Position = position; }
    /// ```
    ///
    /// ## References
    /// GLSL 4.60 §4.4.2.1 "Transform Feedback Layout Qualifiers" ("an
    /// xfb_buffer ... that is less than zero or greater than or equal to ...
    /// gl_MaxTransformFeedbackBuffers", "mismatched buffer", "The offset must
    /// be a multiple of the size of the first component", "No aliasing in
    /// output buffers", "to have any xfb_offset that overflows xfb_stride",
    /// "different values specified for the stride for the same buffer", "the
    /// stride must be a multiple of 8, otherwise ... of 4", and the stride
    /// "divided by 4, must be less than or equal to ...
    /// gl_MaxTransformFeedbackInterleavedComponents"); GL_ARB_enhanced_layouts;
    /// GLSL 4.60 §4.4.2.2 and ARB_gpu_shader5 ("the specified stream must
    /// match the stream associated with the containing block").
    pub static TRANSFORM_FEEDBACK_LAYOUT = {
        code: "GL0244",
        name: "transform-feedback-layout",
        category: Semantic,
        stages: None,
        fix: None,
        check: check,
    }
}

fn check(context: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let renames = &context.parse.renames;
    for finding in context
        .interface_layout()
        .iter()
        .filter(|f| !f.is_component())
    {
        let name = finding
            .name
            .as_deref()
            .map(|n| renames.original(n).to_owned())
            .unwrap_or_default();
        let diagnostic = match &finding.problem {
            Problem::BufferOutOfRange { buffer, last } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                if buffer == last {
                    format!("transform feedback buffer {buffer} does not exist")
                } else {
                    format!("transform feedback buffers {buffer} to {last} do not all exist")
                },
            )
            .note("buffers are numbered from 0 to `gl_MaxTransformFeedbackBuffers - 1`, and an array of blocks takes one buffer per element")
            .help("use a buffer number below `gl_MaxTransformFeedbackBuffers`"),
            Problem::MemberBuffer { member, block, block_span } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("member `{name}` is given buffer {member}, but its block is captured by buffer {block}"),
            )
            .label(*block_span, format!("the block's buffer is {block}"))
            .note("every member of a block goes to its block's transform feedback buffer")
            .help(format!("remove the member's `xfb_buffer`, or write `xfb_buffer = {block}`")),
            Problem::MemberStream { member, block, block_span } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("member `{name}` is given stream {member}, but its block goes to stream {block}"),
            )
            .label(*block_span, format!("the block's stream is {block}"))
            .note("a block member may repeat its block's `stream`, never name another one")
            .help(format!("remove the member's `stream`, or write `stream = {block}`")),
            Problem::StrideMismatch { buffer, stride, first, first_span } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("buffer {buffer} is given a stride of {stride} bytes, but already has {first}"),
            )
            .label(*first_span, format!("stride {first} declared here"))
            .note("a buffer may be given its stride more than once, but always the same value")
            .help(format!("write `xfb_stride = {first}`, or remove this one")),
            Problem::StrideAlignment { stride, multiple } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("a stride of {stride} bytes is not a multiple of {multiple}"),
            )
            .note(if *multiple == 8 {
                "a buffer that captures double-precision values needs a stride that is a multiple of 8"
            } else {
                "a transform feedback stride is a multiple of 4 bytes"
            })
            .help(format!("round the stride up to a multiple of {multiple}")),
            Problem::StrideTooLarge { buffer, stride, declared } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                if *declared {
                    format!("a stride of {stride} bytes for buffer {buffer} is larger than any implementation allows")
                } else {
                    format!("`{name}` makes buffer {buffer} {stride} bytes wide, larger than any implementation allows")
                },
            )
            .note("a stride divided by 4 must be at most `gl_MaxTransformFeedbackInterleavedComponents`")
            .help("capture fewer components in this buffer, or spread them over several buffers"),
            Problem::OffsetAlignment { offset, multiple } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("offset {offset} of `{name}` is not a multiple of {multiple}"),
            )
            .note(if *multiple == 8 {
                "a captured value that contains a double starts at a multiple of 8 bytes"
            } else {
                "an offset is a multiple of the size of the value's first component"
            })
            .help(format!("round the offset up to a multiple of {multiple}")),
            Problem::Overflow { buffer, end, stride, stride_span } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("`{name}` ends at byte {end} of buffer {buffer}, past its stride of {stride}"),
            )
            .label(*stride_span, format!("the stride is {stride} here"))
            .note("every captured value must fit within its buffer's stride")
            .help(format!("make the stride at least {end}, or move `{name}` to a lower offset or another buffer")),
            Problem::Overlap { buffer, other, other_name } => Diagnostic::new(
                &TRANSFORM_FEEDBACK_LAYOUT,
                finding.span,
                format!("`{name}` overlaps `{}` in buffer {buffer}", renames.original(other_name)),
            )
            .label(*other, format!("`{}` is captured here", renames.original(other_name)))
            .note("two captured values cannot share bytes of a transform feedback buffer")
            .help("give it an offset past the end of the other value"),
            _ => continue,
        };
        out.push(diagnostic);
    }
}
