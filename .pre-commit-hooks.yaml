# pre-commit hooks (https://pre-commit.com/#creating-new-hooks). pre-commit
# builds glint with `cargo install` (`language: rust`). In your
# .pre-commit-config.yaml:
#
#   - repo: <this repository's URL>
#     rev: <a tag or commit>
#     hooks:
#       - id: glint
#
# `glint` checks the staged shaders whose extension names their stage (a
# `.glsl` file may be an include-only library, which is not checked alone:
# use `glint-all` for projects that have them). `glint-all` checks the whole
# project as `glint check` does, with its glint.toml (`exclude`, `[stages]`,
# `[[program]]`), on every commit. `--format short` prints one line per
# diagnostic; `--no-cache` keeps `.glint-cache/` out of the work tree.
- id: glint
  name: glint
  description: Check the staged GLSL shaders with glint
  entry: glint check --format short --no-cache
  language: rust
  types: [file]
  files: (?i)\.(vert|vs|vsh|tesc|tcs|tese|tes|geom|gs|gsh|frag|fs|fsh|comp|cs)(\.(glsl|txt|in))?$
- id: glint-all
  name: glint (whole project)
  description: Check every shader and program of the project with glint
  entry: glint check --format short --no-cache
  language: rust
  pass_filenames: false
  always_run: true
