//! Issue 17 item 2: the harmonic field's construction work is bounded. A wide `domain`
//! holds many copies of every C-obstacle (angles are not wrapped), and the dense density
//! solve is quadratic in memory and cubic in time in the panel count: +-20 rad took 25 s
//! and 360 MB, +-1000 rad aborted allocating hundreds of GB. Now more than
//! `MAX_PANELS` panels are refused, naming `panels` and the count, before any is built.

use std::time::Instant;

use arm_dyn::control::harmonic::cspace::Domain;
use arm_dyn::control::harmonic::{HarmonicController, HarmonicParams, MAX_PANELS};
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::scenario::paper::PaperCase;
use arm_dyn::{ArmError, Vec2};

use crate::common::{paper_obstacles, PAPER_GOAL};

fn with_domain(half: f64) -> Result<HarmonicController, ArmError> {
    let params = HarmonicParams {
        domain: Domain {
            lo: Vec2::new(-half, -half),
            hi: Vec2::new(half, half),
        },
        ..HarmonicParams::default()
    };
    HarmonicController::new(
        TwoLinkArm::paper(),
        &paper_obstacles(PaperCase::Case1a),
        PAPER_GOAL,
        params,
    )
}

#[test]
fn wide_domains_are_refused_by_panel_count() {
    for half in [20.0, 1000.0, 1e12] {
        let t = Instant::now();
        match with_domain(half) {
            Err(ArmError::OutOfRange {
                name: "panels",
                value,
                ..
            }) => {
                assert!(value > MAX_PANELS as f64, "{half}: {value}");
            }
            other => panic!("domain +-{half}: {other:?}"),
        }
        assert!(
            t.elapsed().as_secs_f64() < 20.0,
            "{half}: {:?}",
            t.elapsed()
        );
    }
}

#[test]
fn the_default_domain_stays_well_inside_the_bound() {
    let c = with_domain(core::f64::consts::PI).unwrap();
    let n = c.source_panels().len();
    assert!(n > 100 && n < MAX_PANELS / 4, "{n}");
}
