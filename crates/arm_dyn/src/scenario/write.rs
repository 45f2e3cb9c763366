//! Writing a [`Scenario`] back in the file layout: [`Scenario::to_value`] and
//! [`Scenario::to_toml_string`], keys at their defaults left out, required keys always
//! kept, so that [`Scenario::from_value`] reads the result back equal.

use crate::control::safety::SafetyConfig;
use crate::model::joint_limit::{JointLimit, StopModel};
use crate::model::state::Vec2;
use crate::scenario::{value_ser, Scenario, ScenarioError, LAYOUT};
use crate::sim::config::{Limits, SimConfig};
use crate::sim::torque_shaping::TorqueShaping;

impl Scenario {
    /// The scenario as a TOML table in the file layout, keys at their defaults left out
    /// (an empty name or description, default settings, default gains of the chosen
    /// controller and preset, a zero start velocity...). [`Scenario::from_value`] reads it back equal.
    /// Errors only for values TOML cannot hold (an integer setting beyond `i64::MAX`).
    pub fn to_value(&self) -> Result<toml::Value, ScenarioError> {
        let write = |s: &Scenario| match value_ser::to_value(s, &LAYOUT) {
            Ok(Some(v)) => Ok(v),
            Ok(None) => Err(ScenarioError::invalid("", "the scenario wrote nothing")),
            Err(e) => Err(ScenarioError::invalid("", e.0)),
        };
        let mut v = write(self)?;
        let defaults = Scenario {
            name: String::new(),
            description: String::new(),
            arm: self.arm.defaults_of_preset(),
            controller: self.controller.defaults_of_preset(),
            start: self.start,
            goal: self.goal,
            obstacles: Vec::new(),
            sim: SimConfig::default(),
            limits: Limits {
                // min and max are required: NaN never equals them, so they stay.
                q2: self.limits.q2.map(|l| JointLimit {
                    min: f64::NAN,
                    max: f64::NAN,
                    model: match l.model {
                        StopModel::SpringDamper { .. } => StopModel::default(),
                        StopModel::Inelastic => StopModel::Inelastic,
                    },
                }),
                torque: TorqueShaping::default(),
            },
            // A [safety] table is kept (its presence switches the filter on), its keys
            // at their defaults pruned.
            safety: self.safety.map(|_| SafetyConfig::default()),
        };
        let d = write(&defaults)?;
        if let (toml::Value::Table(t), toml::Value::Table(dt)) = (&mut v, &d) {
            for key in ["name", "description", "arm", "sim", "limits"] {
                if t.get(key).is_some() && t.get(key) == dt.get(key) {
                    t.remove(key);
                }
            }
            for key in ["arm", "controller", "sim", "limits", "safety"] {
                if let (Some(sub), Some(dsub)) = (t.get_mut(key), dt.get(key)) {
                    prune_defaults(sub, dsub);
                }
            }
            if self.start.qdot == Vec2::zeros() {
                if let Some(toml::Value::Table(start)) = t.get_mut("start") {
                    start.remove("qdot");
                }
            }
        }
        Ok(v)
    }

    /// The scenario as TOML text ([`Scenario::to_value`]).
    pub fn to_toml_string(&self) -> Result<String, ScenarioError> {
        toml::to_string_pretty(&self.to_value()?)
            .map_err(|e| ScenarioError::invalid("", e.to_string()))
    }
}

/// Tag keys stay in a pruned table even when they equal the default's.
fn is_tag_key(k: &str) -> bool {
    LAYOUT.tags.iter().any(|(_, tag, _)| *tag == k)
}

/// Removes from table `v` every key whose value equals `d`'s, except tag keys; a
/// sub-table that differs is pruned the same way, key by key.
fn prune_defaults(v: &mut toml::Value, d: &toml::Value) {
    let (toml::Value::Table(t), toml::Value::Table(dt)) = (v, d) else {
        return;
    };
    let keys: Vec<String> = t.keys().cloned().collect();
    for k in keys {
        if is_tag_key(&k) {
            continue;
        }
        let Some(dv) = dt.get(&k) else { continue };
        if t.get(&k) == Some(dv) {
            t.remove(&k);
        } else if let Some(sub) = t.get_mut(&k) {
            prune_defaults(sub, dv);
        }
    }
}
