//! The seeded random-scene generator: deterministic per seed, valid scenes (no contact at
//! the start, goal clear of obstacles), runnable.

use arm_dyn::geometry::obstacle::Shape;
use arm_dyn::scenario::scene_gen::{random_scene, SceneGenConfig, SplitMix64};
use arm_dyn::sim::config::SimConfig;

#[test]
fn the_same_seed_gives_the_same_scene_and_seeds_differ() {
    let cfg = SceneGenConfig::default();
    for seed in [0, 1, 42, u64::MAX] {
        assert_eq!(random_scene(seed, &cfg), random_scene(seed, &cfg));
    }
    assert_ne!(random_scene(1, &cfg), random_scene(2, &cfg));
    let mut a = SplitMix64::new(7);
    let mut b = SplitMix64::new(7);
    assert!((0..100).all(|_| a.next_u64() == b.next_u64()));
}

#[test]
fn random_scenes_are_valid_and_clear_at_start_and_goal() {
    let cfg = SceneGenConfig {
        moving_probability: 0.5,
        ..SceneGenConfig::default()
    };
    let mut counts = [0usize; 5];
    for seed in 0..200 {
        let s = random_scene(seed, &cfg);
        s.validate().unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        assert!((1..=4).contains(&s.obstacles.len()) || s.obstacles.is_empty());
        counts[s.obstacles.len()] += 1;
        assert!((s.goal_q() - s.start_state().q).norm() >= cfg.min_goal_distance);
        // The goal configuration is clear too.
        let arm = s.build_arm().unwrap();
        let obstacles = s.build_obstacles().unwrap();
        let p = arm_dyn::geometry::proximity::sense(
            &arm.link_segments(s.goal_q()),
            arm.radius(),
            &obstacles,
            0.0,
            f64::INFINITY,
        );
        for l in p.links.iter().flatten() {
            assert!(
                l.separation.distance >= cfg.clearance - 1e-12,
                "seed {seed}"
            );
        }
    }
    eprintln!("obstacle counts 0..4 over 200 seeds: {counts:?}");
    assert!(counts[1..].iter().all(|&c| c > 20));
}

#[test]
fn random_scenes_run() {
    let cfg = SceneGenConfig {
        sim: SimConfig {
            duration: 20.0,
            record: false,
            ..SimConfig::default()
        },
        ..SceneGenConfig::default()
    };
    let (mut ok, mut collided, mut stalled) = (0, 0, 0);
    for seed in 0..20 {
        let s = random_scene(seed, &cfg);
        let r = s.run().unwrap();
        let m = &r.metrics;
        ok += m.success as usize;
        collided += m.collided as usize;
        stalled += m.stalled_at.is_some() as usize;
        assert!(r.final_state.is_finite(), "seed {seed}");
    }
    eprintln!("20 random scenes (fuzzy, paper gains): {ok} successes, {collided} collisions, {stalled} stalls");
}

#[test]
fn boxes_and_disks_both_occur() {
    let cfg = SceneGenConfig::default();
    let (mut disks, mut boxes) = (0, 0);
    for seed in 0..50 {
        for o in random_scene(seed, &cfg).obstacles {
            match o.shape {
                Shape::Disk { .. } => disks += 1,
                Shape::Box { .. } => boxes += 1,
                Shape::Polygon { .. } => unreachable!(),
            }
        }
    }
    assert!(disks > 20 && boxes > 20, "{disks} disks, {boxes} boxes");
}

#[test]
fn random_scenes_can_be_saved_and_read_back() {
    let cfg = SceneGenConfig {
        moving_probability: 0.5,
        ..SceneGenConfig::default()
    };
    for seed in 0..20 {
        let s = random_scene(seed, &cfg);
        let text = s.to_toml_string().unwrap();
        assert_eq!(
            arm_dyn::scenario::Scenario::from_toml_str(&text).unwrap(),
            s,
            "{text}"
        );
    }
}

#[test]
fn scene_gen_config_rejects_bad_settings_naming_the_field() {
    use arm_dyn::scenario::scene_gen::SceneGenConfig;
    use arm_dyn::ArmError;
    assert_eq!(SceneGenConfig::default().validate(), Ok(()));
    let name_of = |c: SceneGenConfig| match c.validate() {
        Err(ArmError::OutOfRange { name, .. })
        | Err(ArmError::NonFinite { name, .. })
        | Err(ArmError::NotPositive { name, .. })
        | Err(ArmError::Negative { name, .. }) => name,
        other => panic!("expected a named rejection, got {other:?}"),
    };
    let d = SceneGenConfig::default;
    assert_eq!(
        name_of(SceneGenConfig {
            box_probability: 1.5,
            ..d()
        }),
        "box_probability"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            moving_probability: f64::NAN,
            ..d()
        }),
        "moving_probability"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            obstacles: (3, 2),
            ..d()
        }),
        "obstacles[0]"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            disk_radius: (0.3, 0.1),
            ..d()
        }),
        "disk_radius[0]"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            disk_radius: (0.0, 0.1),
            ..d()
        }),
        "disk_radius[0]"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            q_range: [(-1.0, 1.0), (1.0, f64::INFINITY)],
            ..d()
        }),
        "q_range[1][1]"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            max_speed: -0.1,
            ..d()
        }),
        "max_speed"
    );
    assert_eq!(
        name_of(SceneGenConfig {
            clearance: -1.0,
            ..d()
        }),
        "clearance"
    );
}
