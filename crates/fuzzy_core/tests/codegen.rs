//! Code export compiled and run: every test engine (tests/data/fll, tests/data/fis and the
//! paper's rule base) exported to Rust (f64 and f32) and C, compiled with `rustc` and the
//! system `cc`, run over a dense sample of every input range (edges, term parameters,
//! beyond the range, NaN), and compared with `Engine::evaluate`: f64 Rust bit for bit,
//! C within 1e-12, f32 Rust within 1e-4. The modules are also compiled into a
//! `#![no_std]` library. One rustc and one cc invocation for all engines.

use fuzzy_core::codegen::{to_c, to_rust, FloatType};
use fuzzy_core::engine::Engine;
use fuzzy_core::format::{from_fis, from_fll};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

fn engines() -> Vec<(String, Engine)> {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"));
    let mut out = Vec::new();
    for sub in ["fll", "fis"] {
        let Ok(rd) = std::fs::read_dir(dir.join(sub)) else {
            continue;
        };
        let mut paths: Vec<PathBuf> = rd.map(|e| e.unwrap().path()).collect();
        paths.sort();
        for p in paths {
            let text = std::fs::read_to_string(&p).unwrap();
            let e = if sub == "fll" {
                from_fll(&text)
            } else {
                from_fis(&text)
            };
            out.push((
                p.file_name().unwrap().to_string_lossy().into_owned(),
                e.unwrap(),
            ));
        }
    }
    let paper = fuzzy_core::engine::paper_engine(1.5, 0.05, 0.15).unwrap();
    out.push(("paper".into(), paper));
    out
}

/// Deterministic points: the range edges, every term parameter, 30% beyond the range,
/// random points, NaN.
fn points(e: &Engine, seed: u64) -> Vec<Vec<f64>> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut rnd = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut specials: Vec<Vec<f64>> = Vec::new();
    for v in e.inputs() {
        let mut sp = vec![v.minimum, v.maximum];
        for (_, t) in &v.terms {
            sp.extend(t.params().iter().copied().filter(|p| p.is_finite()));
        }
        specials.push(sp);
    }
    let mut pts = Vec::new();
    for k in 0..400 {
        let row = e
            .inputs()
            .iter()
            .zip(&specials)
            .map(|(v, sp)| {
                let (lo, hi) = (v.minimum, v.maximum);
                if k % 4 == 0 {
                    sp[(rnd() * sp.len() as f64) as usize % sp.len()]
                } else {
                    lo - 0.3 * (hi - lo) + 1.6 * (hi - lo) * rnd()
                }
            })
            .collect();
        pts.push(row);
    }
    pts.push(vec![f64::NAN; e.inputs().len()]);
    pts
}

fn tmp() -> PathBuf {
    let d = std::env::temp_dir().join(format!("fuzzy_core_codegen_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().expect("compiler / program runs");
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn parse_bits(s: &str) -> Vec<f64> {
    s.lines()
        .map(|l| f64::from_bits(u64::from_str_radix(l.trim(), 16).unwrap()))
        .collect()
}

fn expected(all: &[(String, Engine)]) -> Vec<(String, f64)> {
    let mut want = Vec::new();
    for (k, (name, e)) in all.iter().enumerate() {
        for p in points(e, k as u64 + 1) {
            for y in e.evaluate(&p).unwrap() {
                want.push((format!("{name} at {p:?}"), y));
            }
        }
    }
    want
}

fn rust_program(all: &[(String, Engine)], dir: &Path, float: FloatType) -> PathBuf {
    let f = if float == FloatType::F64 {
        "f64"
    } else {
        "f32"
    };
    let mut main = String::new();
    let mut lib = String::from("#![no_std]\n");
    for (k, (_, e)) in all.iter().enumerate() {
        let file = format!("e{k}_{f}.rs");
        std::fs::write(dir.join(&file), to_rust(e, float)).unwrap();
        writeln!(main, "#[path = \"{file}\"] mod e{k};").unwrap();
        writeln!(lib, "#[path = \"{file}\"] pub mod e{k};").unwrap();
    }
    for (k, (_, e)) in all.iter().enumerate() {
        let pts = points(e, k as u64 + 1);
        let n = e.inputs().len();
        let rows: Vec<String> = pts
            .iter()
            .map(|p| {
                format!(
                    "[{}]",
                    p.iter()
                        .map(|v| format!("{:#x}", v.to_bits()))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
            .collect();
        writeln!(
            main,
            "static P{k}: [[u64; {n}]; {}] = [{}];",
            pts.len(),
            rows.join(", ")
        )
        .unwrap();
    }
    writeln!(main, "fn main() {{").unwrap();
    for (k, _) in all.iter().enumerate() {
        writeln!(
            main,
            "    for p in P{k}.iter() {{ let x = p.map(|b| f64::from_bits(b) as e{k}::F); for y in e{k}::evaluate(x) {{ println!(\"{{:016x}}\", (y as f64).to_bits()); }} }}"
        )
        .unwrap();
    }
    writeln!(main, "}}").unwrap();
    std::fs::write(dir.join(format!("main_{f}.rs")), main).unwrap();
    std::fs::write(dir.join(format!("lib_{f}.rs")), lib).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    // The modules in a #![no_std] library: they need nothing but core.
    run(Command::new(&rustc)
        .current_dir(dir)
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "lib",
            "--emit=metadata",
            "-D",
            "warnings",
        ])
        .arg(format!("lib_{f}.rs"))
        .args(["--crate-name", &format!("nostd_{f}"), "-o"])
        .arg(dir.join(format!("libnostd_{f}.rmeta"))));
    let exe = dir.join(format!("main_{f}"));
    run(Command::new(&rustc)
        .current_dir(dir)
        .args(["--edition", "2021", "-C", "opt-level=1", "-o"])
        .arg(&exe)
        .arg(format!("main_{f}.rs")));
    exe
}

#[test]
fn rust_export_f64_is_bit_identical_and_no_std() {
    let all = engines();
    let dir = tmp();
    let exe = rust_program(&all, &dir, FloatType::F64);
    let got = parse_bits(&run(&mut Command::new(exe)));
    let want = expected(&all);
    assert_eq!(got.len(), want.len());
    for (g, (at, w)) in got.iter().zip(&want) {
        assert!(
            g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()),
            "{at}: exported {g}, engine {w}"
        );
    }
    println!(
        "{} outputs of {} engines bit-identical",
        got.len(),
        all.len()
    );
}

#[test]
fn rust_export_f32_is_close() {
    let all = engines();
    let dir = tmp();
    let exe = rust_program(&all, &dir, FloatType::F32);
    let got = parse_bits(&run(&mut Command::new(exe)));
    let want = expected(&all);
    let mut worst = 0.0_f64;
    for (g, (at, w)) in got.iter().zip(&want) {
        if g.is_nan() || w.is_nan() {
            assert!(g.is_nan() && w.is_nan(), "{at}: f32 {g}, engine {w}");
            continue;
        }
        let d = (g - w).abs() / w.abs().max(1.0);
        worst = worst.max(d);
    }
    println!("f32 export: max relative difference {worst:e}");
    assert!(worst < 1e-4, "{worst}");
}

#[test]
fn c_export_matches_within_1e_12() {
    let all = engines();
    let dir = tmp();
    let mut main = String::from("#include <stdio.h>\n#include <string.h>\n#include <stdint.h>\n");
    let mut sources = Vec::new();
    for (k, (_, e)) in all.iter().enumerate() {
        let stem = format!("c{k}");
        let mut renamed = e.clone();
        // distinct function names: `<id>_evaluate` comes from the engine's name
        let text = fuzzy_core::format::to_fll(e).replacen(
            &format!("Engine: {}", e.name()),
            &format!("Engine: c{k}"),
            1,
        );
        renamed = from_fll(&text).unwrap_or(renamed);
        let (h, c) = to_c(&renamed, &stem);
        std::fs::write(dir.join(format!("{stem}.h")), h).unwrap();
        std::fs::write(dir.join(format!("{stem}.c")), c).unwrap();
        sources.push(format!("{stem}.c"));
        writeln!(main, "#include \"{stem}.h\"").unwrap();
    }
    main.push_str(
        "static double bits(uint64_t u) { double d; memcpy(&d, &u, 8); return d; }\n\
         static void put(double d) { uint64_t u; memcpy(&u, &d, 8); printf(\"%016llx\\n\", (unsigned long long)u); }\n\
         ",
    );
    let mut body = String::from("int main(void) {\n");
    for (k, (_, e)) in all.iter().enumerate() {
        let (n, m) = (e.inputs().len(), e.outputs().len());
        let pts = points(e, k as u64 + 1);
        let rows: Vec<String> = pts
            .iter()
            .map(|p| {
                format!(
                    "{{{}}}",
                    p.iter()
                        .map(|v| format!("{:#x}ULL", v.to_bits()))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
            .collect();
        writeln!(
            main,
            "static const uint64_t P{k}[{}][{n}] = {{{}}};",
            pts.len(),
            rows.join(", ")
        )
        .unwrap();
        writeln!(
            body,
            "  for (size_t i = 0; i < {}; i++) {{ double x[{n}], y[{m}]; for (int j = 0; j < {n}; j++) x[j] = bits(P{k}[i][j]); c{k}_evaluate(x, y); for (int j = 0; j < {m}; j++) put(y[j]); }}",
            pts.len()
        )
        .unwrap();
    }
    main.push_str(&body);
    main.push_str("  return 0;\n}\n");
    std::fs::write(dir.join("main.c"), main).unwrap();
    let exe = dir.join("main_c");
    run(
        Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
            .current_dir(&dir)
            .args([
                "-std=c99",
                "-O2",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-ffp-contract=off",
                "-o",
            ])
            .arg(&exe)
            .arg("main.c")
            .args(&sources)
            .arg("-lm"),
    );
    let got = parse_bits(&run(&mut Command::new(exe)));
    let want = expected(&all);
    assert_eq!(got.len(), want.len());
    let mut worst = 0.0_f64;
    for (g, (at, w)) in got.iter().zip(&want) {
        if g.is_nan() || w.is_nan() {
            assert!(g.is_nan() && w.is_nan(), "{at}: C {g}, engine {w}");
            continue;
        }
        let d = (g - w).abs();
        assert!(d <= 1e-12, "{at}: C {g}, engine {w}");
        worst = worst.max(d);
    }
    println!(
        "C export: {} outputs, max |C - engine| = {worst:e}",
        got.len()
    );
}

/// benches/exported/four_by_three.rs is `to_rust` of benches/four_by_three.fll: regenerate
/// it with `UPDATE_EXPORTED=1 cargo test -p fuzzy_core --test codegen`.
#[test]
fn bench_export_is_current() {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/benches"));
    let e = from_fll(&std::fs::read_to_string(dir.join("four_by_three.fll")).unwrap()).unwrap();
    let code = to_rust(&e, FloatType::F64);
    let path = dir.join("exported/four_by_three.rs");
    if std::env::var_os("UPDATE_EXPORTED").is_some() {
        std::fs::write(&path, &code).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == code,
        "{} is stale: rerun with UPDATE_EXPORTED=1",
        path.display()
    );
}
