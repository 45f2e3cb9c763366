//! C99 export: a header and a source file.

use super::plan::{body, ident, Lang};
use crate::engine::Engine;
use alloc::format;
use alloc::string::String;
use core::fmt::Write;

struct CLang;

impl Lang for CLang {
    fn lit(&self, v: f64) -> String {
        if v.is_nan() {
            "NAN".into()
        } else if v == f64::INFINITY {
            "INFINITY".into()
        } else if v == f64::NEG_INFINITY {
            "(-INFINITY)".into()
        } else {
            // `{:e}` is exact (shortest round trip) and always a valid C double literal.
            format!("({v:e})")
        }
    }
    fn var(&self, name: &str, init: &str) -> String {
        format!("double {name} = {init};")
    }
    fn is_nan(&self, e: &str) -> String {
        format!("isnan({e})")
    }
    fn set_out(&self, j: usize, e: &str) -> String {
        format!("y[{j}] = {e};")
    }
    fn bail(&self) -> String {
        "return 0;".into()
    }
}

const KERNELS_C: &str = include_str!("kernels.c");

/// The engine as C99: `(header, source)`. The source `#include`s the header as
/// `"<name>.h"`, where `<name>` is `file_stem`; the function is
/// `void <id>_evaluate(const double x[N], double y[M])`, `<id>` the engine's name as an
/// identifier. Link with `-lm`.
pub fn to_c(e: &Engine, file_stem: &str) -> (String, String) {
    let id = ident(e.name());
    let n = e.inputs().len();
    let m = e.outputs().len();
    let guard = format!("{}_H", ident(file_stem).to_ascii_uppercase());
    let mut h = String::new();
    let _ = writeln!(
        h,
        "/* Engine '{}' exported by pyfuzzy (fuzzy_core::codegen): Takagi-Sugeno",
        e.name()
    );
    let _ = writeln!(
        h,
        " * inference with fuzzylite 8's semantics, C99, double, no allocation."
    );
    let _ = writeln!(
        h,
        " * Inputs: {}. Outputs: {}.",
        e.inputs()
            .iter()
            .map(|v| v.name.as_str())
            .collect::<alloc::vec::Vec<_>>()
            .join(", "),
        e.outputs()
            .iter()
            .map(|v| v.name.as_str())
            .collect::<alloc::vec::Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        h,
        " * A NaN output means no rule fired and the output has no default. */"
    );
    let _ = writeln!(h, "#ifndef {guard}\n#define {guard}\n");
    let _ = writeln!(
        h,
        "#define {}_N_INPUTS {n}\n#define {}_N_OUTPUTS {m}\n",
        id.to_ascii_uppercase(),
        id.to_ascii_uppercase()
    );
    let _ = writeln!(h, "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n");
    let _ = writeln!(
        h,
        "void {id}_evaluate(const double x[{n}], double y[{m}]);\n"
    );
    let _ = writeln!(h, "#ifdef __cplusplus\n}}\n#endif\n\n#endif");
    let mut c = String::new();
    let _ = writeln!(
        c,
        "/* Engine '{}' exported by pyfuzzy: see {file_stem}.h. */",
        e.name()
    );
    let _ = writeln!(c, "#include \"{file_stem}.h\"\n#include <math.h>\n");
    c.push_str(KERNELS_C);
    let _ = writeln!(
        c,
        "\n/* Every activation finite: the exact body's results without its nan_to_num. */"
    );
    let _ = writeln!(
        c,
        "static int {id}_fast(const double x[{n}], double y[{m}]) {{"
    );
    c.push_str(&body(e, &CLang, true));
    let _ = writeln!(c, "    return 1;\n}}");
    let _ = writeln!(
        c,
        "\nstatic void {id}_exact(const double x[{n}], double y[{m}]) {{"
    );
    c.push_str(&body(e, &CLang, false));
    let _ = writeln!(c, "}}");
    let _ = writeln!(
        c,
        "\nvoid {id}_evaluate(const double x[{n}], double y[{m}]) {{"
    );
    let _ = writeln!(c, "    if (!{id}_fast(x, y)) {id}_exact(x, y);\n}}");
    (h, c)
}
