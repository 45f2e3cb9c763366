//! Rust export: a self-contained `no_std`, no-heap module.

use super::plan::{body, ident, Lang};
use crate::engine::Engine;
use alloc::format;
use alloc::string::String;
use core::fmt::Write;

/// The float type of an exported Rust module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloatType {
    /// `f64`: bit-identical to the engine.
    F64,
    /// `f32` arithmetic (transcendental functions in `f64`, rounded once).
    F32,
}

impl core::str::FromStr for FloatType {
    type Err = ();
    /// `"f64"` or `"f32"`.
    fn from_str(s: &str) -> Result<Self, ()> {
        match s {
            "f64" => Ok(FloatType::F64),
            "f32" => Ok(FloatType::F32),
            _ => Err(()),
        }
    }
}

struct RustLang;

impl Lang for RustLang {
    fn lit(&self, v: f64) -> String {
        if v.is_nan() {
            "F::NAN".into()
        } else if v == f64::INFINITY {
            "F::INFINITY".into()
        } else if v == f64::NEG_INFINITY {
            "F::NEG_INFINITY".into()
        } else {
            let s = format!("{v:?}");
            if s.starts_with('-') {
                format!("({s} as F)")
            } else {
                format!("{s} as F")
            }
        }
    }
    fn var(&self, name: &str, init: &str) -> String {
        format!("let mut {name}: F = {init};")
    }
    fn is_nan(&self, e: &str) -> String {
        format!("{e}.is_nan()")
    }
    fn set_out(&self, j: usize, e: &str) -> String {
        format!("out[{j}] = {e};")
    }
    fn bail(&self) -> String {
        "return None;".into()
    }
}

const MATH: &str = include_str!("../engine/math.rs");
const KERNELS: &str = include_str!("../engine/kernels.rs");

fn strip_crate_docs(src: &str) -> String {
    // The copies keep their code and `//!` docs; intra-doc links to the crate are dropped.
    src.replace("[`super::math`]", "`math`")
        .replace("(`crate::codegen`)", "")
}

/// The engine as a Rust module (see the [module documentation](super)).
pub fn to_rust(e: &Engine, float: FloatType) -> String {
    let n = e.inputs().len();
    let m = e.outputs().len();
    let f = match float {
        FloatType::F64 => "f64",
        FloatType::F32 => "f32",
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "//! Engine '{}' exported by pyfuzzy (fuzzy_core::codegen): Takagi-Sugeno inference\n\
         //! with fuzzylite 8's semantics, `{f}`, no_std, no heap, no unsafe.\n\
         //!\n\
         //! Use it as a module (`mod {};`) of any crate, `#![no_std]` included, and call\n\
         //! [`evaluate`]. Inputs: {}. Outputs: {}.\n\
         //! A NaN output means no rule fired and the output has no default.\n\
         //! Length: generated straight-line code (one statement per rule); regenerate it\n\
         //! from the engine rather than editing it.",
        e.name(),
        ident(e.name()),
        e.inputs()
            .iter()
            .map(|v| v.name.as_str())
            .collect::<alloc::vec::Vec<_>>()
            .join(", "),
        e.outputs()
            .iter()
            .map(|v| v.name.as_str())
            .collect::<alloc::vec::Vec<_>>()
            .join(", "),
    );
    let _ = writeln!(
        s,
        "#![allow(unused_mut, unused_parens, unused_assignments, unused_variables, dead_code, clippy::all)]\n"
    );
    let _ = writeln!(s, "/// The float type.\npub type F = {f};");
    let _ = writeln!(s, "/// Number of inputs.\npub const N_INPUTS: usize = {n};");
    let _ = writeln!(
        s,
        "/// Number of outputs.\npub const N_OUTPUTS: usize = {m};"
    );
    let names = |it: &mut dyn Iterator<Item = &str>| {
        it.map(|n| format!("\"{n}\""))
            .collect::<alloc::vec::Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(
        s,
        "/// Input names, in the order of `evaluate`'s argument.\npub const INPUT_NAMES: [&str; {n}] = [{}];",
        names(&mut e.inputs().iter().map(|v| v.name.as_str()))
    );
    let _ = writeln!(
        s,
        "/// Output names, in the order of `evaluate`'s result.\npub const OUTPUT_NAMES: [&str; {m}] = [{}];\n",
        names(&mut e.outputs().iter().map(|v| v.name.as_str()))
    );
    let _ = writeln!(s, "/// Evaluates the engine at `x` (one value per input).");
    let _ = writeln!(s, "pub fn evaluate(x: [F; {n}]) -> [F; {m}] {{");
    let _ = writeln!(
        s,
        "    match fast(x) {{\n        Some(y) => y,\n        None => exact(x),\n    }}\n}}\n"
    );
    let _ = writeln!(
        s,
        "/// `evaluate` when every activation is finite (see `exact`), else `None`."
    );
    let _ = writeln!(
        s,
        "#[inline(always)]\nfn fast(x: [F; {n}]) -> Option<[F; {m}]> {{"
    );
    let _ = writeln!(s, "    use kernels::*;");
    let _ = writeln!(s, "    let mut out: [F; {m}] = [0.0; {m}];");
    s.push_str(&body(e, &RustLang, true));
    let _ = writeln!(s, "    Some(out)\n}}\n");
    let _ = writeln!(
        s,
        "/// `evaluate` with fuzzylite's `nan_to_num` of every activation (NaN inputs...).\n#[inline(never)]\nfn exact(x: [F; {n}]) -> [F; {m}] {{"
    );
    let _ = writeln!(s, "    use kernels::*;");
    let _ = writeln!(s, "    let mut out: [F; {m}] = [0.0; {m}];");
    s.push_str(&body(e, &RustLang, false));
    let _ = writeln!(s, "    out\n}}\n");
    let _ = writeln!(
        s,
        "#[rustfmt::skip]\nmod math {{\n{}}}\n",
        strip_crate_docs(MATH)
    );
    let kernels =
        strip_crate_docs(KERNELS).replace("pub type F = f64;", &format!("pub type F = {f};"));
    let _ = writeln!(s, "#[rustfmt::skip]\nmod kernels {{\n{kernels}}}");
    s
}
