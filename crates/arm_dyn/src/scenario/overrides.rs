//! Dotted overrides of a scenario: `obstacles[2].motion.velocity = [0, 0.5]`,
//! `controller.K = [20, 70]`, `sim.duration = 5` ([`Scenario::replace`]).
//!
//! A key is a path in the file layout (the keys a scenario file writes): table keys
//! joined by `.`, array entries as `[i]` (0-based). Each override sets the value at its
//! path in the scenario's TOML tree ([`Scenario::to_value`]; tables on the way are
//! created), or with `None` removes it (the key goes back to its default; an array entry
//! is deleted). An index may be the array's length to append an entry. The new tree is
//! then read and validated by the one loader ([`Scenario::from_value`]), so defaults, key
//! names and checks are a file's.
//!
//! Errors are [`ScenarioError`]s keyed by the override that caused them, with its value:
//! `obstacles[2].motion.velocity: the override = [0.0, nan] is refused:
//! obstacles[2].motion.velocity[1]: must be finite`. An index past the end says how many
//! entries there are. A check that fails on a key no override touched (the arm now
//! overlapping a moved obstacle at the start) lists the overrides applied.

use crate::scenario::{Scenario, ScenarioError};

/// One step of an override's path.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
}

/// The steps of `key` (`a.b[2].c`), or why it is not a path.
fn parse_path(key: &str) -> Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    let mut rest = key;
    let mut first = true;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix('[') {
            let end = r.find(']').ok_or("an `[` without its `]`")?;
            let i = r[..end]
                .parse::<usize>()
                .map_err(|_| format!("`[{}]` is not an index (0, 1, ...)", &r[..end]))?;
            steps.push(Step::Index(i));
            rest = &r[end + 1..];
        } else {
            let r = if first {
                rest
            } else {
                rest.strip_prefix('.')
                    .ok_or_else(|| format!("expected `.` or `[` before `{rest}`"))?
            };
            let end = r.find(['.', '[']).unwrap_or(r.len());
            let name = &r[..end];
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(format!("`{name}` is not a key (letters, digits, `_`)"));
            }
            steps.push(Step::Key(name.to_owned()));
            rest = &r[end..];
        }
        first = false;
    }
    if steps.is_empty() {
        return Err("the key is empty".to_owned());
    }
    Ok(steps)
}

/// The text of a path up to (not including) step `n`.
fn prefix_text(steps: &[Step], n: usize) -> String {
    let mut s = String::new();
    for st in &steps[..n] {
        match st {
            Step::Key(k) if s.is_empty() => s.push_str(k),
            Step::Key(k) => {
                s.push('.');
                s.push_str(k);
            }
            Step::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

fn type_name(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::Table(_) => "a table",
        toml::Value::Array(_) => "an array",
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) | toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
    }
}

/// Sets (or with `None` removes) the value at `steps` in `root`.
fn apply(
    root: &mut toml::Value,
    steps: &[Step],
    value: Option<&toml::Value>,
) -> Result<(), String> {
    let mut cur = root;
    for (n, step) in steps.iter().enumerate() {
        let last = n + 1 == steps.len();
        let here = prefix_text(steps, n);
        match step {
            Step::Key(k) => {
                let t = match cur {
                    toml::Value::Table(t) => t,
                    other => {
                        return Err(format!("`{here}` is {}, not a table", type_name(other)));
                    }
                };
                if last {
                    match value {
                        Some(v) => {
                            t.insert(k.clone(), v.clone());
                        }
                        None => {
                            t.remove(k);
                        }
                    }
                    return Ok(());
                }
                if value.is_none() && !t.contains_key(k) {
                    return Ok(()); // removing inside a table that is not there: nothing to do
                }
                let next_is_index = matches!(steps[n + 1], Step::Index(_));
                cur = t.entry(k.clone()).or_insert_with(|| {
                    if next_is_index {
                        toml::Value::Array(Vec::new())
                    } else {
                        toml::Value::Table(toml::Table::new())
                    }
                });
            }
            Step::Index(i) => {
                let a = match cur {
                    toml::Value::Array(a) => a,
                    other => {
                        return Err(format!("`{here}` is {}, not an array", type_name(other)));
                    }
                };
                let len = a.len();
                let what = if here == "obstacles" {
                    format!("the scenario has {len} obstacles")
                } else {
                    format!("`{here}` has {len} entries")
                };
                if last {
                    return match value {
                        Some(v) if *i < len => {
                            a[*i] = v.clone();
                            Ok(())
                        }
                        Some(v) if *i == len => {
                            a.push(v.clone());
                            Ok(())
                        }
                        None if *i < len => {
                            a.remove(*i);
                            Ok(())
                        }
                        _ => Err(format!(
                            "index {i} is out of range: {what} (indices 0 to {len} to append)"
                        )),
                    };
                }
                if *i >= len {
                    return Err(format!(
                        "index {i} is out of range: {what}{}",
                        if len == 0 {
                            String::new()
                        } else {
                            format!(" (indices 0 to {})", len - 1)
                        }
                    ));
                }
                cur = &mut a[*i];
            }
        }
    }
    Ok(())
}

/// True when `key` is `path` or lies under it (`path.x`, `path[i]`).
fn under(key: &str, path: &str) -> bool {
    key == path
        || key
            .strip_prefix(path)
            .is_some_and(|r| r.starts_with('.') || r.starts_with('['))
}

fn shown(v: Option<&toml::Value>) -> String {
    v.map_or_else(|| "None (the default)".to_owned(), |v| v.to_string())
}

impl Scenario {
    /// A new scenario with the dotted `overrides` applied in order (module docs), read
    /// and validated again by [`Scenario::from_value`]; `self` is unchanged. `None` as a
    /// value removes the key (back to its default) or the array entry.
    pub fn replace(
        &self,
        overrides: &[(String, Option<toml::Value>)],
    ) -> Result<Scenario, ScenarioError> {
        let mut tree = self.to_value()?;
        for (key, value) in overrides {
            let steps = parse_path(key).map_err(|m| ScenarioError::Parse {
                key: key.clone(),
                message: format!("not an override key: {m}"),
            })?;
            apply(&mut tree, &steps, value.as_ref()).map_err(|m| ScenarioError::Parse {
                key: key.clone(),
                message: format!("the override = {} is refused: {m}", shown(value.as_ref())),
            })?;
        }
        Scenario::from_value(&tree).map_err(|e| blame(e, overrides))
    }
}

/// The loader's error `e` keyed by the override it is about (the longest path it lies
/// under), or prefixed with the list of overrides when it is about none of them.
fn blame(e: ScenarioError, overrides: &[(String, Option<toml::Value>)]) -> ScenarioError {
    // The override the error lies under, else one beside it (a missing key of the
    // table an override wrote into).
    let parent = e.key().rfind(['.', '[']).map(|i| &e.key()[..i]);
    let culprit = overrides
        .iter()
        .filter(|(k, _)| under(e.key(), k))
        .max_by_key(|(k, _)| k.len())
        .or_else(|| {
            overrides
                .iter()
                .filter(|(k, _)| parent.is_some_and(|p| under(k, p)))
                .max_by_key(|(k, _)| k.len())
        });
    let value = e.value();
    let rebuild = |key: String, message: String| match &e {
        ScenarioError::Parse { .. } => ScenarioError::Parse { key, message },
        _ => ScenarioError::Invalid {
            key,
            message,
            value,
        },
    };
    match culprit {
        Some((k, v)) => rebuild(
            k.clone(),
            format!("the override = {} is refused: {e}", shown(v.as_ref())),
        ),
        None => {
            let list: Vec<String> = overrides
                .iter()
                .map(|(k, v)| format!("{k} = {}", shown(v.as_ref())))
                .collect();
            let message = match &e {
                ScenarioError::Parse { message, .. } | ScenarioError::Invalid { message, .. } => {
                    message.clone()
                }
                other => other.to_string(),
            };
            rebuild(
                e.key().to_owned(),
                format!("{message} (after the overrides {})", list.join(", ")),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_parse_into_keys_and_indices() {
        assert_eq!(
            parse_path("obstacles[2].motion.velocity").unwrap(),
            vec![
                Step::Key("obstacles".into()),
                Step::Index(2),
                Step::Key("motion".into()),
                Step::Key("velocity".into())
            ]
        );
        for bad in ["", "a..b", "a[x]", "a[1", ".a", "a b", "a[-1]"] {
            assert!(parse_path(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn under_respects_path_boundaries() {
        assert!(under("sim.duration", "sim"));
        assert!(under("obstacles[2].radius", "obstacles[2]"));
        assert!(!under("simulation", "sim"));
        assert!(!under("obstacles[20]", "obstacles[2]"));
    }
}
