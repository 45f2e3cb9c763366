//! The general engine against fuzzylite 8's own outputs: every engine of tests/data/fll
//! (every term, hedge, T-norm, S-norm, aggregation, range lock, default, nothing fired)
//! at the points stored in tests/data/fuzzylite_reference.txt by
//! `benchmarks/fuzzylite_crosscheck.py --write` (pyfuzzylite 8.0.6). No network and no
//! fuzzylite needed here. Tolerance 1e-9 (the measured agreement is printed).

use fuzzy_core::format::from_fll;
use std::collections::BTreeMap;
use std::path::Path;

fn data() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"))
}

fn parse_row(s: &str) -> Vec<f64> {
    s.split_whitespace().map(|t| t.parse().unwrap()).collect()
}

#[test]
fn agrees_with_fuzzylite_to_1e_9() {
    let text = std::fs::read_to_string(data().join("fuzzylite_reference.txt")).unwrap();
    type Points = Vec<(Vec<f64>, Vec<f64>)>;
    let mut rows: BTreeMap<String, Points> = BTreeMap::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let mut parts = line.split('|');
        let name = parts.next().unwrap().trim().to_string();
        let x = parse_row(parts.next().unwrap());
        let y = parse_row(parts.next().unwrap());
        rows.entry(name).or_default().push((x, y));
    }
    assert!(rows.len() >= 11, "reference covers {} engines", rows.len());
    let mut worst = 0.0_f64;
    for (name, points) in &rows {
        let dir = if name.ends_with(".fis") { "fis" } else { "fll" };
        let src = std::fs::read_to_string(data().join(dir).join(name)).unwrap();
        let engine = if dir == "fis" {
            fuzzy_core::format::from_fis(&src)
        } else {
            from_fll(&src)
        }
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        for (x, want) in points {
            let got = engine.evaluate(x).unwrap();
            for (j, (g, w)) in got.iter().zip(want).enumerate() {
                let d = if (g.is_nan() && w.is_nan()) || g == w {
                    0.0
                } else {
                    (g - w).abs()
                };
                assert!(
                    d <= 1e-9,
                    "{name} output {j} at {x:?}: engine {g}, fuzzylite {w}"
                );
                worst = worst.max(d);
            }
        }
    }
    println!(
        "max |engine - fuzzylite| = {worst:e} over {} engines",
        rows.len()
    );
}
